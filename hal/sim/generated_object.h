// A generated object (hal/sim/shape_generator.h) as the rig touches it: the solid meshed on a
// grid (hal/sim/sdf_mesher.h) into a closed MeshShape, whose exact distance is the ground
// truth. Host builds only: it allocates.
#pragma once

#include <cstdint>
#include <string>

#include "hal/sim/mesh_shape.h"
#include "hal/sim/sdf_mesher.h"
#include "hal/sim/shape_generator.h"

namespace tactus::sim {

struct GeneratedObject {
  GeneratedShape shape;  // the solid it was meshed from
  IndexedMesh mesh;      // metres, the object's frame
  MeshShape truth;       // the mesh as a rig object
  // The seed the solid was drawn from: the requested one, or the first of its retries
  // (seed + k * kRetryStride) when a cut left part of the solid floating.
  std::uint64_t drawn_seed = 0;
};

inline constexpr std::uint64_t kRetryStride = 1ull << 40;
inline constexpr double kGeneratedCell = 0.0015;  // m, the mesh's grid

// Generates, meshes and checks one object: the family drawn from the seed, or `family`
// (nullptr: drawn). "" or why not.
std::string MakeGeneratedObject(std::uint64_t seed, const ShapeFamily* family,
                                const GeneratorLimits& limits, GeneratedObject& out,
                                double cell = kGeneratedCell);

// The mesh's lowest vertex (z, metres; +infinity for no vertices).
double LowestZ(const IndexedMesh& mesh);

// The mesh's connected parts (by shared vertices) whose lowest point is above `clearance`:
// a part that floats over the table.
int FloatingParts(const IndexedMesh& mesh, double clearance);

}  // namespace tactus::sim
