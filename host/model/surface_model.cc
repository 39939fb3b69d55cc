#include "host/model/surface_model.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "hal/sim/sdf_mesher.h"

namespace tactus::host::model {

SurfaceModel::SurfaceModel(const SurfaceModelOptions& options)
    : options_(options), radius_(options.support * options.bandwidth) {}

long SurfaceModel::CellOf(double v) const { return static_cast<long>(std::floor(v / radius_)); }

SurfaceModel::Key SurfaceModel::KeyOf(long i, long j, long k) const {
  return ((static_cast<Key>(i) & 0x1FFFFF) << 42) | ((static_cast<Key>(j) & 0x1FFFFF) << 21) |
         (static_cast<Key>(k) & 0x1FFFFF);
}

bool SurfaceModel::Add(const SurfacePoint& contact) {
  const Vec3& p = contact.point;
  // A point beyond any robot's reach, or not a number, would overflow the buckets' keys.
  if (!p.allFinite() || !contact.normal.allFinite() || p.cwiseAbs().maxCoeff() > kFarthest ||
      !(contact.normal.norm() > 0.5)) {
    ++refused_;
    return false;
  }
  buckets_[KeyOf(CellOf(p.x()), CellOf(p.y()), CellOf(p.z()))].push_back(
      static_cast<std::uint32_t>(points_.size()));
  points_.push_back(contact);
  return true;
}

SurfaceModel::Sums SurfaceModel::Accumulate(const Vec3& x, double bandwidth) const {
  Sums sums;
  const double radius = options_.support * bandwidth;
  const double r2 = radius * radius, inv_h2 = 1.0 / (bandwidth * bandwidth);
  sums.nearest2 = r2;
  const long reach = static_cast<long>(std::ceil(radius / radius_ - 1e-9));
  const long ci = CellOf(x.x()), cj = CellOf(x.y()), ck = CellOf(x.z());
  for (long dk = -reach; dk <= reach; ++dk) {
    for (long dj = -reach; dj <= reach; ++dj) {
      for (long di = -reach; di <= reach; ++di) {
        const auto it = buckets_.find(KeyOf(ci + di, cj + dj, ck + dk));
        if (it == buckets_.end()) continue;
        for (std::uint32_t n : it->second) {
          const SurfacePoint& c = points_[n];
          const Vec3 d = x - c.point;
          const double d2 = d.squaredNorm();
          if (d2 > r2) continue;
          sums.nearest2 = std::fmin(sums.nearest2, d2);
          const double w = std::exp(-d2 * inv_h2);
          const double v = c.normal.dot(d);
          sums.w += w;
          sums.wv += w * v;
          sums.wv2 += w * v * v;
        }
      }
    }
  }
  return sums;
}

SurfaceEstimate SurfaceModel::Query(const Vec3& x) const {
  SurfaceEstimate e;
  if (!x.allFinite() || x.cwiseAbs().maxCoeff() > kFarthest) {  // nothing is known out there
    e.distance = std::numeric_limits<double>::infinity();
    e.sigma = options_.prior;
    return e;
  }
  const Sums sums = Accumulate(x, options_.bandwidth);
  e.weight = sums.w;
  const double noise2 = options_.noise * options_.noise;
  if (sums.w < 1e-300) {
    e.distance = FarDistance(x);
    e.sigma = std::sqrt(noise2 + options_.prior * options_.prior);
  } else {
    e.distance = sums.wv / sums.w;
    // The spread of the neighbours' tangent-plane predictions about f.
    const double spread = std::fmax(0.0, sums.wv2 / sums.w - e.distance * e.distance);
    // How far a surface no more curved than curvature_radius can leave the nearest
    // contact's tangent plane at this distance from it.
    const double bend = std::fmin(options_.prior, 0.5 * sums.nearest2 / options_.curvature_radius);
    e.sigma = std::sqrt(noise2 + spread + bend * bend);
  }
  // Below the table is outside (the table is the object's base).
  const double below = options_.table_z - x.z();
  if (below > e.distance) e.distance = below;
  return e;
}

double SurfaceModel::FarDistance(const Vec3& x) const {
  // Rings of buckets outwards until no nearer contact can be left.
  const long ci = CellOf(x.x()), cj = CellOf(x.y()), ck = CellOf(x.z());
  double best = std::numeric_limits<double>::infinity();
  const SurfacePoint* nearest = nullptr;
  for (long r = 0; r < 4096 && !points_.empty(); ++r) {
    for (long dk = -r; dk <= r; ++dk) {
      for (long dj = -r; dj <= r; ++dj) {
        for (long di = -r; di <= r; ++di) {
          if (std::max({std::abs(di), std::abs(dj), std::abs(dk)}) != r) continue;
          const auto it = buckets_.find(KeyOf(ci + di, cj + dj, ck + dk));
          if (it == buckets_.end()) continue;
          for (std::uint32_t n : it->second) {
            const double d2 = (points_[n].point - x).squaredNorm();
            if (d2 < best) {
              best = d2;
              nearest = &points_[n];
            }
          }
        }
      }
    }
    const double reach = static_cast<double>(r) * radius_;
    if (nearest != nullptr && best <= reach * reach) break;
  }
  if (nearest == nullptr) return radius_;
  // The nearest tangent plane's distance: across a band the sweep left untouched (between
  // its last plane and the top) it carries the surface on as a plane; holding it to at least
  // the support instead gave a wall there and a worse mesh on four of the five built-in
  // objects.
  return nearest->normal.dot(x - nearest->point);
}

std::string SurfaceModel::Mesh(double cell, double margin, TriMesh& mesh) const {
  mesh = TriMesh{};
  if (points_.size() < 10) return "a surface needs at least 10 contacts";
  if (!(cell > 0.0) || !(margin >= 0.0)) return "the cell must be positive";
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (const SurfacePoint& p : points_) {
    lo = lo.cwiseMin(p.point);
    hi = hi.cwiseMax(p.point);
  }
  lo -= Vec3::Constant(margin);
  hi += Vec3::Constant(margin);
  // Down to the table (the contacts end a tip's radius or more above it; their tangent
  // planes carry the sides down) and one cell under it, where the base closes.
  lo.z() = options_.table_z - cell;
  sim::GridSpec grid;
  grid.origin = lo;
  grid.cell = cell;
  constexpr double kMaxPoints = 40e6;
  const auto n = [&](int k) { return std::ceil((hi(k) - lo(k)) / cell) + 1.0; };
  if (!(n(0) * n(1) * n(2) <= kMaxPoints)) return "the grid would have over 40 million points";
  grid.nx = static_cast<long>(n(0));
  grid.ny = static_cast<long>(n(1));
  grid.nz = static_cast<long>(n(2));
  std::vector<double> f(grid.size());
  for (long k = 0; k < grid.nz; ++k) {
    for (long j = 0; j < grid.ny; ++j) {
      for (long i = 0; i < grid.nx; ++i) {
        const bool boundary =
            i == 0 || j == 0 || k == 0 || i == grid.nx - 1 || j == grid.ny - 1 || k == grid.nz - 1;
        double v = boundary ? cell : Query(grid.Position(i, j, k)).distance;
        if (std::abs(v) < 1e-4 * cell) v = v < 0.0 ? -1e-4 * cell : 1e-4 * cell;
        f[grid.Index(i, j, k)] = v;
      }
    }
  }
  sim::ContourGrid(grid, f, mesh.vertices, mesh.faces);
  if (mesh.faces.empty()) return "the contacts enclose nothing";
  return "";
}

std::string BuildSurface(const std::vector<SurfacePoint>& points, double table_z,
                         SurfaceModel& model, TriMesh& mesh) {
  SurfaceModelOptions options;
  options.table_z = table_z;
  model = SurfaceModel(options);
  for (const SurfacePoint& p : points) model.Add(p);
  return model.Mesh(kSurfaceCell, kSurfaceMargin, mesh);
}

}  // namespace tactus::host::model
