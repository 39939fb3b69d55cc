// The host link's framing and the processor-in-the-loop messages: golden bytes written
// from the documented layouts (common/host_link.h, common/pil_messages.h; the CRC values
// from an independent CRC-16/CCITT-FALSE), round trips, and malformed input.
#include "common/host_link.h"

#include "common/pil_messages.h"
#include "tests/support/test.h"

namespace tactus::link {
namespace {

// Feeds bytes; returns the last status and counts the frames completed.
Status Feed(FrameDecoder& d, const std::uint8_t* bytes, std::size_t n, int& frames) {
  Status last = Status::kBusy;
  for (std::size_t i = 0; i < n; ++i) {
    last = d.Push(bytes[i]);
    if (last == Status::kOk) ++frames;
  }
  return last;
}

TEST(HostLink, CrcIsCcittFalse) {
  const std::uint8_t check[] = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};
  EXPECT_EQ(Crc16(check, 9), 0x29B1);  // the catalogue's check value
}

TEST(HostLink, GoldenFrames) {
  std::uint8_t out[kMaxFrameBytes];
  const std::uint8_t empty[] = {0xa5, 0x02, 0x03, 0x07, 0x00, 0xa9, 0x6f};
  ASSERT_EQ(EncodeFrame(FrameType::kPilSummary, 7, nullptr, 0, out), sizeof empty);
  for (std::size_t i = 0; i < sizeof empty; ++i) EXPECT_EQ(out[i], empty[i]);

  // A summary: planes 3, given up 1, top contacts 5, trips 0x0102, trip 4, 2000 N/m, done.
  const std::uint8_t summary[] = {0xa5, 0x02, 0x03, 0x2a, 0x0b, 0x03, 0x01, 0x05, 0x01,
                                  0x02, 0x04, 0x44, 0xfa, 0x00, 0x00, 0x01, 0x02, 0x31};
  PilSummary s;
  s.planes_closed = 3;
  s.planes_given_up = 1;
  s.top_contacts = 5;
  s.supervisor_trips = 0x0102;
  s.trip = 4;
  s.stiffness = 2000.0F;
  s.done = true;
  std::uint8_t payload[kMaxPayload];
  const std::size_t n = Encode(s, payload);
  ASSERT_EQ(n, 11u);
  ASSERT_EQ(EncodeFrame(FrameType::kPilSummary, 0x2a, payload, n, out), sizeof summary);
  for (std::size_t i = 0; i < sizeof summary; ++i) EXPECT_EQ(out[i], summary[i]);

  FrameDecoder d;
  int frames = 0;
  ASSERT_EQ(Feed(d, summary, sizeof summary, frames), Status::kOk);
  EXPECT_EQ(frames, 1);
  EXPECT_TRUE(d.frame().type == FrameType::kPilSummary);
  EXPECT_EQ(d.frame().sequence, 0x2a);
  PilSummary back;
  ASSERT_EQ(Decode(d.frame().payload.data(), d.frame().length, back), Status::kOk);
  EXPECT_EQ(back.supervisor_trips, 0x0102);
  EXPECT_EQ(back.stiffness, 2000.0F);
  EXPECT_TRUE(back.done);
}

TEST(HostLink, GoldenInputs) {
  const std::uint8_t golden[] = {0x01, 0x02, 0x03, 0x04, 0x05, 0x06, 0x07, 0x08, 0x05, 0x01,
                                 0x00, 0x0a, 0x0b, 0x3f, 0x80, 0x00, 0x00, 0xc0, 0x00, 0x00,
                                 0x00, 0x3f, 0x00, 0x00, 0x00, 0x3e, 0x80, 0x00, 0x00, 0x00,
                                 0x00, 0x00, 0x00, 0xbf, 0x80, 0x00, 0x00};
  PilInputs m;
  m.now_ns = 0x0102030405060708ull;
  m.ft_new = true;
  m.arm_cycle = true;
  m.command = 1;
  m.ft_device_status = 0x0a0b;
  m.ft_raw = {1.0F, -2.0F, 0.5F, 0.25F, 0.0F, -1.0F};
  std::uint8_t out[kMaxPayload];
  ASSERT_EQ(Encode(m, out), sizeof golden);
  for (std::size_t i = 0; i < sizeof golden; ++i) EXPECT_EQ(out[i], golden[i]);
  PilInputs back;
  ASSERT_EQ(Decode(golden, sizeof golden, back), Status::kOk);
  EXPECT_EQ(back.now_ns, m.now_ns);
  EXPECT_TRUE(back.ft_new && back.arm_cycle && !back.joints_new);
  EXPECT_EQ(back.ft_raw[1], -2.0F);
}

TEST(HostLink, OutputsRoundTripWithEveryPart) {
  PilOutputs m;
  m.arm_command_valid = m.transitioned = m.contact_recorded = m.in_contact = m.pose = true;
  m.state = 5;
  m.reason = 9;
  m.trip = 0;
  m.arm_command = {0.1F, -0.2F, 1.5F, 0.0F, 1.0F, -3.0F};
  m.contact.point = {0.41F, 0.02F, 0.1F};
  m.contact.normal = {-1.0F, 0.0F, 0.0F};
  m.contact.normal_force = 1.5F;
  m.contact.plane = 0xFFFF;
  m.contact.status = 0;
  m.tip = {0.4F, 0.0F, 0.1F};
  m.wrench = {0.1F, 0.2F, -1.4F, 0.01F, 0.0F, 0.0F};
  std::uint8_t out[kMaxPayload];
  const std::size_t n = Encode(m, out);
  EXPECT_EQ(n, 4u + 24u + 39u + 48u);
  PilOutputs back;
  ASSERT_EQ(Decode(out, n, back), Status::kOk);
  EXPECT_TRUE(back.contact_recorded && back.pose && back.arm_command_valid);
  EXPECT_EQ(back.contact.plane, 0xFFFF);
  EXPECT_EQ(back.arm_command[5], -3.0F);
  EXPECT_EQ(back.wrench[2], -1.4F);
  // The flags announce parts the payload does not have, or it has more: corrupt.
  EXPECT_EQ(Decode(out, n - 1, back), Status::kCorrupt);
  out[0] = static_cast<std::uint8_t>(out[0] & ~4u);  // no contact announced, 39 bytes extra
  EXPECT_EQ(Decode(out, n, back), Status::kCorrupt);
  out[0] = 0xFF;  // unknown flags
  EXPECT_EQ(Decode(out, n, back), Status::kCorrupt);
}

TEST(HostLink, BadFramesAreDroppedAndTheNextOneIsFound) {
  std::uint8_t good[kMaxFrameBytes];
  const std::uint8_t payload[] = {1, 2, 3};
  const std::size_t n = EncodeFrame(FrameType::kPilOutputs, 9, payload, 3, good);
  FrameDecoder d;
  int frames = 0;
  // A flipped payload bit: the checksum drops it.
  std::uint8_t bad[kMaxFrameBytes] = {};
  for (std::size_t i = 0; i < n; ++i) bad[i] = good[i];
  bad[6] ^= 0x10;
  EXPECT_EQ(Feed(d, bad, n, frames), Status::kCorrupt);
  // A wrong version, an unknown type, a length over the maximum.
  const std::uint8_t version[] = {0xa5, 0x01};  // version 1: before the host's mission
  const std::uint8_t type[] = {0xa5, 0x02, 0x7f};
  const std::uint8_t length[] = {0xa5, 0x02, 0x01, 0x00, 0xff};
  EXPECT_EQ(Feed(d, version, sizeof version, frames), Status::kCorrupt);
  EXPECT_EQ(Feed(d, type, sizeof type, frames), Status::kCorrupt);
  EXPECT_EQ(Feed(d, length, sizeof length, frames), Status::kCorrupt);
  // Noise before a sync is skipped; then the good frame decodes.
  const std::uint8_t noise[] = {0x00, 0x13, 0x37};
  EXPECT_EQ(Feed(d, noise, sizeof noise, frames), Status::kBusy);
  EXPECT_EQ(Feed(d, good, n, frames), Status::kOk);
  EXPECT_EQ(frames, 1);
  EXPECT_EQ(d.frame().length, 3);
  EXPECT_EQ(d.frame().payload[2], 3);
  EXPECT_EQ(d.dropped(), 4u);
  EXPECT_EQ(d.skipped(), 3u);
  // Payloads past the maximum are refused by the encoder.
  std::uint8_t big[kMaxPayload + 1] = {};
  EXPECT_EQ(EncodeFrame(FrameType::kPilInputs, 0, big, sizeof big, good), 0u);
}

TEST(HostLink, InputsRejectBadFieldsAndLengths) {
  PilInputs m;
  m.joints_new = true;
  m.joints = {0.0F, 0.3F, 1.8F, 0.0F, 1.0F, 0.0F};
  std::uint8_t out[kMaxPayload];
  const std::size_t n = Encode(m, out);
  EXPECT_EQ(n, 61u);
  PilInputs back;
  EXPECT_EQ(Decode(out, n, back), Status::kOk);
  EXPECT_EQ(back.joints[2], 1.8F);
  EXPECT_EQ(Decode(out, 37, back), Status::kCorrupt);  // joints announced, missing
  out[9] = 7;                                          // no such command
  EXPECT_EQ(Decode(out, n, back), Status::kCorrupt);
}

}  // namespace
}  // namespace tactus::link
