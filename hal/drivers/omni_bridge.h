// Both ends of the Omni bridge (common/omni_bridge.h) over any hal::DatagramPort.
//
// OmniBridge is tactus's end, an hal::HapticDevice: Read takes the newest stylus datagram
// (older sequence numbers and malformed ones are counted and dropped); SetForce sends the
// force, clipped to max_force_n, or zero with "disabled" once the stylus stream is older
// than stale_ns, so a dead bridge or a dead tactus never leaves a force on the hand.
//
// OmniBridgePeer is the reference bridge end: what a driver next to the device does (and
// what the tests run): send the stylus state each servo cycle, render the last force
// received, and render zero when no force has come for its own timeout.
#pragma once

#include <array>
#include <cstdint>

#include "common/omni_bridge.h"
#include "hal/datagram_port.h"
#include "hal/haptic_device.h"

namespace tactus::hal {

struct OmniBridgeCounters {
  std::uint32_t received = 0;
  std::uint32_t malformed = 0;
  std::uint32_t out_of_order = 0;  // an older sequence than one already taken
  std::uint32_t sent = 0;
  std::uint32_t stale_zeroed = 0;  // forces sent as zero because the stream was stale
};

class OmniBridge final : public HapticDevice {
 public:
  OmniBridge(DatagramPort& port, double max_force_n = 3.3, std::uint64_t stale_ns = 50'000'000)
      : port_(port), max_force_n_(max_force_n), stale_ns_(stale_ns) {}
  bool stale(std::uint64_t now_ns) const { return !have_ || now_ns - last_rx_ns_ > stale_ns_; }
  const OmniBridgeCounters& counters() const { return counters_; }
  std::uint32_t last_sequence() const { return last_sequence_; }

 private:
  Status DoRead(std::uint64_t now_ns, StylusSample& out) override;
  void DoSetForce(std::uint64_t now_ns, const Vec3& force) override;

  DatagramPort& port_;
  double max_force_n_;
  std::uint64_t stale_ns_;
  bool have_ = false;
  std::uint64_t last_rx_ns_ = 0;
  std::uint32_t last_sequence_ = 0;
  std::uint32_t sent_sequence_ = 0;
  OmniBridgeCounters counters_;
  std::array<std::uint8_t, 64> buffer_{};
};

class OmniBridgePeer {
 public:
  explicit OmniBridgePeer(DatagramPort& port, std::uint64_t stale_ns = 50'000'000)
      : port_(port), stale_ns_(stale_ns) {}
  // Sends one stylus datagram (its sequence is set here) and takes the forces that came.
  Status Servo(std::uint64_t now_ns, omni::StylusDatagram stylus);
  // What the device renders now, N: the last force, or zero when it is stale or disabled.
  Vec3 Rendered(std::uint64_t now_ns) const;
  std::uint32_t malformed() const { return malformed_; }

 private:
  DatagramPort& port_;
  std::uint64_t stale_ns_;
  std::uint32_t sequence_ = 0;
  bool have_ = false;
  std::uint64_t last_rx_ns_ = 0;
  omni::ForceDatagram last_;
  std::uint32_t malformed_ = 0;
  std::array<std::uint8_t, 64> buffer_{};
};

}  // namespace tactus::hal
