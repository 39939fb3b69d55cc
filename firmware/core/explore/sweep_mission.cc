#include "firmware/core/explore/sweep_mission.h"

#include <cmath>

#include "firmware/core/explore/skill_configs.h"

namespace tactus::explore {
Status SweepMission::Configure(const ExplorerConfig& config) {
  Status s = top_probe_.Configure(TopProbeConfigOf(config));
  if (s == Status::kOk) s = sweep_.Configure(SweepConfigOf(config));
  if (s == Status::kOk) s = route_.Configure({config.safe_z, LeanConfigOf(config)});
  if (s != Status::kOk) return s;
  start_ = config.centre_guess + config.search_radius * Dir(config.start_azimuth);
  first_z_ = config.planes.first_z;
  search_radius_ = config.search_radius;
  safe_z_ = config.safe_z;
  reacquire_travel_ = config.reacquire_travel;
  phase_ = Phase::kSides;
  return Status::kOk;
}

WideRise SweepMission::TakeRise() {
  if (!rise_wide_) return WideRise{};
  rise_wide_ = false;
  const SweepConfig& c = sweep_.config();
  // Out from on the centre: the first approach's way (its start is search_radius out).
  return {c.centre_guess, c.search_radius, (start_ - c.centre_guess) / c.search_radius};
}

bool SweepMission::FollowBegins() {
  if (sweep_.follow_started()) return false;
  sweep_.StartFollow();
  return true;
}

bool SweepMission::HitFrom(const Vec3& commanded, const Transit& transit, State state,
                           const Vec3& force, PlaneSweep::BackedOffFrom& from) {
  if (phase_ == Phase::kTop) {
    // Rising (the leg heads more up than across) into something that pushes the tip down.
    const Vec3 leg = transit.Target() - commanded;
    if (leg.z() > kRisingShare * leg.norm() && force.z() < 0.0) rise_wide_ = true;
  }
  if (state != State::kTransit || phase_ != Phase::kSides) return false;
  // The last leg of a move to a plane runs in at the plane's z (the first approach's last
  // leg is its descent).
  const bool at_plane = transit.last_leg() && std::abs(transit.Target().z() - commanded.z()) < 1e-4;
  from = at_plane ? PlaneSweep::BackedOffFrom::kSearchHere : PlaneSweep::BackedOffFrom::kWay;
  return true;
}

}  // namespace tactus::explore
