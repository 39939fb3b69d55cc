#include "host/model/metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "host/model/fit.h"
#include "host/model/mesh_distance.h"

namespace tactus::host::model {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Signed distance to the object clipped by the table (negative inside), world frame, and
// the closest point of that surface.
double ClippedDistance(const sim::Scene& scene, const Vec3& p, Vec3* closest) {
  const sim::SurfaceQuery q = scene.QueryObject(p);
  const double below = scene.table_z - p.z();  // > 0 under the table top
  if (!scene.has_table || q.distance >= below) {
    if (closest != nullptr) *closest = p - q.distance * q.normal;
    return q.distance;
  }
  if (closest != nullptr) *closest = Vec3(p.x(), p.y(), scene.table_z);
  return below;
}

// Upright: the object's z axis is the world's (placed on the table, turned about z).
bool Upright(const sim::Scene& scene) {
  return scene.world_from_object().linear()(2, 2) > 1.0 - 1e-9;
}

// `count` points uniformly over the true surface: uniform points in a thin shell about it,
// projected onto it.
std::vector<Vec3> SampleTruth(const sim::Scene& scene, std::size_t count, std::mt19937_64& rng) {
  const sim::Bounds box = scene.object()->Box();
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (int c = 0; c < 8; ++c) {
    const Vec3 corner((c & 1) ? box.upper.x() : box.lower.x(),
                      (c & 2) ? box.upper.y() : box.lower.y(),
                      (c & 4) ? box.upper.z() : box.lower.z());
    const Vec3 w = scene.world_from_object() * corner;
    lo = lo.cwiseMin(w);
    hi = hi.cwiseMax(w);
  }
  constexpr double kShell = 3e-4;  // m, half-thickness
  lo -= Vec3::Constant(2.0 * kShell);
  hi += Vec3::Constant(2.0 * kShell);
  if (scene.has_table) lo.z() = std::max(lo.z(), scene.table_z - 2.0 * kShell);
  std::uniform_real_distribution<double> ux(lo.x(), hi.x()), uy(lo.y(), hi.y()), uz(lo.z(), hi.z());
  std::vector<Vec3> out;
  out.reserve(count);
  // Enough tries for any shape that fills a tenth of a millimetre shell of its box.
  const std::size_t max_tries = count * 20000;
  for (std::size_t tries = 0; out.size() < count && tries < max_tries; ++tries) {
    const Vec3 p(ux(rng), uy(rng), uz(rng));
    Vec3 q;
    if (std::abs(ClippedDistance(scene, p, &q)) < kShell) out.push_back(q);
  }
  return out;
}

double Percentile(std::vector<double> v, double fraction) {
  if (v.empty()) return 0.0;
  const auto k = static_cast<std::size_t>(fraction * static_cast<double>(v.size() - 1));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

}  // namespace

double TrueVolumeAboveTable(const sim::Scene& scene) {
  const sim::Shape* shape = scene.object();
  if (shape == nullptr || !Upright(scene)) return -1.0;
  const sim::Bounds box = shape->Box();
  // The table's height in the object's frame.
  const double table = scene.has_table ? scene.table_z - scene.world_from_object().translation().z()
                                       : -std::numeric_limits<double>::infinity();
  if (shape->SectionRadius(0.5 * (box.lower.z() + box.upper.z())) >= 0.0) {
    // pi * integral of r(z)^2 above the table, Simpson's rule on 0.02 mm steps.
    const double z0 = std::max(box.lower.z(), table), z1 = box.upper.z();
    if (!(z1 > z0)) return 0.0;
    const int steps = 2 * static_cast<int>(std::ceil((z1 - z0) / 4e-5));
    const double h = (z1 - z0) / steps;
    double sum = 0.0;
    for (int i = 0; i <= steps; ++i) {
      const double r = std::max(0.0, shape->SectionRadius(z0 + i * h));
      const double w = (i == 0 || i == steps) ? 1.0 : (i % 2 == 1 ? 4.0 : 2.0);
      sum += w * r * r;
    }
    return kPi * sum * h / 3.0;
  }
  if (box.lower.z() >= table - 1e-9) return shape->Volume();
  return -1.0;
}

std::string ComputeMetrics(const Model& model, const sim::Scene& scene,
                           const MetricsOptions& options, Metrics& out) {
  out = Metrics{};
  if (scene.object() == nullptr) return "no true object to compare with";
  if (model.mesh.faces.empty()) return "the model has no mesh";
  std::mt19937_64 rng(options.seed);
  const MeshCheck check = CheckMesh(model.mesh);
  out.watertight = check.watertight;
  out.boundary_edges = check.boundary_edges;
  out.model_volume_ml = model.mesh.Volume() * 1e6;
  const double true_volume = TrueVolumeAboveTable(scene);
  out.true_volume_ml = true_volume > 0.0 ? true_volume * 1e6 : -1.0;
  out.volume_error_pct = true_volume > 0.0
                             ? (out.model_volume_ml - out.true_volume_ml) / out.true_volume_ml * 100
                             : std::numeric_limits<double>::quiet_NaN();

  const std::vector<Vec3> on_model = model.mesh.SampleSurface(options.samples, rng);
  const std::vector<Vec3> on_truth = SampleTruth(scene, options.samples, rng);
  if (on_truth.empty()) return "could not sample the true surface";
  std::vector<double> all;
  all.reserve(on_model.size() + on_truth.size());
  double sum_mt = 0.0, sum_tm = 0.0;
  double worst = -1.0;
  for (const Vec3& p : on_model) {
    const double d = std::abs(ClippedDistance(scene, p, nullptr));
    sum_mt += d;
    all.push_back(d);
    if (d > worst) {
      worst = d;
      out.worst_at = p;
    }
  }
  const MeshDistance to_mesh(model.mesh, 0.004);
  for (const Vec3& p : on_truth) {
    const double d = to_mesh.Distance(p);
    sum_tm += d;
    all.push_back(d);
    if (d > worst) {
      worst = d;
      out.worst_at = p;
    }
  }
  out.samples = on_model.size();
  out.model_to_truth_mean_mm = sum_mt / double(on_model.size()) * 1e3;
  out.truth_to_model_mean_mm = sum_tm / double(on_truth.size()) * 1e3;
  out.chamfer_mm = 0.5 * (out.model_to_truth_mean_mm + out.truth_to_model_mean_mm);
  out.hausdorff_mm = *std::max_element(all.begin(), all.end()) * 1e3;
  out.p95_mm = Percentile(all, 0.95) * 1e3;

  // Radius profile: each contour's circle against the true section at its mean height.
  out.contours = model.contours.size();
  const sim::Shape* shape = scene.object();
  const Iso3 object_from_world = scene.world_from_object().inverse();
  if (Upright(scene) &&
      shape->SectionRadius(0.5 * (shape->Box().lower.z() + shape->Box().upper.z())) >= 0.0) {
    double sum2 = 0.0, worst_radius = 0.0;
    std::size_t n = 0;
    for (const Contour& c : model.contours) {
      std::vector<Vec3> pts;
      pts.reserve(c.points.size());
      for (const Vec3& p : c.points) pts.push_back(object_from_world * p);
      const CircleFit fit = FitCircle(pts);
      const double truth = shape->SectionRadius((object_from_world * c.centroid).z());
      if (!fit.ok || truth < 0.0) continue;
      const double e = (fit.radius - truth) * 1e3;
      sum2 += e * e;
      worst_radius = std::max(worst_radius, std::abs(e));
      ++n;
    }
    if (n > 0) {
      out.radius_profile_rms_mm = std::sqrt(sum2 / double(n));
      out.radius_profile_max_mm = worst_radius;
    }
  }
  return "";
}

}  // namespace tactus::host::model
