// A triangle mesh of the host's model (metres, world frame), and what the metrics and the
// exporters ask of it: volume, closedness, area-uniform surface samples, vertex normals.
#pragma once

#include <array>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "common/math.h"

namespace tactus::host::model {

struct TriMesh {
  std::vector<Vec3> vertices;
  std::vector<std::array<std::uint32_t, 3>> faces;  // counter-clockwise seen from outside

  std::array<Vec3, 3> Triangle(std::size_t f) const {
    return {vertices[faces[f][0]], vertices[faces[f][1]], vertices[faces[f][2]]};
  }
  // Enclosed volume by the divergence theorem (m^3; positive for an outward mesh).
  double Volume() const;
  double Area() const;
  // Area-weighted vertex normals (unit; zero for a vertex of degenerate faces only).
  std::vector<Vec3> VertexNormals() const;
  // `count` points uniformly distributed over the surface (seeded, repeatable).
  std::vector<Vec3> SampleSurface(std::size_t count, std::mt19937_64& rng) const;
};

struct MeshCheck {
  bool watertight = false;             // every edge in exactly two faces, once in each direction
  std::size_t boundary_edges = 0;      // edges of one face
  std::size_t non_manifold_edges = 0;  // edges of three or more faces
  std::size_t misoriented_edges = 0;   // edges used twice in the same direction
  std::size_t degenerate_faces = 0;    // repeated vertex index or zero area
  std::size_t bad_indices = 0;         // faces naming a vertex that does not exist
};
MeshCheck CheckMesh(const TriMesh& mesh);

// The closest point of triangle (a, b, c) to p.
Vec3 ClosestPointOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c);

}  // namespace tactus::host::model
