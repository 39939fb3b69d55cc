// The built-in object library of the simulated rig, and the scene it stands in.
//
// Every object stands on its base at z = 0 of its own frame; the scene places it on the
// table with a pose. Dimensions (docs/sim.md):
//   bottle       a 500 ml water bottle, the paper's object: body 65 mm across, rounded
//                base, shoulder, neck 27 mm, cap 29 mm, 197 mm tall
//   sphere       an 80 mm ball sunk to its equator (a vertical probe cannot reach under
//                an equator, so the rig shows the upper half)
//   cylinder     70 mm across, 120 mm tall
//   rounded_box  80 x 60 x 100 mm, every edge rounded 8 mm
//   cone         80 mm across the base, 90 mm tall, sharp apex
#pragma once

#include <cstddef>

#include "hal/sim/profile_shape.h"
#include "hal/sim/shape.h"

namespace tactus::sim {

class BuiltinObjects {
 public:
  BuiltinObjects();
  // The named object, or nullptr for an unknown name.
  const Shape* Find(const char* name) const;
  // The named object's radius profile where it is a solid of revolution given by one
  // (bottle, cylinder, cone), else nullptr.
  const ProfileShape* FindProfile(const char* name) const;

  static constexpr std::size_t kCount = 5;
  static const char* Name(std::size_t i);  // nullptr past the end

 private:
  ProfileShape bottle_;
  SphereShape sphere_;
  ProfileShape cylinder_;
  RoundedBoxShape box_;
  ProfileShape cone_;
};

// The bottle's radius profile (the points BuiltinObjects uses), for tests and docs.
std::size_t BottleProfile(ProfilePoint* out, std::size_t capacity);

// The object on the table, in the world (robot base) frame.
class Scene {
 public:
  void SetObject(const Shape* shape, const Iso3& world_from_object) {
    shape_ = shape;
    world_from_object_ = world_from_object;
    object_from_world_ = world_from_object.inverse();
  }
  const Shape* object() const { return shape_; }
  const Iso3& world_from_object() const { return world_from_object_; }

  // The table top is the plane z = table_z (world); disable with has_table = false.
  bool has_table = true;
  double table_z = 0.0;

  // The object alone (no table), world frame. Without an object: far away.
  SurfaceQuery QueryObject(const Vec3& world) const;
  // The table alone.
  SurfaceQuery QueryTable(const Vec3& world) const;
  // A lower bound of the distance from `world` to the object (its bounding box).
  double ObjectBoundDistance(const Vec3& world) const;

 private:
  const Shape* shape_ = nullptr;
  Iso3 world_from_object_ = Iso3::Identity();
  Iso3 object_from_world_ = Iso3::Identity();
};

}  // namespace tactus::sim
