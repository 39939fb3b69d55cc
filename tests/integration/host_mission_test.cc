// The host's mission (explore/host_mission.h) through the Controller on the simulated rig: a
// script of skills, sent as a host would (each one every step until its end is reported),
// moves the tool round the bottle and touches it from the side and from above. Every recorded
// contact is checked against the simulator's truth.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "hal/harness/rig_loop.h"
#include "hal/sim/objects.h"
#include "host/explore_run.h"

namespace tactus::host {
namespace {

using explore::SkillCommand;
using explore::SkillKind;
using explore::SkillOutcome;

SkillCommand Move(const Vec3& target) {
  SkillCommand s;
  s.kind = SkillKind::kMove;
  s.target = target;
  return s;
}

SkillCommand Touch(const Vec3& direction, double travel) {
  SkillCommand s;
  s.kind = SkillKind::kTouch;
  s.direction = direction;
  s.travel = travel;
  return s;
}

struct Ended {
  SkillOutcome outcome = SkillOutcome::kNone;
  Vec3 tip = Vec3::Zero();
};

struct Script {
  std::vector<Ended> ended;
  std::vector<explore::ContactPoint> contacts;
  std::vector<double> errors;  // m, each contact's distance from the true surface
  std::uint32_t refused = 0;
  double max_force_n = 0.0;
  safety::Trip trip = safety::Trip::kNone;
};

// Runs `skills` in order (sequence numbers from 1), the `refuse_at`-th preceded by one skill
// out of the workspace that must be refused; at most `max_s` of robot time.
Script RunScript(const std::vector<SkillCommand>& skills, int refuse_at = -1,
                 double max_s = 120.0) {
  static sim::BuiltinObjects objects;
  sim::Scene scene;
  ExploreOptions options;
  scene.SetObject(objects.Find("bottle"), options.world_from_object);
  const sim::RigConfig rig_config = harness::DefaultRigConfig(5);
  Controller controller;
  Script script;
  EXPECT_EQ(controller.Configure(harness::DefaultControllerConfig(rig_config, scene)), Status::kOk);
  const Result<JointVector> q0 = harness::StartJoints(controller);
  EXPECT_TRUE(q0.ok());
  if (!q0.ok()) return script;
  sim::Rig rig(rig_config, scene, q0.value());
  Status arm_status = Status::kOk;
  std::size_t next = 0;
  std::uint16_t sequence = 1;
  bool refused_sent = false;
  const auto steps = static_cast<std::uint64_t>(max_s / rig.period_s());
  for (std::uint64_t i = 0; i < steps && next < skills.size(); ++i) {
    ControllerInputs in = harness::StepRig(rig, i == 0, arm_status);
    if (i == 0) in.command = Command::kStartSkills;
    const bool refuse_now = static_cast<int>(next) == refuse_at && !refused_sent;
    if (i > 0) {
      in.skill_new = true;
      in.skill = refuse_now ? Move(Vec3(2.0, 0.0, 0.1)) : skills[next];
      in.skill.sequence = sequence;
    }
    const ControllerOutputs out = controller.Step(in);
    arm_status = out.arm_command_valid ? rig.CommandJoints(out.arm_command) : Status::kOk;
    const sim::ContactState& truth = rig.contact();
    script.max_force_n = std::fmax(
        script.max_force_n, (truth.tip.force + truth.shaft.force + truth.table.force).norm());
    if (out.trip != safety::Trip::kNone) {
      script.trip = out.trip;
      break;
    }
    if (refuse_now && in.skill_new) {
      EXPECT_EQ(out.skill_offer, Status::kInvalidArgument);
      refused_sent = true;
    }
    if (out.contact_recorded) {
      script.contacts.push_back(out.contact);
      script.errors.push_back(std::abs(scene.QueryObject(out.contact.point).distance));
    }
    if (out.skill.any_taken && out.skill.ended == sequence && out.skill.taken == sequence &&
        out.state == explore::State::kAwait) {
      script.ended.push_back({out.skill.outcome, out.tip});
      ++sequence;
      ++next;
    }
  }
  script.refused = controller.host_mission().refused();
  return script;
}

TEST(HostMissionOnRig, TouchesTheBottleWhereTheHostAsksAndRecordsItsTrueSurface) {
  // The bottle stands at (450, 0) mm, 75 mm across at 60 mm up; its top near 205 mm.
  const double cx = 0.45;
  const std::vector<SkillCommand> skills = {
      Move(Vec3(cx - 0.08, 0.0, 0.06)),  // beside it, on the -x side
      Touch(Vec3::UnitX(), 0.08),        // its side
      Touch(-Vec3::UnitY(), 0.02),       // nothing there: missed
      Move(Vec3(cx - 0.08, 0.0, 0.26)),  // up
      Move(Vec3(cx, 0.0, 0.26)),         // over it
      Touch(-Vec3::UnitZ(), 0.10),       // its top
      Move(Vec3(cx, 0.0, 0.27)),         // away
  };
  const Script s = RunScript(skills, 2);
  EXPECT_EQ(s.trip, safety::Trip::kNone);
  ASSERT_EQ(s.ended.size(), skills.size());
  const SkillOutcome expected[] = {
      SkillOutcome::kArrived, SkillOutcome::kTouched, SkillOutcome::kMissed, SkillOutcome::kArrived,
      SkillOutcome::kArrived, SkillOutcome::kTouched, SkillOutcome::kArrived};
  for (std::size_t i = 0; i < skills.size(); ++i)
    EXPECT_EQ(s.ended[i].outcome, expected[i]) << "skill " << i + 1;
  EXPECT_EQ(s.refused, 1u);
  ASSERT_EQ(s.contacts.size(), 2u);
  for (double e : s.errors) EXPECT_LE(e, 0.3e-3);
  // The side touch on the -x side, facing -x; the top one facing up.
  EXPECT_LT(s.contacts[0].point.x(), cx - 0.02);
  EXPECT_LT(s.contacts[0].normal.x(), -0.9);
  EXPECT_GT(s.contacts[1].normal.z(), 0.9);
  EXPECT_GT(s.contacts[1].point.z(), 0.15);
  // A touch presses to the setpoint (1.5 N), well within the guard's stop force.
  EXPECT_LE(s.max_force_n, 4.0);
  // The moves end where they were sent.
  EXPECT_LT((s.ended[0].tip - skills[0].target).norm(), 1e-3);
  EXPECT_LT((s.ended[6].tip - skills[6].target).norm(), 1e-3);
}

}  // namespace
}  // namespace tactus::host
