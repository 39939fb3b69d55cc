#include "host/model/implicit.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <unordered_map>

#include "hal/sim/sdf_mesher.h"

namespace tactus::host::model {
namespace {

// The points in a uniform grid of buckets for nearest-neighbour queries.
class PointGrid {
 public:
  PointGrid(const std::vector<SurfacePoint>& points, double cell) : points_(points), cell_(cell) {
    for (std::size_t i = 0; i < points.size(); ++i) buckets_[Key(points[i].point)].push_back(i);
  }
  // The nearest point to x (searching rings of buckets until none can be nearer).
  const SurfacePoint& Nearest(const Vec3& x) const {
    const auto c = Cell(x);
    double best = std::numeric_limits<double>::infinity();
    std::size_t best_i = 0;
    for (int r = 0; r < 1000; ++r) {
      for (int dz = -r; dz <= r; ++dz) {
        for (int dy = -r; dy <= r; ++dy) {
          for (int dx = -r; dx <= r; ++dx) {
            if (std::max({std::abs(dx), std::abs(dy), std::abs(dz)}) != r) continue;
            const auto it = buckets_.find(Pack(c[0] + dx, c[1] + dy, c[2] + dz));
            if (it == buckets_.end()) continue;
            for (std::size_t i : it->second) {
              const double d = (points_[i].point - x).squaredNorm();
              if (d < best) {
                best = d;
                best_i = i;
              }
            }
          }
        }
      }
      if (best <= std::pow(r * cell_, 2)) break;
    }
    return points_[best_i];
  }

 private:
  std::array<long, 3> Cell(const Vec3& x) const {
    return {static_cast<long>(std::floor(x.x() / cell_)),
            static_cast<long>(std::floor(x.y() / cell_)),
            static_cast<long>(std::floor(x.z() / cell_))};
  }
  static long long Pack(long i, long j, long k) {
    return ((static_cast<long long>(i) & 0x1FFFFF) << 42) |
           ((static_cast<long long>(j) & 0x1FFFFF) << 21) | (static_cast<long long>(k) & 0x1FFFFF);
  }
  long long Key(const Vec3& x) const {
    const auto c = Cell(x);
    return Pack(c[0], c[1], c[2]);
  }
  const std::vector<SurfacePoint>& points_;
  double cell_;
  std::unordered_map<long long, std::vector<std::size_t>> buckets_;
};

}  // namespace

std::string ReconstructImplicit(const std::vector<SurfacePoint>& points, const ImplicitOptions& o,
                                TriMesh& mesh) {
  mesh = TriMesh{};
  if (points.size() < 10) return "a surface needs at least 10 points";
  if (!(o.cell > 0.0) || !(o.margin >= 0.0)) return "the cell must be positive";
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (const SurfacePoint& p : points) {
    lo = lo.cwiseMin(p.point);
    hi = hi.cwiseMax(p.point);
  }
  lo -= Vec3::Constant(o.margin);
  hi += Vec3::Constant(o.margin);
  lo.z() = std::max(lo.z(), o.table_z);
  const auto n = [&](int k) { return static_cast<long>(std::ceil((hi(k) - lo(k)) / o.cell)) + 1; };
  sim::GridSpec grid_spec;
  grid_spec.origin = lo;
  grid_spec.cell = o.cell;
  grid_spec.nx = n(0);
  grid_spec.ny = n(1);
  grid_spec.nz = n(2);
  const long nx = grid_spec.nx, ny = grid_spec.ny, nz = grid_spec.nz;
  if (nx * ny * nz > 40'000'000) return "the grid would have over 40 million points";
  const PointGrid grid(points, std::max(4.0 * o.cell, 0.004));
  std::vector<double> f(grid_spec.size());
  for (long k = 0; k < nz; ++k) {
    for (long j = 0; j < ny; ++j) {
      for (long i = 0; i < nx; ++i) {
        const bool boundary =
            i == 0 || j == 0 || k == 0 || i == nx - 1 || j == ny - 1 || k == nz - 1;
        if (boundary) {
          f[grid_spec.Index(i, j, k)] = o.cell;  // outside: closes the surface in the box
          continue;
        }
        const Vec3 x = grid_spec.Position(i, j, k);
        const SurfacePoint& p = grid.Nearest(x);
        const double v = p.normal.dot(x - p.point);
        f[grid_spec.Index(i, j, k)] = v == 0.0 ? 1e-15 : v;  // no surface through a grid point
      }
    }
  }
  sim::ContourGrid(grid_spec, f, mesh.vertices, mesh.faces);
  if (mesh.faces.empty()) return "the points enclose nothing";
  return "";
}

}  // namespace tactus::host::model
