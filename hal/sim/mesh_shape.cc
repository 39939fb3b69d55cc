#include "hal/sim/mesh_shape.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>
#include <utility>

namespace tactus::sim {
namespace {

enum class Feature : std::uint8_t { kFace, kVertex0, kVertex1, kVertex2, kEdge0, kEdge1, kEdge2 };

// Closest point on triangle abc to p, and the feature it lies on (Ericson, Real-Time
// Collision Detection, 5.1.5). Edge i joins vertex i and vertex i + 1.
Vec3 ClosestOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c, Feature& f) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) {
    f = Feature::kVertex0;
    return a;
  }
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) {
    f = Feature::kVertex1;
    return b;
  }
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) {
    f = Feature::kEdge0;
    return a + (d1 / (d1 - d3)) * ab;
  }
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) {
    f = Feature::kVertex2;
    return c;
  }
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) {
    f = Feature::kEdge2;
    return a + (d2 / (d2 - d6)) * ac;
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
    f = Feature::kEdge1;
    return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
  }
  f = Feature::kFace;
  const double denom = 1.0 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

Bounds Empty() { return {Vec3::Constant(1e300), Vec3::Constant(-1e300)}; }
void Grow(Bounds& b, const Vec3& p) {
  b.lower = b.lower.cwiseMin(p);
  b.upper = b.upper.cwiseMax(p);
}
double BoxDistanceSq(const Bounds& b, const Vec3& p) {
  return (b.lower - p).cwiseMax(p - b.upper).cwiseMax(0.0).squaredNorm();
}

std::string ParseAscii(const std::string& text, const std::string& path,
                       std::vector<std::array<Vec3, 3>>& out) {
  std::istringstream lines(text);
  std::string line;
  long number = 0;
  int in_loop = -1;  // vertices read in the current loop, -1 outside
  std::array<Vec3, 3> tri;
  while (std::getline(lines, line)) {
    ++number;
    std::istringstream words(line);
    std::string word;
    if (!(words >> word)) continue;
    auto where = [&]() { return path + ":" + std::to_string(number) + ": "; };
    if (word == "vertex") {
      if (in_loop < 0 || in_loop >= 3) return where() + "a vertex outside a facet's loop of three";
      double x = 0, y = 0, z = 0;
      std::string rest;
      if (!(words >> x >> y >> z) || (words >> rest) || !std::isfinite(x) || !std::isfinite(y) ||
          !std::isfinite(z)) {
        return where() + "expected 'vertex X Y Z' with three finite numbers";
      }
      tri[static_cast<std::size_t>(in_loop++)] = Vec3(x, y, z) * 1e-3;
    } else if (word == "outer") {
      in_loop = 0;
    } else if (word == "endloop") {
      if (in_loop != 3) return where() + "a facet's loop needs exactly three vertices";
      out.push_back(tri);
      in_loop = -1;
    } else if (word != "solid" && word != "facet" && word != "endfacet" && word != "endsolid") {
      return where() + "unexpected '" + word + "' in an ASCII STL";
    }
  }
  if (in_loop >= 0) return path + ":" + std::to_string(number) + ": the file ends inside a facet";
  return "";
}

std::uint64_t EdgeKey(std::uint32_t a, std::uint32_t b) {
  return (static_cast<std::uint64_t>(a) << 32) | b;
}

// Lexicographic on (x, y, z); -0 and +0 compare equal, so they weld.
bool Before(const Vec3& a, const Vec3& b) {
  if (a.x() != b.x()) return a.x() < b.x();
  if (a.y() != b.y()) return a.y() < b.y();
  return a.z() < b.z();
}

// Welds the triangles' corners (3t + k) by exact position: each corner's vertex id, ids
// given in the order of first use. Sorted, not hashed: a 100k-triangle generated object's
// load was a third of its property run with hash maps.
std::vector<std::uint32_t> WeldCorners(const std::vector<std::array<Vec3, 3>>& triangles,
                                       std::vector<Vec3>& vertices) {
  struct Corner {
    Vec3 p;
    std::uint32_t c;
  };
  const std::size_t n = 3 * triangles.size();
  std::vector<Corner> sorted(n);
  for (std::size_t c = 0; c < n; ++c)
    sorted[c] = {triangles[c / 3][c % 3], static_cast<std::uint32_t>(c)};
  std::sort(sorted.begin(), sorted.end(), [](const Corner& a, const Corner& b) {
    if (Before(a.p, b.p)) return true;
    if (Before(b.p, a.p)) return false;
    return a.c < b.c;
  });
  // Each corner's first corner at the same place (the lowest index: ties sort by index).
  std::vector<std::uint32_t> first(n);
  for (std::size_t i = 0; i < n; ++i) {
    const bool same = i > 0 && !Before(sorted[i - 1].p, sorted[i].p);
    first[sorted[i].c] = same ? first[sorted[i - 1].c] : sorted[i].c;
  }
  std::vector<std::uint32_t> id(n);
  for (std::size_t c = 0; c < n; ++c) {
    if (first[c] == c) {
      id[c] = static_cast<std::uint32_t>(vertices.size());
      vertices.push_back(triangles[c / 3][c % 3]);
    } else {
      id[c] = id[first[c]];
    }
  }
  return id;
}

// The repair of a refused mesh (MeshShape::SetTriangles): near-duplicate vertices welded,
// facets with a repeated vertex dropped, zero-area facets on a line dropped by splitting
// their neighbour across the long edge.
constexpr std::size_t kMaxSplits = 1000;  // more zero-area facets than this: left refused

struct UnionFind {
  std::vector<std::uint32_t> parent;
  explicit UnionFind(std::size_t n) : parent(n) {
    for (std::size_t i = 0; i < n; ++i) parent[i] = static_cast<std::uint32_t>(i);
  }
  std::uint32_t Find(std::uint32_t i) {
    while (parent[i] != i) {
      parent[i] = parent[parent[i]];
      i = parent[i];
    }
    return i;
  }
  void Join(std::uint32_t a, std::uint32_t b) {  // the lower index represents the set
    a = Find(a);
    b = Find(b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  }
};

// Each vertex's representative among those within `tolerance` of it (transitively): a grid
// of cells `tolerance` wide, each vertex compared with the vertices of its 27 cells.
std::vector<std::uint32_t> NearDuplicates(const std::vector<Vec3>& vertices, double tolerance) {
  using Cell = std::array<std::int64_t, 3>;
  auto cell_of = [&](const Vec3& p) {
    return Cell{static_cast<std::int64_t>(std::floor(p.x() / tolerance)),
                static_cast<std::int64_t>(std::floor(p.y() / tolerance)),
                static_cast<std::int64_t>(std::floor(p.z() / tolerance))};
  };
  std::vector<std::pair<Cell, std::uint32_t>> cells(vertices.size());
  for (std::size_t i = 0; i < vertices.size(); ++i)
    cells[i] = {cell_of(vertices[i]), static_cast<std::uint32_t>(i)};
  std::sort(cells.begin(), cells.end());
  UnionFind sets(vertices.size());
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    const Cell c = cell_of(vertices[i]);
    for (std::int64_t dx = -1; dx <= 1; ++dx) {
      for (std::int64_t dy = -1; dy <= 1; ++dy) {
        for (std::int64_t dz = -1; dz <= 1; ++dz) {
          const Cell n{c[0] + dx, c[1] + dy, c[2] + dz};
          auto it =
              std::lower_bound(cells.begin(), cells.end(), std::pair<Cell, std::uint32_t>(n, 0));
          for (; it != cells.end() && it->first == n; ++it) {
            if (it->second != i && (vertices[it->second] - vertices[i]).norm() <= tolerance)
              sets.Join(static_cast<std::uint32_t>(i), it->second);
          }
        }
      }
    }
  }
  std::vector<std::uint32_t> rep(vertices.size());
  for (std::size_t i = 0; i < vertices.size(); ++i)
    rep[i] = sets.Find(static_cast<std::uint32_t>(i));
  return rep;
}

bool ZeroArea(const Vec3& a, const Vec3& b, const Vec3& c) {
  return !((b - a).cross(c - a).norm() > 1e-18);
}

}  // namespace

std::string MeshShape::RepairText(const Repairs& r) {
  std::string text;
  auto add = [&](std::size_t n, const char* one, const char* many) {
    if (n == 0) return;
    text += text.empty() ? "" : ", ";
    text += std::to_string(n) + " " + (n == 1 ? one : many);
  };
  add(r.welded_vertices, "near-duplicate vertex welded", "near-duplicate vertices welded");
  add(r.dropped_facets, "degenerate (zero-area) facet dropped",
      "degenerate (zero-area) facets dropped");
  add(r.split_facets, "neighbour split to drop one", "neighbours split to drop them");
  return text;
}

std::vector<std::array<Vec3, 3>> MeshShape::Repair(
    const std::vector<std::array<Vec3, 3>>& triangles, Repairs& done) {
  std::vector<Vec3> vertices;
  const std::vector<std::uint32_t> corner = WeldCorners(triangles, vertices);
  const std::vector<std::uint32_t> rep = NearDuplicates(vertices, kWeldToleranceM);
  for (std::size_t i = 0; i < rep.size(); ++i) {
    if (rep[i] != i) ++done.welded_vertices;
  }
  // Facets by representative vertex; those with a repeated one dropped.
  std::vector<std::array<std::uint32_t, 3>> faces;
  faces.reserve(triangles.size());
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    const std::array<std::uint32_t, 3> f{rep[corner[3 * t]], rep[corner[3 * t + 1]],
                                         rep[corner[3 * t + 2]]};
    if (f[0] == f[1] || f[1] == f[2] || f[2] == f[0]) {
      ++done.dropped_facets;
      continue;
    }
    faces.push_back(f);
  }
  // A zero-area facet (a, b, m) with m on its long edge ab: the facet across that edge,
  // (b, a, d), becomes (b, m, d) and (m, a, d), which take over the zero-area facet's
  // other two edges.
  for (std::size_t t = 0; t < faces.size() && done.split_facets < kMaxSplits;) {
    const std::array<std::uint32_t, 3> f = faces[t];
    const Vec3 &p0 = vertices[f[0]], &p1 = vertices[f[1]], &p2 = vertices[f[2]];
    if (!ZeroArea(p0, p1, p2)) {
      ++t;
      continue;
    }
    std::size_t k = 0;  // the long edge runs from f[k] to f[k + 1]
    double longest = -1.0;
    for (std::size_t i = 0; i < 3; ++i) {
      const double l = (vertices[f[(i + 1) % 3]] - vertices[f[i]]).norm();
      if (l > longest) {
        longest = l;
        k = i;
      }
    }
    const std::uint32_t a = f[k], b = f[(k + 1) % 3], m = f[(k + 2) % 3];
    std::size_t across = faces.size();
    std::size_t at = 0;
    for (std::size_t u = 0; u < faces.size() && across == faces.size(); ++u) {
      for (std::size_t i = 0; i < 3; ++i) {
        if (u != t && faces[u][i] == b && faces[u][(i + 1) % 3] == a) {
          across = u;
          at = i;
          break;
        }
      }
    }
    if (across == faces.size()) {
      ++t;  // nothing to split: left for the checks to refuse
      continue;
    }
    const std::uint32_t d = faces[across][(at + 2) % 3];
    faces[across] = {b, m, d};
    faces.push_back({m, a, d});
    faces.erase(faces.begin() + static_cast<std::ptrdiff_t>(t));
    ++done.dropped_facets;
    ++done.split_facets;
  }
  std::vector<std::array<Vec3, 3>> out(faces.size());
  for (std::size_t t = 0; t < faces.size(); ++t) {
    for (std::size_t k = 0; k < 3; ++k) out[t][k] = vertices[faces[t][k]];
  }
  return out;
}

std::string MeshShape::LoadStl(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return "cannot open '" + path + "'";
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return ParseStl(buffer.str(), path);
}

std::string MeshShape::ParseStl(const std::string& data, const std::string& path) {
  if (data.empty()) return path + ": empty file";
  std::vector<std::array<Vec3, 3>> triangles;
  std::uint32_t count = 0;
  if (data.size() >= 84) std::memcpy(&count, data.data() + 80, 4);
  const bool binary = data.size() >= 84 && data.size() == 84 + 50ull * count;
  if (binary) {
    for (std::uint32_t t = 0; t < count; ++t) {
      std::array<Vec3, 3> tri;
      for (int v = 0; v < 3; ++v) {
        float xyz[3];
        std::memcpy(xyz, data.data() + 84 + 50ull * t + 12 + 12 * v, 12);
        if (!std::isfinite(xyz[0]) || !std::isfinite(xyz[1]) || !std::isfinite(xyz[2]))
          return path + ": triangle " + std::to_string(t) + ": a non-finite coordinate";
        tri[static_cast<std::size_t>(v)] =
            Vec3(static_cast<double>(xyz[0]), static_cast<double>(xyz[1]),
                 static_cast<double>(xyz[2])) *
            1e-3;
      }
      triangles.push_back(tri);
    }
  } else if (data.compare(0, 5, "solid") == 0) {
    std::string problem = ParseAscii(data, path, triangles);
    if (!problem.empty()) return problem;
  } else {
    return path +
           ": not an STL file (no 'solid' header, and the size does not match a binary "
           "STL's triangle count)";
  }
  if (triangles.empty()) return path + ": no triangles";
  return SetTriangles(triangles, path);
}

std::string MeshShape::SetTriangles(const std::vector<std::array<Vec3, 3>>& triangles,
                                    const std::string& name) {
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    for (const Vec3& p : triangles[t]) {
      // Beyond 100 m is a corrupted file (and overflows the volume; found by fuzzing).
      if (!p.allFinite() || p.cwiseAbs().maxCoeff() > 100.0)
        return name + ": triangle " + std::to_string(t) + ": a vertex beyond 100 m";
    }
  }
  std::string problem = Assemble(triangles, name);
  if (problem.empty()) {
    repairs_ = {};
    repair_note_.clear();
    return "";
  }
  Repairs done;
  const std::vector<std::array<Vec3, 3>> repaired = Repair(triangles, done);
  if (done.welded_vertices == 0 && done.dropped_facets == 0) return problem;
  const std::string what = RepairText(done);
  const std::string again = Assemble(repaired, name);
  if (!again.empty()) return again + " (after the repair: " + what + ")";
  repairs_ = done;
  repair_note_ = name + ": repaired: " + what;
  return "";
}

std::string MeshShape::Assemble(const std::vector<std::array<Vec3, 3>>& triangles,
                                const std::string& name) {
  if (triangles.empty()) return name + ": no triangles";
  std::vector<Vec3> vertices;
  const std::vector<std::uint32_t> corner = WeldCorners(triangles, vertices);
  std::vector<Face> faces(triangles.size());
  // The directed edges (a << 32 | b) with their corner (3t + k), sorted: the same edge twice
  // in the same direction is non-manifold, reported at the later triangle.
  std::vector<std::pair<std::uint64_t, std::uint32_t>> directed;
  directed.reserve(corner.size());
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    for (std::size_t k = 0; k < 3; ++k) {
      faces[t].v[k] = corner[3 * t + k];
      directed.emplace_back(EdgeKey(corner[3 * t + k], corner[3 * t + (k + 1) % 3]),
                            static_cast<std::uint32_t>(3 * t + k));
    }
  }
  std::sort(directed.begin(), directed.end());
  std::size_t twice = faces.size();  // the first triangle that repeats a directed edge
  for (std::size_t i = 1; i < directed.size(); ++i) {
    if (directed[i].first == directed[i - 1].first)
      twice = std::min<std::size_t>(twice, directed[i].second / 3);
  }
  for (std::size_t t = 0; t < faces.size(); ++t) {
    Face& f = faces[t];
    const Vec3 n = (vertices[f.v[1]] - vertices[f.v[0]]).cross(vertices[f.v[2]] - vertices[f.v[0]]);
    if (!(n.norm() > 1e-18)) return name + ": triangle " + std::to_string(t) + " is degenerate";
    f.normal = n.normalized();
    if (t == twice) {
      return name + ": triangle " + std::to_string(t) +
             ": non-manifold (an edge used twice in the same direction: more than two "
             "triangles on it, or inconsistent orientation)";
    }
  }
  // Closed: every directed edge has its reverse. An edge's id is given at its a < b
  // direction, to both corners that use it.
  std::size_t boundary = 0;
  std::uint32_t edges = 0;
  for (const auto& [edge, c] : directed) {
    const auto a = static_cast<std::uint32_t>(edge >> 32), b = static_cast<std::uint32_t>(edge);
    const auto it = std::lower_bound(directed.begin(), directed.end(),
                                     std::pair<std::uint64_t, std::uint32_t>(EdgeKey(b, a), 0));
    if (it == directed.end() || it->first != EdgeKey(b, a)) {
      ++boundary;
    } else if (a < b) {
      faces[c / 3].e[c % 3] = edges;
      faces[it->second / 3].e[it->second % 3] = edges;
      ++edges;
    }
  }
  if (boundary > 0) {
    return name + ": not closed (" + std::to_string(boundary) +
           " edges belong to one triangle only)";
  }
  // Each edge's normal sums its two faces' in triangle order.
  std::vector<Vec3> edge_normals(edges, Vec3::Zero());
  for (const Face& f : faces) {
    for (std::uint32_t e : f.e) edge_normals[e] += f.normal;
  }
  // Angle-weighted vertex pseudo-normals, the volume, the box.
  std::vector<Vec3> vertex_normals(vertices.size(), Vec3::Zero());
  double volume = 0.0;
  Bounds box = Empty();
  for (const Face& f : faces) {
    for (std::size_t k = 0; k < 3; ++k) {
      const Vec3& p = vertices[f.v[k]];
      const Vec3 u = (vertices[f.v[(k + 1) % 3]] - p).normalized();
      const Vec3 w = (vertices[f.v[(k + 2) % 3]] - p).normalized();
      vertex_normals[f.v[k]] += std::acos(std::clamp(u.dot(w), -1.0, 1.0)) * f.normal;
      Grow(box, p);
    }
    volume += vertices[f.v[0]].dot(vertices[f.v[1]].cross(vertices[f.v[2]])) / 6.0;
  }
  // A closed surface of so little volume for its area is flat or doubled (two facets back to
  // back: every edge twice, once each way, and the volumes cancel): no solid to touch.
  double area = 0.0;
  for (const Face& f : faces) {
    area += 0.5 *
            (vertices[f.v[1]] - vertices[f.v[0]]).cross(vertices[f.v[2]] - vertices[f.v[0]]).norm();
  }
  constexpr double kLeastVolumeShare = 1e-6;  // of area^(3/2); a sphere's is 0.094
  if (faces.size() < 4 || !(std::abs(volume) > kLeastVolumeShare * area * std::sqrt(area)))
    return name + ": encloses no volume (" + std::to_string(faces.size()) +
           " triangles; a flat or doubled surface)";
  if (!(volume > 0.0)) return name + ": the mesh is inside out (its normals point inwards)";

  vertices_ = std::move(vertices);
  vertex_normals_ = std::move(vertex_normals);
  edge_normals_ = std::move(edge_normals);
  faces_ = std::move(faces);
  volume_ = volume;
  box_ = box;
  order_.resize(faces_.size());
  for (std::size_t i = 0; i < order_.size(); ++i) order_[i] = static_cast<std::uint32_t>(i);
  nodes_.clear();
  nodes_.reserve(2 * faces_.size());
  nodes_.push_back({});
  std::vector<FaceBound> bounds(faces_.size());
  for (std::size_t i = 0; i < faces_.size(); ++i) {
    FaceBound& fb = bounds[i];
    fb.box = Empty();
    fb.centre = Vec3::Zero();
    for (std::uint32_t v : faces_[i].v) {
      Grow(fb.box, vertices_[v]);
      fb.centre += vertices_[v] / 3.0;
    }
    const std::array<std::uint32_t, 3>& v = faces_[i].v;
    fb.sum = vertices_[v[0]] + vertices_[v[1]] + vertices_[v[2]];
  }
  Build(0, 0, static_cast<std::uint32_t>(faces_.size()), bounds);
  return "";
}

void MeshShape::Build(std::uint32_t node, std::uint32_t begin, std::uint32_t end,
                      const std::vector<FaceBound>& bounds) {
  Bounds box = Empty();
  Bounds centres = Empty();
  for (std::uint32_t i = begin; i < end; ++i) {
    const FaceBound& fb = bounds[order_[i]];
    box.lower = box.lower.cwiseMin(fb.box.lower);
    box.upper = box.upper.cwiseMax(fb.box.upper);
    Grow(centres, fb.centre);
  }
  nodes_[node].box = box;
  if (end - begin <= 4) {
    nodes_[node].first = begin;
    nodes_[node].count = end - begin;
    return;
  }
  Eigen::Index axis = 0;
  (centres.upper - centres.lower).maxCoeff(&axis);
  const std::uint32_t mid = begin + (end - begin) / 2;
  std::nth_element(
      order_.begin() + begin, order_.begin() + mid, order_.begin() + end,
      [&](std::uint32_t a, std::uint32_t b) { return bounds[a].sum(axis) < bounds[b].sum(axis); });
  const auto left = static_cast<std::uint32_t>(nodes_.size());
  nodes_.push_back({});
  nodes_.push_back({});
  nodes_[node].first = left;
  nodes_[node].count = 0;
  Build(left, begin, mid, bounds);
  Build(left + 1, mid, end, bounds);
}

SurfaceQuery MeshShape::Query(const Vec3& p) const {
  SurfaceQuery out{1e9, Vec3::UnitZ()};
  if (faces_.empty()) return out;
  double best = 1e300;
  Vec3 best_point = Vec3::Zero();
  Vec3 best_normal = Vec3::UnitZ();
  std::uint32_t stack[128];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& n = nodes_[stack[--top]];
    if (BoxDistanceSq(n.box, p) >= best) continue;
    if (n.count > 0) {
      for (std::uint32_t i = n.first; i < n.first + n.count; ++i) {
        const Face& f = faces_[order_[i]];
        Feature feature = Feature::kFace;
        const Vec3 q =
            ClosestOnTriangle(p, vertices_[f.v[0]], vertices_[f.v[1]], vertices_[f.v[2]], feature);
        const double d = (p - q).squaredNorm();
        if (d < best) {
          best = d;
          best_point = q;
          switch (feature) {
            case Feature::kFace:
              best_normal = f.normal;
              break;
            case Feature::kVertex0:
              best_normal = vertex_normals_[f.v[0]];
              break;
            case Feature::kVertex1:
              best_normal = vertex_normals_[f.v[1]];
              break;
            case Feature::kVertex2:
              best_normal = vertex_normals_[f.v[2]];
              break;
            case Feature::kEdge0:
              best_normal = edge_normals_[f.e[0]];
              break;
            case Feature::kEdge1:
              best_normal = edge_normals_[f.e[1]];
              break;
            case Feature::kEdge2:
              best_normal = edge_normals_[f.e[2]];
              break;
          }
        }
      }
      continue;
    }
    // Nearer child last, so it is popped first.
    const std::uint32_t l = n.first, r = n.first + 1;
    const bool left_first = BoxDistanceSq(nodes_[l].box, p) < BoxDistanceSq(nodes_[r].box, p);
    if (top + 2 > 128) continue;  // unreachable for a median-split tree under 2^64 faces
    stack[top++] = left_first ? r : l;
    stack[top++] = left_first ? l : r;
  }
  const Vec3 d = p - best_point;
  const double distance = std::sqrt(best);
  const bool outside = d.dot(best_normal) >= 0.0;
  out.distance = outside ? distance : -distance;
  out.normal = distance > 1e-12 ? Vec3((outside ? d : -d) / distance) : best_normal.normalized();
  return out;
}

}  // namespace tactus::sim
