// Whether points are inside a closed triangle mesh: the parity of the faces a ray from the
// point straight up (+z) crosses, with a grid over x, y of the faces' footprints so that a
// query tests only the faces above its own cell. A ray through an edge or a vertex counts
// it once: each point of the plane belongs to exactly one of the faces whose footprints tile
// the plane round it (a fixed rule on the edges, as rasterisers fill triangles).
#pragma once

#include <cstdint>
#include <vector>

#include "host/model/mesh.h"

namespace tactus::host::model {

class MeshInside {
 public:
  // `cell`: the grid's spacing (m) in x and y; a few times the mean edge length is right.
  MeshInside(const TriMesh& mesh, double cell);
  bool Inside(const Vec3& p) const;
  // The mesh's bounding box (empty mesh: lower > upper).
  const Vec3& lower() const { return lower_; }
  const Vec3& upper() const { return upper_; }

 private:
  const TriMesh& mesh_;
  double cell_;
  Vec3 lower_, upper_;
  std::int64_t nx_ = 0, ny_ = 0;
  std::vector<std::uint32_t> start_;  // per cell, into items_ (CSR layout)
  std::vector<std::uint32_t> items_;  // face indices
};

}  // namespace tactus::host::model
