// The model from contacts: contours, loft, fits, metrics against the truth, export.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>

#include "hal/sim/objects.h"
#include "host/model/export.h"
#include "host/model/fit.h"
#include "host/model/loft.h"
#include "host/model/metrics.h"
#include "host/object_files.h"

namespace tactus::host::model {
namespace {

constexpr double kPi = 3.14159265358979323846;
const Vec3 kPlace(0.45, 0.0, 0.0);  // the object's place in the world

// Noise-free contacts on the built-in cylinder (35 mm radius, 120 mm tall) at random
// angles, planes given in a shuffled order, and a few on the top.
std::vector<SurfacePoint> CylinderContacts(std::mt19937_64& rng, double noise = 0.0) {
  std::uniform_real_distribution<double> jitter(-0.01, 0.01);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::vector<SurfacePoint> out;
  const double heights[] = {0.072, 0.012, 0.117, 0.027, 0.042, 0.057, 0.087, 0.102, 0.1195};
  int plane = 0;
  for (double z : heights) {
    for (int i = 0; i < 120; ++i) {
      const double a = 2.0 * kPi * (i + 0.5 * plane) / 120 + jitter(rng);  // as followed
      const Vec3 n(std::cos(a), std::sin(a), 0.0);
      out.push_back({kPlace + 0.035 * n + Vec3(0, 0, z) + noise * gauss(rng) * n, n, plane});
    }
    ++plane;
  }
  for (int i = 0; i < 5; ++i)
    out.push_back({kPlace + Vec3(0.002 * i, 0, 0.120), Vec3::UnitZ(), kTopPlane});
  return out;
}

// Fewer samples than the command's 20,000: enough for these bounds, quick in debug builds.
MetricsOptions FewSamples() {
  MetricsOptions o;
  o.samples = 4000;
  return o;
}

sim::Scene CylinderScene(const sim::BuiltinObjects& objects) {
  sim::Scene scene;
  scene.SetObject(objects.Find("cylinder"), Iso3(Eigen::Translation3d(kPlace)));
  return scene;
}

TEST(ModelBuild, ContoursAreByHeightCounterClockwiseAndOnTheSurface) {
  std::mt19937_64 rng(1);
  Model model;
  ASSERT_EQ(BuildModel(CylinderContacts(rng), LoftOptions{}, model), "");
  ASSERT_EQ(model.contours.size(), 9u);
  for (std::size_t k = 1; k < model.contours.size(); ++k) {
    EXPECT_GT(model.contours[k].mean_z, model.contours[k - 1].mean_z);
  }
  for (const Contour& c : model.contours) {
    ASSERT_EQ(c.points.size(), 128u);
    for (std::size_t j = 0; j < c.points.size(); ++j) {
      const Vec3 d = c.points[j] - kPlace;
      // Radius linear in the angle about the contacts' centroid: exact on a circle about
      // it, and the centroid of evenly spread contacts is within a micrometre of the axis.
      EXPECT_NEAR(std::hypot(d.x(), d.y()), 0.035, 1e-7);
      const Vec3 next = c.points[(j + 1) % c.points.size()] - kPlace;
      EXPECT_GT(d.x() * next.y() - d.y() * next.x(), 0.0);  // counter-clockwise from above
    }
  }
  EXPECT_TRUE(model.top_probed);
  EXPECT_NEAR(model.top_z, 0.120, 1e-12);
}

TEST(ModelBuild, NoiseFreeCylinderModelIsWatertightAndClose) {
  std::mt19937_64 rng(2);
  LoftOptions options;
  options.base_chamfer = 0.0;  // the cylinder's base edge is sharp
  Model model;
  ASSERT_EQ(BuildModel(CylinderContacts(rng), options, model), "");
  EXPECT_TRUE(CheckMesh(model.mesh).watertight);
  const sim::BuiltinObjects objects;
  const sim::Scene scene = CylinderScene(objects);
  Metrics m;
  ASSERT_EQ(ComputeMetrics(model, scene, FewSamples(), m), "");
  EXPECT_TRUE(m.watertight);
  EXPECT_LT(m.chamfer_mm, 0.05);
  EXPECT_LT(m.hausdorff_mm, 0.6);  // the cap's rounding of the sharp top edge
  EXPECT_LT(std::abs(m.volume_error_pct), 0.5);
  EXPECT_LT(m.radius_profile_max_mm, 0.05);
}

TEST(ModelBuild, TheBaseChamferCutsTheEdgeByItsSize) {
  std::mt19937_64 rng(2);
  LoftOptions options;
  options.base_chamfer = 0.002;
  Model model;
  ASSERT_EQ(BuildModel(CylinderContacts(rng), options, model), "");
  double lowest_ring_radius = 1.0;
  for (const Vec3& v : model.mesh.vertices) {
    if (std::abs(v.z()) < 1e-12 && (v - kPlace).norm() > 0.01) {
      lowest_ring_radius = std::min(lowest_ring_radius, std::hypot(v.x() - kPlace.x(), v.y()));
    }
  }
  EXPECT_NEAR(lowest_ring_radius, 0.033, 1e-4);
  EXPECT_TRUE(CheckMesh(model.mesh).watertight);
}

TEST(ModelBuild, RefusesFewerThanTwoPlanesAndBadOptions) {
  std::vector<SurfacePoint> one;
  for (int i = 0; i < 50; ++i) {
    const double a = 2 * kPi * i / 50;
    one.push_back({Vec3(std::cos(a), std::sin(a), 0.01), Vec3(std::cos(a), std::sin(a), 0), 0});
  }
  Model model;
  EXPECT_NE(BuildModel(one, LoftOptions{}, model).find("at least two planes"), std::string::npos);
  LoftOptions bad;
  bad.segments = 2;
  EXPECT_NE(BuildModel(one, bad, model).find("segments"), std::string::npos);
}

TEST(ModelMetrics, TheTrueMeshScoresNearZeroAndAShiftedOneItsShift) {
  const sim::BuiltinObjects objects;
  const sim::Scene scene = CylinderScene(objects);
  Model truth;
  for (const auto& t : RevolveProfile(*objects.FindProfile("cylinder"), 512)) {
    const auto base = static_cast<std::uint32_t>(truth.mesh.vertices.size());
    for (const Vec3& v : t) truth.mesh.vertices.push_back(v + kPlace);
    truth.mesh.faces.push_back({base, base + 1, base + 2});
  }
  Metrics m;
  ASSERT_EQ(ComputeMetrics(truth, scene, FewSamples(), m), "");
  EXPECT_LT(m.chamfer_mm, 0.01);
  EXPECT_LT(m.hausdorff_mm, 0.05);
  EXPECT_LT(std::abs(m.volume_error_pct), 0.01);
  EXPECT_FALSE(m.watertight);  // a triangle soup: no shared vertices

  for (Vec3& v : truth.mesh.vertices) v.x() += 0.001;
  ASSERT_EQ(ComputeMetrics(truth, scene, FewSamples(), m), "");
  EXPECT_NEAR(m.hausdorff_mm, 1.0, 0.05);
  EXPECT_GT(m.chamfer_mm, 0.3);
}

TEST(ModelMetrics, TrueVolumeAboveTheTableHalvesTheSunkSphere) {
  const sim::BuiltinObjects objects;
  sim::Scene scene;
  scene.SetObject(objects.Find("sphere"), Iso3(Eigen::Translation3d(kPlace)));
  EXPECT_NEAR(TrueVolumeAboveTable(scene), 2.0 / 3.0 * kPi * 0.04 * 0.04 * 0.04, 1e-10);
  scene.SetObject(objects.Find("rounded_box"), Iso3(Eigen::Translation3d(kPlace)));
  EXPECT_NEAR(TrueVolumeAboveTable(scene), objects.Find("rounded_box")->Volume(), 1e-15);
}

TEST(ModelFit, SphereCircleAndCylinderRecoverTheirParametersFromNoisyPoints) {
  std::mt19937_64 rng(9);
  std::normal_distribution<double> noise(0.0, 5e-5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Vec3 centre(0.41, -0.02, 0.3);
  std::vector<Vec3> sphere, circle, cylinder, normals;
  const Vec3 axis = Vec3(0.1, -0.05, 1.0).normalized();
  const Vec3 e1 = axis.unitOrthogonal(), e2 = axis.cross(e1);
  for (int i = 0; i < 2000; ++i) {
    const Vec3 d = Vec3(u(rng), u(rng), std::abs(u(rng))).normalized();  // a cap, as touched
    sphere.push_back(centre + (0.02 + noise(rng)) * d);
    const double a = kPi * u(rng);
    circle.push_back(Vec3(0.1 + (0.03 + noise(rng)) * std::cos(a),
                          0.2 + (0.03 + noise(rng)) * std::sin(a), 0.0));
    const Vec3 radial = std::cos(a) * e1 + std::sin(a) * e2;
    cylinder.push_back(centre + 0.05 * u(rng) * axis + (0.035 + noise(rng)) * radial);
    normals.push_back(radial);
  }
  const SphereFit s = FitSphere(sphere);
  ASSERT_TRUE(s.ok);
  EXPECT_LT((s.centre - centre).norm(), 2e-5);
  EXPECT_NEAR(s.radius, 0.02, 2e-5);
  EXPECT_NEAR(s.rms, 5e-5, 5e-6);
  const CircleFit c = FitCircle(circle);
  ASSERT_TRUE(c.ok);
  EXPECT_NEAR(c.cx, 0.1, 1e-5);
  EXPECT_NEAR(c.cy, 0.2, 1e-5);
  EXPECT_NEAR(c.radius, 0.03, 1e-5);
  const CylinderFit y = FitCylinder(cylinder, normals);
  ASSERT_TRUE(y.ok);
  EXPECT_GT(y.axis.dot(axis), std::cos(1e-3));
  EXPECT_NEAR(y.radius, 0.035, 1e-5);
  const Vec3 off = y.point - centre;
  EXPECT_LT((off - off.dot(axis) * axis).norm(), 2e-5);
}

TEST(ModelExport, EveryFormatReadsBackThroughAssimpWithTheSameSolid) {
  std::mt19937_64 rng(4);
  Model model;
  ASSERT_EQ(BuildModel(CylinderContacts(rng), LoftOptions{}, model), "");
  const double volume_mm3 = model.mesh.Volume() * 1e9;
  const auto dir = std::filesystem::temp_directory_path() / "tactus_model_export_test";
  std::filesystem::create_directories(dir);
  for (MeshFormat f : {MeshFormat::kStl, MeshFormat::kObj, MeshFormat::kPly, MeshFormat::kGlb}) {
    std::string bytes;
    ASSERT_EQ(ExportMesh(model.mesh, f, bytes), "");
    const std::string path = (dir / (std::string("model") + Extension(f))).string();
    std::ofstream(path, std::ios::binary) << bytes;
    TriMesh back;
    ASSERT_EQ(ImportMesh(path, back), "") << path;
    EXPECT_EQ(back.faces.size(), model.mesh.faces.size()) << path;
    EXPECT_NEAR(back.Volume(), volume_mm3, 1e-4 * volume_mm3) << path;
    EXPECT_TRUE(CheckMesh(back).watertight) << path;
  }
  std::filesystem::remove_all(dir);
  MeshFormat f = MeshFormat::kStl;
  EXPECT_TRUE(ParseMeshFormat("gltf", f));
  EXPECT_EQ(f, MeshFormat::kGlb);
  EXPECT_FALSE(ParseMeshFormat("dxf", f));
}

}  // namespace
}  // namespace tactus::host::model
