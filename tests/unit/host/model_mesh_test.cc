// The model's mesh tools: closedness, closest points, the grid distance, sampling.
#include <gtest/gtest.h>

#include <random>

#include "host/model/mesh.h"
#include "host/model/mesh_distance.h"

namespace tactus::host::model {
namespace {

// A closed, outward unit cube from (0,0,0) to (1,1,1).
TriMesh Cube() {
  TriMesh m;
  for (int i = 0; i < 8; ++i) m.vertices.emplace_back(i & 1, (i >> 1) & 1, (i >> 2) & 1);
  m.faces = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
             {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  return m;
}

TEST(ModelMesh, CubeIsClosedWithUnitVolumeAndSixArea) {
  const TriMesh m = Cube();
  const MeshCheck c = CheckMesh(m);
  EXPECT_TRUE(c.watertight);
  EXPECT_NEAR(m.Volume(), 1.0, 1e-12);
  EXPECT_NEAR(m.Area(), 6.0, 1e-12);
}

TEST(ModelMesh, CheckFindsAHoleAFlippedFaceAndABadIndex) {
  TriMesh hole = Cube();
  hole.faces.pop_back();
  MeshCheck c = CheckMesh(hole);
  EXPECT_FALSE(c.watertight);
  EXPECT_EQ(c.boundary_edges, 3u);

  TriMesh flipped = Cube();
  std::swap(flipped.faces[0][1], flipped.faces[0][2]);
  c = CheckMesh(flipped);
  EXPECT_FALSE(c.watertight);
  EXPECT_GT(c.misoriented_edges, 0u);
  EXPECT_EQ(c.boundary_edges, 0u);

  TriMesh bad = Cube();
  bad.faces.push_back({0, 1, 99});
  c = CheckMesh(bad);
  EXPECT_FALSE(c.watertight);
  EXPECT_EQ(c.bad_indices, 1u);
}

TEST(ModelMesh, ClosestPointOnTriangleMatchesADenseSearch) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  for (int trial = 0; trial < 100; ++trial) {  // each region of the triangle is hit
    const Vec3 a(u(rng), u(rng), u(rng)), b(u(rng), u(rng), u(rng)), c(u(rng), u(rng), u(rng));
    const Vec3 p(u(rng), u(rng), u(rng));
    const double exact = (ClosestPointOnTriangle(p, a, b, c) - p).norm();
    double dense = 1e9;
    const int n = 120;
    for (int i = 0; i <= n; ++i) {
      for (int j = 0; i + j <= n; ++j) {
        const Vec3 q = a + (b - a) * (double(i) / n) + (c - a) * (double(j) / n);
        dense = std::min(dense, (q - p).norm());
      }
    }
    // The dense grid can only be farther; by at most its spacing.
    EXPECT_LE(exact, dense + 1e-12);
    EXPECT_GT(exact, dense - 4.0 * 4.0 / n);
  }
}

TEST(ModelMesh, GridDistanceEqualsBruteForceInsideAndFarOutside) {
  // A finely split cube so the grid has many cells and faces.
  TriMesh m = Cube();
  std::mt19937_64 rng(5);
  for (int round = 0; round < 3; ++round) {  // split every face in four
    TriMesh next;
    next.vertices = m.vertices;
    for (const auto& f : m.faces) {
      const auto mid = [&](std::uint32_t i, std::uint32_t j) {
        next.vertices.push_back(0.5 * (m.vertices[i] + m.vertices[j]));
        return static_cast<std::uint32_t>(next.vertices.size() - 1);
      };
      const std::uint32_t ab = mid(f[0], f[1]), bc = mid(f[1], f[2]), ca = mid(f[2], f[0]);
      next.faces.push_back({f[0], ab, ca});
      next.faces.push_back({ab, f[1], bc});
      next.faces.push_back({ca, bc, f[2]});
      next.faces.push_back({ab, bc, ca});
    }
    m = next;
  }
  const MeshDistance grid(m, 0.1);
  std::uniform_real_distribution<double> u(-3.0, 4.0);
  for (int trial = 0; trial < 500; ++trial) {
    const Vec3 p(u(rng), u(rng), u(rng));
    double brute = 1e9;
    for (std::size_t f = 0; f < m.faces.size(); ++f) {
      const auto t = m.Triangle(f);
      brute = std::min(brute, (ClosestPointOnTriangle(p, t[0], t[1], t[2]) - p).norm());
    }
    EXPECT_NEAR(grid.Distance(p), brute, 1e-12) << p.transpose();
  }
}

TEST(ModelMesh, SamplesLieOnTheSurfaceAndCoverEveryFace) {
  const TriMesh m = Cube();
  std::mt19937_64 rng(7);
  const std::vector<Vec3> s = m.SampleSurface(6000, rng);
  ASSERT_EQ(s.size(), 6000u);
  int on_face[6] = {0, 0, 0, 0, 0, 0};
  for (const Vec3& p : s) {
    const double d = std::min({p.x(), 1 - p.x(), p.y(), 1 - p.y(), p.z(), 1 - p.z()});
    EXPECT_NEAR(d, 0.0, 1e-12);
    for (int k = 0; k < 3; ++k) {
      if (std::abs(p(k)) < 1e-12) ++on_face[2 * k];
      if (std::abs(p(k) - 1.0) < 1e-12) ++on_face[2 * k + 1];
    }
  }
  for (int f : on_face) EXPECT_NEAR(f, 1000, 150);  // equal areas, equal shares
}

}  // namespace
}  // namespace tactus::host::model
