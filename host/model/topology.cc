#include "host/model/topology.h"

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <unordered_set>
#include <vector>

namespace tactus::host::model {
namespace {

class UnionFind {
 public:
  explicit UnionFind(std::size_t n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), 0); }
  std::size_t Find(std::size_t a) {
    while (parent_[a] != a) a = parent_[a] = parent_[parent_[a]];
    return a;
  }
  void Join(std::size_t a, std::size_t b) { parent_[Find(a)] = Find(b); }

 private:
  std::vector<std::size_t> parent_;
};

// True when every vertex's faces form one fan (its link is one cycle): two pieces that meet
// at a vertex only, or a cone pinched there, are not a surface the Euler formula counts.
bool VerticesManifold(const TriMesh& mesh) {
  std::vector<std::vector<std::uint32_t>> around(mesh.vertices.size());
  for (std::uint32_t f = 0; f < mesh.faces.size(); ++f)
    for (std::uint32_t v : mesh.faces[f]) around[v].push_back(f);
  std::vector<std::uint32_t> link;
  for (std::uint32_t v = 0; v < around.size(); ++v) {
    if (around[v].empty()) continue;
    // The link's vertices (the other corners), and its edges (one per face) joined up.
    link.clear();
    for (std::uint32_t f : around[v])
      for (std::uint32_t w : mesh.faces[f])
        if (w != v) link.push_back(w);
    std::sort(link.begin(), link.end());
    link.erase(std::unique(link.begin(), link.end()), link.end());
    if (link.size() != around[v].size()) return false;  // a cycle has as many edges as vertices
    UnionFind pieces(link.size());
    auto at = [&](std::uint32_t w) {
      return static_cast<std::size_t>(std::lower_bound(link.begin(), link.end(), w) - link.begin());
    };
    for (std::uint32_t f : around[v]) {
      std::uint32_t ends[2], n = 0;
      for (std::uint32_t w : mesh.faces[f])
        if (w != v) ends[n++] = w;
      pieces.Join(at(ends[0]), at(ends[1]));
    }
    for (std::size_t i = 1; i < link.size(); ++i)
      if (pieces.Find(i) != pieces.Find(0)) return false;
  }
  return true;
}

}  // namespace

Topology MeshTopology(const TriMesh& mesh) {
  Topology t;
  const MeshCheck check = CheckMesh(mesh);
  t.closed = check.watertight && check.degenerate_faces == 0 && check.bad_indices == 0 &&
             !mesh.faces.empty() && VerticesManifold(mesh);
  if (!t.closed) return t;
  std::vector<bool> used(mesh.vertices.size(), false);
  std::unordered_set<std::uint64_t> edges;
  edges.reserve(mesh.faces.size() * 2);
  UnionFind pieces(mesh.vertices.size());
  for (const auto& f : mesh.faces) {
    for (std::size_t e = 0; e < 3; ++e) {
      const std::uint32_t a = f[e], b = f[(e + 1) % 3];
      used[a] = true;
      pieces.Join(a, b);
      edges.insert((std::uint64_t{std::min(a, b)} << 32) | std::max(a, b));
    }
  }
  std::unordered_set<std::size_t> roots;
  long vertices = 0;
  for (std::size_t v = 0; v < used.size(); ++v) {
    if (!used[v]) continue;
    ++vertices;
    roots.insert(pieces.Find(v));
  }
  t.components = roots.size();
  t.euler = vertices - static_cast<long>(edges.size()) + static_cast<long>(mesh.faces.size());
  t.genus = static_cast<long>(t.components) - t.euler / 2;
  return t;
}

}  // namespace tactus::host::model
