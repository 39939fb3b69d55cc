#include "firmware/core/explore/skill_configs.h"

namespace tactus::explore {

EscapeConfig EscapeConfigOf(const ExplorerConfig& c) {
  return {c.escape_distance, c.max_escapes, c.path_spacing, c.force_setpoint_n};
}

BackOffConfig BackOffConfigOf(const ExplorerConfig& c) {
  return {c.backoff_distance, c.floor_z, c.force_setpoint_n};
}

TransitConfig TransitConfigOf(const ExplorerConfig& c) { return {c.force_setpoint_n}; }

PressConfig PressConfigOf(const ExplorerConfig& c) {
  return {c.press_speed, c.force_setpoint_n, c.max_press_travel, c.force_filter_time_constant_s,
          c.top_face_normal_z};
}

FollowConfig FollowConfigOf(const ExplorerConfig& c) {
  FollowConfig f;
  f.gains = {c.force_setpoint_n, c.force_gain, c.force_integral_gain, c.gain_reference_stiffness};
  f.tangent_speed = c.tangent_speed;
  f.curvature_radius_ref = c.curvature_radius_ref;
  f.record_spacing = c.record_spacing;
  f.record_force_band = c.record_force_band;
  f.record_settle_cycles = c.record_settle_cycles;
  f.close_distance = c.close_distance;
  f.undercut_normal_z = c.undercut_normal_z;
  f.top_face_normal_z = c.top_face_normal_z;
  f.weak_contact_n = c.weak_contact_n;
  f.weak_contact_s = c.weak_contact_s;
  f.jump_floor_n = c.jump_floor_n;
  f.jump_stiffness_margin = c.jump_stiffness_margin;
  f.jump_settle_s = c.jump_settle_s;
  return f;
}

TopProbeConfig TopProbeConfigOf(const ExplorerConfig& c) {
  return {c.top_probe_points, c.tip_radius, c.floor_z};
}

SweepConfig SweepConfigOf(const ExplorerConfig& c) {
  return {c.planes,
          c.centre_guess,
          c.search_radius,
          c.start_azimuth,
          c.clearance,
          c.max_plane_s,
          c.max_losses_per_plane,
          c.max_transit_replans,
          c.undercut_lean > 0.0};
}

LeanConfig LeanConfigOf(const ExplorerConfig& c) {
  return {c.undercut_lean, c.lean_turn_rate,    c.base_xy,     c.search_radius,
          c.safe_z,        c.undercut_normal_z, c.wrist_limits};
}

}  // namespace tactus::explore
