// The model of an explored object from its contacts: one ordered closed contour per plane,
// lofted into a watertight triangle mesh with a base on the table and a cap at the top.
//
// Each plane's contacts are ordered by their angle about the plane's centroid (the
// sections must be star-shaped about it, as every convex section and the rig's objects
// are) and resampled at `segments` equal angles. Consecutive contours are joined by
// cubic Hermite curves whose end tangents lie in the surface (perpendicular to the
// measured normals), `subdivisions` rings per gap. Below the lowest contour the wall goes
// down to the table along its measured slope (at most 30 degrees from the vertical) and
// closes with a 45-degree chamfer of `base_chamfer`:
// the tip cannot reach the band under its own radius, and the chamfer halves the error of
// both guesses there (a sharp edge and a rounded one). The top is closed flat at the top
// probe's height, or at the highest contour's when there was no top probe.
#pragma once

#include <string>
#include <vector>

#include "host/model/mesh.h"

namespace tactus::host::model {

inline constexpr int kTopPlane = -1;
// A contact of no plane (the host's mission's touches, explore/host_mission.h): in the surface
// model, not in a contour nor in the cap's height.
inline constexpr int kNoPlane = -2;

struct SurfacePoint {
  Vec3 point = Vec3::Zero();    // m, world
  Vec3 normal = Vec3::UnitZ();  // the object's outward normal, world
  int plane = 0;                // exploration plane index, kTopPlane or kNoPlane
};

struct LoftOptions {
  int segments = 128;                  // points per contour (3 to 4096)
  int subdivisions = 4;                // rings per gap between contours (1: straight)
  double table_z = 0.0;                // m, world
  double base_chamfer = 0.002;         // m; 0 for a sharp base edge
  std::size_t min_contour_points = 8;  // planes with fewer contacts are left out
};

struct Contour {
  int plane = 0;
  std::size_t contacts = 0;
  Vec3 centroid = Vec3::Zero();  // of the contacts
  double mean_z = 0.0;
  std::vector<Vec3> points;   // `segments`, at equal angles about the centroid, counter-clockwise
  std::vector<Vec3> normals;  // unit, outward
};

struct Model {
  std::vector<Contour> contours;  // by height
  TriMesh mesh;
  double top_z = 0.0;
  bool top_probed = false;
  std::size_t planes_left_out = 0;  // too few contacts
};

// Builds the model; "" or why it cannot (fewer than two usable contours, bad options).
std::string BuildModel(const std::vector<SurfacePoint>& contacts, const LoftOptions& options,
                       Model& model);

}  // namespace tactus::host::model
