// The Omni bridge datagrams from hand-laid bytes, their rejections, and both ends'
// staleness: no force sticks when either side goes quiet.
#include "hal/drivers/omni_bridge.h"

#include <cstring>
#include <limits>

#include "common/host_link.h"
#include "hal/sim/datagram_pipe.h"
#include "tests/support/test.h"

namespace tactus::hal {
namespace {

// Stylus: grey pressed, sequence 5, t = 0x0000000100000002 ns, x = 0.25 m, y = -1 m,
// z = 0, orientation identity; the CRC-16/CCITT-FALSE of bytes 0..49 at 50.
void GoldenStylus(std::uint8_t (&b)[omni::kStylusBytes]) {
  std::memset(b, 0, sizeof b);
  const std::uint8_t head[20] = {0x4F, 0x4D, 0x4E, 0x31, 0x01, 0x00, 0x01, 0x00, 0x05, 0x00,
                                 0x00, 0x00, 0x02, 0x00, 0x00, 0x00, 0x01, 0x00, 0x00, 0x00};
  std::memcpy(b, head, sizeof head);
  b[22] = 0x80, b[23] = 0x3E;  // x 0.25f = 0x3E800000
  b[26] = 0x80, b[27] = 0xBF;  // y -1.0f = 0xBF800000
  b[34] = 0x80, b[35] = 0x3F;  // qw 1.0f
  const std::uint16_t crc = link::Crc16(b, 50);
  b[50] = static_cast<std::uint8_t>(crc);
  b[51] = static_cast<std::uint8_t>(crc >> 8);
}

TEST(OmniDatagram, StylusFromTheDocumentedLayout) {
  std::uint8_t b[omni::kStylusBytes];
  GoldenStylus(b);
  omni::StylusDatagram d;
  ASSERT_EQ(omni::DecodeStylus(b, sizeof b, d), Status::kOk);
  EXPECT_TRUE(d.grey);
  EXPECT_FALSE(d.white);
  EXPECT_EQ(d.sequence, 5u);
  EXPECT_EQ(d.timestamp_ns, 0x0000000100000002ULL);
  EXPECT_EQ(d.position[0], 0.25F);
  EXPECT_EQ(d.position[1], -1.0F);
  EXPECT_EQ(d.orientation[0], 1.0F);
  std::uint8_t again[omni::kStylusBytes];
  omni::EncodeStylus(d, again);
  EXPECT_EQ(std::memcmp(b, again, sizeof b), 0);
}

TEST(OmniDatagram, RejectsWhatIsNotAStylus) {
  std::uint8_t b[omni::kStylusBytes];
  omni::StylusDatagram d;
  GoldenStylus(b);
  EXPECT_EQ(omni::DecodeStylus(b, sizeof b - 1, d), Status::kCorrupt);
  b[20] ^= 0x01;  // one bit: the CRC catches it
  EXPECT_EQ(omni::DecodeStylus(b, sizeof b, d), Status::kCorrupt);
  GoldenStylus(b);
  b[4] = 2;  // version 2
  EXPECT_EQ(omni::DecodeStylus(b, sizeof b, d), Status::kCorrupt);
  omni::StylusDatagram bad;
  bad.position[2] = std::numeric_limits<float>::quiet_NaN();
  omni::EncodeStylus(bad, b);
  EXPECT_EQ(omni::DecodeStylus(b, sizeof b, d), Status::kNotFinite);
  bad = omni::StylusDatagram{};
  bad.orientation[0] = 0.5F;
  omni::EncodeStylus(bad, b);
  EXPECT_EQ(omni::DecodeStylus(b, sizeof b, d), Status::kInvalidArgument);
  // A force datagram is not a stylus datagram.
  std::uint8_t f[omni::kForceBytes];
  omni::EncodeForce(omni::ForceDatagram{}, f);
  EXPECT_EQ(omni::DecodeStylus(f, sizeof f, d), Status::kCorrupt);
  omni::ForceDatagram fd;
  EXPECT_EQ(omni::DecodeForce(f, sizeof f, fd), Status::kOk);
  f[6] = 0x04;  // unknown flag
  EXPECT_EQ(omni::DecodeForce(f, sizeof f, fd), Status::kCorrupt);
}

constexpr std::uint64_t kMs = 1'000'000;

TEST(OmniBridge, ForceFlowsBackAndStopsWhenEitherSideGoesQuiet) {
  sim::DatagramPipe pipe;
  OmniBridge tactus_end(pipe.a);
  OmniBridgePeer device_end(pipe.b);
  omni::StylusDatagram s;
  s.position[0] = 0.01F;
  s.grey = true;
  std::uint64_t now = 0;
  StylusSample sample;
  for (int i = 0; i < 10; ++i) {
    now += kMs;
    ASSERT_EQ(device_end.Servo(now, s), Status::kOk);
    ASSERT_EQ(tactus_end.Read(now, sample), Status::kOk);
    tactus_end.SetForce(now, Vec3(0.0, 0.0, 10.0));  // clipped to 3.3 N
  }
  now += kMs;
  ASSERT_EQ(device_end.Servo(now, s), Status::kOk);
  EXPECT_NEAR(device_end.Rendered(now).z(), 3.3, 1e-6);
  EXPECT_TRUE(sample.grey);
  EXPECT_NEAR(sample.position.x(), 0.01, 1e-7);
  // tactus goes quiet: the device drops the force to zero after its 50 ms.
  EXPECT_NEAR(device_end.Rendered(now + 49 * kMs).z(), 3.3, 1e-6);
  EXPECT_EQ(device_end.Rendered(now + 51 * kMs).z(), 0.0);
  // The bridge goes quiet: tactus sends zero, disabled.
  (void)tactus_end.Read(now, sample);
  now += 60 * kMs;
  EXPECT_EQ(tactus_end.Read(now, sample), Status::kBusy);
  EXPECT_TRUE(tactus_end.stale(now));
  tactus_end.SetForce(now, Vec3(0.0, 0.0, 1.0));
  EXPECT_EQ(tactus_end.counters().stale_zeroed, 1u);
  ASSERT_EQ(device_end.Servo(now, s), Status::kOk);
  EXPECT_EQ(device_end.Rendered(now).norm(), 0.0);
  // Replayed (older) datagrams are dropped.
  std::uint8_t old[omni::kStylusBytes];
  omni::StylusDatagram replay = s;
  replay.sequence = 3;
  omni::EncodeStylus(replay, old);
  ASSERT_EQ(pipe.b.Send(old, sizeof old), Status::kOk);
  EXPECT_EQ(tactus_end.Read(now, sample), Status::kOk);  // the Servo's fresh one
  EXPECT_EQ(tactus_end.counters().out_of_order, 1u);
}

}  // namespace
}  // namespace tactus::hal
