#include "host/model/metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "hal/sim/sdf_mesher.h"
#include "host/model/fit.h"
#include "host/model/mesh_distance.h"
#include "host/model/mesh_inside.h"
#include "host/model/topology.h"

namespace tactus::host::model {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTruthCell = 0.001;  // m, the true surface's contour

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

// The true object's box in the world, `margin` wider, not below the table by more than it.
void TruthBox(const sim::Scene& scene, double margin, Vec3& lo, Vec3& hi) {
  const sim::Bounds box = scene.object()->Box();
  lo = Vec3::Constant(std::numeric_limits<double>::infinity());
  hi = -lo;
  for (int c = 0; c < 8; ++c) {
    const Vec3 corner((c & 1) ? box.upper.x() : box.lower.x(),
                      (c & 2) ? box.upper.y() : box.lower.y(),
                      (c & 4) ? box.upper.z() : box.lower.z());
    const Vec3 w = scene.world_from_object() * corner;
    lo = lo.cwiseMin(w);
    hi = hi.cwiseMax(w);
  }
  lo -= Vec3::Constant(margin);
  hi += Vec3::Constant(margin);
  if (scene.has_table) lo.z() = std::max(lo.z(), scene.table_z - margin);
}

// `count` points uniformly over the true surface: area-uniform on its contour, each moved
// onto the exact surface along the distance's gradient.
std::vector<Vec3> SampleTruth(const sim::Scene& scene, const TruthSurface& truth, std::size_t count,
                              std::mt19937_64& rng) {
  std::vector<Vec3> out = truth.contour.SampleSurface(count, rng);
  for (Vec3& p : out) {
    Vec3 q;
    ClippedDistance(scene, p, &q);
    p = q;
  }
  return out;
}

double Percentile(std::vector<double> v, double fraction) {
  if (v.empty()) return 0.0;
  const auto k = static_cast<std::size_t>(fraction * static_cast<double>(v.size() - 1));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

double FScore(const std::vector<double>& model_to_truth, const std::vector<double>& truth_to_model,
              double threshold) {
  auto share = [&](const std::vector<double>& d) {
    if (d.empty()) return 0.0;
    const auto n = std::count_if(d.begin(), d.end(), [&](double x) { return x <= threshold; });
    return static_cast<double>(n) / static_cast<double>(d.size());
  };
  const double precision = share(model_to_truth), recall = share(truth_to_model);
  return precision + recall > 0.0 ? 2.0 * precision * recall / (precision + recall) : 0.0;
}

// Uniform points in the box round both solids: the share inside both over the share inside
// either. The truth's inside is its grid's (within a small fraction of a millimetre of the
// exact surface, far below the sampling's own error, and without a distance query a point).
double IntersectionOverUnion(const TriMesh& mesh, const TruthSurface& truth, std::size_t count,
                             std::mt19937_64& rng) {
  const MeshInside inside(mesh, 0.004);
  const Vec3 far = truth.grid.Position(truth.grid.nx - 1, truth.grid.ny - 1, truth.grid.nz - 1);
  const Vec3 lo = truth.grid.origin.cwiseMin(inside.lower());
  const Vec3 hi = far.cwiseMax(inside.upper());
  std::uniform_real_distribution<double> ux(lo.x(), hi.x()), uy(lo.y(), hi.y()), uz(lo.z(), hi.z());
  std::size_t both = 0, either = 0;
  for (std::size_t n = 0; n < count; ++n) {
    const Vec3 p(ux(rng), uy(rng), uz(rng));
    const bool in_model = inside.Inside(p);
    const bool in_truth = truth.Inside(p);
    both += in_model && in_truth ? 1 : 0;
    either += in_model || in_truth ? 1 : 0;
  }
  return either > 0 ? static_cast<double>(both) / static_cast<double>(either) : 0.0;
}

}  // namespace

bool TruthSurface::Inside(const Vec3& p) const {
  if (values.size() != grid.size() || grid.nx < 2 || grid.ny < 2 || grid.nz < 2) return false;
  const Vec3 g = (p - grid.origin) / grid.cell;
  const long i = static_cast<long>(std::floor(g.x())), j = static_cast<long>(std::floor(g.y())),
             k = static_cast<long>(std::floor(g.z()));
  if (i < 0 || j < 0 || k < 0 || i >= grid.nx - 1 || j >= grid.ny - 1 || k >= grid.nz - 1)
    return false;
  const double fx = g.x() - static_cast<double>(i), fy = g.y() - static_cast<double>(j),
               fz = g.z() - static_cast<double>(k);
  double v = 0.0;
  for (int c = 0; c < 8; ++c) {
    const long di = c & 1, dj = (c >> 1) & 1, dk = (c >> 2) & 1;
    const double w =
        (di != 0 ? fx : 1.0 - fx) * (dj != 0 ? fy : 1.0 - fy) * (dk != 0 ? fz : 1.0 - fz);
    v += w * values[grid.Index(i + di, j + dj, k + dk)];
  }
  return v < 0.0;
}

std::string ContourTruth(const sim::Scene& scene, double cell, TruthSurface& out) {
  out = TruthSurface{};
  if (scene.object() == nullptr) return "no true object";
  if (!(cell > 0.0)) return "the cell must be positive";
  constexpr double kMaxPoints = 40e6;
  Vec3 lo, hi;
  TruthBox(scene, 0.0, lo, hi);
  const Vec3 size = hi - lo;
  // Two cells of outside round the box (and under the table: the clipped distance is
  // positive there).
  cell = std::max(cell, std::cbrt(((size.array() + 4.0 * cell).prod()) / kMaxPoints));
  sim::GridSpec grid;
  grid.cell = cell;
  grid.origin = lo - Vec3::Constant(2.0 * cell);
  grid.nx = static_cast<long>(std::ceil((size.x() + 4.0 * cell) / cell)) + 1;
  grid.ny = static_cast<long>(std::ceil((size.y() + 4.0 * cell) / cell)) + 1;
  grid.nz = static_cast<long>(std::ceil((size.z() + 4.0 * cell) / cell)) + 1;
  sim::IndexedMesh contour;
  sim::MeshSampled(
      grid, [&](const Vec3& p) { return ClippedDistance(scene, p, nullptr); }, 4, contour,
      &out.values);
  out.grid = grid;
  if (contour.faces.empty()) return "the object encloses nothing above the table";
  out.contour.vertices = std::move(contour.vertices);
  out.contour.faces = std::move(contour.faces);
  out.genus = MeshTopology(out.contour).genus;
  return "";
}

long TrueGenus(const sim::Scene& scene, double cell) {
  TruthSurface truth;
  return ContourTruth(scene, cell, truth).empty() ? truth.genus : -1;
}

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
                           const MetricsOptions& options, Metrics& out, const TruthSurface* truth) {
  out = Metrics{};
  if (scene.object() == nullptr) return "no true object to compare with";
  if (model.mesh.faces.empty()) return "the model has no mesh";
  TruthSurface own;
  if (truth == nullptr) {
    const std::string problem = ContourTruth(scene, kTruthCell, own);
    if (!problem.empty()) return "the true surface: " + problem;
    truth = &own;
  }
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
  const std::vector<Vec3> on_truth = SampleTruth(scene, *truth, options.samples, rng);
  if (on_truth.empty()) return "could not sample the true surface";
  std::vector<double> all, model_to_truth, truth_to_model;
  all.reserve(on_model.size() + on_truth.size());
  model_to_truth.reserve(on_model.size());
  truth_to_model.reserve(on_truth.size());
  double sum_mt = 0.0, sum_tm = 0.0;
  double worst = -1.0;
  for (const Vec3& p : on_model) {
    const double d = std::abs(ClippedDistance(scene, p, nullptr));
    sum_mt += d;
    all.push_back(d);
    model_to_truth.push_back(d);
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
    truth_to_model.push_back(d);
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
  out.fscore_1mm = FScore(model_to_truth, truth_to_model, 1e-3);
  out.fscore_5mm = FScore(model_to_truth, truth_to_model, 5e-3);
  const Topology topology = MeshTopology(model.mesh);
  out.model_genus = topology.genus;
  out.true_genus = truth->genus;
  if (topology.closed)
    out.iou = IntersectionOverUnion(model.mesh, *truth, options.volume_samples, rng);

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
      const double true_radius = shape->SectionRadius((object_from_world * c.centroid).z());
      if (!fit.ok || true_radius < 0.0) continue;
      const double e = (fit.radius - true_radius) * 1e3;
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
