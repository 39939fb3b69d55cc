// libFuzzer: the MELFA MXT packet decoder and the driver fed with the input as replies.
// Properties: no crash or UB; an accepted packet re-encodes to bytes that decode to the same
// fields (a round trip); the driver's command stays finite and never moves more than
// max_step_rad per cycle, whatever the controller says.
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "common/byte_order.h"
#include "hal/drivers/mxt_arm.h"
#include "hal/drivers/mxt_packet.h"
#include "tests/fuzz/fuzz_check.h"

namespace mxt = tactus::hal::mxt;

namespace {

// Hands out the input in 196-byte replies, the counter patched to match what was sent
// (so the driver takes them), then whatever is left.
class ScriptedPort final : public tactus::hal::DatagramPort {
 public:
  ScriptedPort(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  std::uint32_t last_count = 0;

 private:
  tactus::Status DoSend(const std::uint8_t* d, std::size_t n) override {
    if (n == mxt::kPacketBytes) last_count = tactus::GetLe32(d + 60);
    return tactus::Status::kOk;
  }
  tactus::Status DoReceive(std::uint8_t* d, std::size_t capacity, std::size_t& n) override {
    if (pos_ >= size_ || served_) {
      served_ = false;
      return tactus::Status::kBusy;
    }
    n = std::min<std::size_t>(mxt::kPacketBytes, size_ - pos_);
    if (n > capacity) return tactus::Status::kBusy;
    std::memcpy(d, data_ + pos_, n);
    if (n == mxt::kPacketBytes && (data_[pos_ + 6] & 1) != 0) tactus::PutLe32(d + 60, last_count);
    pos_ += n;
    served_ = true;
    return tactus::Status::kOk;
  }
  const tactus::hal::DatagramCounters& DoCounters() const override { return counters_; }
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
  bool served_ = false;
  tactus::hal::DatagramCounters counters_;
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  mxt::Packet p;
  if (mxt::Decode(data, size, p) == tactus::Status::kOk) {
    std::uint8_t again[mxt::kPacketBytes];
    mxt::Encode(p, again);
    mxt::Packet q;
    if (mxt::Decode(again, sizeof again, q) != tactus::Status::kOk || q.c_count != p.c_count ||
        q.command != p.command || q.recv_type != p.recv_type ||
        std::memcmp(q.dat.f.data(), p.dat.f.data(), sizeof p.dat.f) != 0) {
      tactus::fuzz::Fail("fuzz_mxt", "an accepted packet does not survive a round trip");
    }
  }
  ScriptedPort port(data, size);
  tactus::hal::MxtArmConfig config;
  tactus::hal::MxtArm arm(port, config);
  (void)arm.Start();
  tactus::Vec6 previous = arm.last_command();
  bool had = false;
  for (std::size_t i = 0; i < size / mxt::kPacketBytes + 3; ++i) {
    tactus::Vec6 wish = arm.last_command();
    wish(0) += 0.01;
    (void)arm.Cycle(arm.ready() ? &wish : nullptr);
    const tactus::Vec6 now = arm.last_command();
    if (!now.allFinite()) tactus::fuzz::Fail("fuzz_mxt", "a non-finite command");
    if (had && (now - previous).cwiseAbs().maxCoeff() > config.max_step_rad + 1e-12)
      tactus::fuzz::Fail("fuzz_mxt", "the command jumped");
    had = arm.ready();
    previous = now;
  }
  return 0;
}
