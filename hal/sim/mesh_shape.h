// A closed triangle mesh as a rig object: the signed distance by a bounding-volume
// hierarchy over the triangles (closest point, then the sign from the angle-weighted
// pseudo-normal of the closest feature, Baerentzen and Aanaes 2005), the volume by the
// divergence theorem. Loaded from STL (binary or ASCII, millimetres). Host builds only: it
// allocates.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "hal/sim/shape.h"

namespace tactus::sim {

class MeshShape final : public Shape {
 public:
  // Loads `path`; returns "" or one message naming the file (and the line of an ASCII file,
  // or the triangle of a binary one): unreadable, empty, malformed, non-finite, degenerate,
  // not closed (boundary edges), non-manifold (an edge on more than two triangles, or
  // inconsistently oriented), or inside out. The shape is unchanged on failure.
  std::string LoadStl(const std::string& path);
  // The same from the file's bytes; `name` stands for the file in messages.
  std::string ParseStl(const std::string& data, const std::string& name);
  // From triangles in metres (three vertices each, counter-clockwise seen from outside).
  // A mesh refused as it is gets one repair first, as meshes from CAD tools, scanners and
  // marching cubes need it (issue 26): vertices within kWeldToleranceM of each other are
  // welded, facets left with a repeated vertex are dropped, and a zero-area facet whose
  // three vertices lie on a line is dropped by splitting the facet across its long edge at
  // its middle vertex. A mesh still refused after that is refused with the repair named.
  std::string SetTriangles(const std::vector<std::array<Vec3, 3>>& triangles,
                           const std::string& name);
  static constexpr double kWeldToleranceM = 1e-6;  // 1 um: a few float ulps of a mm STL

  // What the last successful load repaired (all zero for a mesh taken as it was), and one
  // line saying so ("" when nothing was repaired).
  struct Repairs {
    std::size_t welded_vertices = 0;
    std::size_t dropped_facets = 0;  // with a repeated vertex, or zero area
    std::size_t split_facets = 0;    // neighbours split to drop a zero-area facet
  };
  const Repairs& repairs() const { return repairs_; }
  const std::string& repair_note() const { return repair_note_; }

  SurfaceQuery Query(const Vec3& p) const override;
  Bounds Box() const override { return box_; }
  double Volume() const override { return volume_; }
  std::size_t triangles() const { return faces_.size(); }

 private:
  struct Face {
    std::array<std::uint32_t, 3> v;
    std::array<std::uint32_t, 3> e;  // edge i joins v[i] and v[(i + 1) % 3]
    Vec3 normal;
  };
  struct Node {
    Bounds box;
    std::uint32_t first;  // leaf: first face index in order_; inner: left child
    std::uint32_t count;  // leaf: number of faces; inner: 0 (right child = left + 1)
  };
  // A face's box, its centroid, and its corners' sum (the split key, exact in the order
  // the corners are added).
  struct FaceBound {
    Bounds box;
    Vec3 centre;
    Vec3 sum;
  };
  void Build(std::uint32_t node, std::uint32_t begin, std::uint32_t end,
             const std::vector<FaceBound>& bounds);
  // The repaired triangles of a refused mesh, and what was done.
  static std::vector<std::array<Vec3, 3>> Repair(const std::vector<std::array<Vec3, 3>>& triangles,
                                                 Repairs& done);
  static std::string RepairText(const Repairs& r);
  // The checks and the build of SetTriangles, without a repair.
  std::string Assemble(const std::vector<std::array<Vec3, 3>>& triangles, const std::string& name);

  std::vector<Vec3> vertices_;
  std::vector<Vec3> vertex_normals_;
  std::vector<Vec3> edge_normals_;
  std::vector<Face> faces_;
  std::vector<std::uint32_t> order_;
  std::vector<Node> nodes_;
  Bounds box_;
  double volume_ = 0.0;
  Repairs repairs_;
  std::string repair_note_;
};

}  // namespace tactus::sim
