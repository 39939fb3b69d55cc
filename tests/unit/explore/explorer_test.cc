// The explorer's states and transitions, driven one by one against a scripted world: an
// ideal motion plant (position targets reached at once, velocity targets integrated) and a
// soft cylinder that can vanish, or report an off-tip contact, on cue.
#include "firmware/core/explore/explorer.h"

#include <cmath>

#include "tests/support/test.h"

namespace tactus::explore {
namespace {

struct World {
  Vec3 commanded = Vec3::Zero();
  Vec3 velocity = Vec3::Zero();
  bool object = true;        // the cylinder is there
  bool off_tip = false;      // the solver reports kOffTip
  bool pushed_down = false;  // an off-tip (shaft) contact that pushes the probe down
  double radius = 0.035;     // m, the cylinder's, centred on (0.45, 0)
  double height = 0.12;
  double stiffness = 2000.0;
  bool rezeroing = false;
  bool top_face = false;  // the cylinder has a flat top (touched from above)
  double jitter = 0.0;    // m, added to the reported point's x, alternating in sign
  mutable int senses = 0;

  ExplorerInputs Sense() const {
    ExplorerInputs in;
    in.dt = 0.0035;
    in.tip = commanded;
    in.commanded = commanded;
    in.commanded_velocity = velocity;
    in.rezeroing = rezeroing;
    const Vec3 axis(0.45, 0.0, commanded.z());
    Vec3 out = commanded - axis;
    const double rho = out.norm();
    const double depth = radius + 0.010 - rho;
    if (object && commanded.z() < height && depth > 0.0 && rho > 1e-9) {
      out /= rho;
      const double f = stiffness * depth;
      in.in_contact = f > 0.15;
      in.force = f * out;
      in.contact_status = off_tip ? Status::kOffTip : Status::kOk;
      if (off_tip && pushed_down) in.force = f * (0.3 * out - 0.95 * Vec3::UnitZ()).normalized();
      in.tip_normal = -out;
      in.contact_point = commanded - 0.010 * out;
      in.normal_force = f;
    }
    const double top_depth = height + 0.010 - commanded.z();
    if (object && top_face && rho < radius && top_depth > 0.0) {
      const double f = stiffness * top_depth;
      in.in_contact = f > 0.15;
      in.force = f * Vec3::UnitZ();
      in.contact_status = Status::kOk;
      in.tip_normal = -Vec3::UnitZ();
      in.contact_point = commanded - 0.010 * Vec3::UnitZ();
      in.normal_force = f;
    }
    in.contact_point.x() += (++senses % 2 == 0 ? jitter : -jitter);
    return in;
  }
  void Apply(const ExplorerOutputs& o) {
    switch (o.mode) {
      case MotionMode::kHold:
        velocity.setZero();
        break;
      case MotionMode::kPosition:
        commanded = o.target;
        velocity.setZero();
        break;
      case MotionMode::kVelocity:
        velocity = o.target;
        commanded += 0.0035 * o.target;
        break;
    }
  }
};

ExplorerConfig Config() {
  ExplorerConfig c;
  c.planes.first_z = 0.012;
  c.planes.max_step = 0.05;  // few planes: the cylinder is 120 mm tall
  c.force_filter_time_constant_s = 0.0;
  return c;
}

// Steps until `reason` (or `state`) appears; returns the number of cycles, or -1.
int RunUntil(Explorer& e, World& w, Reason reason, int max_cycles = 200000) {
  for (int i = 0; i < max_cycles; ++i) {
    const ExplorerOutputs o = e.Update(w.Sense());
    w.Apply(o);
    if (o.transitioned && o.reason == reason) return i;
  }
  return -1;
}

TEST(Explorer, ApproachRezeroGuardedPressFollow) {
  Explorer e;
  ASSERT_EQ(e.Configure(Config()), Status::kOk);
  World w;
  w.commanded = Vec3(0.36, 0.0, 0.30);
  e.Start(w.commanded);
  EXPECT_TRUE(e.state() == State::kTransit);
  ASSERT_GE(RunUntil(e, w, Reason::kArrived), 0);
  EXPECT_TRUE(e.state() == State::kRezero);
  EXPECT_NEAR(w.commanded.z(), 0.012, 1e-12);
  ASSERT_GE(RunUntil(e, w, Reason::kRezeroed), 0);
  EXPECT_TRUE(e.state() == State::kGuardedMove);
  ASSERT_GE(RunUntil(e, w, Reason::kContact), 0);
  EXPECT_TRUE(e.state() == State::kPress);
  ASSERT_GE(RunUntil(e, w, Reason::kForceReached), 0);
  EXPECT_TRUE(e.state() == State::kFollow);
  // The press measured the cylinder's stiffness.
  EXPECT_NEAR(e.stiffness(), 2000.0, 20.0);
  ASSERT_GE(RunUntil(e, w, Reason::kPlaneClosed), 0);
  EXPECT_EQ(e.planes_closed(), 1u);
  EXPECT_NEAR(e.planner().plane(0).radius, 0.035, 2e-4);
}

TEST(Explorer, RecordedPointsAreCorrectedForTheDeformation) {
  Explorer e;
  ASSERT_EQ(e.Configure(Config()), Status::kOk);
  World w;
  w.commanded = Vec3(0.36, 0.0, 0.30);
  e.Start(w.commanded);
  int records = 0;
  for (int i = 0; i < 200000 && e.planes_closed() == 0; ++i) {
    const ExplorerOutputs o = e.Update(w.Sense());
    w.Apply(o);
    if (o.record) {
      ++records;
      const Vec3 p = o.contact.point;
      // On the undeformed cylinder, although the tip is 0.75 mm into it.
      EXPECT_NEAR(std::hypot(p.x() - 0.45, p.y()), 0.035, 5e-5);
      EXPECT_GT(o.contact.deformation, 0.0005);
    }
  }
  EXPECT_GT(records, 50);
}

TEST(Explorer, ContactLostThenReacquireThenSearchThenGiveUp) {
  Explorer e;
  ASSERT_EQ(e.Configure(Config()), Status::kOk);
  World w;
  w.commanded = Vec3(0.36, 0.0, 0.30);
  e.Start(w.commanded);
  ASSERT_GE(RunUntil(e, w, Reason::kForceReached), 0);
  for (int i = 0; i < 300; ++i) w.Apply(e.Update(w.Sense()));  // following
  w.object = false;
  ASSERT_GE(RunUntil(e, w, Reason::kContactLost, 100), 0);
  EXPECT_TRUE(e.state() == State::kReacquire);
  ASSERT_GE(RunUntil(e, w, Reason::kMaxTravel, 2000), 0);
  EXPECT_TRUE(e.state() == State::kSearch);
  // Nothing on the new search direction either: the plane is given up.
  ExplorerOutputs o;
  for (int i = 0; i < 20000 && !(o.transitioned && o.reason == Reason::kMaxTravel); ++i) {
    o = e.Update(w.Sense());
    w.Apply(o);
  }
  EXPECT_TRUE(e.state() == State::kTransit);
  EXPECT_EQ(e.planes_given_up(), 1u);
}

TEST(Explorer, ContactLostThenReacquired) {
  Explorer e;
  ASSERT_EQ(e.Configure(Config()), Status::kOk);
  World w;
  w.commanded = Vec3(0.36, 0.0, 0.30);
  e.Start(w.commanded);
  ASSERT_GE(RunUntil(e, w, Reason::kForceReached), 0);
  for (int i = 0; i < 300; ++i) w.Apply(e.Update(w.Sense()));
  w.object = false;
  ASSERT_GE(RunUntil(e, w, Reason::kContactLost, 100), 0);
  w.object = true;
  ASSERT_GE(RunUntil(e, w, Reason::kReacquired, 2000), 0);
  EXPECT_TRUE(e.state() == State::kPress);
  ASSERT_GE(RunUntil(e, w, Reason::kForceReached, 2000), 0);
  EXPECT_TRUE(e.state() == State::kFollow);
}

TEST(Explorer, APlaneThatKeepsLosingTheSurfaceIsGivenUp) {
  Explorer e;
  ExplorerConfig c = Config();
  c.max_losses_per_plane = 3;
  ASSERT_EQ(e.Configure(c), Status::kOk);
  World w;
  w.commanded = Vec3(0.36, 0.0, 0.30);
  e.Start(w.commanded);
  ASSERT_GE(RunUntil(e, w, Reason::kForceReached), 0);
  for (int loss = 1; loss <= 3; ++loss) {  // three losses, each reacquired: still following
    w.object = false;
    ASSERT_GE(RunUntil(e, w, Reason::kContactLost, 100), 0) << loss;
    w.object = true;
    ASSERT_GE(RunUntil(e, w, Reason::kForceReached, 4000), 0) << loss;
    EXPECT_EQ(e.planes_given_up(), 0u);
  }
  w.object = false;  // the fourth: the plane is given up, the next one planned
  ASSERT_GE(RunUntil(e, w, Reason::kPlaneGivenUp, 100), 0);
  EXPECT_EQ(e.planes_given_up(), 1u);
}

TEST(Explorer, OffTipContactBacksOffAndGivesUpThePlane) {
  Explorer e;
  ASSERT_EQ(e.Configure(Config()), Status::kOk);
  World w;
  w.commanded = Vec3(0.36, 0.0, 0.30);
  e.Start(w.commanded);
  ASSERT_GE(RunUntil(e, w, Reason::kForceReached), 0);
  for (int i = 0; i < 100; ++i) w.Apply(e.Update(w.Sense()));
  w.off_tip = true;
  const Vec3 before = w.commanded;
  int recorded_after = 0;
  for (int i = 0; i < 5 && e.state() != State::kBackOff; ++i) {
    const ExplorerOutputs o = e.Update(w.Sense());
    recorded_after += o.record ? 1 : 0;
    w.Apply(o);
  }
  EXPECT_TRUE(e.state() == State::kBackOff);
  EXPECT_EQ(recorded_after, 0);
  w.off_tip = false;
  ASSERT_GE(RunUntil(e, w, Reason::kBackedOff, 100), 0);
  // It moved away from the object, along the force.
  EXPECT_GT(std::hypot(w.commanded.x() - 0.45, w.commanded.y()),
            std::hypot(before.x() - 0.45, before.y()) + 0.005);
  EXPECT_EQ(e.planes_given_up(), 1u);
}

TEST(Explorer, ABackOffNeverGoesIntoTheTable) {
  Explorer e;
  const ExplorerConfig c = Config();
  ASSERT_EQ(e.Configure(c), Status::kOk);
  World w;
  w.commanded = Vec3(0.36, 0.0, 0.30);
  e.Start(w.commanded);
  ASSERT_GE(RunUntil(e, w, Reason::kForceReached), 0);  // following the first plane, 12 mm
  for (int i = 0; i < 100; ++i) w.Apply(e.Update(w.Sense()));
  w.off_tip = true;
  w.pushed_down = true;  // backing off along this force would go 9.5 mm down
  const Vec3 before = w.commanded;
  for (int i = 0; i < 5 && e.state() != State::kBackOff; ++i) w.Apply(e.Update(w.Sense()));
  EXPECT_TRUE(e.state() == State::kBackOff);
  w.off_tip = false;
  ASSERT_GE(RunUntil(e, w, Reason::kBackedOff, 100), 0);
  // The tip's lowest point stays a millimetre above the table (z = 0), and it still moved
  // away from the object.
  EXPECT_GE(w.commanded.z(), c.tip_radius + 0.001 - 1e-12);
  EXPECT_GT(std::hypot(w.commanded.x() - 0.45, w.commanded.y()),
            std::hypot(before.x() - 0.45, before.y()) + 0.005);
}

TEST(Explorer, UnexpectedContactInTransitBacksOff) {
  Explorer e;
  ASSERT_EQ(e.Configure(Config()), Status::kOk);
  World w;
  w.radius = 0.095;  // wider than the search radius expects: the descent lands on it
  w.height = 0.5;
  // Start outside (clear of) the big cylinder, then descend onto its expected region.
  w.commanded = Vec3(0.45 - 0.2, 0.0, 0.30);
  e.Start(w.commanded);
  ASSERT_GE(RunUntil(e, w, Reason::kUnexpectedContact, 200000), 0);
  EXPECT_TRUE(e.state() == State::kBackOff);
}

TEST(Explorer, EmptyPlaneLeadsToTheTopProbeAndDone) {
  Explorer e;
  ExplorerConfig c = Config();
  ASSERT_EQ(e.Configure(c), Status::kOk);
  World w;
  w.height = 0.03;  // a low cylinder: the second plane finds nothing
  w.commanded = Vec3(0.36, 0.0, 0.30);
  e.Start(w.commanded);
  ASSERT_GE(RunUntil(e, w, Reason::kPlaneClosed), 0);
  ASSERT_GE(RunUntil(e, w, Reason::kNoObject), 0);
  ASSERT_GE(RunUntil(e, w, Reason::kTopFound), 0);
  EXPECT_TRUE(e.phase() == Phase::kTop);
  // The scripted world has no top face: every touch misses, then it finishes.
  ASSERT_GE(RunUntil(e, w, Reason::kFinished), 0);
  EXPECT_TRUE(e.done());
}

TEST(Explorer, ATransitStartsFromRest) {
  // Following ends at the tangent speed; the transit that closes the plane first brakes
  // (hold) so that its position plans start from rest.
  Explorer e;
  ASSERT_EQ(e.Configure(Config()), Status::kOk);
  World w;
  w.commanded = Vec3(0.36, 0.0, 0.30);
  e.Start(w.commanded);
  ASSERT_GE(RunUntil(e, w, Reason::kPlaneClosed), 0);
  ASSERT_TRUE(e.state() == State::kTransit);
  w.velocity = Vec3(0.0, 0.035, 0.0);  // still moving as the plane closes
  ExplorerOutputs o = e.Update(w.Sense());
  EXPECT_TRUE(o.mode == MotionMode::kHold);
  w.Apply(o);  // the plant stops
  o = e.Update(w.Sense());
  EXPECT_TRUE(o.mode == MotionMode::kPosition);
}

TEST(Explorer, ATopTouchDwellsAndRecordsTheMean) {
  Explorer e;
  ExplorerConfig c = Config();
  c.top_dwell_cycles = 20;
  ASSERT_EQ(e.Configure(c), Status::kOk);
  World w;
  w.height = 0.03;  // a low cylinder, its top face there once the top is found
  w.commanded = Vec3(0.36, 0.0, 0.30);
  e.Start(w.commanded);
  ASSERT_GE(RunUntil(e, w, Reason::kTopFound), 0);
  w.top_face = true;
  w.jitter = 0.5e-3;  // +-0.5 mm on each solution: the dwell's mean cancels it
  int holds = 0;
  bool recorded = false;
  for (int i = 0; i < 200000 && !recorded; ++i) {
    const ExplorerOutputs o = e.Update(w.Sense());
    w.Apply(o);
    if (e.state() == State::kPress && o.mode == MotionMode::kHold) ++holds;
    if (o.record) {
      recorded = true;
      EXPECT_EQ(o.contact.plane, Explorer::kTopPlane);
      EXPECT_NEAR(o.contact.point.z(), 0.03, 1e-4);  // on the undeformed top
      EXPECT_LT(std::fabs(o.contact.point.x() - (w.commanded.x())), 0.05e-3);
      EXPECT_NEAR(o.contact.normal.z(), 1.0, 1e-9);
    }
  }
  EXPECT_TRUE(recorded);
  EXPECT_EQ(holds, 19);  // the 20th cycle records and leaves the press
}

TEST(Explorer, StopHolds) {
  Explorer e;
  ASSERT_EQ(e.Configure(Config()), Status::kOk);
  World w;
  e.Start(Vec3(0.36, 0.0, 0.30));
  e.Stop();
  EXPECT_TRUE(e.state() == State::kIdle);
  EXPECT_TRUE(e.Update(w.Sense()).mode == MotionMode::kHold);
}

TEST(Explorer, ConfigValidation) {
  ExplorerConfig c = Config();
  EXPECT_EQ(c.Validate(), Status::kOk);
  c.force_setpoint_n = -1.0;
  EXPECT_EQ(c.Validate(), Status::kInvalidArgument);
  c = Config();
  c.tangent_speed = std::nan("");
  EXPECT_EQ(c.Validate(), Status::kNotFinite);
  Explorer e;
  EXPECT_EQ(e.Configure(c), Status::kNotFinite);
}

}  // namespace
}  // namespace tactus::explore
