#include "host/model/mesh_inside.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tactus::host::model {
namespace {

std::int64_t Floor(double v) { return static_cast<std::int64_t>(std::floor(v)); }

bool Before(const Vec3& a, const Vec3& b) {
  return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
}

// Twice the signed area of (a, b, p) in x, y, computed from the edge's ends in one order
// whichever way the edge is named, so that two faces sharing it see exactly opposite values.
double Edge(const Vec3& a, const Vec3& b, const Vec3& p) {
  if (Before(b, a)) return -Edge(b, a, p);
  return (b.x() - a.x()) * (p.y() - a.y()) - (b.y() - a.y()) * (p.x() - a.x());
}

// Whether p on the line of edge a -> b (of a face counter-clockwise in x, y) belongs to the
// face: the same rule for every face, and the opposite answer for the edge the other way, so
// a point on an edge or a vertex is in exactly one of the faces that tile the plane round it.
bool Owns(const Vec3& a, const Vec3& b) {
  return b.y() < a.y() || (b.y() == a.y() && b.x() > a.x());
}

}  // namespace

MeshInside::MeshInside(const TriMesh& mesh, double cell)
    : mesh_(mesh),
      cell_(cell),
      lower_(Vec3::Constant(std::numeric_limits<double>::infinity())),
      upper_(-lower_) {
  for (const auto& f : mesh.faces)
    for (std::uint32_t v : f) {
      lower_ = lower_.cwiseMin(mesh.vertices[v]);
      upper_ = upper_.cwiseMax(mesh.vertices[v]);
    }
  if (mesh.faces.empty() || !(cell > 0.0)) return;
  nx_ = Floor((upper_.x() - lower_.x()) / cell_) + 1;
  ny_ = Floor((upper_.y() - lower_.y()) / cell_) + 1;
  const auto cells = static_cast<std::size_t>(nx_ * ny_);
  std::vector<std::uint32_t> count(cells + 1, 0);
  auto for_cells = [&](std::size_t f, auto&& visit) {
    const auto t = mesh.Triangle(f);
    const Vec3 a = (t[0].cwiseMin(t[1]).cwiseMin(t[2]) - lower_) / cell_;
    const Vec3 b = (t[0].cwiseMax(t[1]).cwiseMax(t[2]) - lower_) / cell_;
    for (std::int64_t j = std::max<std::int64_t>(0, Floor(a.y()));
         j <= std::min(ny_ - 1, Floor(b.y())); ++j)
      for (std::int64_t i = std::max<std::int64_t>(0, Floor(a.x()));
           i <= std::min(nx_ - 1, Floor(b.x())); ++i)
        visit(static_cast<std::size_t>(j * nx_ + i));
  };
  for (std::size_t f = 0; f < mesh.faces.size(); ++f)
    for_cells(f, [&](std::size_t c) { ++count[c + 1]; });
  for (std::size_t c = 0; c < cells; ++c) count[c + 1] += count[c];
  start_ = count;
  items_.resize(count[cells]);
  std::vector<std::uint32_t> fill(count.begin(), count.end() - 1);
  for (std::size_t f = 0; f < mesh.faces.size(); ++f)
    for_cells(f, [&](std::size_t c) { items_[fill[c]++] = static_cast<std::uint32_t>(f); });
}

bool MeshInside::Inside(const Vec3& p) const {
  if (items_.empty() || !(p.array() >= lower_.array()).all() ||
      !(p.array() <= upper_.array()).all())
    return false;
  const std::int64_t i = std::min(nx_ - 1, Floor((p.x() - lower_.x()) / cell_));
  const std::int64_t j = std::min(ny_ - 1, Floor((p.y() - lower_.y()) / cell_));
  const auto c = static_cast<std::size_t>(j * nx_ + i);
  bool inside = false;
  for (std::uint32_t n = start_[c]; n < start_[c + 1]; ++n) {
    auto t = mesh_.Triangle(items_[n]);
    if (Edge(t[0], t[1], t[2]) < 0.0) std::swap(t[1], t[2]);  // counter-clockwise in x, y
    const double w0 = Edge(t[1], t[2], p), w1 = Edge(t[2], t[0], p), w2 = Edge(t[0], t[1], p);
    const bool in = (w0 > 0.0 || (w0 == 0.0 && Owns(t[1], t[2]))) &&
                    (w1 > 0.0 || (w1 == 0.0 && Owns(t[2], t[0]))) &&
                    (w2 > 0.0 || (w2 == 0.0 && Owns(t[0], t[1])));
    const double sum = w0 + w1 + w2;
    if (!in || !(sum > 0.0)) continue;  // outside its footprint, or a face seen edge on
    const double z = (w0 * t[0].z() + w1 * t[1].z() + w2 * t[2].z()) / sum;
    if (z > p.z()) inside = !inside;
  }
  return inside;
}

}  // namespace tactus::host::model
