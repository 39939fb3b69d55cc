// Contact between the probe (fingertip sphere on its shaft) and the scene (object and
// table): penalty normal force with stiffness and damping, Coulomb friction with stick
// and slip. The probe moves kinematically with the arm (a position-controlled arm is far
// stiffer than a thin-walled bottle), so the only state is each contact's friction anchor
// and last penetration.
//
// Friction is an elastic "bristle": while stuck, the contact's surface point is tied to an
// anchor by a tangential spring; once the spring's force exceeds the static ratio times
// the normal force the contact slips at the kinetic ratio, opposing its sliding, and the
// anchor follows; it sticks again when the spring force falls below the kinetic limit.
#pragma once

#include <array>

#include "firmware/core/contact/tool_geometry.h"
#include "hal/sim/objects.h"

namespace tactus::sim {

struct ContactMaterial {
  // A 500 ml PET bottle's wall yields about 0.5 mm under 1 N pressed on with a fingertip:
  // 2000 N/m (an estimate, docs/sim.md). The cap and the table are stiffer.
  double stiffness_n_per_m = 2000.0;
  double damping_ns_per_m = 5.0;
  double tangential_stiffness_n_per_m = 4000.0;
  double static_friction = 0.35;
  double kinetic_friction = 0.30;
  double table_stiffness_n_per_m = 50000.0;

  Status Validate() const;
};

struct ProbeContact {
  bool active = false;
  Vec3 point = Vec3::Zero();    // world, on the probe's surface (the deepest point)
  Vec3 normal = Vec3::UnitZ();  // world, the surface's outward normal
  double penetration = 0.0;     // m
  Vec3 force = Vec3::Zero();    // world, on the probe
  bool slipping = false;
};

struct ContactState {
  ProbeContact tip;    // fingertip sphere on the object
  ProbeContact shaft;  // shaft on the object
  ProbeContact table;  // fingertip on the table
  Wrench at_sensor;    // their total, on the probe, sensor frame, about the sensor origin
  bool any() const { return tip.active || shaft.active || table.active; }
};

class ContactPhysics {
 public:
  ContactPhysics(const contact::ToolGeometry& tool, const ContactMaterial& material)
      : tool_(tool), material_(material) {}

  // Advances by dt with the sensor at world_from_sensor.
  const ContactState& Step(const Scene& scene, const Iso3& world_from_sensor, double dt);
  const ContactState& state() const { return state_; }
  // The scene moved: the tip's and the shaft's cached clearances no longer hold.
  void SceneMoved() {
    shaft_slack_.fill(0.0);
    tip_slack_ = 0.0;
  }
  const ContactMaterial& material() const { return material_; }

 private:
  struct Friction {
    bool stuck = false;
    bool slipping = false;
    Vec3 anchor = Vec3::Zero();
    double last_penetration = 0.0;
  };
  // Fills `out` for a contact of depth `penetration` at surface point `surface` with outward
  // normal `normal`, the probe's deepest point being `probe_point`.
  void Resolve(double penetration, const Vec3& surface, const Vec3& normal, const Vec3& probe_point,
               double stiffness, double dt, Friction& friction, ProbeContact& out) const;

  contact::ToolGeometry tool_;
  ContactMaterial material_;
  ContactState state_;
  Friction tip_friction_, shaft_friction_, table_friction_;
  // The shaft's samples: how much clearance each had beyond what needs a query, and where
  // the shaft was then (docs/sim.md).
  static constexpr int kMaxShaftSamples = 32;
  std::array<double, kMaxShaftSamples> shaft_slack_{};
  // The same for the fingertip: its clearance from the object beyond touching, the last
  // query's tip distance less the radius less how far the tip has moved since.
  double tip_slack_ = 0.0;
  Vec3 last_centre_ = Vec3::Zero();
  Vec3 last_origin_ = Vec3::Zero();
  const Scene* last_scene_ = nullptr;
};

}  // namespace tactus::sim
