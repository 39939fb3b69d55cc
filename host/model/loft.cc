#include "host/model/loft.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace tactus::host::model {
namespace {

constexpr double kPi = 3.14159265358979323846;
// tan(30 degrees): the steepest lean the base extrapolates.
constexpr double kMaxFootSlope = 0.57735026918962576;

// Resamples one plane's contacts at `segments` equal angles about their centroid.
Contour MakeContour(int plane, const std::vector<const SurfacePoint*>& pts, int segments) {
  Contour c;
  c.plane = plane;
  c.contacts = pts.size();
  for (const SurfacePoint* p : pts) c.centroid += p->point;
  c.centroid /= static_cast<double>(pts.size());
  c.mean_z = c.centroid.z();
  struct Polar {
    double angle;
    const SurfacePoint* p;
  };
  std::vector<Polar> polar;
  polar.reserve(pts.size());
  for (const SurfacePoint* p : pts) {
    const Vec3 d = p->point - c.centroid;
    polar.push_back({std::atan2(d.y(), d.x()), p});
  }
  std::sort(polar.begin(), polar.end(),
            [](const Polar& a, const Polar& b) { return a.angle < b.angle; });
  const std::size_t n = polar.size();
  for (int j = 0; j < segments; ++j) {
    const double want = -kPi + 2.0 * kPi * j / segments;
    // The bracket (ia, ib) around `want`, circularly.
    const auto upper = std::upper_bound(polar.begin(), polar.end(), want,
                                        [](double w, const Polar& p) { return w < p.angle; });
    std::size_t ib = static_cast<std::size_t>(upper - polar.begin());
    std::size_t ia = ib == 0 ? n - 1 : ib - 1;
    if (ib == n) ib = 0;
    const double w = want;
    double a = polar[ia].angle, b = polar[ib].angle;
    if (a > w) a -= 2.0 * kPi;
    if (b <= a) b += 2.0 * kPi;
    const double t = b - a > 1e-12 ? std::clamp((w - a) / (b - a), 0.0, 1.0) : 0.0;
    const SurfacePoint& pa = *polar[ia].p;
    const SurfacePoint& pb = *polar[ib].p;
    // Radius and height linear in the angle (exact on a circle; a chord would sag).
    const Vec3 da = pa.point - c.centroid, db = pb.point - c.centroid;
    const double r = (1.0 - t) * std::hypot(da.x(), da.y()) + t * std::hypot(db.x(), db.y());
    const double z = (1.0 - t) * pa.point.z() + t * pb.point.z();
    c.points.emplace_back(c.centroid.x() + r * std::cos(want), c.centroid.y() + r * std::sin(want),
                          z);
    Vec3 nrm = (1.0 - t) * pa.normal + t * pb.normal;
    if (!(nrm.norm() > 1e-9)) nrm = pa.normal;
    c.normals.push_back(nrm.normalized());
  }
  return c;
}

// The tangent at p0 towards p1 lying in the surface (perpendicular to n), as long as the
// chord; the chord itself where the normal nearly faces along it.
Vec3 SurfaceTangent(const Vec3& chord, const Vec3& n) {
  const Vec3 t = chord - chord.dot(n) * n;
  const double len = chord.norm();
  if (t.norm() < 0.5 * len) return chord;
  return t * (len / t.norm());
}

Vec3 Hermite(const Vec3& p0, const Vec3& t0, const Vec3& p1, const Vec3& t1, double s) {
  const double s2 = s * s, s3 = s2 * s;
  return (2 * s3 - 3 * s2 + 1) * p0 + (s3 - 2 * s2 + s) * t0 + (-2 * s3 + 3 * s2) * p1 +
         (s3 - s2) * t1;
}

class MeshBuilder {
 public:
  explicit MeshBuilder(TriMesh& mesh, int segments) : mesh_(mesh), m_(segments) {}
  // Appends a ring (segments points) and joins it to the previous one.
  void Ring(const std::vector<Vec3>& ring) {
    const auto base = static_cast<std::uint32_t>(mesh_.vertices.size());
    mesh_.vertices.insert(mesh_.vertices.end(), ring.begin(), ring.end());
    if (has_ring_) {
      const auto m = static_cast<std::uint32_t>(m_);
      for (std::uint32_t j = 0; j < m; ++j) {
        const std::uint32_t j1 = (j + 1) % m;
        const std::uint32_t a = last_ + j, a1 = last_ + j1, b = base + j, b1 = base + j1;
        mesh_.faces.push_back({a, a1, b1});
        mesh_.faces.push_back({a, b1, b});
      }
    }
    last_ = base;
    has_ring_ = true;
  }
  // Closes the last ring with a fan up to `centre` (the top).
  void TopFan(const Vec3& centre) { Fan(centre, last_, false); }
  // Closes the first ring with a fan down to `centre` (the base).
  void BaseFan(const Vec3& centre) { Fan(centre, 0, true); }

 private:
  void Fan(const Vec3& centre, std::uint32_t ring, bool below) {
    const auto c = static_cast<std::uint32_t>(mesh_.vertices.size());
    mesh_.vertices.push_back(centre);
    const auto m = static_cast<std::uint32_t>(m_);
    for (std::uint32_t j = 0; j < m; ++j) {
      const std::uint32_t a = ring + j, a1 = ring + (j + 1) % m;
      if (below) {
        mesh_.faces.push_back({c, a1, a});
      } else {
        mesh_.faces.push_back({a, a1, c});
      }
    }
  }

  TriMesh& mesh_;
  int m_;
  std::uint32_t last_ = 0;
  bool has_ring_ = false;
};

}  // namespace

std::string BuildModel(const std::vector<SurfacePoint>& contacts, const LoftOptions& options,
                       Model& model) {
  if (options.segments < 3 || options.segments > 4096) return "segments must be 3 to 4096";
  if (options.subdivisions < 1 || options.subdivisions > 64) return "subdivisions must be 1 to 64";
  if (!(options.base_chamfer >= 0.0) || options.base_chamfer > 0.05)
    return "the base chamfer must be 0 to 50 mm";
  model = Model{};
  std::map<int, std::vector<const SurfacePoint*>> by_plane;
  std::vector<double> top_z;
  for (const SurfacePoint& c : contacts) {
    if (!c.point.allFinite() || !c.normal.allFinite() || c.plane == kNoPlane) continue;
    if (c.plane == kTopPlane) {
      top_z.push_back(c.point.z());
    } else {
      by_plane[c.plane].push_back(&c);
    }
  }
  for (const auto& [plane, pts] : by_plane) {
    if (pts.size() < std::max<std::size_t>(options.min_contour_points, 3)) {
      ++model.planes_left_out;
      continue;
    }
    model.contours.push_back(MakeContour(plane, pts, options.segments));
  }
  std::sort(model.contours.begin(), model.contours.end(),
            [](const Contour& a, const Contour& b) { return a.mean_z < b.mean_z; });
  if (model.contours.size() < 2) {
    return "a model needs at least two planes of " +
           std::to_string(std::max<std::size_t>(options.min_contour_points, 3)) +
           " or more contacts; this run has " + std::to_string(model.contours.size());
  }
  const auto m = static_cast<std::size_t>(options.segments);
  MeshBuilder builder(model.mesh, options.segments);

  // Base: the chamfer ring on the table, the foot of the wall, then the lowest contour.
  const Contour& low = model.contours.front();
  std::vector<Vec3> chamfer(m), foot(m);
  // The wall goes on down along the lowest contour's mean measured slope (outward run per
  // metre down; the mean, as one column's normal is noisy), at most kMaxFootSlope.
  double slope = 0.0;
  for (std::size_t j = 0; j < m; ++j) {
    Vec3 out = low.points[j] - low.centroid;
    out.z() = 0.0;
    const double n_out = low.normals[j].dot(out.normalized());
    if (n_out > 1e-3) slope += low.normals[j].z() / n_out;
  }
  slope = std::clamp(slope / static_cast<double>(m), -kMaxFootSlope, kMaxFootSlope);
  for (std::size_t j = 0; j < m; ++j) {
    const Vec3& p = low.points[j];
    Vec3 out = p - low.centroid;
    out.z() = 0.0;
    const double r = out.norm();
    const Vec3 dir = r > 0.0 ? Vec3(out / r) : Vec3::Zero();
    const double inset = std::min(options.base_chamfer, 0.5 * r);
    const double drop = std::max(0.0, p.z() - (options.table_z + inset));
    const Vec3 foot_point = Vec3(p.x(), p.y(), p.z() - drop) + slope * drop * dir;
    foot[j] = foot_point;
    chamfer[j] = Vec3(foot_point.x(), foot_point.y(), options.table_z) - inset * dir;
  }
  builder.Ring(chamfer);
  if (options.base_chamfer > 0.0) builder.Ring(foot);
  builder.BaseFan(Vec3(low.centroid.x(), low.centroid.y(), options.table_z));
  // Walls: contour, Hermite rings, next contour.
  std::vector<Vec3> ring(m);
  for (std::size_t k = 0; k < model.contours.size(); ++k) {
    const Contour& c0 = model.contours[k];
    builder.Ring(c0.points);
    if (k + 1 == model.contours.size()) break;
    const Contour& c1 = model.contours[k + 1];
    for (int s = 1; s < options.subdivisions; ++s) {
      const double t = static_cast<double>(s) / options.subdivisions;
      for (std::size_t j = 0; j < m; ++j) {
        const Vec3 chord = c1.points[j] - c0.points[j];
        ring[j] = Hermite(c0.points[j], SurfaceTangent(chord, c0.normals[j]), c1.points[j],
                          SurfaceTangent(chord, c1.normals[j]), t);
      }
      builder.Ring(ring);
    }
  }
  // Top: quadratic Bezier columns from the highest contour to the top centre, each with its
  // control point where the contour's surface tangent meets the top's plane.
  const Contour& high = model.contours.back();
  double z_top = -1e9;
  for (const Vec3& p : high.points) z_top = std::max(z_top, p.z());
  if (!top_z.empty()) {
    std::sort(top_z.begin(), top_z.end());
    model.top_probed = true;
    z_top = std::max(z_top, top_z[top_z.size() / 2]);
  }
  model.top_z = z_top;
  const Vec3 top(high.centroid.x(), high.centroid.y(), z_top);
  std::vector<Vec3> control(m);
  for (std::size_t j = 0; j < m; ++j) {
    const Vec3& p = high.points[j];
    const Vec3 inward = top - p;
    Vec3 tangent = SurfaceTangent(inward, high.normals[j]);
    Vec3 c = top;
    if (tangent.z() > 1e-9 * tangent.norm()) {
      const Vec3 hit = p + tangent * ((z_top - p.z()) / tangent.z());
      Vec3 reach = hit - p;
      reach.z() = 0.0;
      Vec3 span = inward;
      span.z() = 0.0;
      // Not past the axis.
      if (reach.dot(span) >= 0.0 && reach.norm() <= span.norm()) c = hit;
    }
    control[j] = c;
  }
  const int cap_rings = 2 * options.subdivisions;
  for (int s = 1; s < cap_rings; ++s) {
    const double t = static_cast<double>(s) / cap_rings;
    for (std::size_t j = 0; j < m; ++j) {
      ring[j] = (1 - t) * (1 - t) * high.points[j] + 2 * t * (1 - t) * control[j] + t * t * top;
    }
    builder.Ring(ring);
  }
  builder.TopFan(top);
  return "";
}

}  // namespace tactus::host::model
