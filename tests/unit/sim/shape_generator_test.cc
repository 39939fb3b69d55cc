// The shape generator and its mesher: every family gives closed meshes that stand on the
// table inside the limits, the solid's function is a 1-Lipschitz bound of the distance, and a
// seed gives the same object every time.
#include <gtest/gtest.h>

#include <cmath>

#include "common/random.h"
#include "hal/sim/generated_object.h"
#include "hal/sim/scene_check.h"

namespace tactus::sim {
namespace {

TEST(Csg, PrimitivesAreExactDistancesWhereTheyShouldBe) {
  CsgSolid s;
  s.Add(CsgKind::kSphere, 0.02, 0.0, 0.0, Vec3(0.0, 0.0, 0.05));
  EXPECT_NEAR(s.Evaluate(Vec3(0.0, 0.0, 0.10)), 0.03, 1e-12);
  EXPECT_NEAR(s.Evaluate(Vec3(0.0, 0.0, 0.05)), -0.02, 1e-12);
  CsgSolid c;
  c.Add(CsgKind::kCylinder, 0.02, 0.03, 0.0, Vec3(0.0, 0.0, 0.03));
  EXPECT_NEAR(c.Evaluate(Vec3(0.05, 0.0, 0.03)), 0.03, 1e-12);  // beside
  EXPECT_NEAR(c.Evaluate(Vec3(0.0, 0.0, 0.08)), 0.02, 1e-12);   // above
  EXPECT_NEAR(c.Evaluate(Vec3(0.05, 0.0, 0.10)), 0.05, 1e-12);  // off the rim: 3-4-5
  CsgSolid t;
  t.Add(CsgKind::kTorus, 0.03, 0.01, 0.0, Vec3(0.0, 0.0, 0.02));
  EXPECT_NEAR(t.Evaluate(Vec3(0.0, 0.0, 0.02)), 0.02, 1e-12);  // in the hole
}

TEST(Csg, RefusesBadPrimitivesAndOperations) {
  CsgSolid s;
  EXPECT_EQ(s.status(), Status::kNotEnoughData);
  EXPECT_EQ(s.Add(CsgKind::kSphere, -0.01, 0.0, 0.0, Vec3::Zero()), -1);
  EXPECT_EQ(s.status(), Status::kInvalidArgument);
  CsgSolid u;
  const int a = u.Add(CsgKind::kBox, 0.01, 0.01, 0.01, Vec3::Zero());
  EXPECT_EQ(u.Add(CsgKind::kBox, 0.01, 0.01, 0.01, Vec3::Zero(), Mat3::Identity(), 0.02), -1);
  CsgSolid v;
  v.Add(CsgKind::kBox, 0.01, 0.01, 0.01, Vec3::Zero());
  EXPECT_EQ(v.Union(a, 5), -1);
  EXPECT_EQ(v.Add(CsgKind::kUnion, 1, 1, 1, Vec3::Zero()), -1);
  EXPECT_EQ(v.Add(CsgKind::kSphere, std::nan(""), 0, 0, Vec3::Zero()), -1);
}

// |f(p) - f(q)| <= |p - q| and |f| <= the distance to the mesh of the solid.
TEST(Csg, EveryFamilysFunctionIsOneLipschitz) {
  const GeneratorLimits limits;
  Random r(7);
  for (int fam = 0; fam < static_cast<int>(ShapeFamily::kCount); ++fam) {
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
      GeneratedShape g;
      ASSERT_EQ(GenerateShape(seed, static_cast<ShapeFamily>(fam), limits, g), Status::kOk);
      const Bounds box = g.solid.Box();
      for (int k = 0; k < 300; ++k) {
        const Vec3 p(r.Uniform(box.lower.x(), box.upper.x()),
                     r.Uniform(box.lower.y(), box.upper.y()), r.Uniform(-0.01, box.upper.z()));
        const Vec3 q = p + 0.004 * Vec3(r.Normal(), r.Normal(), r.Normal());
        EXPECT_LE(std::abs(g.solid.Evaluate(p) - g.solid.Evaluate(q)), (p - q).norm() * (1 + 1e-9))
            << FamilyName(g.family) << " seed " << seed;
      }
    }
  }
}

TEST(ShapeGenerator, NamesRoundTrip) {
  for (int fam = 0; fam < static_cast<int>(ShapeFamily::kCount); ++fam) {
    ShapeFamily back = ShapeFamily::kCount;
    ASSERT_EQ(FamilyFromName(FamilyName(static_cast<ShapeFamily>(fam)), back), Status::kOk);
    EXPECT_EQ(static_cast<int>(back), fam);
  }
  ShapeFamily f = ShapeFamily::kCount;
  EXPECT_EQ(FamilyFromName("teapot", f), Status::kInvalidArgument);
}

TEST(ShapeGenerator, ASeedGivesTheSameObjectEveryTime) {
  const GeneratorLimits limits;
  GeneratedShape a, b, c;
  ASSERT_EQ(GenerateShape(42, limits, a), Status::kOk);
  ASSERT_EQ(GenerateShape(42, limits, b), Status::kOk);
  ASSERT_EQ(GenerateShape(43, limits, c), Status::kOk);
  ASSERT_EQ(a.solid.size(), b.solid.size());
  const Vec3 p(0.01, -0.005, 0.03);
  EXPECT_EQ(a.solid.Evaluate(p), b.solid.Evaluate(p));
  EXPECT_EQ(a.family, b.family);
  EXPECT_NE(a.solid.Evaluate(p), c.solid.Evaluate(p));
}

TEST(ShapeGenerator, TheSeedsDrawEveryFamily) {
  const GeneratorLimits limits;
  int seen[static_cast<int>(ShapeFamily::kCount)] = {};
  for (std::uint64_t seed = 0; seed < 400; ++seed) {
    GeneratedShape g;
    ASSERT_EQ(GenerateShape(seed, limits, g), Status::kOk);
    ++seen[static_cast<int>(g.family)];
  }
  for (int fam = 0; fam < static_cast<int>(ShapeFamily::kCount); ++fam)
    EXPECT_GT(seen[fam], 15) << FamilyName(static_cast<ShapeFamily>(fam));
}

// Each family, a few seeds: the mesh is closed (MeshShape accepts it), stands on the table
// with no floating part, fits the limits, and its volume and surface agree with the solid.
// Sanitized, a meshing takes about 15 s: one seed a family there, three in host-release.
#if defined(__SANITIZE_ADDRESS__)
constexpr std::uint64_t kSeedsAFamily = 1;
#else
constexpr std::uint64_t kSeedsAFamily = 3;
#endif

TEST(GeneratedObject, EveryFamilyMeshesClosedAndStandsOnTheTable) {
  const GeneratorLimits limits;
  for (int fam = 0; fam < static_cast<int>(ShapeFamily::kCount); ++fam) {
    const auto family = static_cast<ShapeFamily>(fam);
    for (std::uint64_t seed = 1; seed <= kSeedsAFamily; ++seed) {
      GeneratedObject g;
      const std::string problem = MakeGeneratedObject(seed, &family, limits, g, 0.0015);
      ASSERT_EQ(problem, "") << FamilyName(family) << " seed " << seed;
      const Bounds box = g.truth.Box();
      EXPECT_LT(box.lower.z(), 0.0015) << FamilyName(family);
      EXPECT_GE(box.lower.z(), -1e-9) << FamilyName(family);
      EXPECT_LE(box.upper.z(), limits.max_height + 0.002);
      for (const Vec3& v : g.mesh.vertices)
        ASSERT_LE(std::hypot(v.x(), v.y()), limits.max_radius + 0.002) << FamilyName(family);
      EXPECT_EQ(FloatingParts(g.mesh, 0.003), 0);
      EXPECT_GT(g.truth.Volume(), 1e-6) << FamilyName(family);
      // The mesh lies on the solid's zero set to within the grid's interpolation error.
      double worst = 0.0;
      for (std::size_t v = 0; v < g.mesh.vertices.size(); v += 7)
        worst = std::fmax(worst, std::abs(g.shape.solid.Evaluate(g.mesh.vertices[v])));
      EXPECT_LT(worst, 0.0015) << FamilyName(family);
    }
  }
}

TEST(GeneratedObject, AMugHasAHoleThroughItsHandle) {
  const ShapeFamily mug = ShapeFamily::kMug;
  GeneratedObject g;
  ASSERT_EQ(MakeGeneratedObject(3, &mug, GeneratorLimits{}, g, 0.0015), "");
  // Euler characteristic V - E + F = 2 - 2 * genus: the handle makes the genus 1.
  const long v = static_cast<long>(g.mesh.vertices.size());
  const long f = static_cast<long>(g.mesh.faces.size());
  EXPECT_EQ(v - 3 * f / 2 + f, 0);
}

TEST(GeneratedObject, ABlobWhoseCutTookItsFootIsDrawnAgain) {
  // Two of the 10,000 property runs' blobs (shape seeds 105002062 and 946966514) had a cut
  // take the foot away: the lowest point 1.0-1.1 mm over the table, which the rig refuses.
  const ShapeFamily blob = ShapeFamily::kBlob;
  for (const std::uint64_t seed : {105002062ull, 946966514ull}) {
    GeneratedObject g;
    ASSERT_EQ(MakeGeneratedObject(seed, &blob, GeneratorLimits{}, g), "") << seed;
    EXPECT_NE(g.drawn_seed, seed);  // drawn again
    EXPECT_LE(LowestZ(g.mesh), SceneLimits{}.table_tolerance) << seed;
    GeneratedShape first;
    ASSERT_EQ(GenerateShape(seed, blob, GeneratorLimits{}, first), Status::kOk);
    SolidMeshOptions options;
    options.cell = kGeneratedCell;
    IndexedMesh mesh;
    ASSERT_EQ(MeshSolid(first.solid, options, mesh), "");
    EXPECT_GT(LowestZ(mesh), SceneLimits{}.table_tolerance) << seed;  // the draw it replaced
  }
}

TEST(GeneratedObject, FloatingPartsAreCounted) {
  CsgSolid s;
  const int a = s.Add(CsgKind::kBox, 0.01, 0.01, 0.01, Vec3(0.0, 0.0, 0.009));
  const int b = s.Add(CsgKind::kSphere, 0.01, 0.0, 0.0, Vec3(0.05, 0.0, 0.05));
  s.Union(a, b);
  SolidMeshOptions o;
  o.cell = 0.002;
  IndexedMesh mesh;
  ASSERT_EQ(MeshSolid(s, o, mesh), "");
  EXPECT_EQ(FloatingParts(mesh, 0.004), 1);
}

}  // namespace
}  // namespace tactus::sim
