// How much of the object the contacts know (issue 24, item 3): the surface model's mesh
// sampled area-uniformly, each sample
//   - on the table (within base_height of it): the face the object stands on, left out;
//   - lower than the tip can touch a wall (reach_height over the table: the tip centre's
//     floor, its radius and a millimetre): unreachable, reported apart;
//   - known when a contact is within the surface model's support of it (SurfaceModel's
//     weight is not zero there: the model is the contacts' and not the far field's guess);
//   - else unknown: a region the exploration never came near (the inside of a bowl, a
//     ring's hole, an overhang's underside), reported with its area and where it is.
// known_pct = known / (known + unknown) * 100: the reachable surface's share known.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "host/model/loft.h"
#include "host/model/mesh.h"
#include "host/model/surface_model.h"

namespace tactus::host::model {

struct CoverageOptions {
  std::size_t samples = 20000;
  std::uint64_t seed = 1;
  double table_z = 0.0;         // m, world
  double reach_height = 0.011;  // m over the table: lower, a vertical wall is out of reach
  // m: the mesh's base is contoured a cell under the table; its samples lie within this.
  double base_height = 0.001;
};

struct Coverage {
  double area_cm2 = 0.0;                 // the surface model's mesh, its base on the table left out
  double known_pct = 0.0;                // of the reachable area
  double unknown_cm2 = 0.0;              // reachable, and no contact near it
  Vec3 unknown_centroid = Vec3::Zero();  // m, world: where the unknown samples are (mean)
  double unknown_z_min = 0.0, unknown_z_max = 0.0;  // m, world: their height range
  double unreachable_cm2 = 0.0;                     // under reach_height (along the table)
  double lowest_contact_z = 0.0;                    // m, world
};

// "" or why not (no contacts, an empty mesh).
std::string MeasureCoverage(const SurfaceModel& model, const TriMesh& mesh,
                            const std::vector<SurfacePoint>& points, const CoverageOptions& options,
                            Coverage& out);

}  // namespace tactus::host::model
