// The surface model (host/model/surface_model.h): its distance near and far from contacts,
// its uncertainty, and its mesh's accuracy and topology.
#include "host/model/surface_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "host/model/topology.h"

namespace tactus::host::model {
namespace {

constexpr double kPi = 3.14159265358979323846;
const Vec3 kCentre(0.45, 0.0, 0.05);  // the sphere's, world
constexpr double kRadius = 0.04;

// Contacts as the plane sweep takes them: horizontal rings every `gap` in z, one every 2 mm
// along each, on a sphere of kRadius about kCentre, and five on its top.
std::vector<SurfacePoint> SphereSweep(double gap) {
  std::vector<SurfacePoint> out;
  int plane = 0;
  for (double z = -kRadius + 0.008; z < kRadius - 0.004; z += gap, ++plane) {
    const double r = std::sqrt(kRadius * kRadius - z * z);
    const int n = static_cast<int>(2 * kPi * r / 0.002);
    for (int i = 0; i < n; ++i) {
      const double a = 2 * kPi * i / n;
      const Vec3 d(r * std::cos(a), r * std::sin(a), z);
      out.push_back({kCentre + d, d / kRadius, plane});
    }
  }
  for (int i = 0; i < 5; ++i) {
    const Vec3 d = Vec3(0.003 * (i - 2), 0.0, kRadius).normalized() * kRadius;
    out.push_back({kCentre + d, d / kRadius, kTopPlane});
  }
  return out;
}

SurfaceModel Model(const std::vector<SurfacePoint>& contacts) {
  SurfaceModel m;
  for (const SurfacePoint& c : contacts) m.Add(c);
  return m;
}

// On the sphere and 2 mm either side of it: near the planes the distance is the surface's
// within a tenth of a millimetre or so; everywhere (the band between the last plane and the
// top included, where the sweep left 12 mm untouched) the error is within three of its
// sigmas.
TEST(SurfaceModel, ItsDistanceIsTheSurfacesNearTheContactsAndItsErrorWithinItsSigma) {
  const SurfaceModel m = Model(SphereSweep(0.015));
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  double worst_near = 0.0, worst_ratio = 0.0, worst_far = 0.0;
  for (int n = 0; n < 2000; ++n) {
    Vec3 d(u(rng), u(rng), u(rng));
    d = d.normalized() * kRadius;
    if (d.z() < -kRadius + 0.008) continue;  // under the lowest plane: nothing touched
    for (double off : {-0.002, 0.0, 0.002}) {
      const SurfaceEstimate e = m.Query(kCentre + d * (1.0 + off / kRadius));
      const double error = std::abs(e.distance - off);
      worst_ratio = std::fmax(worst_ratio, error / e.sigma);
      if (e.sigma < 5e-4) worst_near = std::fmax(worst_near, error);
      worst_far = std::fmax(worst_far, error);
    }
  }
  EXPECT_LT(worst_near, 2e-4);
  EXPECT_LT(worst_ratio, 3.0);
  EXPECT_GT(worst_far, 1e-3);  // the band below the top is not known to a millimetre
  // The centre is 40 mm from every contact: inside by the wide scale or the nearest tangent
  // plane's sign, and far inside.
  const SurfaceEstimate centre = m.Query(kCentre);
  EXPECT_EQ(centre.weight, 0.0);
  EXPECT_LT(centre.distance, -0.008);
  EXPECT_GT(m.Query(kCentre + Vec3(0.1, 0.0, 0.0)).distance, 0.008);
  // Below the table is outside, whatever the contacts say.
  EXPECT_GT(m.Query(Vec3(0.45, 0.0, -0.001)).distance, 0.0);
}

TEST(SurfaceModel, ItIsSureAtItsContactsAndUnsureWhereNoneIsNear) {
  const std::vector<SurfacePoint> contacts = SphereSweep(0.015);
  const SurfaceModel m = Model(contacts);
  const SurfaceEstimate at = m.Query(contacts[10].point);
  EXPECT_LT(at.sigma, 3e-4);
  EXPECT_GT(at.weight, 1.0);
  // Out along the normal, away from every contact: the uncertainty rises, to the prior
  // beyond every contact's reach.
  double last = at.sigma;
  for (double away : {0.002, 0.004, 0.006, 0.008}) {
    const double s = m.Query(contacts[10].point + away * contacts[10].normal).sigma;
    EXPECT_GT(s, last) << away;
    last = s;
  }
  const double far = m.Query(contacts[10].point + 0.1 * contacts[10].normal).sigma;
  EXPECT_GE(far, last);
  EXPECT_NEAR(far, SurfaceModelOptions{}.prior, 2e-4);
  // On a plane of the full sweep, half way between two of the one with every other plane:
  // the sparser sweep is less sure there.
  const SurfaceModel sparse = Model(SphereSweep(0.030));
  const double z = -kRadius + 0.008 + 0.015 * 3;
  const Vec3 between = kCentre + Vec3(std::sqrt(kRadius * kRadius - z * z), 0.0, z);
  EXPECT_LT(m.Query(between).sigma, 3e-4);
  EXPECT_GT(sparse.Query(between).sigma, 5.0 * m.Query(between).sigma);
}

TEST(SurfaceModel, ItsMeshIsClosedNearTheSphereAndKeepsATorussHole) {
  const SurfaceModel sphere = Model(SphereSweep(0.015));
  TriMesh mesh;
  ASSERT_EQ(sphere.Mesh(kSurfaceCell, kSurfaceMargin, mesh), "");
  const Topology t = MeshTopology(mesh);
  EXPECT_TRUE(t.closed);
  EXPECT_EQ(t.genus, 0);
  // Where the model is sure, the mesh is on the sphere (under the lowest plane and below
  // the top it guesses, and says so).
  double sum2 = 0.0;
  int sure = 0;
  for (const Vec3& v : mesh.vertices) {
    if (sphere.Query(v).sigma > 5e-4) continue;
    sum2 += std::pow((v - kCentre).norm() - kRadius, 2);
    ++sure;
  }
  EXPECT_GT(sure, static_cast<int>(mesh.vertices.size()) / 5);  // within ~3 mm of a contact
  EXPECT_LT(std::sqrt(sum2 / sure), 2e-4);

  // A ring lying on its side above the table (major 30 mm, tube 10 mm), swept in planes 4 mm
  // apart: the inner wall's contacts face the axis, and the hole stays a hole.
  const double a = 0.03, b = 0.01;
  const Vec3 c(0.45, 0.0, 0.02);
  SurfaceModel ring;
  for (double z = -b + 0.002; z < b - 0.001; z += 0.004) {
    for (double side : {-1.0, 1.0}) {
      const double r = a + side * std::sqrt(b * b - z * z);
      const int n = static_cast<int>(2 * kPi * r / 0.002);
      for (int i = 0; i < n; ++i) {
        const double u = 2 * kPi * i / n;
        const Vec3 radial(std::cos(u), std::sin(u), 0.0);
        const Vec3 p = c + r * radial + Vec3(0, 0, z);
        ring.Add({p, (p - (c + a * radial)).normalized(), 0});
      }
    }
  }
  ASSERT_EQ(ring.Mesh(kSurfaceCell, kSurfaceMargin, mesh), "");
  EXPECT_EQ(MeshTopology(mesh).genus, 1);
  EXPECT_EQ(MeshTopology(mesh).components, 1u);
}

TEST(SurfaceModel, TooFewContactsOrABadCellIsAnError) {
  SurfaceModel m;
  TriMesh mesh;
  EXPECT_NE(m.Mesh(kSurfaceCell, kSurfaceMargin, mesh).find("at least 10"), std::string::npos);
  for (const SurfacePoint& c : SphereSweep(0.015)) m.Add(c);
  EXPECT_NE(m.Mesh(0.0, kSurfaceMargin, mesh), "");
  EXPECT_NE(m.Mesh(kSurfaceCell, -1.0, mesh), "");
  EXPECT_TRUE(mesh.faces.empty());
}

}  // namespace
}  // namespace tactus::host::model
