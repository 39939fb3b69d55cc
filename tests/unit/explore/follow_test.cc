// The follow (firmware/core/explore/follow.h): round a cylinder with the force regulated and
// a point every record spacing, the plane closed once the normal has turned a full circle;
// lost, faint, a reading jump, a face that looks up.
#include "firmware/core/explore/follow.h"

#include <cmath>

#include "tests/support/test.h"

namespace tactus::explore {
namespace {

constexpr double kDt = 0.0035;  // s, the explorer's cycle
constexpr double kPi = 3.14159265358979323846;

FollowConfig Config() {
  FollowConfig c;
  c.gains = {1.5, 0.004, 0.02, 4000.0};
  return c;
}

// A vertical cylinder about the z axis, of radius `radius` and stiffness `k`, and a tip of
// radius `tip_radius`: the force is k times the overlap, along the radius.
struct Cylinder {
  double radius = 0.030;
  double tip_radius = 0.010;
  double k = 2000.0;
  double bias_n = 0.0;  // a step added to the reading
  ExplorerInputs Sense(const Vec3& tip, const Vec3& velocity) const {
    ExplorerInputs in;
    in.dt = kDt;
    in.tip = tip;
    in.commanded = tip;
    in.commanded_velocity = velocity;
    const Vec3 out = Horizontal(tip).normalized();
    const double depth = radius + tip_radius - Horizontal(tip).norm();
    in.in_contact = depth > 0.0;
    in.contact_status = in.in_contact ? Status::kOk : Status::kForceTooSmall;
    in.normal_force = in.in_contact ? k * depth + bias_n : 0.0;
    in.force = in.normal_force * out;
    in.tip_normal = -out;
    in.contact_point = tip - tip_radius * out;
    return in;
  }
};

// The tip pressed on at 1.5 N at azimuth 0, at z = 0.05.
Vec3 Pressed(const Cylinder& c) { return {c.radius + c.tip_radius - 1.5 / c.k, 0.0, 0.05}; }

// The tip moved by the follow's velocity round `cyl`, from Pressed(): its unwrapped azimuth
// and its path are kept.
struct Drive {
  explicit Drive(const Cylinder& c) : cyl(c), tip(Pressed(c)) {}
  const Cylinder& cyl;
  Vec3 tip;
  Vec3 v = Vec3::Zero();
  double turned = 0.0;  // rad, the tip's azimuth, unwrapped
  double travel = 0.0;  // m, the tip's path
  ExplorerInputs in;    // what the last Step sensed

  void Begin(Follow& f) {
    f.BeginPlane(tip);
    f.Resume(tip, cyl.Sense(tip, v).tip_normal, 0);
  }
  Follow::Progress Step(Follow& f) {
    in = cyl.Sense(tip, v);
    const Follow::Progress progress = f.Update(in, cyl.k, 0.05);
    v = f.velocity();
    const Vec3 next = tip + v * kDt;
    turned += std::atan2(tip.x() * next.y() - tip.y() * next.x(), Horizontal(tip).dot(next));
    travel += Horizontal(next - tip).norm();
    tip = next;
    return progress;
  }
};

TEST(Follow, RefusesABadConfiguration) {
  Follow f;
  FollowConfig c = Config();
  c.tangent_speed = 0.0;
  EXPECT_EQ(f.Configure(c), Status::kInvalidArgument);
  c = Config();
  c.record_settle_cycles = -1;
  EXPECT_EQ(f.Configure(c), Status::kInvalidArgument);
  c = Config();
  c.jump_floor_n = std::nan("");
  EXPECT_EQ(f.Configure(c), Status::kNotFinite);
  EXPECT_EQ(f.Configure(Config()), Status::kOk);
}

TEST(Follow, GoesRoundACylinderAndClosesThePlane) {
  Follow f;
  ASSERT_EQ(f.Configure(Config()), Status::kOk);
  const Cylinder cyl;
  Drive d(cyl);
  d.Begin(f);
  int records = 0;
  double worst_error = 0.0;
  Follow::Progress progress = Follow::Progress::kFollowing;
  for (int i = 0; i < 100000 && progress == Follow::Progress::kFollowing; ++i) {
    progress = d.Step(f);
    if (i > 300) worst_error = std::fmax(worst_error, std::abs(d.in.normal_force - 1.5));
    records += f.record() ? 1 : 0;
  }
  const double travel = d.travel;
  EXPECT_TRUE(progress == Follow::Progress::kRound);
  EXPECT_NEAR(d.turned, 2.0 * kPi, 0.15);  // round once, back near the first point
  EXPECT_LT(worst_error, 0.3);             // regulated at the setpoint
  EXPECT_NEAR(d.tip.z(), 0.05, 1e-6);      // the plane's height held
  // A point at the first cycle past each 2 mm of the tip's path (the first at once): at most
  // one cycle's travel (0.12 mm at 35 mm/s) past the spacing.
  EXPECT_GT(travel, 0.9 * 2.0 * kPi * (cyl.radius + cyl.tip_radius));
  EXPECT_LE(records, static_cast<int>(travel / 0.002) + 1);
  EXPECT_GE(records, static_cast<int>(travel / (0.002 + 0.035 * kDt)));
}

TEST(Follow, IsLostAfterTwoCyclesWithoutContact) {
  Follow f;
  ASSERT_EQ(f.Configure(Config()), Status::kOk);
  const Cylinder cyl;
  const Vec3 free(0.1, 0.0, 0.05);
  f.BeginPlane(free);
  f.Resume(free, -Vec3::UnitX(), 0);
  EXPECT_TRUE(f.Update(cyl.Sense(free, Vec3::Zero()), cyl.k, 0.05) == Follow::Progress::kFollowing);
  EXPECT_EQ(f.velocity().norm(), 0.0);  // stands while it waits
  EXPECT_TRUE(f.Update(cyl.Sense(free, Vec3::Zero()), cyl.k, 0.05) == Follow::Progress::kLost);
}

TEST(Follow, AFaintForceForLongIsAContactLost) {
  // The detector reads a contact, the force stays at 0.1 N: a drift, not the surface.
  Follow f;
  ASSERT_EQ(f.Configure(Config()), Status::kOk);
  Cylinder cyl;
  const Vec3 tip(cyl.radius + cyl.tip_radius - 0.1 / cyl.k, 0.0, 0.05);
  f.BeginPlane(tip);
  f.Resume(tip, -Vec3::UnitX(), 0);
  int cycles = 0;
  Follow::Progress progress = Follow::Progress::kFollowing;
  while (progress == Follow::Progress::kFollowing && cycles < 10000) {
    progress = f.Update(cyl.Sense(tip, Vec3::Zero()), cyl.k, 0.05);  // the tip held there
    ++cycles;
  }
  EXPECT_TRUE(progress == Follow::Progress::kFaint);
  EXPECT_NEAR(cycles * kDt, 2.0, 2 * kDt);
}

TEST(Follow, AReadingThatStepsFasterThanTheContactCanIsAJump) {
  Follow f;
  ASSERT_EQ(f.Configure(Config()), Status::kOk);
  const Cylinder cyl;
  const Vec3 tip = Pressed(cyl);
  f.BeginPlane(tip);
  f.Resume(tip, -Vec3::UnitX(), 0);
  ExplorerInputs in = cyl.Sense(tip, Vec3(0.0, 0.035, 0.0));
  in.force_step_n = 0.6;  // above the 0.5 N floor, within the settling time: not judged
  in.force_step_s = 0.001;
  EXPECT_TRUE(f.Update(in, cyl.k, 0.05) == Follow::Progress::kFollowing);
  for (int i = 0; i < 40; ++i) {
    in.force_step_n = 0.0;
    static_cast<void>(f.Update(in, cyl.k, 0.05));
  }
  // Threshold 0.5 + 2 * 2000 * 0.035 * 0.001 = 0.64 N.
  in.force_step_n = 0.6;
  EXPECT_TRUE(f.Update(in, cyl.k, 0.05) == Follow::Progress::kFollowing);
  EXPECT_NEAR(f.largest_step_fraction(), 0.6 / 0.64, 1e-9);
  in.force_step_n = 0.7;
  EXPECT_TRUE(f.Update(in, cyl.k, 0.05) == Follow::Progress::kReadingJumped);
}

TEST(Follow, SlidingOntoAFaceThatLooksUpEndsIt) {
  Follow f;
  ASSERT_EQ(f.Configure(Config()), Status::kOk);
  const Cylinder cyl;
  const Vec3 tip = Pressed(cyl);
  f.BeginPlane(tip);
  f.Resume(tip, -Vec3::UnitX(), 3);  // the press saw 3 such cycles: they count on
  ExplorerInputs in = cyl.Sense(tip, Vec3::Zero());
  in.tip_normal = Vec3(-0.1, 0.0, -0.995).normalized();
  int cycles = 0;
  Follow::Progress progress = Follow::Progress::kFollowing;
  while (progress == Follow::Progress::kFollowing && cycles < 100) {
    progress = f.Update(in, cyl.k, 0.05);
    ++cycles;
  }
  EXPECT_TRUE(progress == Follow::Progress::kTopFace);
  EXPECT_EQ(cycles, Follow::kTopFaceCycles - 3);
}

TEST(Follow, ResumingKeepsThePlanesTurn) {
  // Half round, a loss, and on: the plane still closes after one full turn, not one and a
  // half.
  Follow f;
  ASSERT_EQ(f.Configure(Config()), Status::kOk);
  const Cylinder cyl;
  Drive d(cyl);
  d.Begin(f);
  Follow::Progress progress = Follow::Progress::kFollowing;
  bool resumed = false;
  for (int i = 0; i < 100000 && progress == Follow::Progress::kFollowing; ++i) {
    if (!resumed && d.turned > kPi) {
      f.Resume(d.tip, cyl.Sense(d.tip, d.v).tip_normal, 0);
      resumed = true;
    }
    progress = d.Step(f);
  }
  EXPECT_TRUE(resumed);
  EXPECT_TRUE(progress == Follow::Progress::kRound);
  EXPECT_NEAR(d.turned, 2.0 * kPi, 0.15);
}

}  // namespace
}  // namespace tactus::explore
