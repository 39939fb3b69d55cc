// The firmware node (firmware/node/fw_node.h) with the real drivers against the simulated
// devices (hal/sim/rig_peer.h), in lock-step over in-memory datagram pipes: the drivers'
// start-up, an exploration of the cylinder commanded over the host link, the link's
// bounds on commands and limits, and lost or late MXT replies leading to a hold, never a
// jump. Runs on the host and on the Cortex-M7 (QEMU).
#include "firmware/node/fw_node.h"

#include <cmath>
#include <optional>

#include "tests/support/node_bench.h"
#include "tests/support/test.h"

namespace tactus::fw {
namespace {

using Bench = NodeBench;

// Runs `body` with a bench whose devices are up and whose exploration has started.
template <typename Body>
void WithStartedBench(Body&& body) {
  // Static, rebuilt for each test: the controller and the rig stay off the target's stack.
  static std::optional<Bench> bench;
  bench.emplace();
  Bench& b = *bench;
  ASSERT_TRUE(b.Begin());
  ASSERT_TRUE(b.ati.ready());
  ASSERT_TRUE(b.arm.ready());
  ASSERT_NE(b.last.outputs.state, 0);  // the exploration started
  EXPECT_EQ(b.last.health & (link::kHealthSensor | link::kHealthArm),
            link::kHealthSensor | link::kHealthArm);
  body(b);
}

TEST(FwNode, ExploresTheCylinderOverTheLink) {
  WithStartedBench([](Bench& b) {
    for (int i = 0; i < 20'000 && b.planes < 1 && b.last.outputs.trip == 0; ++i) b.Tick();
    for (int i = 0; i < 10; ++i) b.Tick();  // the plane closes on the next arm cycle
    EXPECT_EQ(b.last.outputs.trip, 0);
    EXPECT_GE(b.planes, 1U);
    EXPECT_GT(b.contacts, 20U);
    EXPECT_FALSE(b.peer->truth().arm_stopped);
    EXPECT_EQ(b.peer->truth().arm_refused, 0U);
    EXPECT_LT(b.peer->truth().max_force_n, b.controller.supervisor().limits().force_limit_n);
    EXPECT_EQ(b.ati.counters().malformed, 0U);
    // Each closed plane once, as the planner has it.
    EXPECT_EQ(b.plane_messages, b.planes);
    const explore::PlaneSummary& p = b.controller.explorer().planner().plane(0);
    EXPECT_EQ(b.plane.index, 0);
    EXPECT_NEAR(static_cast<double>(b.plane.z), p.z, 1e-6);
    EXPECT_NEAR(static_cast<double>(b.plane.radius), p.radius, 1e-6);
    EXPECT_GT(b.plane.radius, 0.01F);
    EXPECT_EQ(b.plane.contacts, p.contacts);
    // The summary on request.
    link::LinkCommand c;
    c.want_summary = true;
    b.SendCommand(c);
    for (int i = 0; i < 3; ++i) b.Tick();
    EXPECT_EQ(b.summaries, 1U);
    EXPECT_GE(b.summary.planes_closed, 1);
  });
}

TEST(FwNode, LinkCommandsAreBoundsChecked) {
  WithStartedBench([](Bench& b) {
    const double before = b.controller.supervisor().limits().force_limit_n;
    const std::uint32_t rejected = b.node->counters().rejected;
    link::LinkCommand c;
    c.set_force_limit = true;
    c.force_limit_n = static_cast<float>(safety::kMaxForceLimitN + 1.0);  // beyond the maximum
    b.SendCommand(c);
    b.Tick();
    EXPECT_EQ(b.node->counters().rejected, rejected + 1);
    EXPECT_EQ(b.controller.supervisor().limits().force_limit_n, before);
    for (int i = 0; i < 10; ++i) b.Tick();  // the next telemetry with the pose
    EXPECT_EQ(b.last.rejected, static_cast<std::uint8_t>(rejected + 1));  // the host is told
    c.force_limit_n = -1.0F;
    b.SendCommand(c);
    c.force_limit_n = NAN;
    b.SendCommand(c);
    b.Tick();
    EXPECT_EQ(b.node->counters().rejected, rejected + 3);
    EXPECT_EQ(b.controller.supervisor().limits().force_limit_n, before);
    // A bad command value, and a frame of the wrong type, are rejected too.
    std::uint8_t payload[link::kLinkCommandBytes] = {9, 0, 0, 0, 0, 0};
    std::uint8_t frame[link::kMaxFrameBytes];
    std::size_t n = link::EncodeFrame(link::FrameType::kCommand, 0, payload, sizeof payload, frame);
    static_cast<void>(b.link_pipe.b.Send(frame, n));
    n = link::EncodeFrame(link::FrameType::kPilInputs, 0, payload, sizeof payload, frame);
    static_cast<void>(b.link_pipe.b.Send(frame, n));
    b.Tick();
    EXPECT_EQ(b.node->counters().rejected, rejected + 5);
    // Lowering, and raising back up to the compiled maximum, are taken.
    c.force_limit_n = 5.0F;
    b.SendCommand(c);
    b.Tick();
    EXPECT_EQ(b.controller.supervisor().limits().force_limit_n, 5.0);
    c.force_limit_n = static_cast<float>(safety::kMaxForceLimitN);
    b.SendCommand(c);
    b.Tick();
    EXPECT_EQ(b.controller.supervisor().limits().force_limit_n, safety::kMaxForceLimitN);
    EXPECT_EQ(b.last.outputs.trip, 0);
  });
}

// The host's mission over the link: a move over the cylinder and a touch on its top, each
// sent with every heartbeat until the telemetry reports it ended; a skill frame of a bad
// layout is rejected like a bad command, and one out of the workspace is refused by the
// mission (the telemetry counts it).
TEST(FwNode, TheHostsMissionRunsItsSkillsOverTheLink) {
  static std::optional<Bench> bench;
  bench.emplace();
  Bench& b = *bench;
  b.start_command = Command::kStartSkills;
  ASSERT_TRUE(b.Begin());
  EXPECT_EQ(b.last.outputs.state, static_cast<std::uint8_t>(explore::State::kAwait));
  EXPECT_NE(b.last.skill_flags & link::kSkillRuns, 0);
  const std::uint32_t rejected = b.node->counters().rejected;
  link::SkillMessage bad;
  bad.kind = 7;
  b.SendSkill(bad);
  link::SkillMessage far;
  far.sequence = 1;
  far.vector = {2.0F, 0.0F, 0.1F};  // beyond the workspace box
  b.SendSkill(far);
  for (int i = 0; i < 30; ++i) b.Tick();
  EXPECT_EQ(b.node->counters().rejected, rejected + 1);
  EXPECT_EQ(b.last.skills_refused, 1);
  EXPECT_EQ(b.last.skill_flags & link::kSkillTaken, 0);
  link::SkillMessage skills[2];
  skills[0].sequence = 1;
  skills[0].kind = static_cast<std::uint8_t>(explore::SkillKind::kMove);
  skills[0].vector = {0.45F, 0.0F, 0.145F};  // 15 mm over the cylinder's top (120 mm)
  skills[1].sequence = 2;
  skills[1].kind = static_cast<std::uint8_t>(explore::SkillKind::kTouch);
  skills[1].vector = {0.0F, 0.0F, -1.0F};
  skills[1].travel = 0.05F;
  std::uint8_t outcomes[2] = {};
  for (int k = 0; k < 2; ++k) {
    const std::uint16_t seq = skills[k].sequence;
    for (int i = 0; i < 15'000; ++i) {
      if (i % 20 == 0) b.SendSkill(skills[k]);
      b.Tick();
      if (b.last.outputs.trip != 0) break;
      if ((b.last.skill_flags & link::kSkillTaken) != 0 && b.last.skill_ended == seq &&
          b.last.outputs.state == static_cast<std::uint8_t>(explore::State::kAwait))
        break;
    }
    outcomes[k] = b.last.skill_outcome;
  }
  EXPECT_EQ(outcomes[0], static_cast<std::uint8_t>(explore::SkillOutcome::kArrived));
  EXPECT_EQ(outcomes[1], static_cast<std::uint8_t>(explore::SkillOutcome::kTouched));
  EXPECT_EQ(b.last.outputs.trip, 0);
  EXPECT_EQ(b.contacts, 1U);
  EXPECT_LT(b.worst_contact_error_m, 0.3e-3);
  EXPECT_GT(b.node->counters().skills, 2U);  // each sent again until it ended
  EXPECT_LT(b.peer->truth().max_force_n, 4.0);
}

// Lost or late replies: the driver goes offline after its missed cycles, the controller
// latches an arm timeout within two arm cycles of that, and the arm holds: the simulated
// controller never sees a jump and the arm comes to rest.
void ExpectHold(Bench& b, bool& fault) {
  for (int i = 0; i < 2000; ++i) b.Tick();  // moving towards the object
  ASSERT_EQ(b.last.outputs.trip, 0);
  fault = true;
  const Vec6 before = b.rig->arm().position();
  const std::uint32_t moves = b.peer->truth().moves;
  int detected_at = -1, tripped_at = -1;
  for (int i = 0; i < 300; ++i) {
    b.Tick();
    if (detected_at < 0 && b.arm.missed_in_row() >= hal::MxtArmConfig{}.hold_after_missed)
      detected_at = i;
    if (tripped_at < 0 && b.last.outputs.trip != 0) tripped_at = i;
  }
  ASSERT_GE(detected_at, 0);
  ASSERT_GE(tripped_at, 0);
  EXPECT_EQ(b.last.outputs.trip, static_cast<std::uint8_t>(safety::Trip::kArmTimeout));
  EXPECT_LE(tripped_at - detected_at, 2 * 4);  // two arm cycles of 3.5 ms, in 1 ms ticks
  EXPECT_FALSE(b.peer->truth().arm_stopped);
  EXPECT_LT(b.peer->truth().largest_step_rad, hal::MxtArmConfig{}.max_step_rad);
  EXPECT_GT(b.peer->truth().moves, moves);  // the driver kept sending (the last command)
  const Vec6 after = b.rig->arm().position();
  for (int i = 0; i < 200; ++i) b.Tick();
  EXPECT_LT((b.rig->arm().position() - after).cwiseAbs().maxCoeff(), 1e-6);  // at rest
  EXPECT_LT((after - before).cwiseAbs().maxCoeff(), 0.05);
}

TEST(FwNode, LostMxtRepliesHoldTheArm) {
  WithStartedBench([](Bench& b) { ExpectHold(b, b.peer->faults.lose_mxt_replies); });
}

// The MELFA controller answers again after a lost link (its program restarted): the driver
// makes the handshake again from the reported joints, the hold stays latched until the
// operator's reset, and a new start runs from where the arm is, with no jump on the way.
TEST(FwNode, AnArmLinkThatComesBackIsHandshakenAgainAndRunsAfterTheReset) {
  WithStartedBench([](Bench& b) {
    ExpectHold(b, b.peer->faults.lose_mxt_replies);
    EXPECT_TRUE(b.arm.lost());
    EXPECT_FALSE(b.arm.ready());
    EXPECT_EQ(b.arm.counters().links_lost, 1U);
    const std::uint32_t moves = b.peer->truth().moves;
    for (int i = 0; i < 100; ++i) b.Tick();
    EXPECT_EQ(b.peer->truth().moves, moves);  // lost: NULL packets, nothing moves
    b.peer->faults.lose_mxt_replies = false;
    for (int i = 0; i < 100; ++i) b.Tick();
    EXPECT_TRUE(b.arm.ready());
    EXPECT_FALSE(b.arm.lost());
    EXPECT_EQ(b.arm.counters().rehandshakes, 1U);
    EXPECT_LT((b.arm.last_command() - b.rig->arm().position()).cwiseAbs().maxCoeff(), 1e-3);
    // Still held: the trip is the operator's to clear.
    EXPECT_EQ(b.last.outputs.trip, static_cast<std::uint8_t>(safety::Trip::kArmTimeout));
    link::LinkCommand reset;
    reset.command = static_cast<std::uint8_t>(Command::kReset);
    b.SendCommand(reset);
    for (int i = 0; i < 20; ++i) b.Tick();
    EXPECT_EQ(b.last.outputs.trip, 0);
    b.start = true;
    for (int i = 0; i < 100 && b.last.outputs.state == 0; ++i) b.Tick();
    b.start = false;
    const Vec6 from = b.rig->arm().position();
    for (int i = 0; i < 2000; ++i) b.Tick();
    EXPECT_EQ(b.last.outputs.trip, 0);
    EXPECT_GT((b.rig->arm().position() - from).cwiseAbs().maxCoeff(), 1e-3);  // it moves
    EXPECT_FALSE(b.peer->truth().arm_stopped);
    EXPECT_LT(b.peer->truth().largest_step_rad, hal::MxtArmConfig{}.max_step_rad);
    EXPECT_EQ(b.arm.counters().refused_jumps, 0U);
  });
}

// The board's non-critical status (bit 0: reset by its watchdog; bit 8: an invalid
// configuration) reaches the telemetry's health and stays there; the samples come through.
TEST(FwNode, TheBoardsWatchdogResetAndInvalidConfigurationReachTheTelemetry) {
  WithStartedBench([](Bench& b) {
    for (int i = 0; i < 200; ++i) b.Tick();
    EXPECT_EQ(b.last.health & (link::kHealthFtWatchdogReset | link::kHealthFtInvalidConfig), 0);
    b.peer->faults.board_status = hal::kAtiWatchdogBit;
    for (int i = 0; i < 50; ++i) b.Tick();
    EXPECT_NE(b.last.health & link::kHealthFtWatchdogReset, 0);
    EXPECT_EQ(b.last.health & link::kHealthFtInvalidConfig, 0);
    b.peer->faults.board_status = hal::kAtiInvalidConfigBit;
    for (int i = 0; i < 50; ++i) b.Tick();
    EXPECT_NE(b.last.health & link::kHealthFtWatchdogReset, 0);  // seen once: kept
    EXPECT_NE(b.last.health & link::kHealthFtInvalidConfig, 0);
    b.peer->faults.board_status = 0;
    for (int i = 0; i < 1000; ++i) b.Tick();
    EXPECT_EQ(b.last.outputs.trip, 0);
    EXPECT_NE(b.last.health & link::kHealthSensor, 0);
    EXPECT_EQ(b.ati.counters().critical, 0U);
  });
}

TEST(FwNode, LateMxtRepliesHoldTheArm) {
  WithStartedBench([](Bench& b) {
    ExpectHold(b, b.peer->faults.late_mxt_replies);
    EXPECT_GT(b.arm.counters().late, 0U);
  });
}

TEST(FwNode, LostSensorRepliesTripTheFtWatchdog) {
  WithStartedBench([](Bench& b) {
    for (int i = 0; i < 2000; ++i) b.Tick();
    ASSERT_EQ(b.last.outputs.trip, 0);
    b.peer->faults.lose_can_replies = true;
    for (int i = 0; i < 10; ++i) b.Tick();  // the 5 ms watchdog, and a poll's delay
    EXPECT_EQ(b.last.outputs.trip, static_cast<std::uint8_t>(safety::Trip::kFtTimeout));
  });
}

}  // namespace
}  // namespace tactus::fw
