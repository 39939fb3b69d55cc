// The explorer's parameters (docs/explore.md), one struct with its units and the reasons
// behind its defaults, validated as a whole before a run.
#pragma once

#include "common/math.h"
#include "common/status.h"
#include "firmware/core/explore/plane_planner.h"

namespace tactus::explore {

struct ExplorerConfig {
  PlannerConfig planes;
  Eigen::Vector2d centre_guess{0.45, 0.0};  // m, world: where the object is expected
  double search_radius = 0.090;             // m, first approach this far from the centre guess
  double start_azimuth = 3.14159265358979323846;  // rad, of the first approach point
  double safe_z = 0.30;                           // m, tip centre height for moves over the object
  double tip_radius = 0.010;                      // m (the controller fills it from the tool)
  double guarded_speed = 0.015;                   // m/s
  // Transits that end near the object (within search_radius of its centre, below safe_z),
  // or leave it for anywhere below safe_z, go no faster than this: moving into space the
  // planes have not swept, an unexpected contact must stop within the force limit (at
  // 8,000 N/m the brake from 25 mm/s adds about 0.4 mm; docs/explore.md).
  double near_transit_speed = 0.025;  // m/s
  // Re-plans of a plane after an unexpected contact on the way to it (then it is given up).
  int max_transit_replans = 2;
  double press_speed = 0.003;  // m/s
  double force_setpoint_n = 1.5;
  double force_gain = 0.004;          // m/s per N of force error (admittance)
  double force_integral_gain = 0.02;  // m/s per N*s
  // The force loop's gain is the admittance times the contact's stiffness: on contacts
  // stiffer than this (as the presses measure them) both gains scale down by the ratio,
  // which keeps the loop's gain at most that of this stiffness.
  double gain_reference_stiffness = 4000.0;  // N/m
  double tangent_speed = 0.035;              // m/s on gentle curves
  double curvature_radius_ref = 0.025;       // m: tighter tip paths slow down in proportion
  double record_spacing = 0.002;             // m of tip travel between recorded contacts
  // Contacts are recorded only while the force is regulated: within this fraction of the
  // setpoint (a transient tilts the tip's normal estimate).
  double record_force_band = 0.3;
  int record_settle_cycles = 0;       // arm cycles in the band before recording (docs/explore.md)
  double clearance = 0.008;           // m outside the contour when moving between planes
  double reacquire_travel = 0.006;    // m
  double backoff_distance = 0.010;    // m
  double max_press_travel = 0.006;    // m
  double close_distance = 0.004;      // m from the plane's first follow point
  double default_stiffness = 2000.0;  // N/m, until a press measures one
  // A plane whose follow loses the surface more often than this is given up (a rounded
  // corner on a slippery object kept one plane going for 880 s in the property runs).
  int max_losses_per_plane = 200;
  // A plane still being searched or followed after this long is given up (s of robot
  // time on the plane; the bottle's 22 planes take 207 s, transits included).
  double max_plane_s = 120.0;
  // A follow whose force stays under weak_contact_n for weak_contact_s has lost the
  // surface, whatever the detector says: the bias drifts past the detector's off threshold
  // on a long plane, and following that drift ran the tip off the object at the follow's
  // slowest speed until the workspace limit tripped (2 of 200 property runs). It backs
  // off, re-zeroes and searches again from there.
  double weak_contact_n = 0.3;
  double weak_contact_s = 2.0;
  // A follow whose force reading along the contact normal changes in one sample by more
  // than
  //   jump_floor_n + jump_stiffness_margin * stiffness * |commanded velocity| * gap
  // (gap: the time between the samples) changes faster than the contact can: a static
  // object's normal force moves with the tip, at most the stiffness times the tip's travel
  // (friction's part does not: a stuck contact's tangential stiffness is far higher). The
  // sensor has changed (a scale or bias step), and the stiffness the last press measured no
  // longer fits the reading, so the contacts' deformation would be wrong: it backs off,
  // re-zeroes and searches again, and the next press measures the stiffness anew. The floor
  // is 7 sigma of the Mini45's one-sample Fz difference (0.05 N each; a side contact's
  // normal lies along Fx and Fy, at 0.02 N). 0 turns it off.
  double jump_floor_n = 0.5;
  double jump_stiffness_margin = 2.0;
  // Not in a follow's first jump_settle_s: as the slide begins, friction builds up from the
  // press's zero within a few samples, and on stiff (over 4,900 N/m), rough (over 0.3)
  // bottles in the property runs that read as jumps 28-59 ms into the follow.
  double jump_settle_s = 0.1;
  // Time constant of the wrench filter ahead of the explorer (the controller sets it from
  // the conditioner's low-pass), s.
  double force_filter_time_constant_s = 0.0;
  // A side press whose contact normal has |z| above this is on a top face: the plane is
  // above the object's sides there.
  double top_face_normal_z = 0.85;
  int top_probe_points = 5;  // centre plus a ring (at half the last contour's radius)
  // A top touch holds at the force setpoint this many arm cycles (0.21 s) and records the
  // mean of their solutions: its contact is near the tool axis, where the point's lateral
  // position rests on the force's noise times the 110 mm lever (about 0.35 mm per filtered
  // sample at 1.5 N).
  int top_dwell_cycles = 60;
  // The lowest the tip centre goes (the table plus the tip radius and a millimetre; the
  // controller sets it to the force guard's floor).
  double floor_z = 0.011;
  // A side contact whose tip normal points up more than this (the surface faces down by
  // more than about 6 degrees) for undercut_cycles arm cycles is an undercut: a vertical
  // shaft above the tip meets a surface that leans over it (a wall leaning out by theta
  // reaches the 4 mm shaft (R - r cos theta) / sin theta above the tip centre: 60 mm at 6
  // degrees; the property runs' cups, eggs, vases and rings touched it at normals 9-37 degrees
  // down). Not recorded; the plane is left as out of reach from here.
  double undercut_normal_z = 0.10;
  int undercut_cycles = 10;
  // Recorded contacts go out this many points later (explore/pending_contacts.h); those
  // still held when the plane is left for a shaft contact or an undercut are dropped.
  int pending_points = 5;
  // A back-off that runs into something retraces the free path (explore/path_memory.h)
  // this far; an escape that runs into something again starts another, and after
  // max_escapes the explorer stops (Reason::kTrapped) rather than push.
  double escape_distance = 0.020;  // m
  int max_escapes = 3;
  double path_spacing = 0.002;  // m between the free path's points
  // A plane left out of reach (an undercut, a shaft contact) is tried again with the tool's
  // shaft leaning out from the object by this (rad, up to 60 degrees; explore/lean.h), and the
  // plane after a leaned one that met an undercut starts leaned. 0: never (the tool upright).
  double undercut_lean = 0.0;
  // rad/s: a leaned follow's lean turns with the tip, no faster than this (the controller's
  // angular limit is 0.5 rad/s a component): the follow slows to turn_rate * radius / lean.
  double lean_turn_rate = 0.35;
  // m, world: the arm's base, whose side of the object the wrist's plan keeps in mind
  // (explore/lean.h).
  Eigen::Vector2d base_xy{0.0, 0.0};
  // rad: J4's and J6's limits (lower, upper, lower, upper), near which a leaned follow's lean
  // stops turning (the controller sets them from its arm; zero: not known).
  Eigen::Vector4d wrist_limits = Eigen::Vector4d::Zero();
  Status Validate() const;
};

}  // namespace tactus::explore
