#include "firmware/core/explore/route.h"

#include <cmath>

namespace tactus::explore {

Status RouteConfig::Validate() const {
  if (!std::isfinite(safe_z)) return Status::kNotFinite;
  return lean.Validate();
}

Status Route::Configure(const RouteConfig& config) {
  RouteConfig c = config;
  c.lean.safe_z = c.safe_z;
  const Status s = c.Validate();
  if (s != Status::kOk) return s;
  const Status l = lean_.Configure(c.lean);
  if (l != Status::kOk) return l;
  config_ = c;
  return Status::kOk;
}

void Route::Add(const Vec3& tip, const Vec3& p, const NearZone& zone, Transit& transit,
                const Vec3& tilt, double azimuth) {
  if (transit.count() >= Transit::kMaxWaypoints) return;
  // The leg from the previous waypoint (the tip's position for the first).
  const Vec3& from = transit.count() > 0 ? transit.Last() : tip;
  azimuth_[static_cast<std::size_t>(transit.count())] = azimuth;
  transit.Add(p, zone.Near(p) || (zone.Near(from) && p.z() < config_.safe_z - 1e-3), tilt);
}

void Route::Add(const Vec3& tip, const Lean::Ways& ways, int n, const NearZone& zone,
                Transit& transit) {
  for (int i = 0; i < n; ++i) {
    const Waypoint& w = ways[static_cast<std::size_t>(i)];
    Add(tip, w.position, zone, transit, w.tilt, w.azimuth);
  }
}

Vec3 Route::Upright(const Vec3& tip, const Eigen::Vector2d& centre, const NearZone& zone,
                    Transit& transit) {
  transit.Clear();
  Lean::Ways ways;
  const int n = lean_.ToUpright(tip, centre, ways);
  Add(tip, ways, n, zone, transit);
  return n > 0 ? ways[static_cast<std::size_t>(n - 1)].position : tip;
}

void Route::FirstApproach(const Vec3& tip, const Eigen::Vector2d& start, double first_z,
                          const NearZone& zone, Transit& transit) {
  transit.Clear();
  Add(tip, {tip.x(), tip.y(), std::fmax(tip.z(), config_.safe_z)}, zone, transit);
  Add(tip, At(start, config_.safe_z), zone, transit);
  Add(tip, At(start, first_z), zone, transit);
}

void Route::ToPlane(const Vec3& tip, const Eigen::Vector2d& left, PlaneSweep& sweep,
                    const Wrist& wrist, const NearZone& zone, Transit& transit) {
  if (sweep.leaned()) {
    ToLeanedPlane(tip, sweep, wrist, zone, transit);
    return;
  }
  Vec3 from = Upright(tip, left, zone, transit);
  if (transit.count() > 0) {
    // Upright on the arm's side: on over safe_z to the far side (explore/lean.h).
    Add(tip, {from.x(), from.y(), config_.safe_z}, zone, transit);
    from = lean_.FarSide(left, config_.safe_z);
    Add(tip, from, zone, transit);
  }
  PlaneSweep::Waypoints way;
  sweep.WayFrom(from, way);
  for (const Vec3& p : way) Add(tip, p, zone, transit);
}

void Route::ToLeanedPlane(const Vec3& tip, const PlaneSweep& sweep, const Wrist& wrist,
                          const NearZone& zone, Transit& transit) {
  transit.Clear();
  Lean::Ways ways;
  Add(tip, ways,
      lean_.ToLeanedPlane(tip, sweep.centre(), sweep.planner().current_z(), sweep.r_in(), wrist,
                          ways),
      zone, transit);
}

Vec3 Route::Out(const Vec3& tip, const Vec3& from, const WideRise& wide, const NearZone& zone,
                Transit& transit) {
  if (!(wide.radius > 0.0)) return from;
  const Eigen::Vector2d r = from.head<2>() - wide.centre;
  if (r.norm() >= wide.radius) return from;
  // Horizontal out from the centre (a section is star-shaped about it near enough for the
  // way in to have been free); from on the centre, the fallback's way.
  const Eigen::Vector2d dir =
      r.norm() > PlaneSweep::kOnCentre ? Eigen::Vector2d(r / r.norm()) : wide.fallback;
  Vec3 out = At(wide.centre + wide.radius * dir, from.z());
  Add(tip, out, zone, transit);
  return out;
}

bool Route::ToTopPoint(const Vec3& tip, const Eigen::Vector2d& centre, TopProbe& probe,
                       const NearZone& zone, Transit& transit, const WideRise& wide) {
  const Vec3 from = Out(tip, Upright(tip, centre, zone, transit), wide, zone, transit);
  Add(tip, {from.x(), from.y(), std::fmax(from.z(), probe.z())}, zone, transit);
  Eigen::Vector2d xy;
  if (!probe.Next(xy)) {
    Add(tip, {from.x(), from.y(), config_.safe_z}, zone, transit);
    return false;
  }
  Add(tip, At(xy, probe.z()), zone, transit);
  return true;
}

void Route::Up(const Vec3& tip, const Eigen::Vector2d& centre, const NearZone& zone,
               Transit& transit, const WideRise& wide) {
  const Vec3 from = Out(tip, Upright(tip, centre, zone, transit), wide, zone, transit);
  Add(tip, {from.x(), from.y(), config_.safe_z}, zone, transit);
}

void Route::Adopt(const Transit& transit) {
  if (transit.count() == 0) return;
  lean_.Adopt(transit.TargetTilt(), azimuth_[static_cast<std::size_t>(transit.leg())]);
}

}  // namespace tactus::explore
