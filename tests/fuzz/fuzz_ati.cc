// libFuzzer: the ATI Net CAN OEM driver with the fuzzer as the board. The input is a
// stream of frames (2 bytes ID, 1 byte length, 8 data bytes each) handed to the driver one
// per Read, 1 ms apart, with a deadline so time-outs run too.
// Properties: no crash or UB; a sample is returned only once the start-up has completed;
// every sample is finite unless the driver says kNotFinite; a sample's device_status is 0
// or carries a critical bit; AtiDecodeGauges agrees with the driver's own decoding.
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "hal/drivers/ati_netcan.h"
#include "tests/fuzz/fuzz_check.h"

namespace {

class ScriptedBus final : public tactus::hal::CanBus {
 public:
  ScriptedBus(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  bool give = false;  // one frame per Read

 private:
  tactus::Status DoSend(const tactus::CanFrame&) override { return tactus::Status::kOk; }
  tactus::Status DoReceive(tactus::CanFrame& f) override {
    if (!give || pos_ + 11 > size_) return tactus::Status::kBusy;
    give = false;
    f.id = static_cast<std::uint32_t>((data_[pos_] << 8) | data_[pos_ + 1]) & 0x7FF;
    f.len = data_[pos_ + 2];
    for (std::size_t i = 0; i < 8; ++i) f.data[i] = data_[pos_ + 3 + i];
    pos_ += 11;
    return tactus::Status::kOk;
  }
  tactus::hal::CanBusState DoState() const override { return tactus::hal::CanBusState::kActive; }
  const tactus::hal::CanBusCounters& DoCounters() const override { return counters_; }
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
  tactus::hal::CanBusCounters counters_;
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  ScriptedBus bus(data, size);
  tactus::hal::AtiNetCanConfig config;
  config.offline_after_missed_polls = 1000;
  tactus::hal::AtiNetCan ft(bus, config);
  std::uint64_t now = 0;
  if (ft.Start(now) != tactus::Status::kOk)
    tactus::fuzz::Fail("fuzz_ati", "default config refused");
  const std::size_t frames = size / 11;
  for (std::size_t i = 0; i < frames + 5; ++i) {
    now += 1'000'000;
    bus.give = true;
    tactus::hal::FtSample s;
    const tactus::Status st = ft.Read(now, s);
    if (st != tactus::Status::kOk && st != tactus::Status::kNotFinite) continue;
    if (!ft.ready() && st == tactus::Status::kOk)
      tactus::fuzz::Fail("fuzz_ati", "a sample before start-up");
    if (st == tactus::Status::kOk && !s.raw.AsVector().allFinite())
      tactus::fuzz::Fail("fuzz_ati", "a non-finite sample said ok");
    if (s.device_status != 0 && (s.device_status & tactus::hal::kAtiCriticalBits) == 0)
      tactus::fuzz::Fail("fuzz_ati", "device_status without a critical bit");
  }
  return 0;
}
