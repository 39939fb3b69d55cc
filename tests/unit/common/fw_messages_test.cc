// tactus-fw's link messages (common/fw_messages.h) and CAN frames in datagrams
// (common/can_datagram.h, hal/drivers/datagram_can_bus.h): golden bytes written from the
// documented layouts, round trips, and every malformed input rejected with a status.
#include "common/fw_messages.h"

#include <cmath>
#include <utility>

#include "common/can_datagram.h"
#include "common/host_link.h"
#include "hal/drivers/datagram_can_bus.h"
#include "hal/sim/datagram_pipe.h"
#include "tests/support/test.h"

namespace tactus::link {
namespace {

TEST(FwMessages, CommandGoldenBytes) {
  // Start, with a force limit of 5 N (IEEE-754 0x40A00000), big-endian.
  const std::uint8_t golden[] = {0x01, 0x02, 0x40, 0xA0, 0x00, 0x00};
  LinkCommand c;
  c.command = 1;
  c.set_force_limit = true;
  c.force_limit_n = 5.0F;
  std::uint8_t out[kMaxPayload];
  ASSERT_EQ(Encode(c, out), sizeof golden);
  for (std::size_t i = 0; i < sizeof golden; ++i) EXPECT_EQ(out[i], golden[i]);
  LinkCommand d;
  ASSERT_EQ(Decode(golden, sizeof golden, d), Status::kOk);
  EXPECT_EQ(d.command, 1);
  EXPECT_TRUE(d.set_force_limit);
  EXPECT_FALSE(d.want_summary);
  EXPECT_FALSE(d.quit);
  EXPECT_EQ(d.force_limit_n, 5.0F);
  // Summary and quit flags.
  const std::uint8_t flags[] = {0x00, 0x05, 0x00, 0x00, 0x00, 0x00};
  ASSERT_EQ(Decode(flags, sizeof flags, d), Status::kOk);
  EXPECT_TRUE(d.want_summary);
  EXPECT_TRUE(d.quit);
  EXPECT_FALSE(d.set_force_limit);
}

TEST(FwMessages, MalformedCommandsAreRejected) {
  LinkCommand d;
  const std::uint8_t short_one[] = {0x01, 0x00, 0x00, 0x00, 0x00};
  EXPECT_EQ(Decode(short_one, sizeof short_one, d), Status::kCorrupt);
  const std::uint8_t long_one[] = {0x01, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00};
  EXPECT_EQ(Decode(long_one, sizeof long_one, d), Status::kCorrupt);
  const std::uint8_t unknown_flag[] = {0x00, 0x08, 0x00, 0x00, 0x00, 0x00};
  EXPECT_EQ(Decode(unknown_flag, sizeof unknown_flag, d), Status::kCorrupt);
  // 4 (the operator's mission) is not a link command; 6 is past the last.
  const std::uint8_t bad_command[] = {0x04, 0x00, 0x00, 0x00, 0x00, 0x00};
  EXPECT_EQ(Decode(bad_command, sizeof bad_command, d), Status::kInvalidArgument);
  const std::uint8_t past_last[] = {0x06, 0x00, 0x00, 0x00, 0x00, 0x00};
  EXPECT_EQ(Decode(past_last, sizeof past_last, d), Status::kInvalidArgument);
  const std::uint8_t skills[] = {0x05, 0x00, 0x00, 0x00, 0x00, 0x00};
  EXPECT_EQ(Decode(skills, sizeof skills, d), Status::kOk);
  EXPECT_EQ(d.command, 5);
  const std::uint8_t nan_limit[] = {0x00, 0x02, 0x7F, 0xC0, 0x00, 0x00};
  EXPECT_EQ(Decode(nan_limit, sizeof nan_limit, d), Status::kInvalidArgument);
  const std::uint8_t inf_limit[] = {0x00, 0x02, 0x7F, 0x80, 0x00, 0x00};
  EXPECT_EQ(Decode(inf_limit, sizeof inf_limit, d), Status::kInvalidArgument);
  // A NaN where no limit is announced is not read.
  const std::uint8_t nan_unused[] = {0x00, 0x00, 0x7F, 0xC0, 0x00, 0x00};
  EXPECT_EQ(Decode(nan_unused, sizeof nan_unused, d), Status::kOk);
}

TEST(FwMessages, TelemetryGoldenBytes) {
  // now 0x0102030405060708 ns, health sensor|arm, 2 rejected; the host's mission running with
  // skill 0x0304 taken, 0x0303 ended touched (3), 1 refused; outputs: no flags, state 5,
  // reason 1, trip 0.
  const std::uint8_t golden[] = {0x01, 0x02, 0x03, 0x04, 0x05, 0x06, 0x07, 0x08, 0x03, 0x02, 0x03,
                                 0x03, 0x04, 0x03, 0x03, 0x03, 0x01, 0x00, 0x05, 0x01, 0x00};
  Telemetry t;
  t.now_ns = 0x0102030405060708ULL;
  t.health = kHealthSensor | kHealthArm;
  t.rejected = 2;
  t.skill_flags = kSkillRuns | kSkillTaken;
  t.skill_taken = 0x0304;
  t.skill_ended = 0x0303;
  t.skill_outcome = 3;
  t.skills_refused = 1;
  t.outputs.state = 5;
  t.outputs.reason = 1;
  std::uint8_t out[kMaxPayload];
  ASSERT_EQ(Encode(t, out), sizeof golden);
  for (std::size_t i = 0; i < sizeof golden; ++i) EXPECT_EQ(out[i], golden[i]);
  Telemetry d;
  ASSERT_EQ(Decode(golden, sizeof golden, d), Status::kOk);
  EXPECT_EQ(d.now_ns, t.now_ns);
  EXPECT_EQ(d.health, t.health);
  EXPECT_EQ(d.skill_flags, t.skill_flags);
  EXPECT_EQ(d.skill_taken, 0x0304);
  EXPECT_EQ(d.skill_ended, 0x0303);
  EXPECT_EQ(d.skill_outcome, 3);
  EXPECT_EQ(d.skills_refused, 1);
  EXPECT_EQ(d.outputs.state, 5);
  // With a contact and the pose: a round trip.
  t.outputs.contact_recorded = true;
  t.outputs.pose = true;
  t.outputs.contact.point = {0.45F, 0.01F, 0.02F};
  t.outputs.contact.plane = 7;
  t.outputs.tip = {0.1F, 0.2F, 0.3F};
  const std::size_t n = Encode(t, out);
  ASSERT_EQ(Decode(out, n, d), Status::kOk);
  EXPECT_EQ(d.outputs.contact.point[0], 0.45F);
  EXPECT_EQ(d.outputs.contact.plane, 7);
  EXPECT_EQ(d.outputs.tip[2], 0.3F);
  // The F/T board's notices (health 16, 32) decode.
  {
    std::uint8_t noted[sizeof golden];
    for (std::size_t i = 0; i < sizeof golden; ++i) noted[i] = golden[i];
    noted[8] =
        static_cast<std::uint8_t>(golden[8] | kHealthFtWatchdogReset | kHealthFtInvalidConfig);
    ASSERT_EQ(Decode(noted, sizeof noted, d), Status::kOk);
    EXPECT_EQ(d.health & (kHealthFtWatchdogReset | kHealthFtInvalidConfig), 48);
  }
  // Malformed: short, a cut contact, an unknown health bit, skill flag or outcome.
  EXPECT_EQ(Decode(out, 16, d), Status::kCorrupt);
  EXPECT_EQ(Decode(out, n - 1, d), Status::kCorrupt);
  for (const auto& [at, value] :
       {std::pair<std::size_t, std::uint8_t>{8, 0x40}, {10, 0x04}, {15, 0x09}}) {
    std::uint8_t bad[sizeof golden];
    for (std::size_t i = 0; i < sizeof golden; ++i) bad[i] = golden[i];
    bad[at] = value;
    EXPECT_EQ(Decode(bad, sizeof bad, d), Status::kCorrupt) << at;
  }
}

TEST(FwMessages, SkillGoldenBytes) {
  // Skill 0x0102, a touch (2) along (0, 1, 0) for 0.05 m (0x3D4CCCCD), big-endian.
  const std::uint8_t golden[] = {
      0x01, 0x02, 0x02,                                                        // sequence, kind
      0x00, 0x00, 0x00, 0x00, 0x3F, 0x80, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,  // direction
      0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,  // tilt
      0x3D, 0x4C, 0xCC, 0xCD};                                                 // travel
  static_assert(sizeof golden == kSkillMessageBytes);
  SkillMessage m;
  m.sequence = 0x0102;
  m.kind = 2;
  m.vector = {0.0F, 1.0F, 0.0F};
  m.travel = 0.05F;
  std::uint8_t out[kMaxPayload];
  ASSERT_EQ(Encode(m, out), sizeof golden);
  for (std::size_t i = 0; i < sizeof golden; ++i) EXPECT_EQ(out[i], golden[i]) << i;
  SkillMessage d;
  ASSERT_EQ(Decode(golden, sizeof golden, d), Status::kOk);
  EXPECT_EQ(d.sequence, 0x0102);
  EXPECT_EQ(d.kind, 2);
  EXPECT_EQ(d.vector[1], 1.0F);
  EXPECT_EQ(d.travel, 0.05F);
  // Malformed: a wrong length, an unknown kind, a field not finite.
  EXPECT_EQ(Decode(golden, sizeof golden - 1, d), Status::kCorrupt);
  std::uint8_t bad[sizeof golden];
  for (std::size_t i = 0; i < sizeof golden; ++i) bad[i] = golden[i];
  bad[2] = 3;
  EXPECT_EQ(Decode(bad, sizeof bad, d), Status::kInvalidArgument);
  bad[2] = 0;
  EXPECT_EQ(Decode(bad, sizeof bad, d), Status::kInvalidArgument);
  bad[2] = 1;
  bad[15] = 0x7F;  // tilt x: NaN
  bad[16] = 0xC0;
  EXPECT_EQ(Decode(bad, sizeof bad, d), Status::kInvalidArgument);
  for (std::size_t i = 0; i < sizeof golden; ++i) bad[i] = golden[i];
  bad[27] = 0x7F;  // travel: +Inf
  bad[28] = 0x80;
  bad[29] = 0x00;
  bad[30] = 0x00;
  EXPECT_EQ(Decode(bad, sizeof bad, d), Status::kInvalidArgument);
}

TEST(FwMessages, PlaneGoldenBytes) {
  // Plane 3 at z 0.5 m (0x3F000000), centroid (0.25, -1), radius 0.03125 (0x3D000000), tip
  // 0.0625 (0x3D800000), 300 contacts (0x012C), big-endian.
  const std::uint8_t golden[] = {0x03,                                            // index
                                 0x3F, 0x00, 0x00, 0x00,                          // z
                                 0x3E, 0x80, 0x00, 0x00, 0xBF, 0x80, 0x00, 0x00,  // centroid
                                 0x3D, 0x00, 0x00, 0x00,                          // radius
                                 0x3D, 0x80, 0x00, 0x00,                          // tip radius max
                                 0x01, 0x2C};                                     // contacts
  static_assert(sizeof golden == kPlaneMessageBytes);
  PlaneMessage m;
  m.index = 3;
  m.z = 0.5F;
  m.centroid = {0.25F, -1.0F};
  m.radius = 0.03125F;
  m.tip_radius_max = 0.0625F;
  m.contacts = 300;
  std::uint8_t out[kMaxPayload];
  ASSERT_EQ(Encode(m, out), sizeof golden);
  for (std::size_t i = 0; i < sizeof golden; ++i) EXPECT_EQ(out[i], golden[i]) << i;
  PlaneMessage d;
  ASSERT_EQ(Decode(golden, sizeof golden, d), Status::kOk);
  EXPECT_EQ(d.index, 3);
  EXPECT_EQ(d.centroid[1], -1.0F);
  EXPECT_EQ(d.contacts, 300);
  // Malformed: a wrong length, a negative radius, a height not finite.
  EXPECT_EQ(Decode(golden, sizeof golden + 1, d), Status::kCorrupt);
  std::uint8_t bad[sizeof golden];
  for (std::size_t i = 0; i < sizeof golden; ++i) bad[i] = golden[i];
  bad[13] = 0xBD;  // radius -0.03125
  EXPECT_EQ(Decode(bad, sizeof bad, d), Status::kInvalidArgument);
  bad[13] = 0x3D;
  bad[1] = 0x7F;  // z: NaN
  bad[2] = 0xC0;
  EXPECT_EQ(Decode(bad, sizeof bad, d), Status::kInvalidArgument);
}

TEST(FwMessages, FrameTypesForTheFirmwareAreKnown) {
  EXPECT_TRUE(KnownType(0x10));
  EXPECT_TRUE(KnownType(0x11));
  EXPECT_TRUE(KnownType(0x12));
  EXPECT_TRUE(KnownType(0x13));
  EXPECT_FALSE(KnownType(0x04));
  EXPECT_FALSE(KnownType(0x14));
  std::uint8_t payload[kLinkCommandBytes] = {};
  std::uint8_t frame[kMaxFrameBytes];
  const std::size_t n = EncodeFrame(FrameType::kCommand, 9, payload, sizeof payload, frame);
  FrameDecoder d;
  Status last = Status::kBusy;
  for (std::size_t i = 0; i < n; ++i) last = d.Push(frame[i]);
  ASSERT_EQ(last, Status::kOk);
  EXPECT_EQ(d.frame().type, FrameType::kCommand);
  frame[2] = 0x14;  // an unknown type: dropped
  FrameDecoder e;
  for (std::size_t i = 0; i < n; ++i) last = e.Push(frame[i]);
  EXPECT_NE(last, Status::kOk);
}

TEST(CanDatagram, GoldenBytesAndMalformed) {
  CanFrame f;
  f.id = 0x201;
  f.len = 3;
  f.data = {0xAA, 0xBB, 0xCC, 0x11, 0x22, 0, 0, 0};  // bytes past len are sent as zero
  const std::uint8_t golden[] = {0x01, 0x02, 0x00, 0x00, 0x03, 0x00, 0x00, 0x00,
                                 0xAA, 0xBB, 0xCC, 0x00, 0x00, 0x00, 0x00, 0x00};
  std::uint8_t out[kCanDatagramBytes];
  ASSERT_TRUE(EncodeCanDatagram(f, out));
  for (std::size_t i = 0; i < sizeof golden; ++i) EXPECT_EQ(out[i], golden[i]);
  CanFrame d;
  ASSERT_EQ(DecodeCanDatagram(golden, sizeof golden, d), Status::kOk);
  EXPECT_EQ(d.id, 0x201U);
  EXPECT_EQ(d.len, 3);
  EXPECT_EQ(d.data[2], 0xCC);
  EXPECT_EQ(d.data[3], 0);
  // A 29-bit ID with its flag.
  const std::uint8_t extended[] = {0x34, 0x12, 0x00, 0x80, 0x00, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
  ASSERT_EQ(DecodeCanDatagram(extended, sizeof extended, d), Status::kOk);
  EXPECT_EQ(d.id, 0x80001234U);
  std::uint8_t bad[kCanDatagramBytes];
  for (std::size_t i = 0; i < sizeof golden; ++i) bad[i] = golden[i];
  EXPECT_EQ(DecodeCanDatagram(bad, 15, d), Status::kCorrupt);  // short
  bad[4] = 9;                                                  // length over 8
  EXPECT_EQ(DecodeCanDatagram(bad, sizeof bad, d), Status::kCorrupt);
  bad[4] = 3;
  bad[1] = 0x08;  // 0x801: past 11 bits without the extended flag
  EXPECT_EQ(DecodeCanDatagram(bad, sizeof bad, d), Status::kCorrupt);
  f.len = 9;
  EXPECT_FALSE(EncodeCanDatagram(f, out));
}

TEST(CanDatagram, BusOverAPortCountsErrorsAndMalformed) {
  sim::DatagramPipe pipe;
  hal::DatagramCanBus bus(pipe.a);
  CanFrame f;
  f.id = 0x200;
  ASSERT_EQ(bus.Send(f), Status::kOk);
  std::uint8_t bytes[kCanDatagramBytes + 4];
  std::size_t n = 0;
  ASSERT_EQ(pipe.b.Receive(bytes, sizeof bytes, n), Status::kOk);
  EXPECT_EQ(n, kCanDatagramBytes);
  // From the far end: a malformed datagram, an error frame, then a good frame.
  static_cast<void>(pipe.b.Send(bytes, 15));
  CanFrame error;
  error.id = kCanErrorFlag | 0x40;
  ASSERT_TRUE(EncodeCanDatagram(error, bytes));
  static_cast<void>(pipe.b.Send(bytes, kCanDatagramBytes));
  f.id = 0x201;
  f.len = 2;
  ASSERT_TRUE(EncodeCanDatagram(f, bytes));
  static_cast<void>(pipe.b.Send(bytes, kCanDatagramBytes));
  CanFrame got;
  ASSERT_EQ(bus.Receive(got), Status::kOk);
  EXPECT_EQ(got.id, 0x201U);
  EXPECT_EQ(bus.Receive(got), Status::kBusy);
  EXPECT_EQ(bus.malformed(), 1U);
  EXPECT_EQ(bus.Counters().error_frames, 1U);
  EXPECT_EQ(bus.Counters().received, 1U);
  EXPECT_EQ(bus.State(), hal::CanBusState::kActive);
  f.len = 9;
  EXPECT_EQ(bus.Send(f), Status::kInvalidArgument);
}

}  // namespace
}  // namespace tactus::link
