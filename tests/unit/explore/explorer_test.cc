// The explorer's states and transitions, driven one by one against a scripted world: an
// ideal motion plant (position targets reached at once, velocity targets integrated) and a
// soft cylinder that can vanish, or report an off-tip contact, on cue.
#include "firmware/core/explore/explorer.h"

#include <cmath>
#include <cstring>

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
  // A lip: from lip_z up, the cylinder is lip_radius wide, with a flat underside.
  double lip_z = 1.0;
  double lip_radius = 0.0;
  // Position targets reached at the speed cap (or 80 mm/s) instead of at once.
  bool ramp = false;
  // N: a drifted bias read as a faint contact, pointing at the axis, wherever the tip is
  // (or along phantom_direction, when set).
  double phantom = 0.0;
  Vec3 phantom_direction = Vec3::Zero();
  // The force reading's scale (a sensor's gain), and the one-sample step of the reading
  // and the time between the samples the controller reports with this update.
  double scale = 1.0;
  double step_n = 0.0;
  double step_s = 0.001;
  // The force guard's slow-down towards the floor (z = 0.011): a velocity down at most the
  // height left over 30 ms, as the controller's guard brakes it.
  bool floor_guard = false;
  bool frozen = false;  // the guard holds every motion: the tip does not move
  double lowest = 1.0;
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
    const double depth = (commanded.z() >= lip_z ? lip_radius : radius) + 0.010 - rho;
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
    const double under = commanded.z() + 0.010 - lip_z;
    if (object && commanded.z() < lip_z && under > 0.0 && rho < lip_radius) {
      const double f = stiffness * under;
      in.in_contact = f > 0.15;
      in.force = -f * Vec3::UnitZ();
      in.contact_status = Status::kOk;
      in.tip_normal = Vec3::UnitZ();
      in.contact_point = commanded + 0.010 * Vec3::UnitZ();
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
    if (phantom > 0.0 && !in.in_contact && rho > 1e-9) {
      const Vec3 inward = phantom_direction.norm() > 0.0 ? phantom_direction : Vec3(-out / rho);
      in.in_contact = true;
      in.force = phantom * inward;
      in.contact_status = Status::kOk;
      in.tip_normal = -inward;
      in.contact_point = commanded + 0.010 * in.tip_normal;
      in.normal_force = phantom;
    }
    in.contact_point.x() += (++senses % 2 == 0 ? jitter : -jitter);
    in.force *= scale;
    in.normal_force *= scale;
    in.force_step_n = step_n;
    in.force_step_s = step_s;
    return in;
  }
  void Apply(const ExplorerOutputs& o) {
    if (frozen) {
      velocity.setZero();
      return;
    }
    switch (o.mode) {
      case MotionMode::kHold:
        velocity.setZero();
        break;
      case MotionMode::kPosition: {
        const Vec3 to = o.target - commanded;
        const double step = (o.speed_cap > 0.0 ? o.speed_cap : 0.08) * 0.0035;
        if (!ramp || to.norm() <= step) {
          commanded = o.target;
          velocity.setZero();
        } else {
          velocity = to.normalized() * (step / 0.0035);
          commanded += to.normalized() * step;
        }
        break;
      }
      case MotionMode::kVelocity:
        velocity = o.target;
        if (floor_guard) velocity.z() = std::fmax(velocity.z(), -(commanded.z() - 0.011) / 0.03);
        commanded += 0.0035 * velocity;
        lowest = std::fmin(lowest, commanded.z());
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

// Steps until the explorer asks for a re-zero; false if it never does.
bool RunUntilRezero(Explorer& e, World& w, int max_cycles = 20000) {
  for (int i = 0; i < max_cycles; ++i) {
    const ExplorerOutputs o = e.Update(w.Sense());
    w.Apply(o);
    if (o.request_rezero) return true;
  }
  return false;
}

// Starts from (0.36, 0, 0.30), over the cylinder's side, and runs until the first press
// reaches the force setpoint; then follows for `cycles` arm cycles.
void StartFollowing(Explorer& e, World& w, int cycles) {
  w.commanded = Vec3(0.36, 0.0, 0.30);
  e.Start(w.commanded);
  ASSERT_GE(RunUntil(e, w, Reason::kForceReached), 0);
  for (int i = 0; i < cycles; ++i) w.Apply(e.Update(w.Sense()));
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
  w.Apply(e.Update(w.Sense()));  // the plane closes on the transit's first cycle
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
  StartFollowing(e, w, 300);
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
  StartFollowing(e, w, 300);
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
  StartFollowing(e, w, 0);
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

TEST(Explorer, AFaintContactThatLastsIsLeftOutwardsAndReZeroed) {
  Explorer e;
  ASSERT_EQ(e.Configure(Config()), Status::kOk);
  World w;
  StartFollowing(e, w, 300);
  // The last firm contact's outward normal.
  const Vec3 n0 = (w.commanded - Vec3(0.45, 0.0, w.commanded.z())).normalized();
  w.object = false;
  w.phantom = 0.1;  // the detector goes on reading a contact
  int cycles = 0;
  Vec3 at_loss = Vec3::Zero();
  ExplorerOutputs o;
  for (; cycles < 1000 && !(o.transitioned && o.reason == Reason::kContactLost); ++cycles) {
    at_loss = w.commanded;
    o = e.Update(w.Sense());
    w.Apply(o);
  }
  ASSERT_LT(cycles, 1000);
  EXPECT_TRUE(e.state() == State::kBackOff);
  EXPECT_GE(cycles * 0.0035, Config().weak_contact_s - 1e-9);
  // Out along the last firm contact's normal, not along the faint reading (which points in
  // at the axis); then a re-zero before searching again.
  const Vec3 moved = w.commanded - at_loss;
  EXPECT_GT(moved.dot(n0), 0.009);
  const Vec3 reading = Vec3(0.45, 0.0, at_loss.z()) - at_loss;
  EXPECT_LT(moved.dot(reading.normalized()), 0.0);
  ASSERT_GE(RunUntil(e, w, Reason::kBackedOff, 2000), 0);
  EXPECT_TRUE(e.state() == State::kRezero);
  EXPECT_EQ(e.planes_given_up(), 0u);
}

// One update, `cycles` arm cycles into a follow, whose reading has just stepped by `step` N
// in one sample (`gap` s after the sample before); true if the follow left on it.
bool JumpLeaves(double step, double gap, int cycles = 300, int* recorded = nullptr) {
  Explorer e;
  EXPECT_EQ(e.Configure(Config()), Status::kOk);
  World w;
  StartFollowing(e, w, cycles);
  w.step_n = step;
  w.step_s = gap;
  const ExplorerOutputs o = e.Update(w.Sense());
  if (recorded != nullptr) *recorded = o.record ? 1 : 0;
  const bool left = o.transitioned && o.reason == Reason::kReadingJumped;
  EXPECT_EQ(left, e.state() == State::kBackOff);
  EXPECT_EQ(e.reading_jumps(), left ? 1u : 0u);
  return left;
}

TEST(Explorer, AReadingThatJumpsInAFollowIsLeftAndTheStiffnessMeasuredAnew) {
  Explorer e;
  ASSERT_EQ(e.Configure(Config()), Status::kOk);
  World w;
  StartFollowing(e, w, 300);
  const double k = e.stiffness();
  EXPECT_NEAR(k, w.stiffness, 0.05 * w.stiffness);
  // The sensor's gain steps to 1.5: the 1.5 N reading jumps by 0.75 N in one sample.
  w.scale = 1.5;
  w.step_n = 0.75;
  ExplorerOutputs o = e.Update(w.Sense());
  EXPECT_TRUE(o.transitioned && o.reason == Reason::kReadingJumped);
  EXPECT_FALSE(o.record);  // nothing from the new reading
  EXPECT_TRUE(e.state() == State::kBackOff);
  EXPECT_EQ(e.reading_jumps(), 1u);
  EXPECT_GT(e.largest_step_fraction(), 1.0);
  w.Apply(o);
  w.step_n = 0.0;
  // Backed off, re-zeroed, searched and pressed again: the press measures the stiffness
  // the reading now shows, so the deformation taken off the contacts is the true one.
  ASSERT_GE(RunUntil(e, w, Reason::kBackedOff, 2000), 0);
  EXPECT_TRUE(e.state() == State::kRezero);
  ASSERT_GE(RunUntil(e, w, Reason::kForceReached, 20000), 0);
  EXPECT_NEAR(e.stiffness(), 1.5 * k, 0.05 * k);
  EXPECT_EQ(e.planes_given_up(), 0u);
}

TEST(Explorer, AnEscapeDropsThePointsTheFollowStillHeld) {
  // A back-off that meets the object again had the tool wedged (a tip between a mug's handle
  // and its wall): the points the follow still held may have been measured with the shaft
  // touching (the property runs' mugs recorded them once the escape was out).
  Explorer e;
  ExplorerConfig c = Config();
  ASSERT_EQ(e.Configure(c), Status::kOk);
  World w;
  StartFollowing(e, w, 300);
  const std::uint32_t dropped = e.contacts_dropped();
  w.scale = 1.5;  // a reading jump leaves the follow, holding its last points
  w.step_n = 0.75;
  ExplorerOutputs o = e.Update(w.Sense());
  ASSERT_TRUE(e.state() == State::kBackOff);
  w.Apply(o);
  w.step_n = 0.0;
  w.phantom = 5.0;  // wherever the tip goes, it is pushed: the back-off meets the object again
  int recorded = 0;
  for (int i = 0; i < 2000 && e.state() != State::kEscape; ++i) {
    o = e.Update(w.Sense());
    recorded += o.record ? 1 : 0;
    w.Apply(o);
  }
  ASSERT_TRUE(e.state() == State::kEscape) << StateName(e.state());
  EXPECT_EQ(e.contacts_dropped(), dropped + static_cast<std::uint32_t>(c.pending_points));
  w.phantom = 0.0;
  for (int i = 0; i < 20000 && e.state() != State::kGuardedMove; ++i) {
    o = e.Update(w.Sense());
    recorded += o.record ? 1 : 0;
    w.Apply(o);
  }
  EXPECT_EQ(recorded, 0);
}

TEST(Explorer, ABackOffThatEndsStillTouchingNeverReZeros) {
  // A back-off along a wrong normal slides along a low-friction face and ends still pressed
  // (1.4 N). A re-zero there takes the contact into the bias; it backs off again along the
  // force it feels, then escapes the way it came, and never asks for a re-zero meanwhile.
  Explorer e;
  ASSERT_EQ(e.Configure(Config()), Status::kOk);
  World w;
  StartFollowing(e, w, 300);
  w.step_n = 0.75;
  ExplorerOutputs o = e.Update(w.Sense());
  ASSERT_TRUE(o.transitioned && o.reason == Reason::kReadingJumped);
  w.Apply(o);
  w.step_n = 0.0;
  w.object = false;
  w.phantom = 1.4;
  w.phantom_direction = Vec3(0.0, 1.0, 0.0);
  int backoffs = 0;
  int cycles = 0;
  for (; cycles < 20000 && e.state() != State::kEscape; ++cycles) {
    o = e.Update(w.Sense());
    EXPECT_FALSE(o.request_rezero);
    if (o.transitioned && e.state() == State::kBackOff) ++backoffs;
    w.Apply(o);
  }
  EXPECT_TRUE(e.state() == State::kEscape) << StateName(e.state());
  EXPECT_EQ(backoffs, 2);
  // Free again: the escape's end re-zeroes where nothing touches.
  w.phantom = 0.0;
  EXPECT_TRUE(RunUntilRezero(e, w));
}

TEST(Explorer, ATransitThatArrivesStillTouchingBacksOffInsteadOfReZeroing) {
  // A transit that began in contact and never left it (the tip dragged along the surface
  // from a closed plane down to the next one): at its end a re-zero would take the contact
  // into the bias. It backs off as from a contact met on the way.
  Explorer e;
  ASSERT_EQ(e.Configure(Config()), Status::kOk);
  World w;
  w.object = false;
  w.phantom = 1.4;  // under the transit's 3 N for a contact it is still leaving
  w.phantom_direction = Vec3(0.0, 1.0, 0.0);
  w.commanded = Vec3(0.36, 0.0, 0.30);
  e.Start(w.commanded);
  ExplorerOutputs o;
  int cycles = 0;
  for (; cycles < 20000 && e.state() == State::kTransit; ++cycles) {
    o = e.Update(w.Sense());
    EXPECT_FALSE(o.request_rezero);
    w.Apply(o);
  }
  EXPECT_TRUE(e.state() == State::kBackOff) << StateName(e.state());
  EXPECT_TRUE(o.reason == Reason::kUnexpectedContact) << ReasonName(o.reason);
  EXPECT_NEAR(w.commanded.z(), 0.012, 1e-9);  // at the plane, where the re-zero would be
  // Free again: the run goes on, and re-zeroes where nothing touches.
  w.phantom = 0.0;
  EXPECT_TRUE(RunUntilRezero(e, w));
}

TEST(Explorer, AJumpThresholdGrowsWithTheStiffnessTimesTheTipsTravel) {
  // At the follow's 35 mm/s on the 2,000 N/m cylinder, one 1 ms sample may move the force
  // by 0.07 N: the threshold is 0.5 N + 2 x that. A step above it leaves, one under it
  // (or the same step over a 4 ms gap, as with lost samples) does not.
  int recorded = 0;
  EXPECT_TRUE(JumpLeaves(0.75, 0.001, 300, &recorded));
  EXPECT_EQ(recorded, 0);
  EXPECT_FALSE(JumpLeaves(0.55, 0.001));
  EXPECT_FALSE(JumpLeaves(0.75, 0.004));
  // Not in the follow's first 0.1 s (28 cycles), while friction builds up as the slide
  // begins; from then on.
  EXPECT_FALSE(JumpLeaves(0.75, 0.001, 20));
  EXPECT_TRUE(JumpLeaves(0.75, 0.001, 40));
  ExplorerConfig c = Config();
  c.jump_floor_n = -0.1;
  EXPECT_EQ(c.Validate(), Status::kInvalidArgument);
  c.jump_floor_n = 0.5;
  c.jump_stiffness_margin = std::nan("");
  EXPECT_EQ(c.Validate(), Status::kNotFinite);
  c.jump_stiffness_margin = 2.0;
  c.jump_settle_s = -1.0;
  EXPECT_EQ(c.Validate(), Status::kInvalidArgument);
  // 0 turns the rule off.
  Explorer e;
  c = Config();
  c.jump_floor_n = 0.0;
  ASSERT_EQ(e.Configure(c), Status::kOk);
  World w;
  StartFollowing(e, w, 300);
  w.step_n = 5.0;
  e.Update(w.Sense());
  EXPECT_TRUE(e.state() == State::kFollow);
}

TEST(Explorer, AFaintReadingDoesNotTurnTheFollow) {
  Explorer e;
  ASSERT_EQ(e.Configure(Config()), Status::kOk);
  World w;
  StartFollowing(e, w, 300);
  const Vec3 n0 = (w.commanded - Vec3(0.45, 0.0, w.commanded.z())).normalized();  // outward
  const Vec3 t0 = Vec3::UnitZ().cross(n0);  // the follow's tangent
  // The surface goes and a faint reading stays, pointing along the tangent: its direction
  // is noise, and taking it for the normal would turn the tangent into the surface.
  w.object = false;
  w.phantom = 0.1;
  w.phantom_direction = t0;
  for (int i = 0; i < 100; ++i) {  // 0.35 s, short of the faint-contact rule's 2 s
    w.Apply(e.Update(w.Sense()));
    ASSERT_TRUE(e.state() == State::kFollow) << i;
  }
  // Still along the last firm contact's tangent (and pressing in along its normal).
  EXPECT_GT(w.velocity.dot(t0), 0.005);
  EXPECT_LT(w.velocity.dot(n0), 0.0);
}

TEST(Explorer, AFaintReadingThatLooksUpIsNotTheTop) {
  // A drifted bias of 0.1-0.2 N down read as a face looking up: a 100 mm box's plane at 27 mm
  // was marked empty, the top put at 25 mm, and the top probe's transits ran into the box's
  // side until the run stopped trapped (built-in property run 6030). A firm force looking up
  // still ends the plane.
  const double forces[] = {0.2, 0.6};
  for (const double force : forces) {
    Explorer e;
    ASSERT_EQ(e.Configure(Config()), Status::kOk);
    World w;
    StartFollowing(e, w, 300);
    w.object = false;
    w.phantom = force;
    w.phantom_direction = -Vec3::UnitZ();  // the tip pushed down: the normal looks up
    bool no_object = false;
    for (int i = 0; i < 100 && !no_object; ++i) {  // 0.35 s, short of the faint-contact rule
      const ExplorerOutputs o = e.Update(w.Sense());
      no_object = o.transitioned && o.reason == Reason::kNoObject;
      w.Apply(o);
    }
    EXPECT_EQ(no_object, force > Config().weak_contact_n) << force << " N";
  }
}

TEST(Explorer, APlaneThatGoesOnTooLongIsGivenUp) {
  Explorer e;
  ExplorerConfig c = Config();
  c.max_plane_s = 5.0;  // the approach's guarded move takes 3 s, a full circle 8 s more
  ASSERT_EQ(e.Configure(c), Status::kOk);
  World w;
  w.commanded = Vec3(0.36, 0.0, 0.30);
  e.Start(w.commanded);
  int cycles = 0, on_plane = 0;
  bool following = false;
  ExplorerOutputs o;
  for (; cycles < 10000 && !(o.transitioned && o.reason == Reason::kPlaneGivenUp); ++cycles) {
    following = following || e.state() == State::kFollow;
    on_plane += e.state() == State::kGuardedMove || e.state() == State::kPress ||
                        e.state() == State::kFollow
                    ? 1
                    : 0;
    o = e.Update(w.Sense());
    w.Apply(o);
  }
  ASSERT_LT(cycles, 10000);
  EXPECT_TRUE(following);
  EXPECT_EQ(e.planes_given_up(), 1u);
  EXPECT_TRUE(e.state() == State::kTransit);  // to the next plane
  // Given up when the time on the plane (the transit and re-zero before it do not count)
  // passed the limit, to the cycle.
  EXPECT_NEAR(on_plane * 0.0035, c.max_plane_s, 0.0035 + 1e-9);
  c.max_plane_s = 0.0;
  EXPECT_EQ(c.Validate(), Status::kInvalidArgument);
}

TEST(Explorer, OffTipContactBacksOffAndGivesUpThePlane) {
  Explorer e;
  ASSERT_EQ(e.Configure(Config()), Status::kOk);
  World w;
  StartFollowing(e, w, 100);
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
  // Out of reach from here, not empty, and not a plane given up: the run goes on above it.
  EXPECT_EQ(e.planes_given_up(), 0u);
  EXPECT_EQ(e.unreachable(), 1u);
}

TEST(Explorer, OnceTheShaftHasMetTheObjectAMoveIntoTheUnknownMayMeetTipAndShaftTogether) {
  // What the controller plans its stops with (ForceGuard::kTipAndShaft): never before a shaft
  // contact, then in the states that move on into untouched space, until the next start.
  Explorer e;
  ASSERT_EQ(e.Configure(Config()), Status::kOk);
  World w;
  w.commanded = Vec3(0.36, 0.0, 0.30);
  e.Start(w.commanded);
  bool unknown_before = false;
  for (int i = 0; i < 200000 && e.state() != State::kFollow; ++i) {
    w.Apply(e.Update(w.Sense()));
    unknown_before = unknown_before || MovesIntoUnknown(e.state());
    EXPECT_FALSE(e.TipAndShaftMayMeet());
  }
  EXPECT_TRUE(unknown_before);  // the guarded move came and went
  w.off_tip = true;
  ASSERT_GE(RunUntil(e, w, Reason::kShaftContact, 100), 0);
  w.off_tip = false;
  EXPECT_FALSE(e.TipAndShaftMayMeet());  // backing off from it: nothing new ahead
  int unknown_after = 0;
  for (int i = 0; i < 200000 && e.state() != State::kPress; ++i) {
    w.Apply(e.Update(w.Sense()));
    EXPECT_EQ(e.TipAndShaftMayMeet(), MovesIntoUnknown(e.state()));
    unknown_after += e.TipAndShaftMayMeet() ? 1 : 0;
  }
  EXPECT_GT(unknown_after, 0);  // the next plane's approach
  e.Start(w.commanded);
  w.Apply(e.Update(w.Sense()));
  EXPECT_FALSE(e.TipAndShaftMayMeet());
}

TEST(Explorer, ABackOffTheGuardHoldsEscapes) {
  // Wedged (a shaft on a rim, the tip on a side): the guard lets the back-off go nowhere. It
  // leaves along the path it came by after 5 s, and stops trapped when that is held too.
  Explorer e;
  ASSERT_EQ(e.Configure(Config()), Status::kOk);
  World w;
  StartFollowing(e, w, 100);
  w.off_tip = true;
  w.frozen = true;
  for (int i = 0; i < 5 && e.state() != State::kBackOff; ++i) w.Apply(e.Update(w.Sense()));
  ASSERT_TRUE(e.state() == State::kBackOff);
  int cycles = 0;
  while (e.state() == State::kBackOff && cycles < 5000) {
    w.Apply(e.Update(w.Sense()));
    ++cycles;
  }
  EXPECT_TRUE(e.state() == State::kEscape) << StateName(e.state());
  EXPECT_NEAR(cycles * 0.0035, 5.0, 0.01);
  ASSERT_GE(RunUntil(e, w, Reason::kTrapped, 20000), 0);
  EXPECT_TRUE(e.trapped());
}

TEST(Explorer, ABackOffNeverGoesIntoTheTable) {
  Explorer e;
  const ExplorerConfig c = Config();
  ASSERT_EQ(e.Configure(c), Status::kOk);
  World w;
  StartFollowing(e, w, 100);  // following the first plane, 12 mm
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

// A press whose reading points on along the press (a bias jump read a top press as a
// pull: the fault matrix's 15 N case) backs off the way the tip came, not along it.
TEST(Explorer, APressReadingAPullBacksOffTheWayItCame) {
  Explorer e;
  ExplorerConfig c = Config();
  ASSERT_EQ(e.Configure(c), Status::kOk);
  World w;
  w.height = 0.03;
  w.commanded = Vec3(0.36, 0.0, 0.30);
  e.Start(w.commanded);
  ASSERT_GE(RunUntil(e, w, Reason::kTopFound), 0);
  ASSERT_GE(RunUntil(e, w, Reason::kRezeroed), 0);  // the first top touch moves down
  ASSERT_TRUE(e.state() == State::kTopMove);
  const double z = w.commanded.z();
  for (int i = 0; i < 10 && e.state() != State::kBackOff; ++i) {
    ExplorerInputs in = w.Sense();
    in.in_contact = true;
    in.force = -2.0 * Vec3::UnitZ();  // "pulled down"
    in.contact_status = Status::kOffTip;
    w.Apply(e.Update(in));
  }
  ASSERT_TRUE(e.state() == State::kBackOff);
  for (int i = 0; i < 100 && e.state() == State::kBackOff; ++i) w.Apply(e.Update(w.Sense()));
  EXPECT_FALSE(e.state() == State::kBackOff);
  EXPECT_GT(w.commanded.z(), z + 0.005);  // up, where it came from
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

// Transits into space the planes have not swept run at the near-transit speed; those at
// safe_z or out at the search radius do not.
TEST(Explorer, TransitsNearTheObjectAreSpeedCapped) {
  Explorer e;
  const ExplorerConfig c = Config();
  ASSERT_EQ(e.Configure(c), Status::kOk);
  World w;
  w.commanded = Vec3(0.36, 0.0, 0.30);
  e.Start(w.commanded);
  int capped = 0, free = 0;
  for (int i = 0; i < 400000 && !e.done(); ++i) {
    const ExplorerOutputs o = e.Update(w.Sense());
    w.Apply(o);
    // (A cycle that enters a transit still carries the state before's output.)
    if (e.state() != State::kTransit || o.transitioned || o.mode != MotionMode::kPosition) continue;
    const bool near = o.target.z() < c.safe_z - 1e-3 &&
                      std::hypot(o.target.x() - 0.45, o.target.y()) < c.search_radius - 1e-3;
    if (near) {
      EXPECT_EQ(o.speed_cap, c.near_transit_speed)
          << "target " << o.target.transpose() << " from " << w.commanded.transpose();
    }
    (o.speed_cap > 0.0 ? capped : free) += 1;
  }
  EXPECT_TRUE(e.done());
  EXPECT_GT(capped, 0);
  EXPECT_GT(free, 0);  // the approach and the last rise to safe_z
}

// An object wider above than below (a lip): the rise to the next plane hits its underside.
// The plane is planned again, rising at the search radius; its last leg in then meets the
// lip's side, and the search starts from there. The plane is found, not marked empty.
TEST(Explorer, AnOverhangMetOnTheWayToAPlaneIsSearchedFromOutside) {
  Explorer e;
  ASSERT_EQ(e.Configure(Config()), Status::kOk);
  World w;
  w.lip_z = 0.040;
  w.lip_radius = 0.060;
  w.ramp = true;
  w.commanded = Vec3(0.36, 0.0, 0.30);
  e.Start(w.commanded);
  ASSERT_GE(RunUntil(e, w, Reason::kPlaneClosed), 0);  // the first plane, 12 mm
  ASSERT_GE(RunUntil(e, w, Reason::kUnexpectedContact), 0);
  EXPECT_LT(w.commanded.z(), w.lip_z);  // under the lip, rising
  ASSERT_GE(RunUntil(e, w, Reason::kBackedOff), 0);
  EXPECT_TRUE(e.state() == State::kTransit);  // planned again
  ASSERT_GE(RunUntil(e, w, Reason::kUnexpectedContact), 0);
  EXPECT_NEAR(w.commanded.z(), 0.062, 1e-6);  // at the plane, moving in
  ASSERT_GE(RunUntil(e, w, Reason::kBackedOff), 0);
  EXPECT_TRUE(e.state() == State::kRezero);  // then searches from there
  ASSERT_GE(RunUntil(e, w, Reason::kPlaneClosed), 0);
  w.Apply(e.Update(w.Sense()));  // the plane closes on the transit's first cycle
  ASSERT_GE(e.planner().count(), 2u);
  EXPECT_NEAR(e.planner().plane(1).z, 0.062, 1e-6);
  EXPECT_NEAR(e.planner().plane(1).radius, 0.060, 0.002);
  EXPECT_EQ(e.planes_given_up(), 0u);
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

TEST(Explorer, ATopProbeDownToTheTableEndsAboveIt) {
  // A probe into a ring's hole meets the table, not the object: the guard slows it in
  // proportion to the height left, so a move that waited for the floor itself would never end.
  Explorer e;
  ASSERT_EQ(e.Configure(Config()), Status::kOk);
  World w;
  w.height = 0.015;  // one plane, a top below the tip's radius over the floor
  w.floor_guard = true;
  w.commanded = Vec3(0.36, 0.0, 0.30);
  e.Start(w.commanded);
  ASSERT_GE(RunUntil(e, w, Reason::kTopFound), 0);
  w.object = false;  // where the top probe goes down: a hole to the table
  ASSERT_GE(RunUntil(e, w, Reason::kTopMissed, 20000), 0);  // 70 s of arm cycles
  ASSERT_GE(RunUntil(e, w, Reason::kFinished), 0);
  EXPECT_GE(w.lowest, 0.011);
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
  ASSERT_TRUE(e.state() == State::kClosePlane);
  w.velocity = Vec3(0.0, 0.035, 0.0);  // still moving as the plane closes
  ExplorerOutputs o = e.Update(w.Sense());
  EXPECT_TRUE(o.mode == MotionMode::kHold);
  // The next plane planned: a transit the events show.
  EXPECT_TRUE(o.transitioned && o.state == State::kTransit && o.reason == Reason::kNextPlane);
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
  bool entered = false;  // the dwell shows in the events
  for (int i = 0; i < 200000 && !recorded; ++i) {
    const ExplorerOutputs o = e.Update(w.Sense());
    w.Apply(o);
    if (o.transitioned && o.state == State::kDwell) {
      entered = true;
      EXPECT_TRUE(o.reason == Reason::kForceReached);
    }
    if (e.state() == State::kDwell && o.mode == MotionMode::kHold) ++holds;
    // The last plane's held contacts go out as the top probe begins; then the top touch.
    if (o.record && o.contact.plane == Explorer::kTopPlane) {
      recorded = true;
      EXPECT_NEAR(o.contact.point.z(), 0.03, 1e-4);  // on the undeformed top
      EXPECT_LT(std::fabs(o.contact.point.x() - (w.commanded.x())), 0.05e-3);
      EXPECT_NEAR(o.contact.normal.z(), 1.0, 1e-9);
    }
  }
  EXPECT_TRUE(recorded);
  EXPECT_TRUE(entered);
  EXPECT_EQ(holds, 19);  // the 20th cycle records and leaves the dwell
}

TEST(Explorer, ARunStoppedDuringATopTouchStartsAfresh) {
  // The top touch is a state of its own (top_move, top_press, dwell), and what the re-zero
  // leads to is set on each arrival: a new run's first re-zero searches its first plane.
  Explorer e;
  ASSERT_EQ(e.Configure(Config()), Status::kOk);
  World w;
  w.height = 0.03;
  w.commanded = Vec3(0.36, 0.0, 0.30);
  e.Start(w.commanded);
  ASSERT_GE(RunUntil(e, w, Reason::kTopFound), 0);
  ASSERT_GE(RunUntil(e, w, Reason::kRezeroed), 0);
  ASSERT_TRUE(e.state() == State::kTopMove);
  EXPECT_EQ(std::strcmp(StateName(e.state()), "top_move"), 0);
  e.Stop();
  World fresh;
  fresh.height = 0.03;
  fresh.commanded = Vec3(0.36, 0.0, 0.30);
  e.Start(fresh.commanded);
  ASSERT_GE(RunUntil(e, fresh, Reason::kRezeroed), 0);
  EXPECT_TRUE(e.state() == State::kGuardedMove) << StateName(e.state());
  EXPECT_TRUE(e.phase() == Phase::kSides);
  // Across towards the plane's centre, not down as a top touch goes.
  const ExplorerOutputs o = e.Update(fresh.Sense());
  EXPECT_TRUE(o.mode == MotionMode::kVelocity);
  EXPECT_NEAR(o.target.z(), 0.0, 1e-12);
  EXPECT_GT(o.target.head<2>().norm(), 0.01);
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
