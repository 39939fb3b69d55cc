// Objects of the simulated rig as signed-distance queries.
//
// A Shape answers, for a point in its own frame (metres, z up, base at z = 0), the
// signed distance to its surface (negative inside) and the outward unit normal at the
// closest surface point. The contact physics uses it for penetration and normal; the
// metrics use the same query as ground truth (the distance of a recorded point to the
// true surface is |Query(p).distance|).
#pragma once

#include "common/math.h"

namespace tactus::sim {

struct SurfaceQuery {
  double distance = 0.0;        // m, negative inside
  Vec3 normal = Vec3::UnitZ();  // outward unit normal at the closest surface point
};

struct Bounds {
  Vec3 lower = Vec3::Zero();
  Vec3 upper = Vec3::Zero();
  // Distance from p to the box (0 inside): a lower bound of the distance to the shape.
  double DistanceTo(const Vec3& p) const {
    const Vec3 d = (lower - p).cwiseMax(p - upper).cwiseMax(0.0);
    return d.norm();
  }
};

class Shape {
 public:
  virtual SurfaceQuery Query(const Vec3& p) const = 0;
  virtual Bounds Box() const = 0;
  // m^3, exact for the analytic shapes and the polygonal profile, from the mesh for STL.
  virtual double Volume() const = 0;
  // Radius of the horizontal section at height z about the shape's axis, where the
  // shape is a solid of revolution; negative where it is not one.
  virtual double SectionRadius(double /*z*/) const { return -1.0; }

 protected:
  // Not deleted through the interface (nothing is heap-allocated): no virtual destructor,
  // so no deleting destructor pulling operator delete into a firmware image.
  ~Shape() = default;
};

class SphereShape final : public Shape {
 public:
  SphereShape(double radius, const Vec3& centre) : radius_(radius), centre_(centre) {}
  SurfaceQuery Query(const Vec3& p) const override;
  Bounds Box() const override;
  double Volume() const override;
  double SectionRadius(double z) const override;

 private:
  double radius_;
  Vec3 centre_;
};

// A box of half extents `half` centred at (0, 0, half.z) (standing on z = 0), every edge
// rounded with `rounding`.
class RoundedBoxShape final : public Shape {
 public:
  RoundedBoxShape(const Vec3& half, double rounding) : half_(half), rounding_(rounding) {}
  SurfaceQuery Query(const Vec3& p) const override;
  Bounds Box() const override;
  double Volume() const override;

 private:
  Vec3 half_;
  double rounding_;
};

}  // namespace tactus::sim
