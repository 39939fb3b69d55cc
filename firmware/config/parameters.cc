#include "firmware/config/parameters.h"

#include <cmath>
#include <cstring>

namespace tactus::config {
namespace {

constexpr double kMm = 1e-3;
constexpr double kDeg = 3.14159265358979323846 / 180.0;
constexpr double kMs = 1e6;  // ms to ns for kDuration keys
constexpr double kMsToS = 1e-3;

using T = ParameterType;

// The accessors: a pointer to element `i` of the field.
#define TACTUS_FIELD(expr)           \
  ([](Settings& s, int i) -> void* { \
    (void)i;                         \
    return &(expr);                  \
  })

// clang-format off
constexpr Parameter kParameters[] = {
    // The arm. The model first: it replaces the joint limits the keys after it set.
    {"arm.model", "", "the built-in MELFA arm: rv2fr, rv4fr or rv7fl (links and joint limits)",
     T::kArmModel, 1, 1.0, 0.0, 0.0, TACTUS_FIELD(s.robot.arm)},
    {"arm.lower_deg", "deg", "each joint's lower limit, J1..J6", T::kReal, 6, kDeg, -360.0, 360.0,
     TACTUS_FIELD(s.robot.arm.joints[static_cast<std::size_t>(i)].lower)},
    {"arm.upper_deg", "deg", "each joint's upper limit, J1..J6", T::kReal, 6, kDeg, -360.0, 360.0,
     TACTUS_FIELD(s.robot.arm.joints[static_cast<std::size_t>(i)].upper)},
    {"arm.max_joint_speed_deg_s", "deg/s",
     "each joint's speed the controller commands at most (a faster step is refused)", T::kReal, 6,
     kDeg, 1.0, 720.0, TACTUS_FIELD(s.robot.max_joint_speed[i])},
    {"arm.cycle_ms", "ms", "the MXT cycle: 3.5 (CR800) or 7.11 (CR750)", T::kReal, 1, kMsToS, 1.0,
     20.0, TACTUS_FIELD(s.robot.arm_cycle_s)},
    {"arm.latency_ms", "ms",
     "from a target the controller accepts to the arm moving (its filter, communication, servo)",
     T::kReal, 1, kMsToS, 0.0, 100.0, TACTUS_FIELD(s.robot.arm_latency_s)},
    // The tool.
    {"tool.tip_radius_mm", "mm", "the fingertip sphere's radius", T::kReal, 1, kMm, 1.0, 50.0,
     TACTUS_FIELD(s.robot.tool.tip_radius)},
    {"tool.shaft_radius_mm", "mm", "the shaft's radius (thinner than the tip)", T::kReal, 1, kMm,
     0.1, 49.0, TACTUS_FIELD(s.robot.tool.shaft_radius)},
    {"tool.tip_centre_mm", "mm", "the tip sphere's centre in the sensor frame, [x, y, z]", T::kReal,
     3, kMm, -500.0, 500.0, TACTUS_FIELD(s.robot.tool.tip_centre[i])},
    {"tool.mass_kg", "kg", "the mass below the sensor (until a calibration measures it)",
     T::kReal, 1, 1.0, 0.0, 5.0, TACTUS_FIELD(s.robot.tool_mass_kg)},
    {"tool.centre_of_mass_mm", "mm", "its centre of mass, sensor frame, [x, y, z]", T::kReal, 3,
     kMm, -500.0, 500.0, TACTUS_FIELD(s.robot.tool_centre_of_mass[i])},
    // The sensor.
    {"sensor.rate_hz", "Hz", "the F/T board's output rate (one controller step a sample)",
     T::kReal, 1, 1.0, 100.0, 8000.0, TACTUS_FIELD(s.robot.sensor_rate_hz)},
    {"sensor.stuck_samples", "", "equal samples in a row that read as a stuck sensor", T::kCount,
     1, 1.0, 2.0, 100000.0, TACTUS_FIELD(s.robot.stuck_samples)},
    {"sensor.rezero_s", "s", "the bias re-zero's averaging window", T::kReal, 1, 1.0, 0.01, 5.0,
     TACTUS_FIELD(s.robot.rezero_s)},
    {"sensor.noise_force_n", "N", "one sample's noise, standard deviation, Fx Fy Fz", T::kReal, 3,
     1.0, 1e-5, 10.0, TACTUS_FIELD(s.robot.sensor_noise.force_sigma[i])},
    {"sensor.noise_torque_nmm", "N*mm", "one sample's noise, standard deviation, Tx Ty Tz",
     T::kReal, 3, kMm, 1e-4, 1000.0, TACTUS_FIELD(s.robot.sensor_noise.torque_sigma[i])},
    {"sensor.drift_force_n", "N", "the zero drift's standard deviation after 10 min, Fx Fy Fz",
     T::kReal, 3, 1.0, 0.0, 10.0, TACTUS_FIELD(s.robot.sensor_drift_10min[i])},
    {"sensor.drift_torque_nmm", "N*mm", "the zero drift's standard deviation after 10 min, Tx Ty Tz",
     T::kReal, 3, kMm, 0.0, 1000.0, TACTUS_FIELD(s.robot.sensor_drift_10min[3 + i])},
    {"sensor.range_force_n", "N", "the range, Fx Fy Fz: an axis at or past it reads saturated",
     T::kReal, 3, 1.0, 1.0, 100000.0, TACTUS_FIELD(s.robot.sensor_range[i])},
    {"sensor.range_torque_nm", "N*m", "the range, Tx Ty Tz: an axis at or past it reads saturated",
     T::kReal, 3, 1.0, 0.01, 10000.0, TACTUS_FIELD(s.robot.sensor_range[3 + i])},
    // The workspace.
    {"workspace.half_width_mm", "mm", "the tip's box reaches this far each way from the object",
     T::kReal, 1, kMm, 20.0, 2000.0, TACTUS_FIELD(s.workspace.half_width_m)},
    {"workspace.height_mm", "mm", "the box's top above the table", T::kReal, 1, kMm, 20.0, 2000.0,
     TACTUS_FIELD(s.workspace.height_m)},
    {"workspace.lowest_mm", "mm", "the tip centre's lowest above the table (the box's floor)",
     T::kReal, 1, kMm, 0.0, 100.0, TACTUS_FIELD(s.workspace.lowest_m)},
    // The supervisor.
    {"limits.force_limit_n", "N", "the hard limit: a contact force above it trips and retracts",
     T::kReal, 1, 1.0, 0.5, 40.0, TACTUS_FIELD(s.controller.limits.force_limit_n)},
    {"limits.speed_mm_s", "mm/s", "the tip's speed limit", T::kReal, 1, kMm, 1.0, 250.0,
     TACTUS_FIELD(s.controller.limits.speed_limit)},
    {"limits.acceleration_m_s2", "m/s^2", "the tip's acceleration limit", T::kReal, 1, 1.0, 0.1,
     10.0, TACTUS_FIELD(s.controller.limits.acceleration_limit)},
    {"limits.ft_timeout_ms", "ms", "no F/T sample for this long: hold", T::kDuration, 1, kMs, 1.0,
     100.0, TACTUS_FIELD(s.controller.limits.ft_timeout_ns)},
    {"limits.arm_timeout_ms", "ms", "no MXT reply for this long: hold", T::kDuration, 1, kMs, 1.0,
     500.0, TACTUS_FIELD(s.controller.limits.arm_timeout_ns)},
    {"limits.retract_mm", "mm", "how far the tip backs off after a force-limit trip", T::kReal, 1,
     kMm, 0.0, 50.0, TACTUS_FIELD(s.controller.force_retract_m)},
    // The force guard.
    {"guard.stop_force_n", "N", "the force the guard stops the tip below, on whatever it meets",
     T::kReal, 1, 1.0, 0.2, 20.0, TACTUS_FIELD(s.controller.guard.stop_force_n)},
    {"guard.max_stiffness_n_per_m", "N/m",
     "the stiffest contact assumed until a press measures one", T::kReal, 1, 1.0, 100.0, 1e6,
     TACTUS_FIELD(s.controller.guard.max_stiffness_n_per_m)},
    {"guard.stiffness_margin", "", "on the presses' pooled stiffness", T::kReal, 1, 1.0, 1.0, 10.0,
     TACTUS_FIELD(s.controller.guard.stiffness_margin)},
    {"guard.direction_force_n", "N", "below this force the guard does not slow the tip", T::kReal,
     1, 1.0, 0.0, 5.0, TACTUS_FIELD(s.controller.guard.direction_force_n)},
    // The motion limits (the trajectory generator's, per axis).
    {"motion.speed_mm_s", "mm/s", "Cartesian speed per axis", T::kReal, 1, kMm, 1.0, 250.0,
     TACTUS_FIELD(s.controller.cartesian.velocity)},
    {"motion.acceleration_m_s2", "m/s^2", "Cartesian acceleration per axis (the guard's brake)",
     T::kReal, 1, 1.0, 0.05, 10.0, TACTUS_FIELD(s.controller.cartesian.acceleration)},
    {"motion.jerk_m_s3", "m/s^3", "Cartesian jerk per axis", T::kReal, 1, 1.0, 1.0, 10000.0,
     TACTUS_FIELD(s.controller.cartesian.jerk)},
    {"motion.turn_speed_deg_s", "deg/s", "the tool's turn speed per axis of its tilt", T::kReal, 1,
     kDeg, 1.0, 180.0, TACTUS_FIELD(s.controller.angular.velocity)},
    {"motion.turn_acceleration_deg_s2", "deg/s^2", "the tool's turn acceleration", T::kReal, 1,
     kDeg, 1.0, 3600.0, TACTUS_FIELD(s.controller.angular.acceleration)},
    {"motion.turn_jerk_deg_s3", "deg/s^3", "the tool's turn jerk", T::kReal, 1, kDeg, 1.0, 1e5,
     TACTUS_FIELD(s.controller.angular.jerk)},
    {"motion.max_tilt_deg", "deg", "the largest tilt a skill may command", T::kReal, 1, kDeg, 0.0,
     60.0, TACTUS_FIELD(s.controller.max_tilt_rad)},
    // The filters.
    {"filter.lowpass_alpha", "", "the wrench's first-order low-pass (1: unfiltered)", T::kReal, 1,
     1.0, 0.001, 1.0, TACTUS_FIELD(s.controller.conditioner.lowpass_alpha)},
    {"filter.outlier_force_n", "N", "a force step above this is held back one sample (0: off)",
     T::kReal, 1, 1.0, 0.0, 100.0, TACTUS_FIELD(s.controller.conditioner.outlier_force_n)},
    {"filter.outlier_torque_nm", "N*m", "a torque step above this is held back one sample (0: off)",
     T::kReal, 1, 1.0, 0.0, 10.0, TACTUS_FIELD(s.controller.conditioner.outlier_torque_nm)},
    {"filter.min_sliding_speed_mm_s", "mm/s", "tip speed along the surface the solver calls sliding",
     T::kReal, 1, kMm, 0.1, 100.0, TACTUS_FIELD(s.controller.min_sliding_speed)},
    // The contact: the detector, the solver's gates, the friction it learns.
    {"contact.on_threshold_n", "N", "a contact after contact.debounce_on samples above this",
     T::kReal, 1, 1.0, 0.01, 10.0, TACTUS_FIELD(s.controller.detector.on_threshold_n)},
    {"contact.off_threshold_n", "N", "lost after contact.debounce_off samples below this (< on)",
     T::kReal, 1, 1.0, 0.005, 10.0, TACTUS_FIELD(s.controller.detector.off_threshold_n)},
    {"contact.debounce_on", "", "samples above the on threshold that make a contact", T::kCount16,
     1, 1.0, 1.0, 1000.0, TACTUS_FIELD(s.controller.detector.debounce_on)},
    {"contact.debounce_off", "", "samples below the off threshold that lose it", T::kCount16, 1,
     1.0, 1.0, 1000.0, TACTUS_FIELD(s.controller.detector.debounce_off)},
    {"contact.min_force_n", "N", "below this force no contact point is solved", T::kReal, 1, 1.0,
     0.001, 10.0, TACTUS_FIELD(s.controller.solver.min_force_n)},
    {"contact.friction_cone_mu", "", "a force tilted past atan(mu) off the normal is flagged",
     T::kReal, 1, 1.0, 0.01, 5.0, TACTUS_FIELD(s.controller.solver.friction_cone_mu)},
    {"contact.chi2_gate", "", "the full-wrench fit's residual (chi-square) above which the wrench "
     "is not one tip contact", T::kReal, 1, 1.0, 1.0, 10000.0,
     TACTUS_FIELD(s.controller.solver.chi2_gate)},
    {"contact.max_iterations", "", "the full-wrench fit's Gauss-Newton steps", T::kInt, 1, 1.0,
     1.0, 50.0, TACTUS_FIELD(s.controller.solver.max_iterations)},
    {"friction.window_s", "s", "fits this soon after a re-zero teach the friction ratio",
     T::kReal, 1, 1.0, 0.0, 60.0, TACTUS_FIELD(s.controller.friction.window_s)},
    {"friction.min_normal_force_n", "N", "and only at this normal force or more", T::kReal, 1,
     1.0, 0.0, 10.0, TACTUS_FIELD(s.controller.friction.min_normal_force_n)},
    {"friction.min_samples", "", "fits before the ratio counts as known", T::kCount, 1, 1.0, 1.0,
     1e6, TACTUS_FIELD(s.controller.friction.min_samples)},
    {"friction.memory", "", "the running mean's length in fits (>= friction.min_samples)",
     T::kCount, 1, 1.0, 1.0, 1e7, TACTUS_FIELD(s.controller.friction.memory)},
    {"friction.max_ratio", "", "the largest friction ratio believed", T::kReal, 1, 1.0, 0.01, 5.0,
     TACTUS_FIELD(s.controller.friction.max_ratio)},
    // The operator's mission (tactus teleop, and a host's teleop over the link to tactus-fw).
    {"teleop_skill.stale_ms", "ms", "no operator target for this long: the tip holds", T::kReal,
     1, kMsToS, 1.0, 10000.0, TACTUS_FIELD(s.controller.teleop.stale_s)},
    {"teleop_skill.max_speed_mm_s", "mm/s", "the tip's speed towards the operator's target",
     T::kReal, 1, kMm, 1.0, 500.0, TACTUS_FIELD(s.controller.teleop.max_speed)},
    {"teleop_skill.tracking_time_ms", "ms", "the tip's velocity: the distance left over this",
     T::kReal, 1, kMsToS, 1.0, 1000.0, TACTUS_FIELD(s.controller.teleop.tracking_time_s)},
    {"teleop_skill.workspace_margin_mm", "mm", "the operator's targets kept this far inside the "
     "workspace box", T::kReal, 1, kMm, 0.0, 100.0,
     TACTUS_FIELD(s.controller.teleop.workspace_margin)},
    // The explorer.
    {"explorer.search_radius_mm", "mm", "the first approach's distance from the object's place",
     T::kReal, 1, kMm, 10.0, 500.0, TACTUS_FIELD(s.controller.explorer.search_radius)},
    {"explorer.start_azimuth_deg", "deg", "the first approach point's azimuth", T::kReal, 1, kDeg,
     -360.0, 360.0, TACTUS_FIELD(s.controller.explorer.start_azimuth)},
    {"explorer.safe_z_mm", "mm", "the tip centre's height for moves over the object", T::kReal, 1,
     kMm, 20.0, 2000.0, TACTUS_FIELD(s.controller.explorer.safe_z)},
    {"explorer.guarded_speed_mm_s", "mm/s", "the guarded move's speed", T::kReal, 1, kMm, 0.5, 100.0,
     TACTUS_FIELD(s.controller.explorer.guarded_speed)},
    {"explorer.near_transit_speed_mm_s", "mm/s", "transits near the object", T::kReal, 1, kMm, 1.0,
     200.0, TACTUS_FIELD(s.controller.explorer.near_transit_speed)},
    {"explorer.press_speed_mm_s", "mm/s", "the press's speed into the contact", T::kReal, 1, kMm,
     0.1, 50.0, TACTUS_FIELD(s.controller.explorer.press_speed)},
    {"explorer.force_setpoint_n", "N", "the contact force the follow regulates", T::kReal, 1, 1.0,
     0.1, 10.0, TACTUS_FIELD(s.controller.explorer.force_setpoint_n)},
    {"explorer.force_gain", "m/s/N", "the force loop's admittance", T::kReal, 1, 1.0, 1e-5, 0.1,
     TACTUS_FIELD(s.controller.explorer.force_gain)},
    {"explorer.force_integral_gain", "m/s/(N*s)", "the force loop's integral gain", T::kReal, 1,
     1.0, 0.0, 1.0, TACTUS_FIELD(s.controller.explorer.force_integral_gain)},
    {"explorer.gain_reference_stiffness_n_per_m", "N/m",
     "the stiffness the gains are for (they scale with the measured one)", T::kReal, 1, 1.0, 100.0,
     1e6, TACTUS_FIELD(s.controller.explorer.gain_reference_stiffness)},
    {"explorer.tangent_speed_mm_s", "mm/s", "the follow's speed on gentle curves", T::kReal, 1, kMm,
     1.0, 200.0, TACTUS_FIELD(s.controller.explorer.tangent_speed)},
    {"explorer.curvature_radius_ref_mm", "mm", "tighter tip paths slow the follow in proportion",
     T::kReal, 1, kMm, 1.0, 500.0, TACTUS_FIELD(s.controller.explorer.curvature_radius_ref)},
    {"explorer.record_spacing_mm", "mm", "tip travel between recorded contacts", T::kReal, 1, kMm,
     0.1, 50.0, TACTUS_FIELD(s.controller.explorer.record_spacing)},
    {"explorer.record_force_band_n", "N", "a contact is recorded within this of the setpoint",
     T::kReal, 1, 1.0, 0.01, 5.0, TACTUS_FIELD(s.controller.explorer.record_force_band)},
    {"explorer.clearance_mm", "mm", "outside the contour when moving between planes", T::kReal, 1,
     kMm, 1.0, 100.0, TACTUS_FIELD(s.controller.explorer.clearance)},
    {"explorer.reacquire_travel_mm", "mm", "how far a lost contact is looked for", T::kReal, 1, kMm,
     0.5, 100.0, TACTUS_FIELD(s.controller.explorer.reacquire_travel)},
    {"explorer.backoff_distance_mm", "mm", "the back-off's distance", T::kReal, 1, kMm, 0.5, 100.0,
     TACTUS_FIELD(s.controller.explorer.backoff_distance)},
    {"explorer.max_press_travel_mm", "mm", "the press's travel at most", T::kReal, 1, kMm, 0.5,
     50.0, TACTUS_FIELD(s.controller.explorer.max_press_travel)},
    {"explorer.close_distance_mm", "mm", "a plane closes this near its first follow point",
     T::kReal, 1, kMm, 0.5, 50.0, TACTUS_FIELD(s.controller.explorer.close_distance)},
    {"explorer.default_stiffness_n_per_m", "N/m", "the contact stiffness until a press measures one",
     T::kReal, 1, 1.0, 100.0, 1e6, TACTUS_FIELD(s.controller.explorer.default_stiffness)},
    {"explorer.max_losses_per_plane", "", "lost contacts before a plane is given up", T::kInt, 1,
     1.0, 1.0, 10000.0, TACTUS_FIELD(s.controller.explorer.max_losses_per_plane)},
    {"explorer.max_plane_s", "s", "robot time before a plane is given up", T::kReal, 1, 1.0, 1.0,
     3600.0, TACTUS_FIELD(s.controller.explorer.max_plane_s)},
    {"explorer.weak_contact_n", "N", "a contact weaker than this for weak_contact_s is lost",
     T::kReal, 1, 1.0, 0.01, 5.0, TACTUS_FIELD(s.controller.explorer.weak_contact_n)},
    {"explorer.weak_contact_s", "s", "see weak_contact_n", T::kReal, 1, 1.0, 0.01, 60.0,
     TACTUS_FIELD(s.controller.explorer.weak_contact_s)},
    {"explorer.top_probe_points", "", "touches on the top face (the centre and a ring)", T::kInt, 1,
     1.0, 1.0, 64.0, TACTUS_FIELD(s.controller.explorer.top_probe_points)},
    {"explorer.escape_distance_mm", "mm", "a trapped back-off retraces its free path this far",
     T::kReal, 1, kMm, 1.0, 200.0, TACTUS_FIELD(s.controller.explorer.escape_distance)},
    {"explorer.max_escapes", "", "escapes before the explorer stops as trapped", T::kInt, 1, 1.0,
     0.0, 100.0, TACTUS_FIELD(s.controller.explorer.max_escapes)},
    {"explorer.lean_deg", "deg",
     "a plane out of reach upright is tried again with the shaft leaning out by this (0: never)",
     T::kReal, 1, kDeg, 0.0, 60.0, TACTUS_FIELD(s.controller.explorer.undercut_lean)},
    {"explorer.lean_turn_rate_deg_s", "deg/s", "a leaned follow's lean turns no faster than this",
     T::kReal, 1, kDeg, 1.0, 90.0, TACTUS_FIELD(s.controller.explorer.lean_turn_rate)},
    // The planes.
    {"planes.max_z_mm", "mm", "no plane above this height", T::kReal, 1, kMm, 5.0, 2000.0,
     TACTUS_FIELD(s.controller.explorer.planes.max_z)},
    {"planes.min_step_mm", "mm", "the smallest step between planes", T::kReal, 1, kMm, 0.5, 100.0,
     TACTUS_FIELD(s.controller.explorer.planes.min_step)},
    {"planes.max_step_mm", "mm", "the largest step between planes", T::kReal, 1, kMm, 0.5, 200.0,
     TACTUS_FIELD(s.controller.explorer.planes.max_step)},
    {"planes.max_radius_change_mm", "mm", "between consecutive contours (smaller steps above)",
     T::kReal, 1, kMm, 0.1, 100.0, TACTUS_FIELD(s.controller.explorer.planes.max_radius_change)},
    // The calibration (`tactus calibrate` writes it).
    {"calibration.valid", "", "the values below come from `tactus calibrate` and are used",
     T::kFlag, 1, 1.0, 0.0, 1.0, TACTUS_FIELD(s.calibration.valid)},
    {"calibration.tool_mass_kg", "kg", "the mass below the sensor", T::kReal, 1, 1.0, 0.0, 50.0,
     TACTUS_FIELD(s.calibration.tool_mass_kg)},
    {"calibration.tool_com_mm", "mm", "its centre of mass, sensor frame", T::kReal, 3, kMm, -1e6,
     1e6, TACTUS_FIELD(s.calibration.tool_centre_of_mass[i])},
    {"calibration.force_offset_n", "N", "the sensor's force offsets (bias)", T::kReal, 3, 1.0, -1e6,
     1e6, TACTUS_FIELD(s.calibration.force_offset[i])},
    {"calibration.torque_offset_nm", "N*m", "the sensor's torque offsets (bias)", T::kReal, 3, 1.0,
     -1e6, 1e6, TACTUS_FIELD(s.calibration.torque_offset[i])},
    {"calibration.poses", "", "how many poses the calibration used", T::kCount, 1, 1.0, 0.0,
     100000.0, TACTUS_FIELD(s.calibration.poses)},
    // The devices (tactus-fw's options override them).
    {"devices.mxt", "", "the MELFA controller's MXT address HOST:PORT", T::kText, 1, 1.0, 0.0, 0.0,
     TACTUS_FIELD(*s.devices.mxt)},
    {"devices.can", "", "the F/T board's SocketCAN interface (e.g. can0; \"\": none)", T::kText, 1,
     1.0, 0.0, 0.0, TACTUS_FIELD(*s.devices.can)},
    {"devices.can_bitrate", "bit/s",
     "the CAN bus's bit rate tactus-fw runs at, the board's (set with tactus ati --set-bitrate; "
     "as it ships 250000); an interface at another is refused (0: not checked)",
     T::kCount, 1, 1.0, 0.0, 1000000.0, TACTUS_FIELD(s.devices.can_bitrate)},
    {"devices.can_udp", "", "or its CAN frames in UDP datagrams at HOST:PORT (\"\": none)",
     T::kText, 1, 1.0, 0.0, 0.0, TACTUS_FIELD(*s.devices.can_udp)},
    {"devices.bind", "", "the device ports' local address (this PC on the robot's network)",
     T::kText, 1, 1.0, 0.0, 0.0, TACTUS_FIELD(*s.devices.bind)},
    {"devices.ati_base", "", "the F/T board's base ID (IDs (base << 4) | opcode; as shipped 0x20 = 32)",
     T::kCount, 1, 1.0, 0.0, 127.0, TACTUS_FIELD(s.devices.ati_base)},
    {"devices.ati_calibration", "", "the board's active calibration", T::kCount, 1, 1.0, 0.0, 15.0,
     TACTUS_FIELD(s.devices.ati_calibration)},
    {"devices.rt_priority", "", "the 1 kHz loop's SCHED_FIFO priority", T::kCount, 1, 1.0, 1.0,
     99.0, TACTUS_FIELD(s.devices.rt_priority)},
};
// clang-format on
#undef TACTUS_FIELD

constexpr kinematics::ArmId kArms[] = {kinematics::ArmId::kRv2fr, kinematics::ArmId::kRv4fr,
                                       kinematics::ArmId::kRv7fl};
constexpr const char* kArmKeys[] = {"rv2fr", "rv4fr", "rv7fl"};

bool Integral(ParameterType t) {
  return t == T::kInt || t == T::kCount || t == T::kCount16 || t == T::kDuration || t == T::kFlag;
}

}  // namespace

std::size_t ParameterCount() { return sizeof(kParameters) / sizeof(kParameters[0]); }

const Parameter& ParameterAt(std::size_t index) { return kParameters[index]; }

const Parameter* FindParameter(const char* name) {
  for (const Parameter& p : kParameters) {
    if (std::strcmp(p.name, name) == 0) return &p;
  }
  return nullptr;
}

Status SetParameter(const Parameter& p, const double* values, int count, Settings& settings) {
  if (p.type == T::kText || p.type == T::kArmModel || count != p.size)
    return Status::kInvalidArgument;
  for (int i = 0; i < count; ++i) {
    const double v = values[i];
    if (!std::isfinite(v) || v < p.lower || v > p.upper) return Status::kInvalidArgument;
    if (Integral(p.type) && v != std::floor(v)) return Status::kInvalidArgument;
  }
  for (int i = 0; i < count; ++i) {
    void* f = p.field(settings, i);
    const double stored = values[i] * p.scale;
    switch (p.type) {
      case T::kReal:
        *static_cast<double*>(f) = stored;
        break;
      case T::kInt:
        *static_cast<int*>(f) = static_cast<int>(stored);
        break;
      case T::kCount:
        *static_cast<std::uint32_t*>(f) = static_cast<std::uint32_t>(stored);
        break;
      case T::kCount16:
        *static_cast<std::uint16_t*>(f) = static_cast<std::uint16_t>(stored);
        break;
      case T::kDuration:
        *static_cast<std::uint64_t*>(f) = static_cast<std::uint64_t>(std::llround(stored));
        break;
      case T::kFlag:
        *static_cast<bool*>(f) = stored != 0.0;
        break;
      case T::kText:
      case T::kArmModel:
        break;
    }
  }
  return Status::kOk;
}

void GetParameter(const Parameter& p, const Settings& settings, double* values) {
  // The accessors do not write: the const_cast only lets one table serve both ways.
  Settings& s = const_cast<Settings&>(settings);
  for (int i = 0; i < p.size; ++i) {
    const void* f = p.field(s, i);
    double stored = 0.0;
    switch (p.type) {
      case T::kReal:
        stored = *static_cast<const double*>(f);
        break;
      case T::kInt:
        stored = *static_cast<const int*>(f);
        break;
      case T::kCount:
        stored = *static_cast<const std::uint32_t*>(f);
        break;
      case T::kCount16:
        stored = *static_cast<const std::uint16_t*>(f);
        break;
      case T::kDuration:
        stored = static_cast<double>(*static_cast<const std::uint64_t*>(f));
        break;
      case T::kFlag:
        stored = *static_cast<const bool*>(f) ? 1.0 : 0.0;
        break;
      case T::kText:
        break;
      case T::kArmModel: {
        const char* key = ArmModelKeyOf(*static_cast<const kinematics::ArmModel*>(f));
        for (std::size_t a = 0; a < ArmModelCount(); ++a) {
          if (key != nullptr && std::strcmp(key, kArmKeys[a]) == 0) stored = static_cast<double>(a);
        }
        break;
      }
    }
    values[i] = stored / p.scale;
  }
}

Status SetText(const Parameter& p, const char* text, Settings& settings) {
  if (p.type == T::kArmModel) {
    for (std::size_t a = 0; a < ArmModelCount(); ++a) {
      if (std::strcmp(text, kArmKeys[a]) == 0) {
        *static_cast<kinematics::ArmModel*>(p.field(settings, 0)) =
            kinematics::ArmModel::Builtin(kArms[a]);
        return Status::kOk;
      }
    }
    return Status::kInvalidArgument;
  }
  if (p.type != T::kText) return Status::kInvalidArgument;
  const std::size_t n = std::strlen(text);
  if (n >= kAddressChars) return Status::kInvalidArgument;
  char* out = static_cast<char*>(p.field(settings, 0));
  std::memcpy(out, text, n + 1);
  return Status::kOk;
}

const char* GetText(const Parameter& p, const Settings& settings) {
  Settings& s = const_cast<Settings&>(settings);  // as in GetParameter: read only
  if (p.type == T::kArmModel) {
    const char* key = ArmModelKeyOf(*static_cast<const kinematics::ArmModel*>(p.field(s, 0)));
    return key != nullptr ? key : "custom";
  }
  if (p.type != T::kText) return "";
  return static_cast<const char*>(p.field(s, 0));
}

std::size_t ArmModelCount() { return sizeof(kArms) / sizeof(kArms[0]); }

const char* ArmModelKey(std::size_t index) { return kArmKeys[index]; }

const char* ArmModelKeyOf(const kinematics::ArmModel& arm) {
  for (std::size_t a = 0; a < ArmModelCount(); ++a) {
    if (std::strcmp(arm.name, kinematics::ArmModel::Builtin(kArms[a]).name) == 0)
      return kArmKeys[a];
  }
  return nullptr;
}

Status Settings::Validate() const {
  const Status robot_status = robot.Validate();
  if (robot_status != Status::kOk) return robot_status;
  return InvalidPart(*this) == SettingsPart::kNone ? Status::kOk : Status::kInvalidArgument;
}

SettingsPart InvalidPart(const Settings& s) {
  if (s.robot.arm.Validate() != Status::kOk) return SettingsPart::kArm;
  if (s.robot.tool.Validate() != Status::kOk) return SettingsPart::kTool;
  if (s.robot.Validate() != Status::kOk) return SettingsPart::kRobot;
  if (!(s.workspace.half_width_m > 0.0) || !(s.workspace.height_m > s.workspace.lowest_m))
    return SettingsPart::kWorkspace;
  const ControllerConfig c = ControllerConfigFor(s, Vec3::Zero());
  if (c.Validate() == Status::kOk) return SettingsPart::kNone;
  if (c.detector.Validate() != Status::kOk) return SettingsPart::kDetector;
  if (!c.friction.Valid()) return SettingsPart::kFriction;
  if (c.solver.Validate() != Status::kOk) return SettingsPart::kSolver;
  if (c.conditioner.Validate() != Status::kOk) return SettingsPart::kConditioner;
  if (c.explorer.Validate() != Status::kOk) return SettingsPart::kExplorer;
  if (c.limits.Validate() != Status::kOk) return SettingsPart::kLimits;
  if (c.guard.Validate() != Status::kOk) return SettingsPart::kGuard;
  return SettingsPart::kController;
}

void ApplyCalibration(const Calibration& calibration, ControllerConfig& config) {
  if (!calibration.valid) return;
  contact::ToolGravity& g = config.conditioner.gravity;
  g.mass = calibration.tool_mass_kg;
  g.mass_moment = calibration.tool_mass_kg * calibration.tool_centre_of_mass;
  g.force_offset = calibration.force_offset;
  g.torque_offset = calibration.torque_offset;
}

ControllerConfig ControllerConfigFor(const Settings& settings, const Vec3& object_at) {
  const Robot& robot = settings.robot;
  const Workspace& w = settings.workspace;
  ControllerConfig c = settings.controller;
  c.arm = robot.arm;
  DescribeToolAndSensor(robot, c.solver);
  c.conditioner.range = robot.sensor_range;
  c.arm_cycle_s = robot.arm_cycle_s;
  c.max_joint_speed = robot.max_joint_speed;
  c.sensor_period_s = 1.0 / robot.sensor_rate_hz;
  c.gravity_world = robot.gravity_world;
  // The tool's weight as its description has it; a calibration replaces it (and the
  // offsets) below. Re-zeroing before each plane removes what is left with the bias.
  c.conditioner.gravity.mass = robot.tool_mass_kg;
  c.conditioner.gravity.mass_moment = robot.tool_mass_kg * robot.tool_centre_of_mass;
  ApplyCalibration(settings.calibration, c);
  c.rezero_samples = static_cast<std::uint32_t>(std::lround(robot.rezero_s * robot.sensor_rate_hz));
  c.stuck_samples = robot.stuck_samples;
  c.drift_10min = robot.sensor_drift_10min;
  c.explorer.centre_guess = object_at.head<2>();
  // The first plane's tip 2 mm above the base.
  c.explorer.planes.first_z = object_at.z() + robot.tool.tip_radius + 0.002;
  c.limits.workspace_lower = Vec3(object_at.x() - w.half_width_m, object_at.y() - w.half_width_m,
                                  object_at.z() + w.lowest_m);
  c.limits.workspace_upper = Vec3(object_at.x() + w.half_width_m, object_at.y() + w.half_width_m,
                                  object_at.z() + w.height_m);
  c.limits.table_z = object_at.z();  // the object stands on the table
  c.arm_latency_s = robot.arm_latency_s;
  // The table the tip must stay off: its lowest point a millimetre above.
  c.guard.floor_z = object_at.z() + robot.tool.tip_radius + 0.001;
  return c;
}

}  // namespace tactus::config
