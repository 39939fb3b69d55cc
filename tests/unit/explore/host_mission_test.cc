// The host's mission (explore/host_mission.h) against a scripted world: an ideal motion plant
// (position targets reached at the speed cap, velocity targets integrated) and a soft wall, the
// plane x = 0.5 m, that the 10 mm tip touches from the side.
#include "firmware/core/explore/host_mission.h"

#include <array>
#include <cmath>

#include "firmware/core/explore/transitions.h"
#include "tests/support/test.h"

namespace tactus::explore {
namespace {

constexpr double kWallX = 0.5;
constexpr double kTip = 0.010;
constexpr double kDt = 0.0035;

struct World {
  Vec3 commanded{0.45, 0.0, 0.05};
  Vec3 velocity = Vec3::Zero();
  Vec3 tilt = Vec3::Zero();  // the tool turns to its target at once
  double stiffness = 3000.0;
  bool off_tip = false;
  bool wall = true;
  int rezero_cycles = 0;  // the conditioner's re-zero still running

  ExplorerInputs Sense() const {
    ExplorerInputs in;
    in.dt = kDt;
    in.tip = commanded;
    in.commanded = commanded;
    in.commanded_velocity = velocity;
    in.commanded_tilt = tilt;
    in.rezeroing = rezero_cycles > 0;
    const double depth = commanded.x() + kTip - kWallX;
    if (wall && depth > 0.0) {
      const double f = stiffness * depth;
      in.in_contact = f > 0.15;
      in.force = -f * Vec3::UnitX();
      in.contact_status = off_tip ? Status::kOffTip : Status::kOk;
      in.tip_normal = Vec3::UnitX();
      in.contact_point = commanded + kTip * Vec3::UnitX();
      in.normal_force = f;
    }
    return in;
  }
  void Apply(const ExplorerOutputs& o) {
    if (o.request_rezero) rezero_cycles = 5;
    if (rezero_cycles > 0) --rezero_cycles;
    tilt = o.tilt;
    switch (o.mode) {
      case MotionMode::kHold:
        velocity.setZero();
        break;
      case MotionMode::kPosition: {
        const Vec3 to = o.target - commanded;
        const double step = (o.speed_cap > 0.0 ? o.speed_cap : 0.08) * kDt;
        if (to.norm() <= step) {
          commanded = o.target;
          velocity.setZero();
        } else {
          velocity = to.normalized() * (step / kDt);
          commanded += to.normalized() * step;
        }
        break;
      }
      case MotionMode::kVelocity:
        velocity = o.target;
        commanded += kDt * velocity;
        break;
    }
  }
};

ExplorerConfig Config() {
  ExplorerConfig c;
  c.force_filter_time_constant_s = 0.0;
  c.top_dwell_cycles = 20;
  return c;
}

HostMissionLimits Limits() {
  HostMissionLimits l;
  l.lower = Vec3(0.2, -0.3, 0.0);
  l.upper = Vec3(0.8, 0.3, 0.6);
  l.max_travel = 0.1;
  return l;
}

struct Session {
  HostMission mission;
  World world;
  int records = 0;
  ContactPoint last;
  std::array<Reason, 16> reasons{};
  int transitions = 0;

  Session() {
    EXPECT_EQ(mission.Configure(Config(), Limits()), Status::kOk);
    mission.Start(Vec3::Zero());
  }
  // Updates until the mission awaits its next skill (or is done), at most `cycles`.
  int UntilAwait(int cycles = 20000) {
    int n = 0;
    for (; n < cycles; ++n) {
      const ExplorerOutputs o = mission.Update(world.Sense());
      if (o.transitioned && transitions < 16)
        reasons[static_cast<std::size_t>(transitions++)] = o.reason;
      if (o.record) {
        ++records;
        last = o.contact;
      }
      world.Apply(o);
      if (n > 0 && (mission.state() == State::kAwait || mission.state() == State::kDone)) break;
    }
    return n;
  }
};

SkillCommand Move(std::uint16_t sequence, const Vec3& target, const Vec3& tilt = Vec3::Zero()) {
  SkillCommand s;
  s.sequence = sequence;
  s.kind = SkillKind::kMove;
  s.target = target;
  s.tilt = tilt;
  return s;
}

SkillCommand Touch(std::uint16_t sequence, const Vec3& direction, double travel) {
  SkillCommand s;
  s.sequence = sequence;
  s.kind = SkillKind::kTouch;
  s.direction = direction;
  s.travel = travel;
  return s;
}

TEST(HostMission, StartsInAwaitAndHoldsUntilASkillComes) {
  Session r;
  EXPECT_EQ(r.mission.state(), State::kAwait);
  const Vec3 from = r.world.commanded;
  for (int i = 0; i < 100; ++i) {
    const ExplorerOutputs o = r.mission.Update(r.world.Sense());
    EXPECT_EQ(o.mode, MotionMode::kHold);
    r.world.Apply(o);
  }
  EXPECT_LT((r.world.commanded - from).norm(), 1e-15);
  EXPECT_EQ(r.mission.outcome(), SkillOutcome::kNone);
  EXPECT_FALSE(r.mission.any_taken());
}

TEST(HostMission, AMoveGoesToItsTargetWithItsTiltAndEndsArrived) {
  Session r;
  const Vec3 target(0.42, 0.05, 0.08), tilt(0.0, 0.3, 0.0);
  EXPECT_EQ(r.mission.Offer(Move(7, target, tilt)), Status::kOk);
  EXPECT_EQ(r.mission.taken(), 7);
  const ExplorerOutputs first = r.mission.Update(r.world.Sense());
  EXPECT_TRUE(first.transitioned);
  EXPECT_EQ(first.reason, Reason::kCommanded);
  EXPECT_EQ(r.mission.state(), State::kTransit);
  EXPECT_LT((first.tilt - tilt).norm(), 1e-15);
  r.world.Apply(first);
  r.UntilAwait();
  EXPECT_EQ(r.mission.state(), State::kAwait);
  EXPECT_EQ(r.mission.outcome(), SkillOutcome::kArrived);
  EXPECT_EQ(r.mission.ended(), 7);
  EXPECT_LT((r.world.commanded - target).norm(), 1e-12);
  EXPECT_EQ(r.records, 0);
  EXPECT_EQ(r.mission.unlisted(), 0U);
}

TEST(HostMission, ATouchRecordsOneContactOnTheSurfaceAndBacksOffTheWayItCame) {
  Session r;
  EXPECT_EQ(r.mission.Offer(Touch(1, Vec3(2.0, 0.0, 0.0), 0.08)), Status::kOk);
  r.UntilAwait();
  EXPECT_EQ(r.mission.outcome(), SkillOutcome::kTouched);
  EXPECT_EQ(r.records, 1);
  EXPECT_EQ(r.mission.touches(), 1U);
  // The deformation is taken out: the point is on the undeformed wall.
  EXPECT_NEAR(r.last.point.x(), kWallX, 2e-4);
  EXPECT_NEAR(r.last.normal.x(), -1.0, 1e-9);
  EXPECT_EQ(r.last.plane, HostMission::kHostPlane);
  EXPECT_GT(r.last.normal_force, 0.5 * Config().force_setpoint_n);
  // Backed off along -x, free of the wall.
  EXPECT_LT(r.world.commanded.x() + kTip, kWallX - 0.005);
  EXPECT_NEAR(r.world.commanded.y(), 0.0, 1e-12);
  // Re-zeroed first (the tip free and still), then the touch and the way back.
  const Reason expected[] = {Reason::kCommanded,    Reason::kRezeroed, Reason::kContact,
                             Reason::kForceReached, Reason::kTouched,  Reason::kBackedOff};
  EXPECT_EQ(r.transitions, 6);
  for (int i = 0; i < 6; ++i) EXPECT_EQ(r.reasons[static_cast<std::size_t>(i)], expected[i]);
  EXPECT_GT(r.mission.stiffness_measured(), 0.0);
  EXPECT_EQ(r.mission.unlisted(), 0U);
}

TEST(HostMission, ATouchWithNothingWithinItsTravelEndsMissedWhereItStopped) {
  Session r;
  EXPECT_EQ(r.mission.Offer(Touch(1, Vec3(-1.0, 0.0, 0.0), 0.02)), Status::kOk);
  r.UntilAwait();
  EXPECT_EQ(r.mission.outcome(), SkillOutcome::kMissed);
  EXPECT_EQ(r.records, 0);
  EXPECT_NEAR(r.world.commanded.x(), 0.45 - 0.02, 1e-3);
}

TEST(HostMission, ATouchOffTheTipRecordsNothingAndBacksOff) {
  Session r;
  r.world.off_tip = true;
  EXPECT_EQ(r.mission.Offer(Touch(1, Vec3::UnitX(), 0.08)), Status::kOk);
  r.UntilAwait();
  EXPECT_EQ(r.mission.outcome(), SkillOutcome::kShaftContact);
  EXPECT_EQ(r.records, 0);
  EXPECT_LT(r.world.commanded.x() + kTip, kWallX);
}

TEST(HostMission, AfterAShaftContactATouchsApproachMayMeetTipAndShaftTogether) {
  // As the explorer's: the controller plans the approach's stops for two contacts.
  Session r;
  EXPECT_EQ(r.mission.Offer(Touch(1, Vec3::UnitX(), 0.08)), Status::kOk);
  for (int i = 0; i < 20000 && r.mission.state() != State::kPress; ++i) {
    r.world.Apply(r.mission.Update(r.world.Sense()));
    EXPECT_FALSE(r.mission.TipAndShaftMayMeet());
  }
  r.world.off_tip = true;
  r.UntilAwait();
  ASSERT_EQ(r.mission.outcome(), SkillOutcome::kShaftContact);
  r.world.off_tip = false;
  EXPECT_EQ(r.mission.Offer(Touch(2, Vec3::UnitX(), 0.08)), Status::kOk);
  int approach = 0;
  for (int i = 0; i < 20000 && r.mission.state() != State::kPress; ++i) {
    r.world.Apply(r.mission.Update(r.world.Sense()));
    approach += r.mission.TipAndShaftMayMeet() ? 1 : 0;
    EXPECT_EQ(r.mission.TipAndShaftMayMeet(), MovesIntoUnknown(r.mission.state()));
  }
  EXPECT_GT(approach, 0);
}

TEST(HostMission, AMoveThatMeetsSomethingBacksOffAndEndsHit) {
  Session r;
  EXPECT_EQ(r.mission.Offer(Move(1, Vec3(0.6, 0.0, 0.05))), Status::kOk);
  r.UntilAwait();
  EXPECT_EQ(r.mission.outcome(), SkillOutcome::kHit);
  EXPECT_EQ(r.mission.state(), State::kAwait);
  EXPECT_LT(r.world.commanded.x() + kTip, kWallX);  // backed off clear
  EXPECT_EQ(r.records, 0);
}

TEST(HostMission, ATouchBegunTouchingIsRefusedWithoutARezero) {
  Session r;
  r.world.commanded.x() = kWallX - kTip + 0.001;  // 1 mm in: touching
  EXPECT_EQ(r.mission.Offer(Touch(1, Vec3::UnitX(), 0.02)), Status::kOk);
  const ExplorerOutputs o = r.mission.Update(r.world.Sense());
  EXPECT_FALSE(o.request_rezero);
  EXPECT_EQ(r.mission.state(), State::kAwait);
  EXPECT_EQ(r.mission.outcome(), SkillOutcome::kNotFree);
  EXPECT_EQ(r.mission.ended(), 1);
}

TEST(HostMission, ATouchWaitsForTheToolToStopBeforeItsRezero) {
  Session r;
  EXPECT_EQ(r.mission.Offer(Touch(1, Vec3::UnitX(), 0.02)), Status::kOk);
  ExplorerInputs in = r.world.Sense();
  in.commanded_velocity = Vec3(0.004, 0.0, 0.0);  // still braking from a guarded move
  for (int i = 0; i < 3; ++i) {
    const ExplorerOutputs o = r.mission.Update(in);
    EXPECT_FALSE(o.request_rezero);
    EXPECT_EQ(o.mode, MotionMode::kHold);
    EXPECT_EQ(r.mission.state(), State::kAwait);
  }
  in.commanded_velocity = Vec3::Zero();
  EXPECT_TRUE(r.mission.Update(in).request_rezero);
  EXPECT_EQ(r.mission.state(), State::kRezero);
}

TEST(HostMission, SequenceNumbersTakeOnlyTheNextAndIgnoreAResend) {
  Session r;
  EXPECT_EQ(r.mission.Offer(Move(65535, Vec3(0.45, 0.0, 0.06))), Status::kOk);
  // Sent again while it runs: nothing changes.
  EXPECT_EQ(r.mission.Offer(Move(65535, Vec3(0.3, 0.0, 0.06))), Status::kOk);
  // The next one while it runs: wait.
  EXPECT_EQ(r.mission.Offer(Move(0, Vec3(0.45, 0.0, 0.07))), Status::kBusy);
  r.UntilAwait();
  EXPECT_NEAR(r.world.commanded.z(), 0.06, 1e-12);
  EXPECT_EQ(r.mission.ended(), 65535);
  // Not the next (0 after 65535): refused.
  EXPECT_EQ(r.mission.Offer(Move(2, Vec3(0.45, 0.0, 0.07))), Status::kInvalidArgument);
  EXPECT_EQ(r.mission.refused(), 1U);
  EXPECT_EQ(r.mission.Offer(Move(0, Vec3(0.45, 0.0, 0.07))), Status::kOk);
  r.UntilAwait();
  EXPECT_NEAR(r.world.commanded.z(), 0.07, 1e-12);
  EXPECT_EQ(r.mission.ended(), 0);
}

TEST(HostMission, SkillsOutOfBoundsAreRefusedAndTheToolHolds) {
  Session r;
  const double nan = std::nan("");
  const SkillCommand bad[] = {
      Move(1, Vec3(0.9, 0.0, 0.1)),                    // past the workspace
      Move(1, Vec3(0.201, 0.0, 0.1)),                  // within its margin
      Move(1, Vec3(0.45, 0.0, nan)),                   // not finite
      Move(1, Vec3(0.45, 0.0, 0.1), Vec3(1.2, 0, 0)),  // tilted past 60 degrees
      Touch(1, Vec3::Zero(), 0.02),                    // no direction
      Touch(1, Vec3(nan, 0.0, 0.0), 0.02),             // not finite
      Touch(1, Vec3::UnitX(), 0.2),                    // travel past its maximum
      Touch(1, Vec3::UnitX(), -0.01),                  // negative travel
  };
  for (const SkillCommand& s : bad) EXPECT_EQ(r.mission.Offer(s), Status::kInvalidArgument);
  EXPECT_EQ(r.mission.refused(), 8U);
  EXPECT_FALSE(r.mission.any_taken());
  const ExplorerOutputs o = r.mission.Update(r.world.Sense());
  EXPECT_EQ(o.mode, MotionMode::kHold);
  EXPECT_EQ(r.mission.state(), State::kAwait);
}

TEST(HostMission, NothingIsTakenBeforeStartOrAfterStop) {
  HostMission m;
  EXPECT_EQ(m.Configure(Config(), Limits()), Status::kOk);
  EXPECT_EQ(m.Offer(Move(1, Vec3(0.45, 0.0, 0.1))), Status::kInvalidArgument);
  m.Start(Vec3::Zero());
  m.Stop();
  EXPECT_EQ(m.state(), State::kIdle);
  EXPECT_EQ(m.Offer(Move(1, Vec3(0.45, 0.0, 0.1))), Status::kInvalidArgument);
}

TEST(HostMission, ABadConfigurationIsRefused) {
  HostMission m;
  HostMissionLimits l = Limits();
  l.upper = l.lower;
  EXPECT_EQ(m.Configure(Config(), l), Status::kInvalidArgument);
  l = Limits();
  l.max_travel = std::nan("");
  EXPECT_EQ(m.Configure(Config(), l), Status::kNotFinite);
}

}  // namespace
}  // namespace tactus::explore
