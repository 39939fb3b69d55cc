// The core's entry points run without touching the heap. Every malloc-family call
// and operator new in this process is counted while an AllocationGuard is alive, and
// Eigen's own check (EIGEN_RUNTIME_NO_MALLOC) is switched on as well. Host only: the
// sanitizer builds interpose malloc themselves.
#include <dlfcn.h>
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "firmware/core/contact/contact_detector.h"
#include "firmware/core/contact/fusion_solver.h"
#include "firmware/core/contact/gravity_calibration.h"
#include "firmware/core/contact/paper_rule.h"
#include "firmware/core/contact/wrench_conditioner.h"
#include "firmware/core/contact/wrench_solver.h"
#include "firmware/core/controller.h"
#include "firmware/core/kinematics/forward.h"
#include "firmware/core/kinematics/inverse.h"
#include "firmware/core/motion/trajectory_generator.h"
#include "hal/sim/objects.h"
#include "hal/sim/rig.h"
#include "host/explore_run.h"
#include "tests/support/contact_fixtures.h"

// glibc's own entry points, which the counting replacements below forward to.
// NOLINTBEGIN(bugprone-reserved-identifier)
extern "C" void* __libc_malloc(std::size_t);
extern "C" void* __libc_calloc(std::size_t, std::size_t);
extern "C" void* __libc_realloc(void*, std::size_t);
extern "C" void __libc_free(void*);
// NOLINTEND(bugprone-reserved-identifier)

namespace {
thread_local bool g_counting = false;
thread_local long g_allocations = 0;
void Count() {
  if (g_counting) ++g_allocations;
}
}  // namespace

extern "C" void* malloc(std::size_t size) {
  Count();
  return __libc_malloc(size);
}
extern "C" void* calloc(std::size_t n, std::size_t size) {
  Count();
  return __libc_calloc(n, size);
}
extern "C" void* realloc(void* p, std::size_t size) {
  Count();
  return __libc_realloc(p, size);
}
extern "C" void free(void* p) { __libc_free(p); }

namespace tactus {
namespace {

class AllocationGuard {
 public:
  AllocationGuard() {
    g_allocations = 0;
    g_counting = true;
    Eigen::internal::set_is_malloc_allowed(false);
  }
  ~AllocationGuard() {
    Eigen::internal::set_is_malloc_allowed(true);
    g_counting = false;
  }
  long allocations() const { return g_allocations; }
};

TEST(NoAllocation, TheGuardCatchesADeliberateAllocation) {
  // Proof that the check bites: the same guard that passes the core below sees these.
  long seen = 0;
  {
    AllocationGuard guard;
    int* volatile p = new int(3);
    delete p;
    void* volatile q = std::malloc(16);
    std::free(q);
    seen = guard.allocations();
  }
  EXPECT_EQ(seen, 2);
}

TEST(NoAllocation, ContactCoreEntryPoints) {
  using namespace contact;
  const SolverConfig config;
  Random random(3);
  const Vec3 n = testing::RandomNormalInCap(random, config.tool.Axis(), -0.3);
  const Vec3 slide = testing::RandomTangent(random, n);
  const Wrench w = testing::AddNoise(
      random, testing::TipContactWrench(config.tool, n, slide, 2.0, 0.3), config.noise);
  ConditionerConfig conditioner_config;
  WrenchConditioner conditioner(conditioner_config);
  ContactDetector detector(ContactDetectorConfig::FromNoise(0.05));
  GravityCalibration calibration;
  FusionOptions told;
  told.friction = FrictionModel::kSlidingDirection;
  told.tip_velocity = slide;
  double sink = 0.0;

  AllocationGuard guard;
  for (int i = 0; i < 10; ++i) {
    sink += SolvePaperRule(config, w).point.sum();
    sink += SolveFullWrench(config, w).point.sum();
    sink += SolveFusion(config, w).point.sum();
    sink += SolveFusion(config, w, told).point.sum();
    sink += conditioner.Update(w, Vec3(0, 0, -9.81)).wrench.force.sum();
    sink += detector.Update(w.force.norm()) ? 1.0 : 0.0;
    static_cast<void>(calibration.AddPose(Vec3(0.1 * i, 1.0, -9.0), w, config.noise));
  }
  static_cast<void>(conditioner.StartRezero(5));
  sink += calibration.Solve().value().gravity.mass;
  EXPECT_EQ(guard.allocations(), 0);
  EXPECT_TRUE(std::isfinite(sink));
}

TEST(NoAllocation, KinematicsAndMotionEntryPoints) {
  using namespace kinematics;
  const ArmModel arm = ArmModel::Default();
  JointVector q;
  q << 0.3, 0.4, 1.2, 0.5, 0.7, 0.2;
  motion::TrajectoryGenerator<3> generator;
  motion::MotionState<3> state;
  state.velocity << 0.02, -0.01, 0.005;
  const motion::TrajectoryGenerator<3>::Vec target(0.05, -0.04, 0.03);
  double sink = 0.0;

  AllocationGuard guard;
  for (int i = 0; i < 10; ++i) {
    const Iso3 pose = Flange(arm, q);
    sink += Jacobian(arm, q, Vec3(0, 0, 0.1)).sum();
    const IkSolutions all = SolveAll(arm, pose, q);
    sink += all.count;
    sink += SolveNearest(arm, pose, q).value().sum();
    for (int k = 0; k < 50; ++k) {
      state = generator.ToPosition(state, target, 0.001).next;
      sink += generator.ToVelocity(state, target, 0.001).next.velocity.sum();
    }
  }
  EXPECT_EQ(guard.allocations(), 0);
  EXPECT_TRUE(std::isfinite(sink));
}

TEST(NoAllocation, ControllerAndRigInTheLoop) {
  // 30 s of the bottle's exploration (approach, rezero, guarded move, press, following):
  // every Controller::Step and every rig step without touching the heap.
  sim::BuiltinObjects objects;
  sim::Scene scene;
  scene.SetObject(objects.Find("bottle"), Iso3(Eigen::Translation3d(0.45, 0.0, 0.0)));
  const sim::RigConfig rig_config = harness::DefaultRigConfig(1);
  Controller controller;
  ASSERT_EQ(controller.Configure(harness::DefaultControllerConfig(rig_config, scene)), Status::kOk);
  JointVector seed;
  seed << 0.0, 0.3, 1.8, 0.0, 1.0, 0.0;
  const Result<JointVector> q0 = controller.JointsForTip(Vec3(0.36, 0.0, 0.30), seed);
  ASSERT_TRUE(q0.ok());
  sim::Rig rig(rig_config, scene, q0.value());
  long contacts = 0;
  Status arm_status = Status::kOk;

  AllocationGuard guard;
  for (int step = 0; step < 30000; ++step) {
    const ControllerOutputs out =
        harness::StepRigAndController(rig, controller, step == 0, arm_status);
    contacts += out.contact_recorded ? 1 : 0;
  }
  EXPECT_EQ(guard.allocations(), 0);
  EXPECT_GT(contacts, 50);  // it got as far as following
  EXPECT_FALSE(controller.supervisor().tripped());
}

}  // namespace
}  // namespace tactus
