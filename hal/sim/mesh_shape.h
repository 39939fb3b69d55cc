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
  std::string SetTriangles(const std::vector<std::array<Vec3, 3>>& triangles,
                           const std::string& name);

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

  std::vector<Vec3> vertices_;
  std::vector<Vec3> vertex_normals_;
  std::vector<Vec3> edge_normals_;
  std::vector<Face> faces_;
  std::vector<std::uint32_t> order_;
  std::vector<Node> nodes_;
  Bounds box_;
  double volume_ = 0.0;
};

}  // namespace tactus::sim
