#include "hal/sim/sdf_mesher.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <unordered_map>

namespace tactus::sim {
namespace {

// The cube's corners (bit 0: +x, bit 1: +y, bit 2: +z) and its six tetrahedra, all sharing
// the diagonal 0-7.
constexpr std::array<std::array<int, 4>, 6> kTets = {
    {{0, 1, 3, 7}, {0, 3, 2, 7}, {0, 2, 6, 7}, {0, 6, 4, 7}, {0, 4, 5, 7}, {0, 5, 1, 7}}};

}  // namespace

std::vector<std::array<Vec3, 3>> IndexedMesh::Triangles() const {
  std::vector<std::array<Vec3, 3>> out;
  out.reserve(faces.size());
  for (const auto& f : faces) out.push_back({vertices[f[0]], vertices[f[1]], vertices[f[2]]});
  return out;
}

void ContourGrid(const GridSpec& grid, const std::vector<double>& f, std::vector<Vec3>& vertices,
                 std::vector<std::array<std::uint32_t, 3>>& faces) {
  const long long total = static_cast<long long>(grid.size());
  std::unordered_map<long long, std::uint32_t> edge_vertex;
  auto vertex_on = [&](std::size_t a, std::size_t b, const Vec3& pa, const Vec3& pb) {
    const std::size_t lo_i = std::min(a, b), hi_i = std::max(a, b);
    const long long key = static_cast<long long>(lo_i) * total + static_cast<long long>(hi_i);
    const auto it = edge_vertex.find(key);
    if (it != edge_vertex.end()) return it->second;
    const double fa = f[a], fb = f[b];
    const double t = fa / (fa - fb);
    vertices.push_back(pa + t * (pb - pa));
    const auto id = static_cast<std::uint32_t>(vertices.size() - 1);
    edge_vertex.emplace(key, id);
    return id;
  };
  std::array<std::size_t, 8> idx;
  std::array<Vec3, 8> pos;
  for (long k = 0; k + 1 < grid.nz; ++k) {
    for (long j = 0; j + 1 < grid.ny; ++j) {
      for (long i = 0; i + 1 < grid.nx; ++i) {
        bool any_in = false, any_out = false;
        for (int c = 0; c < 8; ++c) {
          const long ci = i + (c & 1), cj = j + ((c >> 1) & 1), ck = k + ((c >> 2) & 1);
          idx[static_cast<std::size_t>(c)] = grid.Index(ci, cj, ck);
          const bool in = f[idx[static_cast<std::size_t>(c)]] < 0.0;
          any_in = any_in || in;
          any_out = any_out || !in;
        }
        if (!any_in || !any_out) continue;
        for (int c = 0; c < 8; ++c)
          pos[static_cast<std::size_t>(c)] =
              grid.Position(i + (c & 1), j + ((c >> 1) & 1), k + ((c >> 2) & 1));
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
          std::array<std::array<std::uint32_t, 3>, 2> tris;
          std::size_t nt = 0;
          Vec3 inside = Vec3::Zero();
          for (int q = 0; q < ni; ++q)
            inside += pos[static_cast<std::size_t>(in[static_cast<std::size_t>(q)])];
          inside /= ni;
          if (ni == 1) {
            tris[nt++] = {V(in[0], out[0]), V(in[0], out[1]), V(in[0], out[2])};
          } else if (ni == 3) {
            tris[nt++] = {V(out[0], in[0]), V(out[0], in[1]), V(out[0], in[2])};
          } else {
            const std::uint32_t a = V(in[0], out[0]), b = V(in[0], out[1]), c = V(in[1], out[1]),
                                d = V(in[1], out[0]);
            tris[nt++] = {a, b, c};
            tris[nt++] = {a, c, d};
          }
          for (std::size_t q = 0; q < nt; ++q) {
            auto& t = tris[q];
            const Vec3& p0 = vertices[t[0]];
            const Vec3 normal = (vertices[t[1]] - p0).cross(vertices[t[2]] - p0);
            if (normal.dot(p0 - inside) < 0.0) std::swap(t[1], t[2]);
            if (t[0] != t[1] && t[1] != t[2] && t[0] != t[2]) faces.push_back(t);
          }
        }
      }
    }
  }
}

void MeshSampled(const GridSpec& grid, const std::function<double(const Vec3&)>& distance,
                 int block, IndexedMesh& mesh, std::vector<double>* values) {
  std::vector<double> f(grid.size(), 0.0);
  // A value that is exactly zero (or nearly) would put a vertex on a grid point and give
  // zero-area triangles: it is moved off by a ten-thousandth of a cell.
  const double floor = 1e-4 * grid.cell;
  auto sample = [&](long i, long j, long k) {
    double v = distance(grid.Position(i, j, k));
    if (std::abs(v) < floor) v = v < 0.0 ? -floor : floor;
    return v;
  };
  const long b = std::max(1, block);
  const double reach = (0.5 * std::sqrt(3.0) * static_cast<double>(b) + std::sqrt(3.0)) * grid.cell;
  for (long k0 = 0; k0 < grid.nz; k0 += b) {
    for (long j0 = 0; j0 < grid.ny; j0 += b) {
      for (long i0 = 0; i0 < grid.nx; i0 += b) {
        const long i1 = std::min(i0 + b, grid.nx), j1 = std::min(j0 + b, grid.ny),
                   k1 = std::min(k0 + b, grid.nz);
        const Vec3 centre =
            0.5 * (grid.Position(i0, j0, k0) + grid.Position(i1 - 1, j1 - 1, k1 - 1));
        const double fc = distance(centre);
        // Every point of a skipped block is more than a cube's diagonal from the surface, so
        // no tetrahedron edge from it crosses and its value is never interpolated.
        const bool skip = std::abs(fc) > reach;
        for (long k = k0; k < k1; ++k)
          for (long j = j0; j < j1; ++j)
            for (long i = i0; i < i1; ++i)
              f[grid.Index(i, j, k)] = skip ? (fc < 0.0 ? -reach : reach) : sample(i, j, k);
      }
    }
  }
  ContourGrid(grid, f, mesh.vertices, mesh.faces);
  if (values != nullptr) *values = std::move(f);
}

std::string MeshSolid(const CsgSolid& solid, const SolidMeshOptions& o, IndexedMesh& mesh) {
  mesh = IndexedMesh{};
  if (solid.status() != Status::kOk) return "the solid is not valid (a refused primitive)";
  if (!(o.cell > 0.0) || o.block < 1) return "the cell and the block must be positive";
  const Bounds box = solid.Box();
  if (!(box.upper.array() > box.lower.array()).all()) return "the solid is empty";
  // Two cells of outside round the box; the table's plane z = 0 falls half way between two
  // grid planes, so no vertex lands on a grid point there.
  GridSpec grid;
  grid.cell = o.cell;
  grid.origin = box.lower - Vec3::Constant(2.0 * o.cell);
  grid.origin.z() = -1.5 * o.cell;
  const auto n = [&](int k) {
    return static_cast<long>(std::ceil((box.upper(k) + 2.0 * o.cell - grid.origin(k)) / o.cell)) +
           1;
  };
  grid.nx = n(0);
  grid.ny = n(1);
  grid.nz = n(2);
  if (grid.nx * grid.ny * grid.nz > o.max_points)
    return "the grid would have over " + std::to_string(o.max_points) + " points";
  MeshSampled(
      grid, [&](const Vec3& p) { return solid.Evaluate(p); }, o.block, mesh);
  if (mesh.faces.empty()) return "the solid encloses nothing at this cell size";
  return "";
}

}  // namespace tactus::sim
