#include "host/model_files.h"

#include <cmath>
#include <sstream>

#include "host/model/export.h"
#include "host/model/fit.h"
#include "host/model/surface_model.h"

namespace tactus::host {
namespace {

std::string Number(double v) {
  if (!std::isfinite(v)) return "null";
  std::ostringstream o;
  o.precision(6);
  o << v;
  return o.str();
}

std::string Contours(const model::Model& m) {
  std::ostringstream o;
  o.precision(9);
  o << "contour,plane,contacts,segment,x_mm,y_mm,z_mm,nx,ny,nz\n";
  for (std::size_t k = 0; k < m.contours.size(); ++k) {
    const model::Contour& c = m.contours[k];
    for (std::size_t j = 0; j < c.points.size(); ++j) {
      const Vec3 p = c.points[j] * 1e3;
      const Vec3& n = c.normals[j];
      o << k << ',' << c.plane << ',' << c.contacts << ',' << j << ',' << p.x() << ',' << p.y()
        << ',' << p.z() << ',' << n.x() << ',' << n.y() << ',' << n.z() << '\n';
    }
  }
  return o.str();
}

std::string Vector(const Vec3& v, double scale) {
  std::ostringstream o;  // not operator+: GCC 12's -Wrestrict misfires on that chain
  o << '[' << Number(v.x() * scale) << ", " << Number(v.y() * scale) << ", "
    << Number(v.z() * scale) << ']';
  return o.str();
}

std::string Primitives(const std::vector<model::SurfacePoint>& points, const model::Model& m) {
  std::vector<Vec3> wall, normals;
  for (const model::SurfacePoint& p : points) {
    if (p.plane == model::kTopPlane || p.plane == model::kNoPlane) continue;
    wall.push_back(p.point);
    normals.push_back(p.normal);
  }
  std::vector<Vec3> all;
  all.reserve(points.size());
  for (const model::SurfacePoint& p : points) all.push_back(p.point);
  const model::SphereFit sphere = model::FitSphere(all);
  const model::CylinderFit cylinder = model::FitCylinder(wall, normals);
  std::ostringstream o;
  o << "{\n  \"units\": \"mm\",\n";
  o << "  \"sphere\": {\"ok\": " << (sphere.ok ? "true" : "false")
    << ", \"centre\": " << Vector(sphere.centre, 1e3)
    << ", \"radius\": " << Number(sphere.radius * 1e3) << ", \"rms\": " << Number(sphere.rms * 1e3)
    << "},\n";
  o << "  \"cylinder\": {\"ok\": " << (cylinder.ok ? "true" : "false")
    << ", \"axis_point\": " << Vector(cylinder.point, 1e3)
    << ", \"axis\": " << Vector(cylinder.axis, 1.0)
    << ", \"radius\": " << Number(cylinder.radius * 1e3)
    << ", \"rms\": " << Number(cylinder.rms * 1e3) << "},\n";
  o << "  \"circles\": [";
  for (std::size_t k = 0; k < m.contours.size(); ++k) {
    const model::CircleFit c = model::FitCircle(m.contours[k].points);
    o << (k ? ",\n    " : "\n    ") << "{\"z\": " << Number(m.contours[k].mean_z * 1e3)
      << ", \"centre\": [" << Number(c.cx * 1e3) << ", " << Number(c.cy * 1e3)
      << "], \"radius\": " << Number(c.radius * 1e3) << ", \"rms\": " << Number(c.rms * 1e3) << "}";
  }
  o << "\n  ]\n}\n";
  return o.str();
}

}  // namespace

ModelFileOptions ModelOptionsFrom(const HostConfig& config) {
  ModelFileOptions o;
  o.loft.segments = static_cast<int>(config.model.segments);
  o.loft.subdivisions = static_cast<int>(config.model.subdivisions);
  o.loft.base_chamfer = config.model.base_chamfer_mm * 1e-3;
  o.metrics.samples = static_cast<std::size_t>(config.model.samples);
  return o;
}

std::vector<model::SurfacePoint> ModelPoints(const ExploreResult& result) {
  std::vector<model::SurfacePoint> points;
  points.reserve(result.contacts.size());
  for (const RecordedContact& c : result.contacts) {
    int plane = static_cast<int>(c.contact.plane);
    if (c.contact.plane == explore::Explorer::kTopPlane) plane = model::kTopPlane;
    if (c.contact.plane == explore::HostMission::kHostPlane) plane = model::kNoPlane;
    points.push_back({c.contact.point, c.contact.normal, plane});
  }
  return points;
}

std::string MetricsJson(const model::Metrics& m, const model::Metrics* surface) {
  std::ostringstream o;
  auto known = [](double v) { return v >= 0.0 ? Number(v) : std::string("null"); };
  auto genus = [](long g) { return g >= 0 ? std::to_string(g) : std::string("null"); };
  o << "{\n"
    << "  \"chamfer_mm\": " << Number(m.chamfer_mm) << ",\n"
    << "  \"hausdorff_mm\": " << Number(m.hausdorff_mm) << ",\n"
    << "  \"p95_mm\": " << Number(m.p95_mm) << ",\n"
    << "  \"hausdorff_at_mm\": " << Vector(m.worst_at, 1e3) << ",\n"
    << "  \"model_to_truth_mean_mm\": " << Number(m.model_to_truth_mean_mm) << ",\n"
    << "  \"truth_to_model_mean_mm\": " << Number(m.truth_to_model_mean_mm) << ",\n"
    << "  \"volume_error_pct\": " << Number(m.volume_error_pct) << ",\n"
    << "  \"model_volume_ml\": " << Number(m.model_volume_ml) << ",\n"
    << "  \"true_volume_ml\": " << known(m.true_volume_ml) << ",\n"
    << "  \"watertight\": " << (m.watertight ? "true" : "false") << ",\n"
    << "  \"boundary_edges\": " << m.boundary_edges << ",\n"
    << "  \"radius_profile_rms_mm\": " << known(m.radius_profile_rms_mm) << ",\n"
    << "  \"radius_profile_max_mm\": " << known(m.radius_profile_max_mm) << ",\n"
    << "  \"contours\": " << m.contours << ",\n"
    << "  \"samples_each_way\": " << m.samples << ",\n"
    << "  \"fscore_1mm\": " << Number(m.fscore_1mm) << ",\n"
    << "  \"fscore_5mm\": " << Number(m.fscore_5mm) << ",\n"
    << "  \"iou\": " << known(m.iou) << ",\n"
    << "  \"model_genus\": " << genus(m.model_genus) << ",\n"
    << "  \"true_genus\": " << genus(m.true_genus);
  if (surface != nullptr) {  // the unordered-cloud reconstruction, surface.stl
    o << ",\n  \"surface_chamfer_mm\": " << Number(surface->chamfer_mm)
      << ",\n  \"surface_hausdorff_mm\": " << Number(surface->hausdorff_mm)
      << ",\n  \"surface_p95_mm\": " << Number(surface->p95_mm)
      << ",\n  \"surface_volume_error_pct\": " << Number(surface->volume_error_pct)
      << ",\n  \"surface_watertight\": " << (surface->watertight ? "true" : "false")
      << ",\n  \"surface_fscore_1mm\": " << Number(surface->fscore_1mm)
      << ",\n  \"surface_fscore_5mm\": " << Number(surface->fscore_5mm)
      << ",\n  \"surface_iou\": " << known(surface->iou)
      << ",\n  \"surface_genus\": " << genus(surface->model_genus);
  }
  o << "\n}\n";
  return o.str();
}

namespace {

// surface.stl and, with a truth, surface_metrics.json (metrics.json's keys, of the surface
// model's mesh) for a run whose loft cannot be built.
std::string SurfaceOnlyFiles(const sim::Scene* truth, const ModelFileOptions& options,
                             ModelOutputs& out) {
  std::string bytes;
  std::string problem = model::ExportMesh(out.surface, model::MeshFormat::kStl, bytes);
  if (!problem.empty()) return problem;
  out.files.emplace_back("surface.stl", std::move(bytes));
  if (truth == nullptr) return "";
  model::Model surface;
  surface.mesh = out.surface;
  problem = model::ComputeMetrics(surface, *truth, options.metrics, out.surface_metrics);
  if (!problem.empty()) return problem;
  out.has_surface_metrics = true;
  out.files.emplace_back("surface_metrics.json", MetricsJson(out.surface_metrics, nullptr));
  return "";
}

}  // namespace

std::string MakeModelFiles(const std::vector<model::SurfacePoint>& points, const sim::Scene* truth,
                           const ModelFileOptions& options, ModelOutputs& out) {
  out = ModelOutputs{};
  // The surface model and what it knows first: from the points alone (no planes, no order),
  // so a run too short for the loft still says how much of the object it knows.
  model::SurfaceModel surface_model;
  const std::string no_surface =
      model::BuildSurface(points, options.loft.table_z, surface_model, out.surface);
  if (no_surface.empty()) {
    model::CoverageOptions coverage;
    coverage.table_z = options.loft.table_z;
    out.has_coverage =
        model::MeasureCoverage(surface_model, out.surface, points, coverage, out.coverage).empty();
  }
  std::string problem = model::BuildModel(points, options.loft, out.model);
  if (!problem.empty()) {
    // No loft (too few planes: a skills run, an object out of reach upright): the surface
    // model's mesh, and its metrics with a truth, still go out, in files of their own.
    if (no_surface.empty()) {
      const std::string surface_problem = SurfaceOnlyFiles(truth, options, out);
      if (!surface_problem.empty()) return problem + "; the surface model: " + surface_problem;
    }
    return problem;
  }
  for (model::MeshFormat f : {model::MeshFormat::kStl, model::MeshFormat::kObj,
                              model::MeshFormat::kPly, model::MeshFormat::kGlb}) {
    std::string bytes;
    problem = model::ExportMesh(out.model.mesh, f, bytes);
    if (!problem.empty()) return problem;
    out.files.emplace_back(std::string("model") + model::Extension(f), std::move(bytes));
  }
  if (!no_surface.empty()) return "the surface reconstruction: " + no_surface;
  {
    std::string bytes;
    problem = model::ExportMesh(out.surface, model::MeshFormat::kStl, bytes);
    if (!problem.empty()) return problem;
    out.files.emplace_back("surface.stl", std::move(bytes));
  }
  out.files.emplace_back("contours.csv", Contours(out.model));
  out.files.emplace_back("primitives.json", Primitives(points, out.model));
  if (truth != nullptr) {
    model::TruthSurface surface_of_truth;  // once for both meshes
    problem = model::ContourTruth(*truth, 0.001, surface_of_truth);
    if (!problem.empty()) return "the true surface: " + problem;
    problem =
        model::ComputeMetrics(out.model, *truth, options.metrics, out.metrics, &surface_of_truth);
    if (!problem.empty()) return problem;
    out.has_metrics = true;
    model::Model surface;
    surface.mesh = out.surface;
    problem = model::ComputeMetrics(surface, *truth, options.metrics, out.surface_metrics,
                                    &surface_of_truth);
    if (!problem.empty()) return problem;
    out.files.emplace_back("metrics.json", MetricsJson(out.metrics, &out.surface_metrics));
  }
  return "";
}

}  // namespace tactus::host
