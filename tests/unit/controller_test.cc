// The core's seam (firmware/core/controller.h), driven through ControllerInputs alone: no
// rig, an arm that goes exactly where it is told, an F/T reading set by the test. It checks
// the order of Step's stages within one step (intake, the command, the supervisor, the arm
// cycle) and what Step carries from one step to the next (the joints it commanded, the
// re-zero the explorer asked for, the watchdogs' clocks, a latched trip).
#include "firmware/core/controller.h"

#include <cmath>

#include "firmware/core/kinematics/forward.h"
#include "tests/support/test.h"

namespace tactus {
namespace {

constexpr std::uint64_t kStepNs = 1'000'000;  // one F/T sample: 1 kHz
constexpr int kStepsPerArmCycle = 4;          // arm_cycle_s 4 ms below

ControllerConfig Config() {
  ControllerConfig c;
  c.arm_cycle_s = 0.004;
  c.arm_latency_s = 0.008;
  c.explorer.centre_guess = Eigen::Vector2d(0.45, 0.0);
  c.explorer.planes.first_z = 0.05;
  c.explorer.safe_z = 0.10;
  c.rezero_samples = 20;
  return c;
}

// The arm: its joints are the last command; the F/T reading is `raw` every step.
struct Bench {
  explicit Bench(Controller& controller) : c(controller) {}
  Controller& c;
  JointVector q = JointVector::Zero();
  Wrench raw;
  std::uint64_t now = 0;
  int steps = 0;
  bool report_joints = true;
  bool link = false;
  Status arm_status = Status::kOk;

  ControllerOutputs Step(Command command = Command::kNone) {
    ControllerInputs in;
    now += kStepNs;
    in.now_ns = now;
    in.ft_new = true;
    in.ft_raw = raw;
    in.arm_cycle = steps % kStepsPerArmCycle == 0;
    in.joints_new = report_joints && in.arm_cycle;
    in.joints = q;
    in.arm_status = arm_status;
    in.link_alive = link;
    in.command = command;
    ++steps;
    ControllerOutputs out = c.Step(in);
    if (out.arm_command_valid) q = out.arm_command;
    return out;
  }
  // One arm cycle's steps (the joints reported), then Command::kStart.
  ControllerOutputs Start() {
    for (int i = 0; i < kStepsPerArmCycle; ++i) static_cast<void>(Step());
    return Step(Command::kStart);
  }
};

// The joints with the tip at the explorer's first approach point, over the search circle.
JointVector StartJoints(const Controller& c) {
  const explore::ExplorerConfig& e = c.config().explorer;
  const Vec3 start(e.centre_guess.x() + e.search_radius * std::cos(e.start_azimuth),
                   e.centre_guess.y() + e.search_radius * std::sin(e.start_azimuth), e.safe_z);
  JointVector seed;
  seed << std::atan2(start.y(), start.x()), 0.3, 1.8, 0.0, 1.0, 0.0;
  const Result<JointVector> q = c.JointsForTip(start, seed);
  EXPECT_TRUE(q.ok());
  return q.value();
}

TEST(Controller, DoesNothingUntilConfigured) {
  static Controller c;
  Bench b(c);
  const ControllerOutputs out = b.Step(Command::kStart);
  EXPECT_FALSE(out.arm_command_valid);
  EXPECT_FALSE(c.running());
  ControllerConfig bad = Config();
  bad.arm_cycle_s = 0.0;
  EXPECT_EQ(c.Configure(bad), Status::kInvalidArgument);
  EXPECT_FALSE(b.Step(Command::kStart).arm_command_valid);
}

TEST(Controller, StartsOnlyOnceTheArmHasReported) {
  static Controller c;
  ASSERT_EQ(c.Configure(Config()), Status::kOk);
  Bench b(c);
  b.q = StartJoints(c);
  b.report_joints = false;
  static_cast<void>(b.Step(Command::kStart));  // no joints yet: where would it start from?
  EXPECT_FALSE(c.running());
  b.report_joints = true;
  const ControllerOutputs out = b.Start();
  EXPECT_TRUE(c.running());
  EXPECT_TRUE(out.state == explore::State::kTransit);
}

TEST(Controller, CommandsTheArmOnItsCyclesFromWhereItIs) {
  static Controller c;
  ASSERT_EQ(c.Configure(Config()), Status::kOk);
  Bench b(c);
  const JointVector q0 = StartJoints(c);
  b.q = q0;
  static_cast<void>(b.Step());  // an arm cycle: the joints are in
  for (int i = 1; i < kStepsPerArmCycle; ++i) EXPECT_FALSE(b.Step().arm_command_valid);
  const ControllerOutputs first = b.Step(Command::kStart);  // the next arm cycle
  ASSERT_TRUE(first.arm_command_valid);
  // From rest at the measured joints: the first command moves by at most what one cycle's
  // jerk allows (nanometres), not a jump.
  EXPECT_LT((first.arm_command - q0).cwiseAbs().maxCoeff(), 1e-6);
  int commands = 0;
  for (int i = 0; i < 40 * kStepsPerArmCycle; ++i) {
    const bool cycle = b.steps % kStepsPerArmCycle == 0;
    const ControllerOutputs out = b.Step();
    EXPECT_EQ(out.arm_command_valid, cycle);
    commands += out.arm_command_valid ? 1 : 0;
  }
  EXPECT_EQ(commands, 40);
  // The tip is under way, and continuously: the arm's joints are the commands it was sent.
  EXPECT_GT((b.q - q0).cwiseAbs().maxCoeff(), 1e-6);
}

TEST(Controller, AStopOnAnArmCycleBrakesInThatStep) {
  // The command is taken before the supervisor and the arm cycle: the stop that arrives with
  // an arm cycle already stops the explorer in that step.
  static Controller c;
  ASSERT_EQ(c.Configure(Config()), Status::kOk);
  Bench b(c);
  b.q = StartJoints(c);
  static_cast<void>(b.Step());
  for (int i = 1; i < kStepsPerArmCycle; ++i) static_cast<void>(b.Step());
  static_cast<void>(b.Step(Command::kStart));
  while (b.steps % kStepsPerArmCycle != 0) static_cast<void>(b.Step());
  const ControllerOutputs out = b.Step(Command::kStop);
  EXPECT_TRUE(out.arm_command_valid);
  EXPECT_TRUE(out.trip == safety::Trip::kCommanded);
  EXPECT_TRUE(out.state == explore::State::kIdle);
  // Latched: the trip stays, step after step, until a reset.
  for (int i = 0; i < 10; ++i) EXPECT_TRUE(b.Step().trip == safety::Trip::kCommanded);
  EXPECT_TRUE(b.Step(Command::kReset).trip == safety::Trip::kNone);
}

TEST(Controller, TheRezeroTheExplorerAsksForTakesTheBiasOut) {
  // A 0.1 N bias (under the contact detector's threshold) reads until the explorer, at its
  // first plane, asks for a re-zero; from then on the reading is the bias's noise-free zero.
  static Controller c;
  ControllerConfig config = Config();
  config.conditioner.gravity.mass = 0.0;
  ASSERT_EQ(c.Configure(config), Status::kOk);
  Bench b(c);
  b.q = StartJoints(c);
  b.raw.force = Vec3(0.0, 0.0, 0.1);
  static_cast<void>(b.Start());
  bool rezeroing = false;
  int steps_in_rezero = 0;
  for (int i = 0; i < 20000 && !rezeroing; ++i) {
    const ControllerOutputs out = b.Step();
    EXPECT_NEAR(out.wrench.force.z(), 0.1, 1e-9);  // the bias, before the re-zero
    rezeroing = out.state == explore::State::kRezero;
  }
  ASSERT_TRUE(rezeroing);
  ControllerOutputs out;
  while (c.explorer().state() == explore::State::kRezero && steps_in_rezero < 1000) {
    out = b.Step();
    ++steps_in_rezero;
  }
  EXPECT_GE(steps_in_rezero, 20);  // rezero_samples
  EXPECT_TRUE(out.state == explore::State::kGuardedMove);
  // The sample after the re-zero reads the bias taken out.
  out = b.Step();
  EXPECT_LT(out.wrench.force.norm(), 1e-9);
}

TEST(Controller, ChecksTheWholeToolNotTheTipAlone) {
  // The box's top 50 mm over the tip's safe height: the tip centre stays inside, but the
  // vertical tool's far end (100 mm above the tip) does not. The first motion trips.
  static Controller c;
  ControllerConfig config = Config();
  config.limits.workspace_upper.z() = config.explorer.safe_z + 0.05;
  ASSERT_EQ(c.Configure(config), Status::kOk);
  Bench b(c);
  b.q = StartJoints(c);
  static_cast<void>(b.Start());
  safety::Trip trip = safety::Trip::kNone;
  for (int i = 0; i < 4 * kStepsPerArmCycle && trip == safety::Trip::kNone; ++i)
    trip = b.Step().trip;
  EXPECT_TRUE(trip == safety::Trip::kWorkspace);
  // With room for the tool it runs.
  static Controller roomy;
  config.limits.workspace_upper.z() = config.explorer.safe_z + 0.15;
  ASSERT_EQ(roomy.Configure(config), Status::kOk);
  Bench r(roomy);
  r.q = StartJoints(roomy);
  static_cast<void>(r.Start());
  for (int i = 0; i < 200; ++i) ASSERT_TRUE(r.Step().trip == safety::Trip::kNone);
}

// The tool's angle off its home orientation (pointing down) at joints `q`, rad.
double TiltOf(const Controller& c, const JointVector& q) {
  const Mat3 r =
      (kinematics::Flange(c.config().arm, q) * c.config().solver.tool.flange_from_sensor).linear();
  return Eigen::AngleAxisd(r * c.config().tool_orientation.transpose()).angle();
}

// A start with the tool tilted: the tool turns upright about the tip centre, jerk-limited,
// without overshoot, while the explorer's first move runs; the tip is not thrown about.
TEST(Controller, AStartWithTheToolTiltedTurnsItUprightAboutTheTip) {
  static Controller c;
  ASSERT_EQ(c.Configure(Config()), Status::kOk);
  Bench b(c);
  const JointVector upright = StartJoints(c);
  // The shaft leaning away from the arm's base (about +y): the way back to upright stays
  // clear of the wrist's singularity, which lies 6 degrees the other way from upright here
  // (J5 = 0.10 rad; towards it the wrist would have to spin, and the command is refused).
  const Vec3 tilt(0.0, 0.45, 0.0);
  const Vec3 tip =
      (kinematics::Flange(c.config().arm, upright) * c.config().solver.tool.flange_from_sensor) *
      c.config().solver.tool.tip_centre;
  const Result<JointVector> q0 = c.JointsForPose(tip, tilt, upright);
  ASSERT_TRUE(q0.ok());
  b.q = q0.value();
  EXPECT_NEAR(TiltOf(c, b.q), tilt.norm(), 1e-9);
  ASSERT_TRUE(b.Start().arm_command_valid);
  double last = TiltOf(c, b.q);
  const double per_cycle = c.config().angular.velocity * std::sqrt(3.0) * c.config().arm_cycle_s;
  int cycles = 0;
  while (TiltOf(c, b.q) > 1e-9 && cycles < 2000) {
    const ControllerOutputs out = b.Step();
    if (!out.arm_command_valid) continue;
    ++cycles;
    const double now = TiltOf(c, b.q);
    EXPECT_LE(now, last + 1e-12);              // no overshoot: it only comes back
    EXPECT_LE(last - now, per_cycle + 1e-12);  // at the tilt's speed limit at most
    last = now;
  }
  EXPECT_LT(TiltOf(c, b.q), 1e-9);
  EXPECT_GT(cycles, 200);  // 0.45 rad at 0.5 rad/s: about a second, not a jump
  EXPECT_FALSE(c.supervisor().tripped()) << safety::TripName(c.supervisor().trip());
  EXPECT_LT(c.commanded_tilt().norm(), 1e-12);
}

// A command whose joints would move faster than the arm's joint speeds is not sent: the
// supervisor latches `unreachable` and the arm keeps the last command (here with joint speeds
// set so low that the explorer's first transit is already too fast).
TEST(Controller, NeverSendsAJointStepFasterThanTheArmAllows) {
  static Controller c;
  ControllerConfig config = Config();
  config.max_joint_speed = JointVector::Constant(1e-4);  // rad/s
  ASSERT_EQ(c.Configure(config), Status::kOk);
  Bench b(c);
  b.q = StartJoints(c);
  static_cast<void>(b.Start());
  JointVector last = b.q;
  for (int i = 0; i < 400 && !c.supervisor().tripped(); ++i) {
    const ControllerOutputs out = b.Step();
    if (!out.arm_command_valid) continue;
    EXPECT_LE((out.arm_command - last).cwiseAbs().maxCoeff(), 1e-4 * config.arm_cycle_s + 1e-15);
    last = out.arm_command;
  }
  ASSERT_TRUE(c.supervisor().tripped());
  EXPECT_TRUE(c.supervisor().trip() == safety::Trip::kUnreachable);
  config.max_joint_speed(3) = 0.0;
  EXPECT_EQ(c.Configure(config), Status::kInvalidArgument);
}

TEST(Controller, TheLinkWatchdogRunsAcrossSteps) {
  static Controller c;
  ControllerConfig config = Config();
  config.limits.link_timeout_ns = 50'000'000;
  ASSERT_EQ(c.Configure(config), Status::kOk);
  Bench b(c);
  b.q = StartJoints(c);
  b.link = true;
  static_cast<void>(b.Start());
  for (int i = 0; i < 200; ++i) ASSERT_TRUE(b.Step().trip == safety::Trip::kNone);
  b.link = false;  // the host goes quiet
  int quiet_ms = 0;
  safety::Trip trip = safety::Trip::kNone;
  while (trip == safety::Trip::kNone && quiet_ms < 200) {
    trip = b.Step().trip;
    ++quiet_ms;
  }
  EXPECT_TRUE(trip == safety::Trip::kLinkTimeout);
  EXPECT_GE(quiet_ms, 50);
  EXPECT_LE(quiet_ms, 52);
}

TEST(Controller, TheArmsAnswerLatchesItsTrip) {
  static Controller c;
  ASSERT_EQ(c.Configure(Config()), Status::kOk);
  Bench b(c);
  b.q = StartJoints(c);
  static_cast<void>(b.Start());
  for (int i = 0; i < 10; ++i) static_cast<void>(b.Step());
  b.arm_status = Status::kOffline;  // its link lost
  EXPECT_TRUE(b.Step().trip == safety::Trip::kArmTimeout);
  b.arm_status = Status::kOk;
  EXPECT_TRUE(b.Step().trip == safety::Trip::kArmTimeout);  // latched
}

TEST(Controller, ARefusedCommandAndANonFiniteSampleLatch) {
  static Controller c;
  ASSERT_EQ(c.Configure(Config()), Status::kOk);
  Bench b(c);
  b.q = StartJoints(c);
  static_cast<void>(b.Start());
  b.arm_status = Status::kJointLimit;
  EXPECT_TRUE(b.Step().trip == safety::Trip::kArmRefused);
  b.arm_status = Status::kOk;
  // Reset: a fresh run; then a NaN in the reading.
  static_cast<void>(b.Step(Command::kReset));
  static_cast<void>(b.Start());
  ASSERT_TRUE(c.running());
  b.raw.torque.x() = std::nan("");
  EXPECT_TRUE(b.Step().trip == safety::Trip::kNotFinite);
}

}  // namespace
}  // namespace tactus
