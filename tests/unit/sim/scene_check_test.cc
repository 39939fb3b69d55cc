// The rig's scene check: objects that float over the table, outgrow the exploration's
// envelope, stand at the arm's base or on the tool's start pose are refused with a line that
// says so; the built-in and generated objects at their places are not.
#include <gtest/gtest.h>

#include <memory>

#include "hal/harness/exploration_scene.h"
#include "hal/harness/rig_loop.h"
#include "hal/sim/generated_object.h"
#include "hal/sim/objects.h"

namespace tactus::sim {
namespace {

Iso3 At(double x, double y, double yaw = 0.0) {
  return Eigen::Translation3d(x, y, 0.0) * Eigen::AngleAxisd(yaw, Vec3::UnitZ());
}

// The exploration's check of `shape` placed at `world_from_object`.
std::string Explore(const Shape& shape, const Iso3& world_from_object) {
  Scene scene;
  scene.SetObject(&shape, world_from_object);
  const RigConfig rig = harness::DefaultRigConfig(1);
  return harness::CheckExplorationScene(rig, harness::DefaultControllerConfig(rig, scene), scene);
}

bool Says(const std::string& message, const char* part) {
  return message.find(part) != std::string::npos;
}

TEST(SceneCheck, TheBuiltInObjectsStartAtTheirPlace) {
  const BuiltinObjects builtins;
  for (std::size_t i = 0; BuiltinObjects::Name(i) != nullptr; ++i) {
    const Shape* shape = builtins.Find(BuiltinObjects::Name(i));
    ASSERT_NE(shape, nullptr);
    EXPECT_EQ(Explore(*shape, At(0.45, 0.0)), "") << BuiltinObjects::Name(i);
    EXPECT_EQ(Explore(*shape, At(0.40, -0.12, 2.0)), "") << BuiltinObjects::Name(i);
  }
}

TEST(SceneCheck, EveryGeneratedFamilyFitsTheEnvelope) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "meshes every family: runs in the optimised preset (host-release)";
#endif
  auto object = std::make_unique<GeneratedObject>();
  for (int f = 0; f < static_cast<int>(ShapeFamily::kCount); ++f) {
    const auto family = static_cast<ShapeFamily>(f);
    // One seed a family (each meshing takes a while sanitized), placed off the envelope's
    // centre by the property runs' most (8 mm) and turned.
    ASSERT_EQ(MakeGeneratedObject(1, &family, GeneratorLimits{}, *object), "");
    Scene scene;
    scene.SetObject(&object->truth, At(0.458, 0.0, 0.3 * f));
    const RigConfig rig = harness::DefaultRigConfig(1);
    ControllerConfig config = harness::DefaultControllerConfig(rig, scene);
    config.explorer.centre_guess = Eigen::Vector2d(0.45, 0.0);  // where the user said
    EXPECT_EQ(harness::CheckExplorationScene(rig, config, scene), "") << FamilyName(family);
  }
}

TEST(SceneCheck, AnObjectThatFloatsIsRefused) {
  const SphereShape floating(0.03, Vec3(0.0, 0.0, 0.05));  // lowest point 20 mm up
  const std::string up = Explore(floating, At(0.45, 0.0));
  EXPECT_TRUE(Says(up, "does not stand on the table")) << up;
  EXPECT_TRUE(Says(up, "20.0 mm above")) << up;
  // Sunk into the table it stands (the table hides the rest, as the built-in sphere's lower
  // half), and within the tolerance above it too.
  const SphereShape sunk(0.03, Vec3(0.0, 0.0, 0.02));
  EXPECT_EQ(Explore(sunk, At(0.45, 0.0)), "");
  const SphereShape resting(0.03, Vec3(0.0, 0.0, 0.0305));
  EXPECT_EQ(Explore(resting, At(0.45, 0.0)), "");
}

TEST(SceneCheck, AnObjectLargerThanTheEnvelopeIsRefused) {
  // 180 mm long: the envelope is 78 mm about the place (search radius 90 less tip and margin).
  const RoundedBoxShape wide(Vec3(0.09, 0.03, 0.05), 0.005);
  const std::string m = Explore(wide, At(0.45, 0.0));
  EXPECT_TRUE(Says(m, "too large for the exploration")) << m;
  // The same box turned so its long side would still reach out: refused at any yaw.
  EXPECT_TRUE(Says(Explore(wide, At(0.45, 0.0, 0.8)), "too large")) << m;
  // Taller than the envelope's top (288 mm).
  const RoundedBoxShape tall(Vec3(0.03, 0.03, 0.16), 0.005);
  EXPECT_TRUE(Says(Explore(tall, At(0.45, 0.0)), "too large"));
  // Off its place: a small object whose own frame is 80 mm from its material.
  const SphereShape off(0.02, Vec3(0.08, 0.0, 0.02));
  EXPECT_TRUE(Says(Explore(off, At(0.45, 0.0)), "too large"));
  // Just inside: 70 mm.
  const RoundedBoxShape fits(Vec3(0.07, 0.02, 0.05), 0.005);
  EXPECT_EQ(Explore(fits, At(0.45, 0.0)), "");
}

TEST(SceneCheck, AnObjectAtTheArmsBaseIsRefused) {
  const SphereShape ball(0.03, Vec3(0.0, 0.0, 0.03));
  const std::string m = Explore(ball, At(0.27, 0.0));
  EXPECT_TRUE(Says(m, "too close to the arm's base")) << m;
  // Without an envelope (teleoperation) the object itself is checked.
  Scene scene;
  scene.SetObject(&ball, At(0.15, 0.05));
  SceneLimits limits;
  limits.world_from_sensor = Iso3(Eigen::Translation3d(0.5, 0.0, 0.4));
  const std::string t = CheckScene(scene, limits);
  EXPECT_TRUE(Says(t, "of the arm's base axis")) << t;
  scene.SetObject(&ball, At(0.30, 0.0));
  EXPECT_EQ(CheckScene(scene, limits), "");
}

TEST(SceneCheck, AnObjectOnTheToolsStartPoseIsRefused) {
  const RoundedBoxShape block(Vec3(0.05, 0.05, 0.1), 0.005);
  Scene scene;
  scene.SetObject(&block, At(0.45, 0.0));
  SceneLimits limits;  // no envelope: the start pose alone
  // The sensor 0.15 m over the block's top, the tip (0.1 m down the tool's z) into it.
  limits.world_from_sensor = Eigen::Translation3d(0.45, 0.0, 0.30) *
                             Eigen::AngleAxisd(3.14159265358979323846, Vec3::UnitX());
  const std::string tip = CheckScene(scene, limits);
  EXPECT_TRUE(Says(tip, "start pose overlaps the object: the tip")) << tip;
  // Beside the block, 20 mm off its side, the shaft slanting down through its top edge.
  limits.world_from_sensor =
      Eigen::Translation3d(0.46, 0.0, 0.22) * Eigen::AngleAxisd(2.498, Vec3::UnitY());
  const std::string shaft = CheckScene(scene, limits);
  EXPECT_TRUE(Says(shaft, "start pose overlaps the object: its shaft")) << shaft;
  // Well clear.
  limits.world_from_sensor = Eigen::Translation3d(0.45, 0.0, 0.45) *
                             Eigen::AngleAxisd(3.14159265358979323846, Vec3::UnitX());
  EXPECT_EQ(CheckScene(scene, limits), "");
}

TEST(SceneCheck, NoObjectIsRefused) {
  const Scene scene;
  EXPECT_EQ(CheckScene(scene, SceneLimits{}), "there is no object");
}

}  // namespace
}  // namespace tactus::sim
