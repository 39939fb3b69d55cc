// The MELFA MXT packet and driver: bytes written out by hand at the documented offsets
// (not by our encoder), malformed packets refused, the handshake that does not jump, and
// lost or late replies leading to a hold.
#include <cstring>
#include <limits>

#include "hal/drivers/mxt_arm.h"
#include "hal/drivers/mxt_packet.h"
#include "hal/sim/mxt_controller_sim.h"
#include "tests/support/test.h"

namespace tactus::hal {
namespace {

// A MOVE of JOINT (j1 = 1.0 rad, j2 = -0.5 rad), asking JOINT back, CCount 0x01020304,
// RecvType1 = 8 (joint encoder), laid out by hand from REFERENCE.md section 4.
void GoldenMove(std::uint8_t (&b)[mxt::kPacketBytes]) {
  std::memset(b, 0, sizeof b);
  b[0] = 0x01;                                             // Command MOVE
  b[2] = 0x02;                                             // SendType JOINT
  b[4] = 0x02;                                             // RecvType JOINT
  b[8] = 0x00, b[9] = 0x00, b[10] = 0x80, b[11] = 0x3F;    // dat j1 = 1.0f
  b[12] = 0x00, b[13] = 0x00, b[14] = 0x00, b[15] = 0xBF;  // dat j2 = -0.5f
  b[58] = 0x07;                                            // TCount 7
  b[60] = 0x04, b[61] = 0x03, b[62] = 0x02, b[63] = 0x01;  // CCount
  b[64] = 0x08;                                            // RecvType1 joint encoder
}

TEST(MxtPacket, EncodesAndDecodesTheDocumentedLayout) {
  std::uint8_t golden[mxt::kPacketBytes];
  GoldenMove(golden);
  mxt::Packet p;
  ASSERT_EQ(mxt::Decode(golden, sizeof golden, p), Status::kOk);
  EXPECT_EQ(p.command, mxt::Command::kMove);
  EXPECT_EQ(p.send_type, mxt::DataType::kJoint);
  EXPECT_EQ(p.recv_type, mxt::DataType::kJoint);
  EXPECT_EQ(p.dat.f[0], 1.0F);
  EXPECT_EQ(p.dat.f[1], -0.5F);
  EXPECT_EQ(p.dat.f[2], 0.0F);
  EXPECT_EQ(p.t_count, 7u);
  EXPECT_EQ(p.c_count, 0x01020304u);
  EXPECT_EQ(p.recv_extra[0], mxt::DataType::kJointEncoder);
  std::uint8_t again[mxt::kPacketBytes];
  mxt::Encode(p, again);
  EXPECT_EQ(std::memcmp(golden, again, sizeof golden), 0);
}

TEST(MxtPacket, PulseBlocksAreIntegers) {
  std::uint8_t b[mxt::kPacketBytes];
  std::memset(b, 0, sizeof b);
  b[4] = 0x03;                                           // RecvType PULSE
  b[8] = 0xFF, b[9] = 0xFF, b[10] = 0xFF, b[11] = 0xFF;  // j1 = -1 pulse
  b[12] = 0x10, b[13] = 0x27;                            // j2 = 10000
  mxt::Packet p;
  ASSERT_EQ(mxt::Decode(b, sizeof b, p), Status::kOk);
  EXPECT_EQ(p.dat.pulse[0], -1);
  EXPECT_EQ(p.dat.pulse[1], 10000);
}

TEST(MxtPacket, RefusesMalformedPackets) {
  std::uint8_t b[mxt::kPacketBytes];
  mxt::Packet p;
  GoldenMove(b);
  EXPECT_EQ(mxt::Decode(b, sizeof b - 1, p), Status::kCorrupt);  // short
  EXPECT_EQ(mxt::Decode(nullptr, sizeof b, p), Status::kCorrupt);
  b[0] = 0x02;  // no command 2
  EXPECT_EQ(mxt::Decode(b, sizeof b, p), Status::kCorrupt);
  GoldenMove(b);
  b[4] = 12;  // no data type 12
  EXPECT_EQ(mxt::Decode(b, sizeof b, p), Status::kCorrupt);
  GoldenMove(b);
  b[108] = 0x40;  // RecvType2 64
  EXPECT_EQ(mxt::Decode(b, sizeof b, p), Status::kCorrupt);
  GoldenMove(b);
  b[10] = 0xC0, b[11] = 0x7F;  // j1 = NaN
  EXPECT_EQ(mxt::Decode(b, sizeof b, p), Status::kNotFinite);
  GoldenMove(b);
  b[0] = 0xFF;  // END is a command
  EXPECT_EQ(mxt::Decode(b, sizeof b, p), Status::kOk);
}

Vec6 Start6() { return (Vec6() << 0.1, -0.2, 1.3, 0.0, 0.4, -0.5).finished(); }

TEST(MxtArm, HandshakeTakesTheReportedPositionSoTheArmDoesNotJump) {
  sim::MxtControllerSim robot(Start6());
  sim::MxtSimLink link(robot);
  MxtArm arm(link, MxtArmConfig{});
  ASSERT_EQ(arm.Start(), Status::kOk);
  EXPECT_EQ(arm.Cycle(nullptr), Status::kBusy);  // NULL out, nothing back yet
  EXPECT_FALSE(arm.ready());
  EXPECT_EQ(arm.Cycle(nullptr), Status::kOk);  // the reply: position known, MOVE to it
  EXPECT_TRUE(arm.ready());
  EXPECT_NEAR((arm.joints() - Start6()).cwiseAbs().maxCoeff(), 0.0, 1e-6);
  EXPECT_NEAR((arm.last_command() - Start6()).cwiseAbs().maxCoeff(), 0.0, 1e-6);
  // Follow a ramp on j1, one small step per cycle.
  Vec6 q = arm.last_command();
  for (int i = 0; i < 50; ++i) {
    q(0) += 0.01;
    EXPECT_EQ(arm.Cycle(&q), Status::kOk);
  }
  EXPECT_EQ(arm.Cycle(nullptr), Status::kOk);
  EXPECT_NEAR(robot.joints()(0), Start6()(0) + 0.5, 1e-5);
  EXPECT_NEAR(arm.joints()(0), robot.joints()(0), 1e-6);
  EXPECT_LE(robot.largest_step_rad(), 0.0100001);
  EXPECT_FALSE(robot.stopped());
  EXPECT_EQ(arm.counters().missed, 0u);
  EXPECT_EQ(arm.counters().sent, 53u);
}

TEST(MxtArm, AJumpIsRefusedAndNeverSent) {
  sim::MxtControllerSim robot(Start6());
  sim::MxtSimLink link(robot);
  MxtArm arm(link, MxtArmConfig{});
  ASSERT_EQ(arm.Start(), Status::kOk);
  (void)arm.Cycle(nullptr);
  ASSERT_EQ(arm.Cycle(nullptr), Status::kOk);
  Vec6 far = arm.last_command();
  far(2) += 0.5;
  EXPECT_EQ(arm.Cycle(&far), Status::kInvalidArgument);
  Vec6 nan = arm.last_command();
  nan(1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(arm.Cycle(&nan), Status::kInvalidArgument);
  EXPECT_EQ(arm.Cycle(nullptr), Status::kOk);
  EXPECT_EQ(arm.counters().refused_jumps, 2u);
  EXPECT_FALSE(robot.stopped());
  EXPECT_NEAR((robot.joints() - Start6()).cwiseAbs().maxCoeff(), 0.0, 1e-6);
}

TEST(MxtArm, LostRepliesHoldAfterTheConfiguredCountAndLateOnesAreNotUsed) {
  sim::MxtControllerSim robot(Start6());
  sim::MxtSimLink link(robot);
  MxtArmConfig config;
  config.hold_after_missed = 3;
  MxtArm arm(link, config);
  ASSERT_EQ(arm.Start(), Status::kOk);
  (void)arm.Cycle(nullptr);
  ASSERT_EQ(arm.Cycle(nullptr), Status::kOk);
  const Vec6 held = arm.last_command();
  link.drop_replies = true;
  EXPECT_EQ(arm.Cycle(nullptr), Status::kOk);  // the reply to the packet before the loss
  EXPECT_EQ(arm.Cycle(nullptr), Status::kBusy);
  EXPECT_EQ(arm.Cycle(nullptr), Status::kBusy);
  EXPECT_EQ(arm.Cycle(nullptr), Status::kOffline);
  EXPECT_EQ(arm.Cycle(nullptr), Status::kOffline);
  EXPECT_EQ(arm.missed_in_row(), 4u);
  // Meanwhile the last command kept going out: the arm holds, it does not jump.
  EXPECT_NEAR((robot.joints() - held).cwiseAbs().maxCoeff(), 0.0, 1e-6);
  link.drop_replies = false;
  link.late_replies = true;
  for (int i = 0; i < 5; ++i) EXPECT_NE(arm.Cycle(nullptr), Status::kOk);
  EXPECT_GE(arm.counters().late, 3u);
  link.late_replies = false;
  (void)arm.Cycle(nullptr);
  EXPECT_EQ(arm.Cycle(nullptr), Status::kOk);
  EXPECT_EQ(arm.missed_in_row(), 0u);
}

// A lost link: NULL packets (nothing moves) until the controller answers again, then the
// handshake again from where it reports the arm (moved by hand meanwhile): no jump back to the
// last command, and a caller's command from before is refused as the jump it now is.
TEST(MxtArm, ALostLinkSendsNothingToMoveAndHandshakesAgainWhenAnswered) {
  // (A controller that takes any step: the hand's move is only in what it reports.)
  sim::MxtControllerSim robot(Start6(), 10.0);
  sim::MxtSimLink link(robot);
  MxtArm arm(link, MxtArmConfig{});
  ASSERT_EQ(arm.Start(), Status::kOk);
  (void)arm.Cycle(nullptr);
  ASSERT_EQ(arm.Cycle(nullptr), Status::kOk);
  const Vec6 before = arm.last_command();
  link.drop_replies = true;
  for (int i = 0; i < 4; ++i) (void)arm.Cycle(nullptr);
  EXPECT_TRUE(arm.lost());
  EXPECT_FALSE(arm.ready());
  const std::uint32_t moves = robot.moves();
  Vec6 stale = before;
  stale(0) += 0.005;
  for (int i = 0; i < 5; ++i) EXPECT_EQ(arm.Cycle(&stale), Status::kOffline);
  EXPECT_EQ(robot.moves(), moves);  // NULL packets: the caller's command is not sent
  // Moved by hand while the link was down; then the controller answers again.
  Vec6 moved = Start6();
  moved(1) += 0.3;
  robot.Report(moved);
  link.drop_replies = false;
  EXPECT_EQ(arm.Cycle(nullptr), Status::kOffline);         // the NULL out, no reply yet
  EXPECT_EQ(arm.Cycle(&stale), Status::kInvalidArgument);  // handshaken: stale is a jump
  EXPECT_TRUE(arm.ready());
  EXPECT_FALSE(arm.lost());
  EXPECT_NEAR((arm.last_command() - moved).cwiseAbs().maxCoeff(), 0.0, 1e-6);
  EXPECT_EQ(arm.counters().links_lost, 1U);
  EXPECT_EQ(arm.counters().rehandshakes, 1U);
  Vec6 next = moved;
  next(0) += 0.005;
  EXPECT_EQ(arm.Cycle(&next), Status::kOk);  // a step from where it is: taken
  EXPECT_NEAR((arm.last_command() - next).cwiseAbs().maxCoeff(), 0.0, 1e-12);
}

TEST(MxtArm, ExtraFeedbackIsAskedForAndReturned) {
  sim::MxtControllerSim robot(Start6());
  sim::MxtSimLink link(robot);
  MxtArmConfig config;
  config.extra_feedback = mxt::DataType::kJointEncoder;
  MxtArm arm(link, config);
  ASSERT_EQ(arm.Start(), Status::kOk);
  (void)arm.Cycle(nullptr);
  ASSERT_EQ(arm.Cycle(nullptr), Status::kOk);
  EXPECT_NEAR(double(arm.extra_feedback().f[2]), Start6()(2), 1e-6);
  MxtArmConfig bad;
  bad.hold_after_missed = 0;
  MxtArm refused(link, bad);
  EXPECT_EQ(refused.Start(), Status::kInvalidArgument);
  EXPECT_EQ(refused.Cycle(nullptr), Status::kBusy);
}

}  // namespace
}  // namespace tactus::hal
