// The plane sweep as a mission (firmware/core/explore/sweep_mission.h), against a fake of the
// skills: which skill each event begins, with which event, and where the sweep's own
// bookkeeping (planes out of reach, the phase, the losses) goes with it. The explorer's
// scripted-world tests run the same mission over the real skills.
#include "firmware/core/explore/sweep_mission.h"

#include <cmath>
#include <string_view>

#include "tests/support/test.h"

namespace tactus::explore {
namespace {

// What the mission asked for last, and a record of the plans and flushes.
class FakeSkills {
 public:
  State state() const { return state_; }
  const Vec3& commanded() const { return commanded_; }
  const Wrist& wrist() const { return wrist_; }
  Transit& transit() { return transit_; }
  void Go(Event event, State to, ExplorerOutputs& /*out*/) { Took("go", event, to); }
  void BeginTransit(State to, Event event, ExplorerOutputs& /*out*/) { Took("transit", event, to); }
  void BeginRezero(State s, Event event, ExplorerOutputs& /*out*/) { Took("rezero", event, s); }
  void BeginGuarded(State s, const Vec3& direction, double travel, const Vec3& /*from*/,
                    Event event, ExplorerOutputs& /*out*/) {
    Took("guarded", event, s);
    direction_ = direction;
    travel_ = travel;
  }
  void BeginBackOff(const Vec3& direction, double /*force_n*/, Event cause,
                    PlaneSweep::BackedOffFrom from, ExplorerOutputs& /*out*/) {
    Took("back_off", cause, State::kBackOff);
    direction_ = direction;
    from_ = from;
  }
  void Planned() { ++plans_; }
  void Flush() { ++flushes_; }

  void Took(const char* what, Event event, State to) {
    what_ = what;
    event_ = event;
    state_ = to;  // the transition as the explorer would fire it
    ++calls_;
  }

  State state_ = State::kIdle;
  Vec3 commanded_ = Vec3(0.36, 0.0, 0.30);
  Wrist wrist_;
  Transit transit_;
  const char* what_ = "";
  Event event_ = Event::kStop;
  Vec3 direction_ = Vec3::Zero();
  double travel_ = 0.0;
  PlaneSweep::BackedOffFrom from_ = PlaneSweep::BackedOffFrom::kPlane;
  int plans_ = 0;
  int flushes_ = 0;
  int calls_ = 0;
};

bool Is(const FakeSkills& f, const char* what, Event event, State to) {
  return std::string_view(f.what_) == what && f.event_ == event && f.state_ == to;
}

ExplorerConfig Config() {
  ExplorerConfig c;
  c.planes.first_z = 0.012;
  return c;
}

// A mission configured with `config` and started, on a fake of the skills.
struct Started {
  explicit Started(const ExplorerConfig& config) : configured(m.Configure(config) == Status::kOk) {
    if (configured) m.Start(f.commanded_, f, out);
  }
  SweepMission m;
  FakeSkills f;
  ExplorerOutputs out;
  bool configured;
};

TEST(SweepMission, StartsWithTheFirstApproachDownToTheFirstPlane) {
  Started run(Config());
  ASSERT_TRUE(run.configured);
  SweepMission& m = run.m;
  FakeSkills& f = run.f;
  ExplorerOutputs& out = run.out;
  EXPECT_TRUE(Is(f, "transit", Event::kStart, State::kTransit));
  ASSERT_GT(f.transit_.count(), 0);
  EXPECT_NEAR(f.transit_.Last().z(), 0.012, 1e-12);
  EXPECT_TRUE(m.phase() == Phase::kSides);
  // Arrived: the plane's re-zero, then the search towards the plane's centre.
  m.Arrived(f, out);
  EXPECT_TRUE(Is(f, "rezero", Event::kArrived, State::kRezero));
  const Vec3 tip = f.transit_.Last();
  m.Rezeroed(tip, f, out);
  EXPECT_TRUE(Is(f, "guarded", Event::kRezeroed, State::kGuardedMove));
  EXPECT_NEAR(f.direction_.z(), 0.0, 1e-12);
  EXPECT_GT(f.direction_.dot(Vec3(0.45, 0.0, 0.0) - tip), 0.0);  // towards the centre
}

// The current plane followed round a 30 mm circle and closed (the cycle after the follow
// went round): the next plane planned.
void CloseACircle(SweepMission& m, FakeSkills& f, ExplorerOutputs& out) {
  PlanePlanner& planner = m.sweep().planner();
  const double z = planner.current_z();
  for (int i = 0; i < 60; ++i) {
    const double a = 2.0 * 3.14159265358979323846 * i / 60.0;
    const Vec3 radial(std::cos(a), std::sin(a), 0.0);
    planner.AddContact(Vec3(0.45, 0.0, z) + 0.030 * radial, Vec3(0.45, 0.0, z) + 0.040 * radial);
  }
  f.state_ = State::kClosePlane;
  m.Close(0, f, out);
}

TEST(SweepMission, AClosedPlaneLeadsToTheNextAndAnEmptyOneToTheTop) {
  Started run(Config());
  ASSERT_TRUE(run.configured);
  SweepMission& m = run.m;
  FakeSkills& f = run.f;
  ExplorerOutputs& out = run.out;
  CloseACircle(m, f, out);
  EXPECT_EQ(m.sweep().planner().count(), 1);
  EXPECT_TRUE(Is(f, "transit", Event::kPlanned, State::kTransit));
  EXPECT_EQ(f.plans_, 1);                   // a plan: the failed escapes start again
  EXPECT_GT(f.transit_.Last().z(), 0.012);  // up to the next plane
  m.Arrived(f, out);
  // A re-acquire's travel used up: a search towards the centre, the plane kept.
  f.state_ = State::kReacquire;
  m.MaxTravel(Vec3(0.40, 0.0, 0.05), f, out);
  EXPECT_TRUE(Is(f, "guarded", Event::kMaxTravel, State::kSearch));
  // Searches that cross their planes with no contact at all: the planner closes in on the
  // object's top between the closed plane and the empty ones, then the top probe is next.
  int empty = 0;
  for (; empty < 10; ++empty) {
    f.state_ = State::kGuardedMove;
    m.MaxTravel(Vec3(0.40, 0.0, 0.05), f, out);
    if (f.state_ != State::kTransit) break;
    EXPECT_TRUE(f.event_ == Event::kPlaneEmpty);
    m.Arrived(f, out);
  }
  EXPECT_LT(empty, 10);
  EXPECT_TRUE(Is(f, "transit", Event::kPlaneEmpty, State::kTopTransit));
  EXPECT_TRUE(m.phase() == Phase::kTop);
  // Over the top point: its re-zero, then straight down.
  m.Arrived(f, out);
  EXPECT_TRUE(Is(f, "rezero", Event::kArrived, State::kTopRezero));
  m.Rezeroed(f.transit_.Last(), f, out);
  EXPECT_TRUE(Is(f, "guarded", Event::kRezeroed, State::kTopMove));
  EXPECT_NEAR((f.direction_ + Vec3::UnitZ()).norm(), 0.0, 1e-12);
  // In the top phase a back-off's end goes on to the next top point (or the way up).
  f.state_ = State::kBackOff;
  m.BackedOff(PlaneSweep::BackedOffFrom::kPlane, Event::kShaftContact, f, out);
  EXPECT_TRUE(f.state_ == State::kTopTransit || f.state_ == State::kRetract);
  EXPECT_TRUE(f.event_ == Event::kBackedOff);
  EXPECT_EQ(m.sweep().unreachable(), 0);  // not a plane left out of reach
}

TEST(SweepMission, AnEmptyFirstPlaneIsNoObject) {
  Started run(Config());
  ASSERT_TRUE(run.configured);
  SweepMission& m = run.m;
  FakeSkills& f = run.f;
  ExplorerOutputs& out = run.out;
  m.Arrived(f, out);
  f.state_ = State::kGuardedMove;
  m.MaxTravel(f.transit_.Last(), f, out);
  EXPECT_TRUE(Is(f, "transit", Event::kPlaneEmpty, State::kRetract));
}

TEST(SweepMission, APressOnAFaceLookingUpAtTheFirstPlaneTriesHigher) {
  // A cup's flared base: the first plane's press meets a face looking up. The sides may be
  // higher: the next plane up, twice; the third such face is no object (the top is below).
  Started run(Config());
  ASSERT_TRUE(run.configured);
  SweepMission& m = run.m;
  FakeSkills& f = run.f;
  ExplorerOutputs& out = run.out;
  m.Arrived(f, out);
  double last_z = f.transit_.Last().z();
  for (int k = 0; k < PlanePlanner::kFacesBelowFirst; ++k) {
    f.state_ = State::kPress;
    m.TopFace(f, out);
    ASSERT_TRUE(Is(f, "transit", Event::kTopFace, State::kTransit)) << k;
    EXPECT_GT(f.transit_.Last().z(), last_z + 0.01) << k;
    last_z = f.transit_.Last().z();
    m.Arrived(f, out);
  }
  f.state_ = State::kPress;
  m.TopFace(f, out);
  EXPECT_TRUE(Is(f, "transit", Event::kTopFace, State::kRetract));
  // A follow that rides onto such a face leaves the plane empty at once: no object.
  Started again(Config());
  ASSERT_TRUE(again.configured);
  again.m.Arrived(again.f, again.out);
  again.f.state_ = State::kFollow;
  again.m.TopFace(again.f, again.out);
  EXPECT_TRUE(Is(again.f, "transit", Event::kTopFace, State::kRetract));
}

TEST(SweepMission, AShaftContactsPlaneIsLeftOutOfReach) {
  Started run(Config());
  ASSERT_TRUE(run.configured);
  SweepMission& m = run.m;
  FakeSkills& f = run.f;
  ExplorerOutputs& out = run.out;
  CloseACircle(m, f, out);
  f.state_ = State::kBackOff;
  m.BackedOff(PlaneSweep::BackedOffFrom::kPlane, Event::kShaftContact, f, out);
  EXPECT_EQ(m.sweep().unreachable(), 1);
  EXPECT_EQ(m.sweep().given_up(), 0);  // not counted as given up
  EXPECT_TRUE(Is(f, "transit", Event::kBackedOff, State::kTransit));
  // The same back-off from a lost surface gives the plane up instead.
  f.state_ = State::kBackOff;
  m.BackedOff(PlaneSweep::BackedOffFrom::kPlane, Event::kContactLost, f, out);
  EXPECT_EQ(m.sweep().unreachable(), 1);
  EXPECT_EQ(m.sweep().given_up(), 1);
  // One that backed off on the way's last leg searches from there.
  f.state_ = State::kBackOff;
  m.BackedOff(PlaneSweep::BackedOffFrom::kSearchHere, Event::kUnexpectedContact, f, out);
  EXPECT_TRUE(Is(f, "rezero", Event::kBackedOff, State::kRezero));
}

TEST(SweepMission, AHitOnTheWayToAPlaneSaysWhereFrom) {
  Started run(Config());
  ASSERT_TRUE(run.configured);
  SweepMission& m = run.m;
  FakeSkills& f = run.f;
  Transit& t = f.transit_;
  t.Begin(true);
  PlaneSweep::BackedOffFrom from = PlaneSweep::BackedOffFrom::kPlane;
  // On the first leg: the way.
  ASSERT_TRUE(m.HitFrom(f.commanded_, t, State::kTransit, Vec3::Zero(), from));
  EXPECT_EQ(from, PlaneSweep::BackedOffFrom::kWay);
  // On the last leg, at the plane's z: the plane is nearer than the planes below said.
  while (!t.last_leg()) t.Update(t.Target(), Vec3::Zero(), true, false, 0.0);
  ASSERT_TRUE(m.HitFrom(t.Target(), t, State::kTransit, Vec3::Zero(), from));
  EXPECT_EQ(from, PlaneSweep::BackedOffFrom::kSearchHere);
  // A top transit's hit says nothing about a plane.
  EXPECT_FALSE(m.HitFrom(t.Target(), t, State::kTopTransit, Vec3::Zero(), from));
}

TEST(SweepMission, LossesPastTheLimitGiveThePlaneUp) {
  ExplorerConfig c = Config();
  c.max_losses_per_plane = 2;
  Started run(c);
  ASSERT_TRUE(run.configured);
  SweepMission& m = run.m;
  FakeSkills& f = run.f;
  ExplorerOutputs& out = run.out;
  CloseACircle(m, f, out);
  const Vec3 normal(-1.0, 0.0, 0.0);
  f.state_ = State::kFollow;
  m.Lost(Vec3(0.40, 0.0, 0.012), normal, f, out);
  EXPECT_TRUE(Is(f, "guarded", Event::kContactLost, State::kReacquire));
  EXPECT_NEAR((f.direction_ + normal).norm(), 0.0, 1e-12);  // back along the normal
  f.state_ = State::kFollow;
  m.Leave(normal, 0.1, Event::kFaint, f, out);
  EXPECT_TRUE(Is(f, "back_off", Event::kFaint, State::kBackOff));
  EXPECT_EQ(f.from_, PlaneSweep::BackedOffFrom::kSearchHere);
  f.state_ = State::kFollow;
  m.Lost(Vec3(0.40, 0.0, 0.012), normal, f, out);  // the third
  EXPECT_TRUE(Is(f, "transit", Event::kPlaneGivenUp, State::kTransit));
  EXPECT_EQ(m.sweep().given_up(), 1);
}

TEST(SweepMission, TooManyPlanesGivenUpEndTheSidesAndTheRun) {
  Started run(Config());
  ASSERT_TRUE(run.configured);
  SweepMission& m = run.m;
  FakeSkills& f = run.f;
  ExplorerOutputs& out = run.out;
  for (int i = 0; i <= PlaneSweep::kMaxGivenUp && m.phase() == Phase::kSides; ++i) {
    f.state_ = State::kSearch;
    m.GiveUp(Event::kMaxTravel, f, out);
  }
  // No plane closed to probe the top above: the way up, then done.
  EXPECT_TRUE(m.phase() == Phase::kTop);
  EXPECT_TRUE(Is(f, "transit", Event::kMaxTravel, State::kRetract));
  m.Arrived(f, out);
  EXPECT_TRUE(Is(f, "go", Event::kArrived, State::kDone));
}

}  // namespace
// The run's way up met the object (a mushroom's cap over an empty first plane): after the
// back-off the way up goes out to the search radius round the centre guess first. A way up
// that meets nothing rises where the tool is, and so does one after a hit across (a top
// point's way in at the probe's height).
TEST(SweepMission, AWayUpThatMetTheObjectRisingGoesOutBeforeItRisesAgain) {
  const Vec3 kDown(0.1, 0.0, -0.8);  // N: what the tip met pushes it down
  ExplorerConfig c = Config();
  Started run(c);
  ASSERT_TRUE(run.configured);
  SweepMission& m = run.m;
  FakeSkills& f = run.f;
  ExplorerOutputs& out = run.out;
  m.Arrived(f, out);
  f.state_ = State::kGuardedMove;
  f.commanded_ = Vec3(c.centre_guess.x() - 0.03, c.centre_guess.y(), c.planes.first_z);
  m.MaxTravel(f.commanded_, f, out);
  ASSERT_TRUE(Is(f, "transit", Event::kPlaneEmpty, State::kRetract));
  // Straight up, the first time.
  ASSERT_EQ(f.transit_.count(), 1);
  EXPECT_NEAR((f.transit_.Last().head<2>() - f.commanded_.head<2>()).norm(), 0.0, 1e-15);
  // It met the cap 20 mm up and backed off 10 mm: out, then up.
  f.commanded_.z() += 0.020;
  f.transit_.Begin(false);
  PlaneSweep::BackedOffFrom from = PlaneSweep::BackedOffFrom::kPlane;
  EXPECT_FALSE(
      m.HitFrom(f.commanded_, f.transit_, State::kRetract, kDown, from));  // not the sides'
  f.commanded_.z() -= 0.010;
  m.BackedOff(PlaneSweep::BackedOffFrom::kPlane, Event::kUnexpectedContact, f, out);
  ASSERT_TRUE(Is(f, "transit", Event::kBackedOff, State::kRetract));
  ASSERT_GE(f.transit_.count(), 2);  // (and up to the top probe's height: none here)
  f.transit_.Begin(false);
  const Vec3 first = f.transit_.Target();
  EXPECT_NEAR((first.head<2>() - c.centre_guess).norm(), c.search_radius, 1e-12);
  EXPECT_NEAR(first.z(), f.commanded_.z(), 1e-15);
  EXPECT_NEAR(f.transit_.Last().z(), c.safe_z, 1e-15);
  EXPECT_NEAR((f.transit_.Last().head<2>() - first.head<2>()).norm(), 0.0, 1e-15);

  // A hit on the way out across (the leg horizontal): the way after it rises where it is.
  f.commanded_ = first - Vec3(0.01, 0.0, 0.0);
  ASSERT_TRUE(m.phase() == Phase::kTop);
  EXPECT_FALSE(m.HitFrom(f.commanded_, f.transit_, State::kRetract, kDown, from));
  m.BackedOff(PlaneSweep::BackedOffFrom::kPlane, Event::kUnexpectedContact, f, out);
  f.transit_.Begin(false);
  EXPECT_NEAR((f.transit_.Target().head<2>() - f.commanded_.head<2>()).norm(), 0.0, 1e-15);

  // Rising off what pushes the tip up (the top a touch has just pressed on): where it is.
  f.transit_.Clear();
  f.transit_.Add(Vec3(f.commanded_.x(), f.commanded_.y(), c.safe_z), true, Vec3::Zero());
  f.transit_.Begin(false);
  EXPECT_FALSE(m.HitFrom(f.commanded_, f.transit_, State::kRetract, -kDown, from));
  m.BackedOff(PlaneSweep::BackedOffFrom::kPlane, Event::kUnexpectedContact, f, out);
  f.transit_.Begin(false);
  EXPECT_NEAR((f.transit_.Target().head<2>() - f.commanded_.head<2>()).norm(), 0.0, 1e-15);

  // An escape after a rising hit goes out too.
  f.commanded_ = Vec3(c.centre_guess.x(), c.centre_guess.y() + 0.02, 0.04);
  f.transit_.Clear();
  f.transit_.Add(Vec3(f.commanded_.x(), f.commanded_.y(), c.safe_z), true, Vec3::Zero());
  f.transit_.Begin(false);
  EXPECT_FALSE(m.HitFrom(f.commanded_, f.transit_, State::kRetract, kDown, from));
  m.Escaped(f, out);
  ASSERT_TRUE(Is(f, "transit", Event::kEscaped, State::kRetract));
  f.transit_.Begin(false);
  EXPECT_NEAR((f.transit_.Target().head<2>() - c.centre_guess).norm(), c.search_radius, 1e-12);
  EXPECT_NEAR(f.transit_.Target().z(), 0.04, 1e-15);
}

}  // namespace tactus::explore
