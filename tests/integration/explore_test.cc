// The main job end to end: the bottle explored on the simulated rig by the core's
// Controller, judged against the simulated ground truth (issue 6's bounds), and the
// explorer's states and transitions driven one by one.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "hal/sim/mesh_shape.h"
#include "hal/sim/objects.h"
#include "host/explore_run.h"
#include "host/object_files.h"

namespace tactus::host {
namespace {

ExploreResult Explore(const char* object, std::uint64_t seed, double max_time_s = 900.0) {
  static sim::BuiltinObjects objects;
  sim::Scene scene;
  ExploreOptions options;
  options.seed = seed;
  options.max_robot_time_s = max_time_s;
  scene.SetObject(objects.Find(object), options.world_from_object);
  const sim::RigConfig rig = harness::DefaultRigConfig(seed);
  ExploreResult r;
  EXPECT_EQ(
      RunExplore(rig, harness::DefaultControllerConfig(rig, scene), scene, options, nullptr, r),
      "");
  return r;
}

// The whole bottle takes 150 s sanitized: it runs where the optimiser is on (host-release);
// the sanitized preset runs the STL cylinder and the determinism check end to end instead.
TEST(Explore, BottleEndToEnd) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "runs in the optimised preset (host-release)";
#endif
  const ExploreResult r = Explore("bottle", 1);
  EXPECT_TRUE(r.complete);
  EXPECT_EQ(r.planes_given_up, 0u);
  EXPECT_GE(r.planes, 15u);
  EXPECT_GE(r.top_contacts, 1u);
  EXPECT_LE(r.max_force_n, 5.0);
  EXPECT_EQ(r.supervisor_trips, 0u);
  EXPECT_EQ(r.shaft_contacts_recorded, 0u);
  EXPECT_EQ(r.arm_refusals, 0u);
  EXPECT_LE(r.SurfaceErrorRms(), 0.2e-3);
  EXPECT_LE(r.SurfaceErrorMax(), 1.0e-3);
  // Measured 0.049 / 0.138 mm (docs/explore.md): a regression well inside the bounds shows.
  EXPECT_LE(r.SurfaceErrorRms(), 0.1e-3);
  EXPECT_LE(r.SurfaceErrorMax(), 0.5e-3);
  EXPECT_LE(r.robot_time_s, 360.0);
  // Every plane from near the base to the cap.
  ASSERT_FALSE(r.plane_summaries.empty());
  EXPECT_LE(r.plane_summaries.front().z, 0.015);
  EXPECT_GE(r.plane_summaries.back().z, 0.190);
  // The stiffness the presses measured, against the rig's 2000 N/m.
  EXPECT_NEAR(r.stiffness_n_per_m, 2000.0, 300.0);

  // Each state of a clean run, and the transitions that lead there.
  std::set<std::string> states, reasons;
  for (const Event& e : r.events) {
    states.insert(explore::StateName(e.state));
    reasons.insert(explore::ReasonName(e.reason));
  }
  for (const char* s : {"transit", "rezero", "guarded_move", "press", "follow", "top_move",
                        "top_press", "dwell", "done"})
    EXPECT_TRUE(states.count(s)) << s;
  for (const char* s : {"arrived", "rezeroed", "contact", "force_reached", "plane_closed",
                        "no_object", "top_contact", "finished"})
    EXPECT_TRUE(reasons.count(s)) << s;
}

TEST(Explore, StlObjectEndToEnd) {
  // A cylinder as a 96-facet binary STL, explored like the analytic one (60 mm tall, half the
  // built-in one: the whole run is in every preset, sanitized too).
  sim::ProfileShape cylinder;
  const sim::ProfilePoint points[] = {{0.0, 0.035}, {0.060, 0.035}};
  ASSERT_EQ(cylinder.Set(points, 2), Status::kOk);
  const std::string path = ::testing::TempDir() + "explore_cylinder.stl";
  ASSERT_EQ(WriteBinaryStl(path, RevolveProfile(cylinder, 96)), "");
  sim::MeshShape mesh;
  ASSERT_EQ(mesh.LoadStl(path), "");
  sim::Scene scene;
  ExploreOptions options;
  scene.SetObject(&mesh, options.world_from_object);
  const sim::RigConfig rig = harness::DefaultRigConfig(1);
  ExploreResult r;
  ASSERT_EQ(
      RunExplore(rig, harness::DefaultControllerConfig(rig, scene), scene, options, nullptr, r),
      "");
  EXPECT_TRUE(r.complete);
  EXPECT_LE(r.max_force_n, 5.0);
  EXPECT_EQ(r.shaft_contacts_recorded, 0u);
  EXPECT_LE(r.SurfaceErrorRms(), 0.2e-3);
  EXPECT_LE(r.SurfaceErrorMax(), 1.0e-3);
}

// Issue 6's bounds on every other built-in object and a profile CSV. About 1 s in an
// optimised build, over a minute unoptimised: run where the optimiser is on (host-release).
TEST(Explore, EveryBuiltInShapeAndAProfileMeetTheBounds) {
#ifndef NDEBUG
  GTEST_SKIP() << "runs in the optimised preset (host-release)";
#else
  for (const char* name : {"sphere", "cylinder", "rounded_box", "cone", "vase"}) {
    SCOPED_TRACE(name);
    ExploreResult r;
    if (std::string(name) == "vase") {
      sim::ProfileShape vase;
      ASSERT_EQ(LoadProfileCsv(TACTUS_TEST_DATA_DIR "/vase_profile.csv", vase), "");
      sim::Scene scene;
      ExploreOptions options;
      scene.SetObject(&vase, options.world_from_object);
      const sim::RigConfig rig = harness::DefaultRigConfig(1);
      ASSERT_EQ(
          RunExplore(rig, harness::DefaultControllerConfig(rig, scene), scene, options, nullptr, r),
          "");
    } else {
      r = Explore(name, 1);
    }
    EXPECT_TRUE(r.complete);
    EXPECT_EQ(r.planes_given_up, 0u);
    EXPECT_LE(r.max_force_n, 5.0);
    EXPECT_EQ(r.supervisor_trips, 0u);
    EXPECT_EQ(r.shaft_contacts_recorded, 0u);
    EXPECT_LE(r.SurfaceErrorRms(), 0.2e-3);
    EXPECT_LE(r.SurfaceErrorMax(), 1.0e-3);
    EXPECT_LE(r.robot_time_s, 360.0);
  }
#endif
}

TEST(Explore, SameSeedSameRun) {
  // The first 20 s: the approach, a rezero, a press and part of a plane.
  const ExploreResult a = Explore("cylinder", 7, 20.0);
  const ExploreResult b = Explore("cylinder", 7, 20.0);
  ASSERT_GT(a.contacts.size(), 50u);
  ASSERT_EQ(a.contacts.size(), b.contacts.size());
  for (std::size_t i = 0; i < a.contacts.size(); ++i) {
    ASSERT_EQ(a.contacts[i].contact.point, b.contacts[i].contact.point) << i;
  }
  EXPECT_EQ(a.robot_time_s, b.robot_time_s);
}

}  // namespace
}  // namespace tactus::host
