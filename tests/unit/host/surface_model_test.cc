// The surface model (host/model/surface_model.h): its distance near and far from contacts,
// its uncertainty, and its mesh's accuracy and topology.
#include "host/model/surface_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "host/explore_run.h"
#include "host/model/coverage.h"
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
  const int planes = static_cast<int>(std::ceil((2.0 * kRadius - 0.012) / gap));
  for (int plane = 0; plane < planes; ++plane) {
    const double z = -kRadius + 0.008 + gap * plane;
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
  for (int k = 0; k < 5; ++k) {  // z = -8, -4, 0, 4, 8 mm from the tube's centre
    const double z = -b + 0.002 + 0.004 * k;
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
  // Not numbers, or beyond any robot's reach: refused, and the model unchanged.
  const std::size_t before = m.size();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(m.Add({Vec3(nan, 0, 0), Vec3::UnitX(), 0}));
  EXPECT_FALSE(m.Add({Vec3(1e300, 0, 0), Vec3::UnitX(), 0}));
  EXPECT_FALSE(m.Add({Vec3(0.4, 0, 0.1), Vec3::Zero(), 0}));
  EXPECT_EQ(m.size(), before);
  EXPECT_EQ(m.refused(), 3u);
  EXPECT_TRUE(std::isinf(m.Query(Vec3(nan, 0, 0)).distance));
  EXPECT_TRUE(std::isinf(m.Query(Vec3(0, 1e300, 0)).distance));
  // Two far-apart contacts make a box too big for the grid: an error, not an allocation.
  SurfaceModel wide;
  for (int i = 0; i < 10; ++i) wide.Add({Vec3(900.0 * (i % 2), 0.01 * i, 0.05), Vec3::UnitX(), 0});
  EXPECT_NE(wide.Mesh(kSurfaceCell, kSurfaceMargin, mesh).find("40 million"), std::string::npos);
}

// The sphere swept whole is known but for the band between its last plane and its top
// touches and the skirt its lowest plane's tangent planes guess down to the table; with only
// its upper planes, the lower part is unknown too, and reported where it is.
TEST(Coverage, ASweptSphereIsKnownAndAHalfSweptOneSaysWhereNot) {
  const std::vector<SurfacePoint> all = SphereSweep(0.015);
  const SurfaceModel whole = Model(all);
  TriMesh mesh;
  ASSERT_EQ(whole.Mesh(kSurfaceCell, kSurfaceMargin, mesh), "");
  Coverage c;
  ASSERT_EQ(MeasureCoverage(whole, mesh, all, CoverageOptions{}, c), "");
  EXPECT_GT(c.known_pct, 85.0);
  const double whole_pct = c.known_pct;

  std::vector<SurfacePoint> upper;
  for (const SurfacePoint& p : all)
    if (p.point.z() > kCentre.z()) upper.push_back(p);
  const SurfaceModel half = Model(upper);
  ASSERT_EQ(half.Mesh(kSurfaceCell, kSurfaceMargin, mesh), "");
  ASSERT_EQ(MeasureCoverage(half, mesh, upper, CoverageOptions{}, c), "");
  EXPECT_LT(c.known_pct, whole_pct - 20.0);
  EXPECT_GT(c.unknown_cm2, 5.0);
  EXPECT_LT(c.unknown_centroid.z(), kCentre.z());

  // A run that finished with its top found but knows less than kCompleteKnownPct of the
  // surface is not complete.
  // A run asked for N planes is complete when they closed, whatever it knows.
  ExploreResult r;
  r.complete_within_reach = r.complete = true;
  ExploreResult::Coverage measured;
  measured.known_pct = c.known_pct;
  ExploreOptions options;
  ApplyCoverage(options, measured, r);
  EXPECT_TRUE(r.has_coverage);
  EXPECT_FALSE(r.complete);
  EXPECT_FALSE(r.complete_within_reach);
  measured.known_pct = 99.0;
  r.complete_within_reach = r.complete = true;
  ApplyCoverage(options, measured, r);
  EXPECT_TRUE(r.complete);
  options.max_planes = 2;
  measured.known_pct = 50.0;
  ApplyCoverage(options, measured, r);
  EXPECT_TRUE(r.complete);
  EXPECT_NE(MeasureCoverage(half, TriMesh{}, upper, CoverageOptions{}, c), "");
  EXPECT_NE(MeasureCoverage(half, mesh, {}, CoverageOptions{}, c), "");
}

// What stands on the table: its base is left out, and the strip under reach_height is out
// of reach, not unknown.
TEST(Coverage, TheBaseIsLeftOutAndTheStripAlongTheTableIsOutOfReach) {
  SurfaceModel m;
  std::vector<SurfacePoint> points;
  const double r = 0.03;
  for (int k = 0; k <= 8; ++k) {  // z = 12 to 60 mm
    const double z = 0.012 + 0.006 * k;
    for (int i = 0; i < 94; ++i) {
      const double a = 2 * kPi * i / 94;
      const Vec3 n(std::cos(a), std::sin(a), 0.0);
      points.push_back({Vec3(0.45, 0.0, z) + r * n, n, 0});
    }
  }
  for (int i = -4; i <= 4; ++i) {
    for (int j = -4; j <= 4; ++j) {
      const double x = 0.006 * i, y = 0.006 * j;
      if (std::hypot(x, y) < 0.027) points.push_back({Vec3(0.45 + x, y, 0.066), Vec3::UnitZ(), 1});
    }
  }
  for (const SurfacePoint& p : points) m.Add(p);
  TriMesh mesh;
  ASSERT_EQ(m.Mesh(kSurfaceCell, kSurfaceMargin, mesh), "");
  Coverage c;
  ASSERT_EQ(MeasureCoverage(m, mesh, points, CoverageOptions{}, c), "");
  // The side from 11 mm up and the top: about 2 pi r (66 - 11) mm + pi r^2.
  const double reachable = (2 * kPi * r * 0.055 + kPi * r * r) * 1e4;
  EXPECT_NEAR(c.area_cm2 - c.unreachable_cm2, reachable, 0.08 * reachable);
  EXPECT_NEAR(c.unreachable_cm2, 2 * kPi * r * 0.011 * 1e4, 0.3 * 2 * kPi * r * 0.011 * 1e4);
  EXPECT_GT(c.known_pct, 99.0);
}

}  // namespace
}  // namespace tactus::host::model
