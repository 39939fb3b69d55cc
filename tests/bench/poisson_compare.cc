// Issue 24, item 1: the surface model's mesh (host/model/surface_model.h, what surface.stl
// is) against Open3D's screened Poisson reconstruction (Kazhdan and Hoppe 2013, Debian's
// libopen3d-dev) on the same oriented contacts of a run folder, each measured against the
// simulated truth with the same metrics (host/model/metrics.h). Prints one markdown row per
// run and method.
//
//   build/host-release/tests/bench/poisson_compare [--depth D]... [--check] RUN_DIR...
//
// Poisson is given the contacts (points and the object's outward normals) at each octree
// depth asked (default 8 and 9), as they are ("poisson dN"), trimmed of its vertices of
// the lowest 2 % density (the usual cleaning of a Poisson surface, "trim": no longer closed),
// and with the table the object stands on added as the robot knows it ("+table": points
// every 2 mm on the table under the convex hull of the lowest ring of contacts, normal down).
// --check: exit 1 unless every run gave every row (a smoke test for ctest).
#include <open3d/geometry/PointCloud.h>
#include <open3d/geometry/TriangleMesh.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "hal/sim/objects.h"
#include "host/model/metrics.h"
#include "host/model/surface_model.h"
#include "host/object_files.h"
#include "host/run_folder.h"
#include "host/run_reader.h"

namespace {

// m, world: the rig's table, as `tactus explore` models it (below it is outside).
constexpr double kTableZ = 0.0;

using tactus::Vec3;
namespace model = tactus::host::model;

constexpr double kTrimQuantile = 0.02;   // the lowest-density share of vertices dropped
constexpr double kTableSpacing = 0.002;  // m between the added table points
constexpr double kLowestRing = 0.003;    // m above the lowest contact: its ring

struct Row {
  std::string method;
  model::Metrics metrics;
  std::size_t triangles = 0;
  double ms = 0.0;
  std::string problem;
};

// Andrew's monotone chain: the convex hull of 2-D points, counter-clockwise.
std::vector<Eigen::Vector2d> Hull(std::vector<Eigen::Vector2d> p) {
  std::sort(p.begin(), p.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  if (p.size() < 3) return p;
  auto cross = [](const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
  };
  std::vector<Eigen::Vector2d> h(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross(h[k - 2], h[k - 1], p[i - 1]) <= 0) --k;
    h[k++] = p[i - 1];
  }
  h.resize(k - 1);
  return h;
}

bool InsideHull(const std::vector<Eigen::Vector2d>& h, const Eigen::Vector2d& q) {
  if (h.size() < 3) return false;
  for (std::size_t i = 0; i < h.size(); ++i) {
    const Eigen::Vector2d& a = h[i];
    const Eigen::Vector2d& b = h[(i + 1) % h.size()];
    if ((b.x() - a.x()) * (q.y() - a.y()) - (b.y() - a.y()) * (q.x() - a.x()) < 0) return false;
  }
  return true;
}

// The table under the lowest ring of contacts, as oriented points (normal down: the face
// the object stands on).
void AddTable(const std::vector<model::SurfacePoint>& points, double table_z,
              open3d::geometry::PointCloud& cloud) {
  double lowest = 1e300;
  for (const model::SurfacePoint& p : points) lowest = std::min(lowest, p.point.z());
  std::vector<Eigen::Vector2d> ring;
  for (const model::SurfacePoint& p : points)
    if (p.point.z() <= lowest + kLowestRing) ring.push_back(p.point.head<2>());
  const std::vector<Eigen::Vector2d> hull = Hull(ring);
  if (hull.size() < 3) return;
  Eigen::Vector2d lo = hull[0], hi = hull[0];
  for (const Eigen::Vector2d& q : hull) {
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
  }
  const auto nx = static_cast<int>((hi.x() - lo.x()) / kTableSpacing);
  const auto ny = static_cast<int>((hi.y() - lo.y()) / kTableSpacing);
  for (int ix = 0; ix <= nx; ++ix) {
    for (int iy = 0; iy <= ny; ++iy) {
      const double x = lo.x() + ix * kTableSpacing, y = lo.y() + iy * kTableSpacing;
      if (!InsideHull(hull, {x, y})) continue;
      cloud.points_.emplace_back(x, y, table_z);
      cloud.normals_.emplace_back(0.0, 0.0, -1.0);
    }
  }
}

model::TriMesh FromOpen3d(const open3d::geometry::TriangleMesh& m) {
  model::TriMesh out;
  out.vertices.reserve(m.vertices_.size());
  for (const Eigen::Vector3d& v : m.vertices_) out.vertices.push_back(v);
  out.faces.reserve(m.triangles_.size());
  for (const Eigen::Vector3i& t : m.triangles_) {
    out.faces.push_back({static_cast<std::uint32_t>(t.x()), static_cast<std::uint32_t>(t.y()),
                         static_cast<std::uint32_t>(t.z())});
  }
  return out;
}

Row Measure(const std::string& method, const model::TriMesh& mesh, double ms,
            const tactus::sim::Scene& scene, const model::TruthSurface& truth) {
  Row row;
  row.method = method;
  row.triangles = mesh.faces.size();
  row.ms = ms;
  model::Model m;
  m.mesh = mesh;
  model::MetricsOptions options;
  row.problem = model::ComputeMetrics(m, scene, options, row.metrics, &truth);
  return row;
}

double MsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

std::vector<Row> PoissonRows(const std::vector<model::SurfacePoint>& points, int depth, bool table,
                             const tactus::sim::Scene& scene, const model::TruthSurface& truth) {
  open3d::geometry::PointCloud cloud;
  for (const model::SurfacePoint& p : points) {
    cloud.points_.push_back(p.point);
    cloud.normals_.push_back(p.normal);
  }
  if (table) AddTable(points, kTableZ, cloud);
  const auto t0 = std::chrono::steady_clock::now();
  auto [mesh, density] = open3d::geometry::TriangleMesh::CreateFromPointCloudPoisson(
      cloud, static_cast<size_t>(depth));
  const double ms = MsSince(t0);
  const std::string name = "poisson d" + std::to_string(depth) + (table ? " +table" : "");
  std::vector<Row> rows;
  rows.push_back(Measure(name, FromOpen3d(*mesh), ms, scene, truth));
  if (!density.empty()) {
    std::vector<double> sorted = density;
    std::sort(sorted.begin(), sorted.end());
    const double cut =
        sorted[static_cast<std::size_t>(kTrimQuantile * static_cast<double>(sorted.size() - 1))];
    std::vector<bool> drop(density.size());
    for (std::size_t i = 0; i < density.size(); ++i) drop[i] = density[i] < cut;
    mesh->RemoveVerticesByMask(drop);
    rows.push_back(Measure(name + " trim", FromOpen3d(*mesh), ms, scene, truth));
  }
  return rows;
}

std::string Genus(const model::Metrics& m) {
  return (m.model_genus < 0 ? std::string("-") : std::to_string(m.model_genus)) + " / " +
         (m.true_genus < 0 ? std::string("-") : std::to_string(m.true_genus));
}

int Usage() {
  std::fprintf(stderr, "usage: poisson_compare [--depth D]... [--check] RUN_DIR...\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<int> depths;
  std::vector<std::string> runs;
  bool check = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--depth" && i + 1 < argc) {
      char* end = nullptr;
      const long d = std::strtol(argv[++i], &end, 10);
      if (*end != '\0' || d < 4 || d > 12) {
        std::fprintf(stderr, "poisson_compare: --depth takes 4 to 12, not %s\n", argv[i]);
        return 2;
      }
      depths.push_back(static_cast<int>(d));
    } else if (a == "--check") {
      check = true;
    } else if (!a.empty() && a[0] == '-') {
      return Usage();
    } else {
      runs.push_back(a);
    }
  }
  if (runs.empty()) return Usage();
  if (depths.empty()) depths = {8, 9};

  std::printf(
      "| run | method | contacts | triangles | ms | watertight | chamfer mm | hausdorff mm | "
      "p95 mm | volume %% | F 1 mm | F 5 mm | IoU | genus model / true |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  static tactus::host::ObjectStore objects;
  int failures = 0;
  for (const std::string& dir : runs) {
    tactus::host::RunInfo info;
    std::vector<model::SurfacePoint> points;
    std::string problem = tactus::host::ReadRunSummary(dir + "/summary.json", info);
    if (problem.empty()) problem = tactus::host::ReadContactsCsv(dir + "/contacts.csv", points);
    const tactus::sim::Shape* shape = nullptr;
    if (problem.empty()) problem = tactus::host::ResolveObject(info.object, objects, shape);
    if (!problem.empty()) {
      std::fprintf(stderr, "poisson_compare: %s: %s\n", dir.c_str(), problem.c_str());
      ++failures;
      continue;
    }
    tactus::sim::Scene scene;
    scene.SetObject(shape, tactus::host::WorldFromObject(info));
    model::TruthSurface truth;
    problem = model::ContourTruth(scene, 0.001, truth);
    if (!problem.empty()) {
      std::fprintf(stderr, "poisson_compare: %s: the true surface: %s\n", dir.c_str(),
                   problem.c_str());
      ++failures;
      continue;
    }
    std::vector<Row> rows;
    {
      const auto t0 = std::chrono::steady_clock::now();
      model::SurfaceModel surface;
      model::TriMesh mesh;
      const std::string no_mesh = model::BuildSurface(points, kTableZ, surface, mesh);
      const double ms = MsSince(t0);
      if (no_mesh.empty()) {
        rows.push_back(Measure("surface model", mesh, ms, scene, truth));
      } else {
        rows.push_back({"surface model", {}, 0, ms, no_mesh});
      }
    }
    for (int d : depths) {
      for (bool table : {false, true}) {
        for (Row& r : PoissonRows(points, d, table, scene, truth)) rows.push_back(std::move(r));
      }
    }
    for (const Row& r : rows) {
      if (!r.problem.empty()) {
        std::printf("| %s | %s | %zu | - | %.0f | %s |\n", info.object.c_str(), r.method.c_str(),
                    points.size(), r.ms, r.problem.c_str());
        ++failures;
        continue;
      }
      const model::Metrics& m = r.metrics;
      char iou[32] = "-";
      if (m.iou >= 0.0) std::snprintf(iou, sizeof iou, "%.3f", m.iou);
      std::printf(
          "| %s | %s | %zu | %zu | %.0f | %s | %.3f | %.2f | %.3f | %+.1f | %.3f | %.3f | %s | %s "
          "|\n",
          info.object.c_str(), r.method.c_str(), points.size(), r.triangles, r.ms,
          m.watertight ? "yes" : "no", m.chamfer_mm, m.hausdorff_mm, m.p95_mm, m.volume_error_pct,
          m.fscore_1mm, m.fscore_5mm, iou, Genus(m).c_str());
    }
    std::fflush(stdout);
  }
  if (check && failures > 0) {
    std::fprintf(stderr, "poisson_compare: %d runs or rows failed\n", failures);
    return 1;
  }
  return 0;
}
