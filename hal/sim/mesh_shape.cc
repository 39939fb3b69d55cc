#include "hal/sim/mesh_shape.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>
#include <unordered_map>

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

struct VertexKey {
  double x, y, z;
  bool operator==(const VertexKey& o) const { return x == o.x && y == o.y && z == o.z; }
};
struct VertexKeyHash {
  std::size_t operator()(const VertexKey& k) const {
    std::uint64_t h = 0x9E3779B97F4A7C15ull;
    for (double c : {k.x, k.y, k.z}) {
      std::uint64_t bits = 0;
      std::memcpy(&bits, &c, sizeof bits);
      h = (h ^ bits) * 0xBF58476D1CE4E5B9ull;
      h ^= h >> 31;
    }
    return static_cast<std::size_t>(h);
  }
};
std::uint64_t EdgeKey(std::uint32_t a, std::uint32_t b) {
  return (static_cast<std::uint64_t>(a) << 32) | b;
}

}  // namespace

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
  std::vector<Vec3> vertices;
  std::vector<Face> faces;
  // Hashed, not ordered: every id below is assigned in the triangles' order, so the result
  // does not depend on the containers (and the welding took most of a 400k-triangle load
  // with ordered maps).
  std::unordered_map<VertexKey, std::uint32_t, VertexKeyHash> index;
  std::unordered_map<std::uint64_t, std::uint32_t> directed;  // edge (a << 32 | b) -> face
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    Face f{};
    for (std::size_t k = 0; k < 3; ++k) {
      const Vec3& p = triangles[t][k];
      // Beyond 100 m is a corrupted file (and overflows the volume; found by fuzzing).
      if (!p.allFinite() || p.cwiseAbs().maxCoeff() > 100.0)
        return name + ": triangle " + std::to_string(t) + ": a vertex beyond 100 m";
      // + 0.0 turns -0 into +0, which compare equal (and welded in the ordered map).
      const VertexKey key{p.x() + 0.0, p.y() + 0.0, p.z() + 0.0};
      const auto it = index.find(key);
      if (it != index.end()) {
        f.v[k] = it->second;
      } else {
        f.v[k] = static_cast<std::uint32_t>(vertices.size());
        index.emplace(key, f.v[k]);
        vertices.push_back(p);
      }
    }
    const Vec3 n = (vertices[f.v[1]] - vertices[f.v[0]]).cross(vertices[f.v[2]] - vertices[f.v[0]]);
    if (!(n.norm() > 1e-18)) return name + ": triangle " + std::to_string(t) + " is degenerate";
    f.normal = n.normalized();
    for (std::size_t k = 0; k < 3; ++k) {
      if (!directed.emplace(EdgeKey(f.v[k], f.v[(k + 1) % 3]), static_cast<std::uint32_t>(t))
               .second) {
        return name + ": triangle " + std::to_string(t) +
               ": non-manifold (an edge used twice in the same direction: more than two "
               "triangles on it, or inconsistent orientation)";
      }
    }
    faces.push_back(f);
  }
  // Closed: every directed edge has its reverse. Edge ids from the lower-indexed direction.
  std::unordered_map<std::uint64_t, std::uint32_t> edge_id;
  std::vector<Vec3> edge_normals;
  std::size_t boundary = 0;
  for (const auto& [edge, face] : directed) {
    const auto a = static_cast<std::uint32_t>(edge >> 32), b = static_cast<std::uint32_t>(edge);
    if (directed.find(EdgeKey(b, a)) == directed.end()) ++boundary;
  }
  if (boundary > 0) {
    return name + ": not closed (" + std::to_string(boundary) +
           " edges belong to one triangle only)";
  }
  for (std::size_t t = 0; t < faces.size(); ++t) {
    for (std::size_t k = 0; k < 3; ++k) {
      const std::uint32_t a = faces[t].v[k], b = faces[t].v[(k + 1) % 3];
      const std::uint64_t key = EdgeKey(std::min(a, b), std::max(a, b));
      auto it = edge_id.find(key);
      if (it == edge_id.end()) {
        it = edge_id.emplace(key, static_cast<std::uint32_t>(edge_normals.size())).first;
        edge_normals.push_back(Vec3::Zero());
      }
      faces[t].e[k] = it->second;
      edge_normals[it->second] += faces[t].normal;
    }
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
  Build(0, 0, static_cast<std::uint32_t>(faces_.size()));
  return "";
}

void MeshShape::Build(std::uint32_t node, std::uint32_t begin, std::uint32_t end) {
  Bounds box = Empty();
  Bounds centres = Empty();
  for (std::uint32_t i = begin; i < end; ++i) {
    const Face& f = faces_[order_[i]];
    Vec3 c = Vec3::Zero();
    for (std::uint32_t v : f.v) {
      Grow(box, vertices_[v]);
      c += vertices_[v] / 3.0;
    }
    Grow(centres, c);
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
  auto centre = [&](std::uint32_t f) {
    const Face& face = faces_[f];
    return vertices_[face.v[0]](axis) + vertices_[face.v[1]](axis) + vertices_[face.v[2]](axis);
  };
  std::nth_element(order_.begin() + begin, order_.begin() + mid, order_.begin() + end,
                   [&](std::uint32_t a, std::uint32_t b) { return centre(a) < centre(b); });
  const auto left = static_cast<std::uint32_t>(nodes_.size());
  nodes_.push_back({});
  nodes_.push_back({});
  nodes_[node].first = left;
  nodes_[node].count = 0;
  Build(left, begin, mid);
  Build(left + 1, mid, end);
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
