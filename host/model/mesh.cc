#include "host/model/mesh.h"

#include <algorithm>
#include <map>
#include <utility>

namespace tactus::host::model {

double TriMesh::Volume() const {
  double six_v = 0.0;
  for (std::size_t f = 0; f < faces.size(); ++f) {
    const auto t = Triangle(f);
    six_v += t[0].dot(t[1].cross(t[2]));
  }
  return six_v / 6.0;
}

double TriMesh::Area() const {
  double a = 0.0;
  for (std::size_t f = 0; f < faces.size(); ++f) {
    const auto t = Triangle(f);
    a += 0.5 * (t[1] - t[0]).cross(t[2] - t[0]).norm();
  }
  return a;
}

std::vector<Vec3> TriMesh::VertexNormals() const {
  std::vector<Vec3> n(vertices.size(), Vec3::Zero());
  for (std::size_t f = 0; f < faces.size(); ++f) {
    const auto t = Triangle(f);
    const Vec3 w = (t[1] - t[0]).cross(t[2] - t[0]);  // |w| = twice the area
    for (std::uint32_t v : faces[f]) n[v] += w;
  }
  for (Vec3& v : n) {
    const double len = v.norm();
    v = len > 0.0 ? Vec3(v / len) : Vec3::Zero();
  }
  return n;
}

std::vector<Vec3> TriMesh::SampleSurface(std::size_t count, std::mt19937_64& rng) const {
  std::vector<double> cumulative(faces.size());
  double total = 0.0;
  for (std::size_t f = 0; f < faces.size(); ++f) {
    const auto t = Triangle(f);
    total += 0.5 * (t[1] - t[0]).cross(t[2] - t[0]).norm();
    cumulative[f] = total;
  }
  std::vector<Vec3> out;
  if (faces.empty() || !(total > 0.0)) return out;
  out.reserve(count);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (std::size_t i = 0; i < count; ++i) {
    const double pick = u(rng) * total;
    const auto it = std::lower_bound(cumulative.begin(), cumulative.end(), pick);
    const std::size_t f =
        std::min(static_cast<std::size_t>(it - cumulative.begin()), faces.size() - 1);
    const auto t = Triangle(f);
    double s = u(rng), r = u(rng);
    if (s + r > 1.0) {  // fold the square onto the triangle
      s = 1.0 - s;
      r = 1.0 - r;
    }
    out.push_back(t[0] + s * (t[1] - t[0]) + r * (t[2] - t[0]));
  }
  return out;
}

MeshCheck CheckMesh(const TriMesh& mesh) {
  MeshCheck c;
  // Directed edge -> count; the undirected count is the sum of both directions.
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> directed;
  const auto n = static_cast<std::uint32_t>(mesh.vertices.size());
  for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
    const auto& face = mesh.faces[f];
    if (face[0] >= n || face[1] >= n || face[2] >= n) {
      ++c.bad_indices;
      continue;
    }
    const auto t = mesh.Triangle(f);
    if (face[0] == face[1] || face[1] == face[2] || face[0] == face[2] ||
        !((t[1] - t[0]).cross(t[2] - t[0]).norm() > 0.0)) {
      ++c.degenerate_faces;
    }
    for (std::size_t k = 0; k < 3; ++k) ++directed[{face[k], face[(k + 1) % 3]}];
  }
  for (const auto& [edge, count] : directed) {
    if (count > 1) ++c.misoriented_edges;
    const auto back = directed.find({edge.second, edge.first});
    const std::uint32_t other = back == directed.end() ? 0 : back->second;
    if (edge.first > edge.second && other > 0) continue;  // counted from the other side
    const std::uint32_t total = count + other;
    if (total == 1) ++c.boundary_edges;
    if (total > 2) ++c.non_manifold_edges;
  }
  c.watertight = !mesh.faces.empty() && c.boundary_edges == 0 && c.non_manifold_edges == 0 &&
                 c.misoriented_edges == 0 && c.degenerate_faces == 0 && c.bad_indices == 0;
  return c;
}

Vec3 ClosestPointOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  // Voronoi regions of the vertices, then of the edges, else the face.
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return a;
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return a + ab * (d1 / (d1 - d3));
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return a + ac * (d2 / (d2 - d6));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
    return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
  }
  const double denom = va + vb + vc;
  if (!(denom > 0.0)) return a;  // degenerate triangle
  return a + ab * (vb / denom) + ac * (vc / denom);
}

}  // namespace tactus::host::model
