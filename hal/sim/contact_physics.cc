#include "hal/sim/contact_physics.h"

#include <algorithm>
#include <cmath>

namespace tactus::sim {
namespace {
constexpr double kSlackMargin = 1e-9;  // m
}  // namespace

Status ContactMaterial::Validate() const {
  const double values[] = {stiffness_n_per_m, damping_ns_per_m, tangential_stiffness_n_per_m,
                           static_friction,   kinetic_friction, table_stiffness_n_per_m};
  for (double v : values) {
    if (!std::isfinite(v)) return Status::kNotFinite;
    if (v < 0.0) return Status::kInvalidArgument;
  }
  if (stiffness_n_per_m <= 0.0 || table_stiffness_n_per_m <= 0.0 ||
      tangential_stiffness_n_per_m <= 0.0 || kinetic_friction > static_friction) {
    return Status::kInvalidArgument;
  }
  return Status::kOk;
}

void ContactPhysics::Resolve(double penetration, const Vec3& surface, const Vec3& normal,
                             const Vec3& probe_point, double stiffness, double dt,
                             Friction& friction, ProbeContact& out) const {
  out = ProbeContact{};
  if (penetration <= 0.0) {
    friction.stuck = false;
    friction.slipping = false;
    friction.last_penetration = 0.0;
    return;
  }
  const double rate = dt > 0.0 ? (penetration - friction.last_penetration) / dt : 0.0;
  friction.last_penetration = penetration;
  const double fn = std::fmax(0.0, stiffness * penetration + material_.damping_ns_per_m * rate);
  if (!friction.stuck) {
    friction.anchor = surface;
    friction.stuck = true;
  }
  Vec3 stretch = surface - friction.anchor;
  stretch -= stretch.dot(normal) * normal;
  Vec3 ft = -material_.tangential_stiffness_n_per_m * stretch;
  const double ft_norm = ft.norm();
  // Stuck: up to the static limit; once slipping (the spring at the kinetic limit), it
  // sticks again only when the spring force falls below the kinetic limit.
  const double limit =
      (friction.slipping ? material_.kinetic_friction : material_.static_friction) * fn;
  if (ft_norm > limit && ft_norm > 0.0) {
    const Vec3 dir = ft / ft_norm;
    ft = material_.kinetic_friction * fn * dir;
    friction.anchor = surface + dir * (ft.norm() / material_.tangential_stiffness_n_per_m);
    friction.slipping = true;
  } else {
    friction.slipping = false;
  }
  out.slipping = friction.slipping;
  out.active = true;
  out.point = probe_point;
  out.normal = normal;
  out.penetration = penetration;
  out.force = fn * normal + ft;
}

const ContactState& ContactPhysics::Step(const Scene& scene, const Iso3& world_from_sensor,
                                         double dt) {
  const double radius = tool_.tip_radius;
  const Vec3 centre = world_from_sensor * tool_.tip_centre;
  const Vec3 origin = world_from_sensor.translation();

  if (&scene != last_scene_) SceneMoved();
  last_scene_ = &scene;
  // How far the tip and the sensor moved since the last step: a cached clearance shrinks
  // at most by this much (the distance is 1-Lipschitz).
  const double moved = std::fmax((centre - last_centre_).norm(), (origin - last_origin_).norm());

  // Fingertip on the object: while its clearance cannot have been used up, it is not
  // touching and the query is skipped (the same result as querying: no contact).
  tip_slack_ -= moved;
  if (tip_slack_ > 0.0) {
    Resolve(-tip_slack_, centre, Vec3::UnitZ(), centre, material_.stiffness_n_per_m, dt,
            tip_friction_, state_.tip);
  } else {
    const SurfaceQuery tip = scene.QueryObject(centre);
    // A margin for the rounding in the running subtraction above.
    tip_slack_ = tip.distance - radius - kSlackMargin;
    Resolve(radius - tip.distance, centre - tip.distance * tip.normal, tip.normal,
            centre - radius * tip.normal, material_.stiffness_n_per_m, dt, tip_friction_,
            state_.tip);
  }

  // Fingertip on the table.
  const SurfaceQuery table = scene.QueryTable(centre);
  Resolve(radius - table.distance, centre - table.distance * table.normal, table.normal,
          centre - radius * table.normal, material_.table_stiffness_n_per_m, dt, table_friction_,
          state_.table);

  // Shaft: its axis from where it leaves the sphere up to the sensor, sampled coarsely; a
  // sample clear by more than half the spacing clears its interval (the distance is
  // 1-Lipschitz), the others are refined at 1 mm.
  const double rs = tool_.shaft_radius;
  const double start = std::sqrt(radius * radius - rs * rs);
  const double length = tool_.tip_centre.norm();
  const Vec3 up = (origin - centre) / length;
  double best = 1e9;
  double best_t = 0.0;
  SurfaceQuery best_q;
  if (scene.ObjectBoundDistance(centre) < length + rs) {
    constexpr double kCoarse = 0.008;
    constexpr double kFine = 0.001;
    const int coarse_steps =
        std::min(static_cast<int>((length - start) / kCoarse) + 1, kMaxShaftSamples);
    // A sample's clearance shrinks at most by how far the shaft moved since it was queried:
    // while that cannot use it up, the query is skipped.
    for (int i = 0; i < coarse_steps; ++i) {
      double& slack = shaft_slack_[static_cast<std::size_t>(i)];
      slack -= moved;
      if (slack > 0.0) continue;
      const double t = start + i * kCoarse;
      const SurfaceQuery q = scene.QueryObject(centre + t * up);
      slack = q.distance - rs - kCoarse / 2.0;
      if (slack > 0.0) continue;
      const double from = std::fmax(start, t - kCoarse / 2.0);
      const double to = std::fmin(length, t + kCoarse / 2.0);
      const int fine_steps = static_cast<int>((to - from) / kFine) + 1;
      for (int j = 0; j < fine_steps; ++j) {
        const double s = from + j * kFine;
        const SurfaceQuery f = scene.QueryObject(centre + s * up);
        if (f.distance < best) {
          best = f.distance;
          best_t = s;
          best_q = f;
        }
      }
    }
  } else {
    shaft_slack_.fill(0.0);
  }
  last_centre_ = centre;
  last_origin_ = origin;
  const Vec3 axis_point = centre + best_t * up;
  Resolve(rs - best, axis_point - best * best_q.normal, best_q.normal,
          axis_point - rs * best_q.normal, material_.stiffness_n_per_m, dt, shaft_friction_,
          state_.shaft);

  // The total on the probe, in the sensor frame about its origin.
  Vec3 force = Vec3::Zero();
  Vec3 torque = Vec3::Zero();
  for (const ProbeContact* c : {&state_.tip, &state_.table, &state_.shaft}) {
    if (!c->active) continue;
    force += c->force;
    torque += (c->point - origin).cross(c->force);
  }
  const Mat3 sensor_from_world = world_from_sensor.linear().transpose();
  state_.at_sensor = {sensor_from_world * force, sensor_from_world * torque};
  return state_;
}

}  // namespace tactus::sim
