#include "host/model/coverage.h"

#include <algorithm>
#include <limits>
#include <random>

namespace tactus::host::model {

std::string MeasureCoverage(const SurfaceModel& model, const TriMesh& mesh,
                            const std::vector<SurfacePoint>& points, const CoverageOptions& options,
                            Coverage& out) {
  out = Coverage{};
  if (points.empty()) return "no contacts";
  if (mesh.faces.empty() || options.samples == 0) return "no surface to sample";
  out.lowest_contact_z = std::numeric_limits<double>::infinity();
  for (const SurfacePoint& p : points)
    out.lowest_contact_z = std::min(out.lowest_contact_z, p.point.z());
  std::mt19937_64 rng(options.seed);
  const std::vector<Vec3> samples = mesh.SampleSurface(options.samples, rng);
  std::size_t known = 0, unknown = 0, unreachable = 0;
  Vec3 sum = Vec3::Zero();
  out.unknown_z_min = std::numeric_limits<double>::infinity();
  out.unknown_z_max = -out.unknown_z_min;
  std::size_t base = 0;
  for (const Vec3& s : samples) {
    if (s.z() < options.table_z + options.base_height) {
      ++base;  // the face the object stands on
    } else if (s.z() < options.table_z + options.reach_height) {
      ++unreachable;
    } else if (model.Query(s).weight > 0.0) {
      ++known;
    } else {
      ++unknown;
      sum += s;
      out.unknown_z_min = std::min(out.unknown_z_min, s.z());
      out.unknown_z_max = std::max(out.unknown_z_max, s.z());
    }
  }
  const double per_sample = mesh.Area() * 1e4 / static_cast<double>(samples.size());
  out.area_cm2 = per_sample * static_cast<double>(samples.size() - base);
  out.unknown_cm2 = per_sample * static_cast<double>(unknown);
  out.unreachable_cm2 = per_sample * static_cast<double>(unreachable);
  const std::size_t reachable = known + unknown;
  out.known_pct =
      reachable > 0 ? 100.0 * static_cast<double>(known) / static_cast<double>(reachable) : 0.0;
  if (unknown > 0) {
    out.unknown_centroid = sum / static_cast<double>(unknown);
  } else {
    out.unknown_z_min = out.unknown_z_max = 0.0;
  }
  return "";
}

}  // namespace tactus::host::model
