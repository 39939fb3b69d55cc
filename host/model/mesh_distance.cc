#include "host/model/mesh_distance.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tactus::host::model {
namespace {

std::int64_t Floor(double v) { return static_cast<std::int64_t>(std::floor(v)); }

}  // namespace

MeshDistance::MeshDistance(const TriMesh& mesh, double cell) : mesh_(mesh), cell_(cell) {
  if (mesh.faces.empty()) return;
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity());
  Vec3 hi = -lo;
  for (const Vec3& v : mesh.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  origin_ = lo;
  nx_ = Floor((hi.x() - lo.x()) / cell_) + 1;
  ny_ = Floor((hi.y() - lo.y()) / cell_) + 1;
  nz_ = Floor((hi.z() - lo.z()) / cell_) + 1;
  const auto cells = static_cast<std::size_t>(nx_ * ny_ * nz_);
  // Two passes: count the faces of each cell, then fill.
  std::vector<std::uint32_t> count(cells + 1, 0);
  auto for_cells = [&](std::size_t f, auto&& visit) {
    const auto t = mesh.Triangle(f);
    const Vec3 a = (t[0].cwiseMin(t[1]).cwiseMin(t[2]) - origin_) / cell_;
    const Vec3 b = (t[0].cwiseMax(t[1]).cwiseMax(t[2]) - origin_) / cell_;
    for (std::int64_t k = std::max<std::int64_t>(0, Floor(a.z()));
         k <= std::min(nz_ - 1, Floor(b.z())); ++k) {
      for (std::int64_t j = std::max<std::int64_t>(0, Floor(a.y()));
           j <= std::min(ny_ - 1, Floor(b.y())); ++j) {
        for (std::int64_t i = std::max<std::int64_t>(0, Floor(a.x()));
             i <= std::min(nx_ - 1, Floor(b.x())); ++i) {
          visit(static_cast<std::size_t>(Index(i, j, k)));
        }
      }
    }
  };
  for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
    for_cells(f, [&](std::size_t c) { ++count[c + 1]; });
  }
  for (std::size_t c = 0; c < cells; ++c) count[c + 1] += count[c];
  start_ = count;
  items_.resize(count[cells]);
  std::vector<std::uint32_t> fill(count.begin(), count.end() - 1);
  for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
    for_cells(f, [&](std::size_t c) { items_[fill[c]++] = static_cast<std::uint32_t>(f); });
  }
  stamp_.assign(mesh.faces.size(), 0);
}

double MeshDistance::Distance(const Vec3& p) const {
  double best = std::numeric_limits<double>::infinity();
  if (mesh_.faces.empty()) return best;
  if (++query_ == 0) {  // the stamps wrapped: start them again
    std::fill(stamp_.begin(), stamp_.end(), 0);
    query_ = 1;
  }
  const Vec3 g = (p - origin_) / cell_;
  const std::int64_t ci = Floor(g.x()), cj = Floor(g.y()), ck = Floor(g.z());
  // How far outside the grid p is, in cells: shells nearer than that hold nothing.
  const std::int64_t outside =
      std::max({std::int64_t{0}, -ci, ci - (nx_ - 1), -cj, cj - (ny_ - 1), -ck, ck - (nz_ - 1)});
  const std::int64_t max_shell = std::max({nx_, ny_, nz_}) + outside;
  for (std::int64_t r = outside; r <= max_shell; ++r) {
    for (std::int64_t k = std::max<std::int64_t>(0, ck - r); k <= std::min(nz_ - 1, ck + r); ++k) {
      for (std::int64_t j = std::max<std::int64_t>(0, cj - r); j <= std::min(ny_ - 1, cj + r);
           ++j) {
        for (std::int64_t i = std::max<std::int64_t>(0, ci - r); i <= std::min(nx_ - 1, ci + r);
             ++i) {
          // Only the shell's surface: the inside was visited at smaller r.
          if (std::max({std::abs(i - ci), std::abs(j - cj), std::abs(k - ck)}) != r) continue;
          const auto c = static_cast<std::size_t>(Index(i, j, k));
          for (std::uint32_t n = start_[c]; n < start_[c + 1]; ++n) {
            const std::uint32_t f = items_[n];
            if (stamp_[f] == query_) continue;
            stamp_[f] = query_;
            const auto t = mesh_.Triangle(f);
            best = std::min(best, (ClosestPointOnTriangle(p, t[0], t[1], t[2]) - p).norm());
          }
        }
      }
    }
    // Every face not yet tested lies in cells at least r cells away from p's cell, so at
    // least r * cell from p.
    if (best <= static_cast<double>(r) * cell_) break;
  }
  return best;
}

}  // namespace tactus::host::model
