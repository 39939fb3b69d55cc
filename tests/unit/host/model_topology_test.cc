// The metrics the literature reports: genus (MeshTopology, TrueGenus), inside tests (MeshInside)
// for the IoU, and the F-score, on meshes whose answers are known.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "hal/sim/objects.h"
#include "host/model/loft.h"
#include "host/model/mesh_inside.h"
#include "host/model/metrics.h"
#include "host/model/topology.h"
#include "host/object_files.h"

namespace tactus::host::model {
namespace {

constexpr double kPi = 3.14159265358979323846;

// A torus about z (major radius a, minor b) around `centre` as a closed indexed grid mesh,
// facing out.
TriMesh Torus(double a, double b, const Vec3& centre, int nu = 48, int nv = 24) {
  TriMesh m;
  for (int i = 0; i < nu; ++i) {
    for (int j = 0; j < nv; ++j) {
      const double u = 2 * kPi * i / nu, v = 2 * kPi * j / nv;
      m.vertices.push_back(centre + Vec3((a + b * std::cos(v)) * std::cos(u),
                                         (a + b * std::cos(v)) * std::sin(u), b * std::sin(v)));
    }
  }
  auto at = [&](int i, int j) { return static_cast<std::uint32_t>((i % nu) * nv + (j % nv)); };
  for (int i = 0; i < nu; ++i) {
    for (int j = 0; j < nv; ++j) {
      m.faces.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
      m.faces.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    }
  }
  return m;
}

// An octahedron of radius r about `centre`, facing out.
TriMesh Octahedron(double r, const Vec3& centre) {
  TriMesh m;
  const Vec3 corners[] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (const Vec3& d : corners) m.vertices.push_back(centre + r * d);
  m.faces = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4},
             {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  return m;
}

TriMesh Join(TriMesh a, const TriMesh& b) {
  const auto base = static_cast<std::uint32_t>(a.vertices.size());
  a.vertices.insert(a.vertices.end(), b.vertices.begin(), b.vertices.end());
  for (auto f : b.faces) a.faces.push_back({f[0] + base, f[1] + base, f[2] + base});
  return a;
}

TEST(ModelTopology, ASphereHasNoHandleATorusOneAndPiecesAddUp) {
  const Topology sphere = MeshTopology(Octahedron(0.02, Vec3::Zero()));
  EXPECT_TRUE(sphere.closed);
  EXPECT_EQ(sphere.components, 1u);
  EXPECT_EQ(sphere.euler, 2);
  EXPECT_EQ(sphere.genus, 0);

  const Topology torus = MeshTopology(Torus(0.03, 0.01, Vec3::Zero()));
  EXPECT_TRUE(torus.closed);
  EXPECT_EQ(torus.euler, 0);
  EXPECT_EQ(torus.genus, 1);

  // Two tori and a sphere apart: three pieces, two handles.
  const TriMesh three =
      Join(Join(Torus(0.03, 0.01, Vec3::Zero()), Torus(0.03, 0.01, Vec3(0.1, 0, 0))),
           Octahedron(0.01, Vec3(0, 0.1, 0)));
  const Topology t = MeshTopology(three);
  EXPECT_TRUE(t.closed);
  EXPECT_EQ(t.components, 3u);
  EXPECT_EQ(t.genus, 2);
}

TEST(ModelTopology, AnOpenOrPinchedMeshHasNoGenus) {
  TriMesh open = Torus(0.03, 0.01, Vec3::Zero());
  open.faces.pop_back();
  EXPECT_FALSE(MeshTopology(open).closed);
  EXPECT_EQ(MeshTopology(open).genus, -1);

  // Two octahedra sharing one vertex: every edge in two faces, but not a surface there.
  TriMesh pinched = Join(Octahedron(0.01, Vec3::Zero()), Octahedron(0.01, Vec3(0.02, 0, 0)));
  for (auto& f : pinched.faces)
    for (auto& v : f)
      if (v == 6 + 1) v = 0;  // the second's -x corner is the first's +x corner
  EXPECT_FALSE(MeshTopology(pinched).closed);
  EXPECT_EQ(MeshTopology(pinched).genus, -1);
  EXPECT_FALSE(MeshTopology(TriMesh{}).closed);
}

TEST(ModelTopology, InsideATorusIsItsTubeNotItsHole) {
  const double a = 0.03, b = 0.01;
  const Vec3 c(0.4, -0.1, 0.05);
  const TriMesh torus = Torus(a, b, c, 192, 96);
  const MeshInside inside(torus, 0.004);
  EXPECT_TRUE(inside.Inside(c + Vec3(a, 0.0, 0.0)));
  EXPECT_TRUE(inside.Inside(c + Vec3(0.0, -a, 0.003)));
  EXPECT_FALSE(inside.Inside(c));  // the hole
  EXPECT_FALSE(inside.Inside(c + Vec3(a, 0.0, 0.012)));
  EXPECT_FALSE(inside.Inside(c + Vec3(0.5, 0.0, 0.0)));
  // Random points against the analytic torus: only those within the facets' chord error of
  // the surface may disagree.
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-0.045, 0.045), w(-0.015, 0.015);
  int disagree = 0, near = 0;
  for (int n = 0; n < 20000; ++n) {
    const Vec3 p = c + Vec3(u(rng), u(rng), w(rng));
    const Vec3 q = p - c;
    const double tube = std::hypot(std::hypot(q.x(), q.y()) - a, q.z()) - b;
    if (std::abs(tube) < 2e-4) {
      ++near;
      continue;
    }
    if (inside.Inside(p) != (tube < 0.0)) ++disagree;
  }
  EXPECT_EQ(disagree, 0) << near << " points near the surface left out";
}

// A ray up through the diagonal that splits a box's top and bottom into two faces each, or
// through a corner of those faces, crosses each once: inside at every height between them.
TEST(ModelTopology, ARayThroughAnEdgeOrAVertexCountsItOnce) {
  TriMesh box;
  const double s = 0.02;
  for (int c = 0; c < 8; ++c) box.vertices.push_back(s * Vec3(c & 1, (c >> 1) & 1, (c >> 2) & 1));
  box.faces = {{0, 2, 3}, {0, 3, 1}, {4, 5, 7}, {4, 7, 6}, {0, 1, 5}, {0, 5, 4},
               {2, 6, 7}, {2, 7, 3}, {0, 4, 6}, {0, 6, 2}, {1, 3, 7}, {1, 7, 5}};
  ASSERT_TRUE(MeshTopology(box).closed);
  // The same box beside it, sharing nothing: its top's diagonal runs the other way.
  TriMesh flipped = box;
  for (Vec3& v : flipped.vertices) v = Vec3(s - v.x() + 0.05, v.y(), v.z());
  for (auto& f : flipped.faces) std::swap(f[1], f[2]);  // mirrored: turned back out
  ASSERT_TRUE(MeshTopology(flipped).closed);
  for (const TriMesh* m : {&box, &flipped}) {
    const MeshInside inside(*m, 0.004);
    const double x0 = m == &box ? 0.0 : 0.05;
    for (int i = 1; i < 8; ++i) {
      for (int j = 1; j < 8; ++j) {
        const Vec3 p(x0 + s * i / 8.0, s * j / 8.0, 0.5 * s);
        EXPECT_TRUE(inside.Inside(p)) << p.transpose();
        EXPECT_FALSE(inside.Inside(p + Vec3(0, 0, s))) << p.transpose();
      }
    }
  }
}

sim::Scene SceneOf(const sim::Shape* shape) {
  sim::Scene scene;
  scene.SetObject(shape, Iso3(Eigen::Translation3d(Vec3(0.45, 0.0, 0.0))));
  return scene;
}

// On a 1.5 mm grid (the generator's own; the metrics use 1 mm): quick in the sanitized build.
constexpr double kTestCell = 0.0015;

TEST(ModelTopology, TheTruthsGenusCountsAMugsHandleAndARing) {
  for (const auto& [name, genus] : {std::pair<const char*, long>{"generated:mug:3", 1},
                                    {"generated:ring:17", 1},
                                    {"bottle", 0}}) {
    ObjectStore store;
    const sim::Shape* shape = nullptr;
    ASSERT_EQ(ResolveObject(name, store, shape), "") << name;
    EXPECT_EQ(TrueGenus(SceneOf(shape), kTestCell), genus) << name;
  }
  EXPECT_EQ(TrueGenus(sim::Scene{}), -1);
}

// The truth's own mesh (the generated ring's, as the rig touches it) scores a full F-score
// and IoU and the right genus; moved 2 mm, the 1 mm F-score falls and the 5 mm one holds.
TEST(ModelTopology, TheTrueMeshScoresOneAndAMovedOneLoses) {
  ObjectStore store;
  const sim::Shape* shape = nullptr;
  ASSERT_EQ(ResolveObject("generated:ring:17", store, shape), "");
  const sim::Scene scene = SceneOf(shape);
  Model truth;
  for (const Vec3& v : store.generated.mesh.vertices)
    truth.mesh.vertices.push_back(scene.world_from_object() * v);
  truth.mesh.faces = store.generated.mesh.faces;
  MetricsOptions options;
  options.samples = 2000;
  options.volume_samples = 20000;
  TruthSurface surface;
  ASSERT_EQ(ContourTruth(scene, kTestCell, surface), "");
  Metrics m;
  ASSERT_EQ(ComputeMetrics(truth, scene, options, m, &surface), "");
  EXPECT_GT(m.fscore_1mm, 0.999);
  EXPECT_GT(m.iou, 0.97);
  EXPECT_EQ(m.model_genus, 1);
  EXPECT_EQ(m.true_genus, 1);

  for (Vec3& v : truth.mesh.vertices) v.x() += 0.002;
  ASSERT_EQ(ComputeMetrics(truth, scene, options, m, &surface), "");
  EXPECT_LT(m.fscore_1mm, 0.8);
  EXPECT_GT(m.fscore_5mm, 0.999);
  EXPECT_LT(m.iou, 0.9);
}

}  // namespace
}  // namespace tactus::host::model
