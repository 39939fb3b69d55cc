// Fault injection for the fault matrix (issue 10; docs/reliability.md): decorators that sit
// between a driver and what it talks to, as PX4's failure injection does per component.
//   FaultyFtSensor   around the F/T sensor (its driver): off, stuck, NaN, Inf, a bias jump,
//                    a scale error, one spike, saturation (the board's status), intermittent
//   FaultyPort       around a datagram port (the MXT link, CAN over UDP, the host link):
//                    loss, delay (each datagram one later), garbage bytes, intermittent loss
//   FaultyCanBus     around a CAN bus: bus-off, a full transmit queue
// Each is transparent while its fault is kNone. Deterministic (seeded), heap-free.
#pragma once

#include <array>
#include <cstdint>

#include "common/random.h"
#include "hal/can_bus.h"
#include "hal/datagram_port.h"
#include "hal/ft_sensor.h"

namespace tactus::sim {

enum class FtFault : std::uint8_t {
  kNone,
  kOff,           // no samples
  kStuck,         // the last good sample, repeated
  kNaN,           // Fx not a number
  kInf,           // Tz infinite
  kBiasJump,      // +3 N on Fz from now on
  kScaleError,    // every channel x 1.5
  kSpike,         // one sample with +40 N on Fz, then normal
  kSaturation,    // the board reports its ADC out of range (status bit 1)
  kIntermittent,  // three samples in four missing
};

class FaultyFtSensor final : public hal::FtSensor {
 public:
  explicit FaultyFtSensor(hal::FtSensor& inner) : inner_(inner) {}
  void Set(FtFault fault) {
    fault_ = fault;
    count_ = 0;
  }

 private:
  Status DoRead(std::uint64_t now_ns, hal::FtSample& out) override;
  hal::FtSensor& inner_;
  FtFault fault_ = FtFault::kNone;
  hal::FtSample held_;
  std::uint32_t count_ = 0;
};

enum class PortFault : std::uint8_t {
  kNone,
  kLoss,          // nothing arrives
  kDelay,         // each datagram arrives after the next one was sent (one late)
  kGarbage,       // what arrives is random bytes
  kIntermittent,  // every other datagram lost
};

// Faults apply to what this end receives (the replies, for a driver's port).
class FaultyPort final : public hal::DatagramPort {
 public:
  explicit FaultyPort(hal::DatagramPort& inner, std::uint64_t seed = 5)
      : inner_(inner), random_(seed) {}
  void Set(PortFault fault) { fault_ = fault; }

 private:
  Status DoSend(const std::uint8_t* data, std::size_t length) override {
    return inner_.Send(data, length);
  }
  Status DoReceive(std::uint8_t* data, std::size_t capacity, std::size_t& length) override;
  const hal::DatagramCounters& DoCounters() const override { return inner_.Counters(); }

  hal::DatagramPort& inner_;
  Random random_;
  PortFault fault_ = PortFault::kNone;
  std::array<std::uint8_t, 256> held_{};
  std::size_t held_length_ = 0;
  bool has_held_ = false;
  std::uint32_t count_ = 0;
};

enum class CanFault : std::uint8_t { kNone, kBusOff, kTxFull };

class FaultyCanBus final : public hal::CanBus {
 public:
  explicit FaultyCanBus(hal::CanBus& inner) : inner_(inner) {}
  void Set(CanFault fault) { fault_ = fault; }

 private:
  Status DoSend(const CanFrame& frame) override;
  Status DoReceive(CanFrame& frame) override;
  hal::CanBusState DoState() const override {
    return fault_ == CanFault::kBusOff ? hal::CanBusState::kBusOff : inner_.State();
  }
  const hal::CanBusCounters& DoCounters() const override { return inner_.Counters(); }

  hal::CanBus& inner_;
  CanFault fault_ = CanFault::kNone;
};

const char* FtFaultName(FtFault f);
const char* PortFaultName(PortFault f);
const char* CanFaultName(CanFault f);

}  // namespace tactus::sim
