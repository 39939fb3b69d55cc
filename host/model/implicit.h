// A general surface reconstruction for unordered clouds of oriented points (no planes, no
// order): Hoppe et al.'s signed distance (1992), f(x) = n_i . (x - p_i) for the contact p_i
// nearest x, sampled on a grid and contoured by marching tetrahedra (six per cube, split
// along the same diagonal everywhere, so neighbouring cells share their faces' triangles).
// Grid points on the box's boundary count as outside, so the surface is closed; the box's
// bottom is the table. Shared edge vertices make the mesh watertight.
#pragma once

#include <string>
#include <vector>

#include "host/model/loft.h"
#include "host/model/mesh.h"

namespace tactus::host::model {

struct ImplicitOptions {
  double cell = 0.002;    // m, grid spacing
  double margin = 0.004;  // m, the box around the points (not below the table)
  double table_z = 0.0;   // m, world
};

// "" or why not (too few points, a grid beyond 40 million cells).
std::string ReconstructImplicit(const std::vector<SurfacePoint>& points,
                                const ImplicitOptions& options, TriMesh& mesh);

}  // namespace tactus::host::model
