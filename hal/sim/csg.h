// Solids built from primitives by union, difference and intersection (constructive solid
// geometry), for the shape generator (hal/sim/shape_generator.h).
//
// Each primitive's function f is zero on its surface, negative inside and 1-Lipschitz
// (exact distance for the sphere, box, cylinder, torus and capsule; the ellipse-based and
// conical ones scaled by their largest gradient), and min / max keep all three properties. So
// |f(p)| is a lower bound of the distance from p to the solid's surface, exact outside a
// union: the mesher (hal/sim/sdf_mesher.h) skips whole blocks on it, and the mesh, not f, is
// the rig's ground truth. The solid is clipped by the table (z >= 0 of its frame).
// Allocation-free: a fixed array of nodes, each operation naming two earlier ones.
#pragma once

#include <array>
#include <cstdint>

#include "common/math.h"
#include "common/status.h"
#include "hal/sim/shape.h"

namespace tactus::sim {

enum class CsgKind : std::uint8_t {
  // Primitives, in their own frame (parameters a, b, c, d):
  kSphere,            // radius a
  kBox,               // half extents a, b, c; edges rounded by d (d < each half extent)
  kCylinder,          // radius a, half height b, axis z
  kEllipticCylinder,  // semi-axes a (x), b (y), half height c, axis z
  kEllipsoid,         // semi-axes a, b, c
  kFrustum,           // radius a at z = -c, radius b at z = +c (a cone when one is 0)
  kTorus,             // major radius a, minor radius b, in the xy plane
  kCapsule,           // the segment z in [-a, a], radius b
  // Operations on two earlier nodes (left, right):
  kUnion,
  kDifference,  // left minus right
  kIntersection,
};

const char* CsgKindName(CsgKind kind);

struct CsgNode {
  CsgKind kind = CsgKind::kSphere;
  double a = 0.0, b = 0.0, c = 0.0, d = 0.0;
  // Primitives: where the primitive's frame sits in the solid's (object_from_primitive).
  Mat3 rotation = Mat3::Identity();
  Vec3 centre = Vec3::Zero();
  // Operations: node indices, each below this node's.
  std::int16_t left = -1, right = -1;
};

class CsgSolid {
 public:
  static constexpr int kMaxNodes = 48;

  void Clear() { count_ = 0; }
  // Adds a primitive; its index, or -1 when full or its parameters are not positive and finite
  // (kInvalidArgument from status()).
  int Add(CsgKind primitive, double a, double b, double c, const Vec3& centre,
          const Mat3& rotation = Mat3::Identity(), double d = 0.0);
  // Adds an operation on two earlier nodes; its index, or -1.
  int Combine(CsgKind operation, int left, int right);
  int Union(int left, int right) { return Combine(CsgKind::kUnion, left, right); }
  int Difference(int left, int right) { return Combine(CsgKind::kDifference, left, right); }

  // The solid is the last node, clipped by z >= 0. kOk, or kInvalidArgument after a
  // refused Add or Combine, or kNotEnoughData while empty.
  Status status() const;
  // The 1-Lipschitz function of the solid at p (its frame; negative inside).
  double Evaluate(const Vec3& p) const;
  // A box that holds the solid (from the primitives' own boxes), not below z = 0.
  Bounds Box() const;

  // Scales the solid about its origin, then moves it by `shift` (metres).
  void ScaleAndShift(double scale, const Vec3& shift);

  int size() const { return count_; }
  const CsgNode& node(int i) const { return nodes_[static_cast<std::size_t>(i)]; }

 private:
  double EvaluateNode(int i, const Vec3& p) const;
  Bounds NodeBox(int i) const;

  std::array<CsgNode, kMaxNodes> nodes_{};
  int count_ = 0;
  bool refused_ = false;
};

// One primitive's function at p in its own frame.
double EvaluatePrimitive(const CsgNode& node, const Vec3& local);

}  // namespace tactus::sim
