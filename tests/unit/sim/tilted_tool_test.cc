// What depends on the tool's orientation, checked at tilts up to 60 degrees on the simulated
// rig (issue 23): the tool's weight taken out at the measured orientation after a re-zero
// upright, the contact solver's point and normal, the world transform through the arm's
// forward kinematics, and the contact's stiffness from two press depths. The pose is the
// controller's (Controller::JointsForPose: the tool turned about the tip centre by a tilt).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "firmware/core/contact/fusion_solver.h"
#include "firmware/core/contact/wrench_conditioner.h"
#include "firmware/core/controller.h"
#include "firmware/core/kinematics/forward.h"
#include "hal/harness/rig_loop.h"
#include "hal/sim/rig.h"
#include "hal/sim/shape.h"

namespace tactus::sim {
namespace {

using contact::ConditionedWrench;

constexpr double kPi = 3.14159265358979323846;
constexpr double kBallRadius = 0.040;
const Vec3 kBallCentre(0.45, 0.0, 0.10);

struct Reading {
  Wrench wrench;  // conditioned, sensor frame, mean of the last samples
  Iso3 world_from_sensor = Iso3::Identity();
  ProbeContact truth;
};

class TiltedRig {
 public:
  explicit TiltedRig(const Vec3& free_tip) : ball_(kBallRadius, kBallCentre) {
    scene_.SetObject(&ball_, Iso3::Identity());
    config_ = harness::DefaultRigConfig(5);
    config_.sensor.drift_10min.setZero();  // the orientation's effects, not the drift's
    controller_config_ = harness::DefaultControllerConfig(config_, scene_);
    EXPECT_EQ(controller_.Configure(controller_config_), Status::kOk);
    conditioner_ = contact::WrenchConditioner(controller_config_.conditioner);
    JointVector seed;
    seed << 0.0, 0.3, 1.8, 0.0, 1.0, 0.0;
    q_ = controller_.JointsForTip(free_tip, seed).value();
    rig_ = std::make_unique<Rig>(config_, scene_, q_);
  }

  // Moves the tip to `tip` at `tilt`, in joint space over `seconds`, then holds `hold_s`;
  // the reading is the conditioned mean over the hold's second half.
  Reading MoveAndRead(const Vec3& tip, const Vec3& tilt, double seconds, double hold_s) {
    const Result<JointVector> target = controller_.JointsForPose(tip, tilt, q_);
    EXPECT_TRUE(target.ok());
    const JointVector from = q_;
    const long steps = std::lround((seconds + hold_s) * 1000.0);
    const long move = std::lround(seconds * 1000.0);
    Vec6 sum = Vec6::Zero();
    int count = 0;
    for (long i = 1; i <= steps; ++i) {
      if (rig_->ArmCycleDue()) {
        const double s = std::fmin(1.0, static_cast<double>(i) / static_cast<double>(move));
        const double smooth = s * s * (3.0 - 2.0 * s);
        EXPECT_EQ(rig_->CommandJoints(from + smooth * (target.value() - from)), Status::kOk);
      }
      EXPECT_EQ(rig_->Step(), Status::kOk);
      const ConditionedWrench c = Condition();
      if (i > move + std::lround(hold_s * 500.0) && c.status == Status::kOk) {
        sum += c.wrench.AsVector();
        ++count;
      }
    }
    q_ = target.value();
    Reading r;
    r.wrench = Wrench::FromVector(sum / std::fmax(1, count));
    r.world_from_sensor = WorldFromSensor();
    r.truth = rig_->contact().tip;
    return r;
  }

  // Re-zeroes where the tool is (0.1 s).
  void Rezero() {
    EXPECT_EQ(conditioner_.StartRezero(100), Status::kOk);
    for (int i = 0; i < 150; ++i) {
      EXPECT_EQ(rig_->Step(), Status::kOk);
      static_cast<void>(Condition());
    }
  }

  const ControllerConfig& config() const { return controller_config_; }
  bool shaft_touching() const { return rig_->contact().shaft.active; }

 private:
  // What the controller does with a sample: the weight removed at the orientation the
  // measured joints give (not the simulator's own).
  ConditionedWrench Condition() {
    const Vec3 g = WorldFromSensor().linear().transpose() * controller_config_.gravity_world;
    return conditioner_.Update(rig_->sample().raw, g);
  }
  Iso3 WorldFromSensor() {
    return kinematics::Flange(controller_config_.arm, rig_->JointFeedback()) *
           controller_config_.solver.tool.flange_from_sensor;
  }

  SphereShape ball_;
  Scene scene_;
  RigConfig config_;
  ControllerConfig controller_config_;
  Controller controller_;
  contact::WrenchConditioner conditioner_{ControllerConfig().conditioner};
  JointVector q_;
  std::unique_ptr<Rig> rig_;
};

// The tip pressed on the ball's side from `side` (horizontal, from the ball outwards), the
// shaft leaning out along it by `tilt_deg`, after a re-zero with the tool upright.
TEST(TiltedTool, WeightSolverAndWorldTransformHoldUpToSixtyDegrees) {
  for (const double tilt_deg : {0.0, 30.0, 45.0, 60.0}) {
    for (const double side_deg : {0.0, 90.0, -90.0}) {
      SCOPED_TRACE(::testing::Message() << "tilt " << tilt_deg << " side " << side_deg);
      const Vec3 side(std::cos(side_deg * kPi / 180.0), std::sin(side_deg * kPi / 180.0), 0.0);
      const Vec3 free_tip = kBallCentre + side * 0.09;
      TiltedRig rig(free_tip);
      rig.Rezero();
      const Vec3 tilt = tilt_deg * kPi / 180.0 * Vec3::UnitZ().cross(side);
      const double r = kBallRadius + rig.config().solver.tool.tip_radius;
      // Free, tilted: only the weight's change with orientation, and it is taken out.
      const Reading free = rig.MoveAndRead(kBallCentre + side * (r + 0.010), tilt, 2.0, 0.4);
      EXPECT_FALSE(free.truth.active);
      EXPECT_LT(free.wrench.force.norm(), 0.05);
      // Pressed 0.6 mm and 1.0 mm into the ball (about 1.2 and 2.0 N at 2,000 N/m).
      double normal_force[2] = {0.0, 0.0};
      const double depth[2] = {0.0006, 0.0010};
      for (int k = 0; k < 2; ++k) {
        const Reading press = rig.MoveAndRead(kBallCentre + side * (r - depth[k]), tilt, 0.6, 0.6);
        ASSERT_TRUE(press.truth.active);
        EXPECT_FALSE(rig.shaft_touching());
        contact::SolverConfig solver = rig.config().solver;
        const contact::ContactEstimate e = contact::SolveFusion(solver, press.wrench, {});
        ASSERT_TRUE(e.ok()) << StatusName(e.status);
        const Vec3 point = press.world_from_sensor * e.point;
        const Vec3 normal = press.world_from_sensor.linear() * e.normal;
        // Within 0.3 mm of the true contact and 2 degrees of its normal (the tip's outward
        // normal points into the ball, against the surface's).
        EXPECT_LT((point - press.truth.point).norm(), 0.3e-3);
        EXPECT_GT(normal.dot(-press.truth.normal), std::cos(2.0 * kPi / 180.0));
        normal_force[k] = e.normal_force;
      }
      // The stiffness from the two depths: within 10 % of the ball's.
      const double k = (normal_force[1] - normal_force[0]) / (depth[1] - depth[0]);
      EXPECT_NEAR(k, 2000.0, 200.0);
    }
  }
}

}  // namespace
}  // namespace tactus::sim
