#include "firmware/core/explore/explorer_config.h"

#include <cmath>

#include "firmware/core/explore/pending_contacts.h"
#include "firmware/core/explore/skill_configs.h"

namespace tactus::explore {

Status ExplorerConfig::Validate() const {
  const Status planes_ok = planes.Validate();
  if (planes_ok != Status::kOk) return planes_ok;
  const double positive[] = {search_radius,
                             tip_radius,
                             guarded_speed,
                             press_speed,
                             near_transit_speed,
                             force_setpoint_n,
                             force_gain,
                             tangent_speed,
                             curvature_radius_ref,
                             gain_reference_stiffness,
                             force_integral_gain,
                             record_spacing,
                             clearance,
                             reacquire_travel,
                             backoff_distance,
                             max_press_travel,
                             close_distance,
                             default_stiffness,
                             weak_contact_n,
                             weak_contact_s,
                             max_plane_s,
                             undercut_normal_z,
                             escape_distance,
                             path_spacing};
  for (double v : positive) {
    if (!std::isfinite(v)) return Status::kNotFinite;
    if (v <= 0.0) return Status::kInvalidArgument;
  }
  for (double v : {jump_floor_n, jump_stiffness_margin, jump_settle_s}) {  // 0 allowed
    if (!std::isfinite(v)) return Status::kNotFinite;
    if (v < 0.0) return Status::kInvalidArgument;
  }
  if (!centre_guess.allFinite() || !std::isfinite(start_azimuth) || !std::isfinite(safe_z) ||
      !std::isfinite(floor_z))
    return Status::kNotFinite;
  if (safe_z <= planes.first_z || top_probe_points < 1 || top_probe_points > 16 ||
      top_dwell_cycles < 1 || top_dwell_cycles > 1000 || max_losses_per_plane < 1 ||
      max_transit_replans < 0 || undercut_cycles < 1 || pending_points < 0 ||
      pending_points > PendingContacts::kCapacity || max_escapes < 1 || floor_z >= safe_z)
    return Status::kInvalidArgument;
  return LeanConfigOf(*this).Validate();
}

}  // namespace tactus::explore
