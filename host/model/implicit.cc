#include "host/model/implicit.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <unordered_map>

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

// The cube's corners (bit 0: +x, bit 1: +y, bit 2: +z) and its six tetrahedra, all sharing
// the diagonal 0-7.
constexpr std::array<std::array<int, 4>, 6> kTets = {
    {{0, 1, 3, 7}, {0, 3, 2, 7}, {0, 2, 6, 7}, {0, 6, 4, 7}, {0, 4, 5, 7}, {0, 5, 1, 7}}};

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
  const long nx = n(0), ny = n(1), nz = n(2);
  if (nx * ny * nz > 40'000'000) return "the grid would have over 40 million points";
  const PointGrid grid(points, std::max(4.0 * o.cell, 0.004));
  std::vector<double> f(static_cast<std::size_t>(nx * ny * nz));
  auto at = [&](long i, long j, long k) { return static_cast<std::size_t>((k * ny + j) * nx + i); };
  auto position = [&](long i, long j, long k) {
    return Vec3(lo.x() + static_cast<double>(i) * o.cell, lo.y() + static_cast<double>(j) * o.cell,
                lo.z() + static_cast<double>(k) * o.cell);
  };
  for (long k = 0; k < nz; ++k) {
    for (long j = 0; j < ny; ++j) {
      for (long i = 0; i < nx; ++i) {
        const bool boundary =
            i == 0 || j == 0 || k == 0 || i == nx - 1 || j == ny - 1 || k == nz - 1;
        if (boundary) {
          f[at(i, j, k)] = o.cell;  // outside: closes the surface in the box
          continue;
        }
        const Vec3 x = position(i, j, k);
        const SurfacePoint& p = grid.Nearest(x);
        const double v = p.normal.dot(x - p.point);
        f[at(i, j, k)] = v == 0.0 ? 1e-15 : v;  // no surface through a grid point
      }
    }
  }
  // Marching tetrahedra; one mesh vertex per crossed grid edge.
  std::unordered_map<long long, std::uint32_t> edge_vertex;
  auto vertex_on = [&](std::size_t a, std::size_t b, const Vec3& pa, const Vec3& pb) {
    const std::size_t lo_i = std::min(a, b), hi_i = std::max(a, b);
    const long long key =
        static_cast<long long>(lo_i) * (nx * ny * nz) + static_cast<long long>(hi_i);
    const auto it = edge_vertex.find(key);
    if (it != edge_vertex.end()) return it->second;
    const double fa = f[a], fb = f[b];
    const double t = fa / (fa - fb);
    mesh.vertices.push_back(pa + t * (pb - pa));
    const auto id = static_cast<std::uint32_t>(mesh.vertices.size() - 1);
    edge_vertex.emplace(key, id);
    return id;
  };
  for (long k = 0; k + 1 < nz; ++k) {
    for (long j = 0; j + 1 < ny; ++j) {
      for (long i = 0; i + 1 < nx; ++i) {
        std::array<std::size_t, 8> idx;
        std::array<Vec3, 8> pos;
        for (int c = 0; c < 8; ++c) {
          const long ci = i + (c & 1), cj = j + ((c >> 1) & 1), ck = k + ((c >> 2) & 1);
          idx[static_cast<std::size_t>(c)] = at(ci, cj, ck);
          pos[static_cast<std::size_t>(c)] = position(ci, cj, ck);
        }
        for (const auto& tet : kTets) {
          std::array<int, 4> in{}, out{};
          int ni = 0, no = 0;
          for (int v : tet) {
            if (f[idx[static_cast<std::size_t>(v)]] < 0.0) {
              in[static_cast<std::size_t>(ni++)] = v;
            } else {
              out[static_cast<std::size_t>(no++)] = v;
            }
          }
          if (ni == 0 || no == 0) continue;
          auto V = [&](int a, int b) {
            return vertex_on(idx[static_cast<std::size_t>(a)], idx[static_cast<std::size_t>(b)],
                             pos[static_cast<std::size_t>(a)], pos[static_cast<std::size_t>(b)]);
          };
          // Triangles, then oriented so their normal points from inside to outside.
          std::vector<std::array<std::uint32_t, 3>> tris;
          Vec3 inside = Vec3::Zero();
          for (int q = 0; q < ni; ++q)
            inside += pos[static_cast<std::size_t>(in[static_cast<std::size_t>(q)])];
          inside /= ni;
          if (ni == 1) {
            tris.push_back({V(in[0], out[0]), V(in[0], out[1]), V(in[0], out[2])});
          } else if (ni == 3) {
            tris.push_back({V(out[0], in[0]), V(out[0], in[1]), V(out[0], in[2])});
          } else {
            const std::uint32_t a = V(in[0], out[0]), b = V(in[0], out[1]), c = V(in[1], out[1]),
                                d = V(in[1], out[0]);
            tris.push_back({a, b, c});
            tris.push_back({a, c, d});
          }
          for (auto& t : tris) {
            const Vec3& p0 = mesh.vertices[t[0]];
            const Vec3 normal = (mesh.vertices[t[1]] - p0).cross(mesh.vertices[t[2]] - p0);
            if (normal.dot(p0 - inside) < 0.0) std::swap(t[1], t[2]);
            if (t[0] != t[1] && t[1] != t[2] && t[0] != t[2]) mesh.faces.push_back(t);
          }
        }
      }
    }
  }
  if (mesh.faces.empty()) return "the points enclose nothing";
  return "";
}

}  // namespace tactus::host::model
