// Distance from points to a triangle mesh, exact (closest point on each candidate
// triangle), with a uniform grid of triangle bounding boxes so a query visits only the
// cells near the point.
#pragma once

#include <cstdint>
#include <vector>

#include "host/model/mesh.h"

namespace tactus::host::model {

class MeshDistance {
 public:
  // `cell`: grid spacing (m); a few times the mean edge length is right.
  MeshDistance(const TriMesh& mesh, double cell);
  // Unsigned distance from p to the mesh (m); infinity for an empty mesh.
  double Distance(const Vec3& p) const;

 private:
  std::int64_t Index(std::int64_t i, std::int64_t j, std::int64_t k) const {
    return (k * ny_ + j) * nx_ + i;
  }
  const TriMesh& mesh_;
  double cell_;
  Vec3 origin_ = Vec3::Zero();
  std::int64_t nx_ = 0, ny_ = 0, nz_ = 0;
  std::vector<std::uint32_t> start_;          // per cell, into items_ (CSR layout)
  std::vector<std::uint32_t> items_;          // face indices
  mutable std::vector<std::uint32_t> stamp_;  // per face: the query that last tested it
  mutable std::uint32_t query_ = 0;
};

}  // namespace tactus::host::model
