// Closed triangle meshes from functions sampled on a grid: marching tetrahedra (six per
// cube, all split along the same diagonal, so neighbouring cubes share their faces'
// triangles and the mesh is watertight where the grid's boundary is outside). Shared by the
// shape generator (a CSG solid to the mesh the rig touches) and the host's implicit surface
// reconstruction. Host builds only: it allocates.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "common/math.h"
#include "hal/sim/csg.h"

namespace tactus::sim {

struct GridSpec {
  Vec3 origin = Vec3::Zero();  // m, the grid point (0, 0, 0)
  double cell = 0.001;         // m between grid points
  long nx = 0, ny = 0, nz = 0;
  std::size_t Index(long i, long j, long k) const {
    return static_cast<std::size_t>((k * ny + j) * nx + i);
  }
  Vec3 Position(long i, long j, long k) const {
    return origin +
           cell * Vec3(static_cast<double>(i), static_cast<double>(j), static_cast<double>(k));
  }
  std::size_t size() const { return static_cast<std::size_t>(nx * ny * nz); }
};

struct IndexedMesh {
  std::vector<Vec3> vertices;
  std::vector<std::array<std::uint32_t, 3>> faces;  // counter-clockwise seen from outside
  std::vector<std::array<Vec3, 3>> Triangles() const;
};

// Contours the zero level of `values` (negative inside, one per grid point, x fastest) into
// `vertices` and `faces` (appended; one vertex per crossed grid edge, faces facing out). A
// value of exactly 0 counts as outside.
void ContourGrid(const GridSpec& grid, const std::vector<double>& values,
                 std::vector<Vec3>& vertices, std::vector<std::array<std::uint32_t, 3>>& faces);

struct SolidMeshOptions {
  double cell = 0.001;  // m
  // Grid points are evaluated only in blocks this many cells across whose centre is within
  // the block's reach of the surface (the function is 1-Lipschitz); the rest take the
  // centre's sign.
  int block = 4;
  long max_points = 60'000'000;
};

// Contours the zero level of a 1-Lipschitz signed distance (negative inside) sampled on
// `grid` into `mesh` (appended), evaluating it only in blocks of `block` cells that may hold
// the surface (as SolidMeshOptions says). The caller keeps the grid's boundary outside.
// `values`, when given, receives the grid's values (those of skipped blocks carry only their
// sign).
void MeshSampled(const GridSpec& grid, const std::function<double(const Vec3&)>& distance,
                 int block, IndexedMesh& mesh, std::vector<double>* values = nullptr);

// The solid's closed mesh (its frame, metres). "" or why not (an invalid solid, an empty
// one, a grid beyond max_points).
std::string MeshSolid(const CsgSolid& solid, const SolidMeshOptions& options, IndexedMesh& mesh);

}  // namespace tactus::sim
