// The rig's other devices: the scripted and replayed Omni with its force sink, the paper's
// verification probe pressing on the held tip, and the MXT arm's refusals.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "firmware/core/contact/fusion_solver.h"
#include "firmware/core/kinematics/forward.h"
#include "firmware/core/kinematics/inverse.h"
#include "hal/harness/rig_loop.h"
#include "hal/sim/objects.h"
#include "hal/sim/omni_sim.h"
#include "hal/sim/rig.h"
#include "hal/sim/verification_probe.h"

namespace tactus::sim {
namespace {

TEST(OmniSim, ScriptInterpolatesAtTheServoRate) {
  OmniSim omni;
  const StylusWaypoint script[] = {{0.0, Vec3(0, 0, 0), false, false},
                                   {1.0, Vec3(0.1, 0, 0), true, false},
                                   {2.0, Vec3(0.1, 0.05, 0), false, true}};
  ASSERT_EQ(omni.SetScript(script, 3), Status::kOk);
  hal::StylusSample s;
  ASSERT_EQ(omni.Read(500'000'000, s), Status::kOk);
  EXPECT_NEAR(s.position.x(), 0.05, 1e-12);
  EXPECT_FALSE(s.grey);
  EXPECT_EQ(omni.Read(500'500'000, s), Status::kBusy);  // 1 kHz
  ASSERT_EQ(omni.Read(1'500'000'000, s), Status::kOk);
  EXPECT_NEAR(s.position.y(), 0.025, 1e-12);
  EXPECT_TRUE(s.grey);
  ASSERT_EQ(omni.Read(3'000'000'000, s), Status::kOk);  // holds the last waypoint
  EXPECT_NEAR(s.position.y(), 0.05, 1e-12);
  EXPECT_TRUE(s.white);
  const StylusWaypoint bad[] = {{1.0, Vec3::Zero()}, {1.0, Vec3::Zero()}};
  EXPECT_EQ(omni.SetScript(bad, 2), Status::kInvalidArgument);
}

TEST(OmniSim, ReplayThenEnds) {
  std::vector<hal::StylusSample> samples(3);
  for (int i = 0; i < 3; ++i) {
    samples[static_cast<std::size_t>(i)].timestamp_ns = static_cast<std::uint64_t>(i) * 1'000'000;
    samples[static_cast<std::size_t>(i)].position = Vec3(i * 0.01, 0, 0);
  }
  OmniSim omni;
  ASSERT_EQ(omni.SetReplay(samples.data(), samples.size()), Status::kOk);
  hal::StylusSample s;
  ASSERT_EQ(omni.Read(0, s), Status::kOk);
  EXPECT_EQ(omni.Read(500'000, s), Status::kBusy);
  ASSERT_EQ(omni.Read(2'000'000, s), Status::kOk);  // skips to the newest due
  EXPECT_NEAR(s.position.x(), 0.02, 1e-12);
  EXPECT_EQ(omni.Read(3'000'000, s), Status::kNotEnoughData);
}

TEST(OmniSim, ForceIsClippedAndPersistsLikeTheRealDriver) {
  OmniSim omni;
  omni.SetForce(1'000, Vec3(0, 0, 5.0));
  EXPECT_TRUE(omni.rendered().clipped);
  EXPECT_NEAR(omni.rendered().force.norm(), OmniSim::kMaxForceN, 1e-12);
  omni.SetForce(2'000, Vec3(1.0, 0, 0));
  EXPECT_FALSE(omni.rendered().clipped);
  // No staleness timeout in the device: still rendered long after.
  EXPECT_NEAR(omni.rendered().force.x(), 1.0, 1e-12);
  omni.SetForce(3'000, Vec3(std::nan(""), 0, 0));
  EXPECT_EQ(omni.rendered().force, Vec3::Zero());
}

TEST(VerificationProbe, PressesAlongTheArcAndTheWrenchFindsEachPoint) {
  RigConfig config;
  config.sensor.seed = 3;
  // Without drift: this checks the probe and the wrench geometry. (With the Mini45's drift a
  // 3 s dwell moves a 1.6 N contact by up to a millimetre: `tactus verify`, issue 7, has to
  // re-zero right before each touch.)
  config.sensor.drift_10min.setZero();
  // Hold the tool pointing down with the tip centre at (0.45, 0, 0.15).
  const Vec3 tip(0.45, 0.0, 0.15);
  Iso3 sensor = Iso3::Identity();
  sensor.linear() = Vec3(1, -1, -1).asDiagonal();
  sensor.translation() = tip - sensor.linear() * config.tool.tip_centre;
  JointVector seed;
  seed << 0.0, 0.3, 1.8, 0.0, 1.0, 0.0;
  const auto q = kinematics::SolveNearest(config.arm.model, sensor, seed);
  ASSERT_TRUE(q.ok());
  VerificationProbeConfig pc;
  VerificationProbe probe(pc, tip, -Vec3::UnitZ(), Vec3::UnitX(), config.tool.tip_radius);
  Scene scene;
  scene.has_table = false;
  scene.SetObject(&probe.shape(), probe.PoseAt(0.0));
  Rig rig(config, scene, q.value());

  contact::SolverConfig solver;
  solver.tool = config.tool;
  const Iso3 world_from_sensor = rig.WorldFromSensor();
  // Re-zeroed before each touch (the weight, the bias and the drift so far): the mean reading
  // over the first 0.2 s of each period, the probe clear of the tip.
  std::vector<Vec6> zeros(static_cast<std::size_t>(pc.touches), Vec6::Zero());
  std::vector<Vec6> sums(static_cast<std::size_t>(pc.touches), Vec6::Zero());
  std::vector<int> counts(static_cast<std::size_t>(pc.touches), 0);
  long free_samples_in_contact = 0;
  const long steps = static_cast<long>(probe.duration_s() * 1000.0);
  for (long i = 0; i < steps; ++i) {
    const double t = static_cast<double>(i) * 1e-3;
    rig.SetObjectPose(probe.PoseAt(t));
    ASSERT_EQ(rig.Step(), Status::kOk);
    const int touch = probe.DwellingAt(t);
    const ProbeContact& c = rig.contact().tip;
    if (touch >= 0) {
      ASSERT_TRUE(c.active) << t;
      // The true contact lies on the tip along the touch's direction.
      EXPECT_LT((c.point - (tip + config.tool.tip_radius * probe.Direction(touch))).norm(), 1e-3);
      EXPECT_NEAR(c.force.norm(), config.material.stiffness_n_per_m * pc.depth, 0.05);
      sums[static_cast<std::size_t>(touch)] += rig.sample().raw.AsVector();
      ++counts[static_cast<std::size_t>(touch)];
    } else if (std::fmod(t, 5.0) < 0.2) {
      zeros[static_cast<std::size_t>(t / 5.0)] += rig.sample().raw.AsVector() / 200.0;
    } else if (std::fmod(t, 5.0) > 4.9 && c.active) {
      ++free_samples_in_contact;
    }
  }
  EXPECT_EQ(free_samples_in_contact, 0);
  for (int k = 0; k < pc.touches; ++k) {
    ASSERT_GT(counts[static_cast<std::size_t>(k)], 2000);
    const auto kk = static_cast<std::size_t>(k);
    const Wrench mean = Wrench::FromVector(sums[kk] / counts[kk] - zeros[kk]);
    const contact::ContactEstimate e = contact::SolveFusion(solver, mean);
    ASSERT_TRUE(e.ok()) << k << " " << StatusName(e.status);
    const Vec3 world = world_from_sensor * e.point;
    // The dwell's mean wrench places the point within 0.25 mm of the true touch (measured:
    // up to 0.15 mm with the free-force model; noise alone would give about 0.02 mm).
    EXPECT_LT((world - (tip + config.tool.tip_radius * probe.Direction(k))).norm(), 0.25e-3) << k;
  }
}

TEST(VerificationProbe, RollsOnAtTheSlideRateWhileDwellingAndHoldsOtherwise) {
  VerificationProbeConfig pc;
  pc.slide_deg_per_s = 2.0;
  const VerificationProbe probe(pc, Vec3(0.45, 0, 0.15), -Vec3::UnitZ(), Vec3::UnitX(), 0.01);
  const double deg = 3.14159265358979323846 / 180.0;
  // Touch 1: approach 5-6 s, dwell 6-9 s (middle 7.5 s), retreat 9-10 s.
  EXPECT_LT((probe.DirectionAt(7.5) - probe.Direction(1)).norm(), 1e-12);
  EXPECT_NEAR(std::acos(probe.DirectionAt(8.5).dot(probe.Direction(1))), 2.0 * deg, 1e-9);
  EXPECT_NEAR(std::acos(probe.DirectionAt(6.0).dot(probe.Direction(1))), 3.0 * deg, 1e-9);
  EXPECT_LT((probe.DirectionAt(5.2) - probe.DirectionAt(6.0)).norm(), 1e-12);  // held
  EXPECT_LT((probe.DirectionAt(9.7) - probe.DirectionAt(9.0)).norm(), 1e-12);
  pc.slide_deg_per_s = 100.0;
  EXPECT_EQ(pc.Validate(), Status::kInvalidArgument);
}

TEST(ArmSim, RefusesWhatTheControllerWouldRefuseAndHolds) {
  ArmSimConfig config;
  JointVector q0;
  q0 << 0.0, 0.3, 1.8, 0.0, 1.0, 0.0;
  ArmSim arm(config, q0);
  JointVector beyond = q0;
  beyond(2) = 3.0;  // J3 above 162 deg
  EXPECT_EQ(arm.Command(beyond), Status::kJointLimit);
  JointVector jump = q0;
  jump(0) += 0.5;  // 0.5 rad in one 3.5 ms cycle
  EXPECT_EQ(arm.Command(jump), Status::kInvalidArgument);
  JointVector nan = q0;
  nan(1) = std::nan("");
  EXPECT_EQ(arm.Command(nan), Status::kNotFinite);
  for (int i = 0; i < 100; ++i) arm.Step(0.001);
  EXPECT_LT((arm.position() - q0).norm(), 1e-12);  // held
  EXPECT_EQ(arm.refused(), 3u);
  // A reachable step is taken after the configured delay.
  JointVector step = q0;
  step(0) += 0.005;
  EXPECT_EQ(arm.Command(step), Status::kOk);
  arm.Step(0.001);
  EXPECT_LT((arm.position() - q0).norm(), 1e-12);  // still in the 2-cycle pipeline
  for (int i = 0; i < 2; ++i) EXPECT_EQ(arm.Command(step), Status::kOk);
  for (int i = 0; i < 200; ++i) arm.Step(0.001);
  EXPECT_NEAR(arm.position()(0), step(0), 1e-6);
}

TEST(ArmSim, PoseTargetsGoThroughTheControllersInverseKinematics) {
  ArmSimConfig config;
  JointVector q0;
  q0 << 0.0, 0.3, 1.8, 0.0, 1.0, 0.0;
  ArmSim arm(config, q0);
  Iso3 target = arm.FlangePose();
  target.translation() += Vec3(0.002, -0.001, 0.001);
  for (int i = 0; i < 5; ++i) EXPECT_EQ(arm.CommandPose(target), Status::kOk);
  for (int i = 0; i < 300; ++i) arm.Step(0.001);
  EXPECT_LT((arm.FlangePose().translation() - target.translation()).norm(), 1e-6);
  Iso3 far = target;
  far.translation() = Vec3(3.0, 0.0, 0.0);  // out of reach
  EXPECT_EQ(arm.CommandPose(far), Status::kUnreachable);
  EXPECT_EQ(arm.refused(), 1u);
  for (int i = 0; i < 100; ++i) arm.Step(0.001);
  EXPECT_LT((arm.FlangePose().translation() - target.translation()).norm(), 1e-6);  // held
}

}  // namespace
}  // namespace tactus::sim

namespace tactus::sim {
namespace {

// The arm driver's verdicts reach the supervisor: a lost link (MXT after its missed
// replies) latches an arm timeout, a refused command an arm refusal; both stay latched.
TEST(ArmStatus, ALostLinkLatchesAnArmTimeoutAndARefusalLatchesArmRefused) {
  for (const Status verdict : {Status::kOffline, Status::kJointLimit}) {
    BuiltinObjects objects;
    Scene scene;
    scene.SetObject(objects.Find("bottle"), Iso3(Eigen::Translation3d(0.45, 0.0, 0.0)));
    const RigConfig rig_config = harness::DefaultRigConfig(1);
    Controller controller;
    ASSERT_EQ(controller.Configure(harness::DefaultControllerConfig(rig_config, scene)),
              Status::kOk);
    JointVector seed;
    seed << 0.0, 0.3, 1.8, 0.0, 1.0, 0.0;
    const Result<JointVector> q0 = controller.JointsForTip(Vec3(0.36, 0.0, 0.30), seed);
    ASSERT_TRUE(q0.ok());
    Rig rig(rig_config, scene, q0.value());
    Status arm_status = Status::kOk;
    for (int step = 0; step < 200; ++step)
      (void)harness::StepRigAndController(rig, controller, step == 0, arm_status);
    ASSERT_FALSE(controller.supervisor().tripped());
    arm_status = verdict;
    ControllerOutputs out = harness::StepRigAndController(rig, controller, false, arm_status);
    EXPECT_TRUE(controller.supervisor().tripped());
    EXPECT_TRUE(
        controller.supervisor().trip() ==
        (verdict == Status::kOffline ? safety::Trip::kArmTimeout : safety::Trip::kArmRefused));
    for (int step = 0; step < 10; ++step)
      out = harness::StepRigAndController(rig, controller, false, arm_status);
    EXPECT_TRUE(controller.supervisor().tripped());  // latched
  }
}

}  // namespace
}  // namespace tactus::sim
