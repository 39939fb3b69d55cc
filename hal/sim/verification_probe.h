// The paper's verification (section IV): the fingertip held still, a second sphere pressed
// on it at discrete points along an arc, one touch every `period` seconds (approach, dwell,
// retreat), so that the recovered contact points can be fitted with a sphere and compared
// with the real tip.
//
// Touch i presses along n_i = cos(a_i) e + sin(a_i) t (rolling on along the arc while it
// dwells, when slide_deg_per_s is set), the angles a_i spread evenly over
// [arc_from, arc_to], with t the tool axis (from the sensor towards the tip) and e a direction
// across it: 90 degrees is the tip's apex, 0 its side. The probe's centre sits at
// c + (R + r - depth) n_i while dwelling, c + (R + r + clearance) n_i between touches.
#pragma once

#include "common/status.h"
#include "hal/sim/shape.h"

namespace tactus::sim {

struct VerificationProbeConfig {
  double probe_radius = 0.010;  // m
  double arc_from_deg = -30.0;  // clear of the shaft's cap
  double arc_to_deg = 90.0;
  int touches = 9;
  double depth = 0.0008;     // m: 1.6 N at the rig's 2000 N/m
  double clearance = 0.004;  // m between touches
  double approach_s = 1.0;
  double dwell_s = 3.0;
  double retreat_s = 1.0;  // approach + dwell + retreat = the paper's 5 s apart
  // While dwelling the probe rolls round the tip along the arc at this rate (deg/s), so the
  // contact slides and friction loads it (0: a pure press, no tangential force). Touch i's
  // direction is a_i at the dwell's middle.
  double slide_deg_per_s = 0.0;
  Status Validate() const;
};

class VerificationProbe {
 public:
  // tip_centre and tool_axis (unit, sensor -> tip) and across (unit, normal to the axis) in
  // the world frame; tip_radius of the fingertip.
  VerificationProbe(const VerificationProbeConfig& config, const Vec3& tip_centre,
                    const Vec3& tool_axis, const Vec3& across, double tip_radius);

  const Shape& shape() const { return sphere_; }  // centred at the origin: pose it with PoseAt
  Iso3 PoseAt(double t_s) const;                  // the probe sphere's pose (a translation)
  // The touch dwelling at t (its index), or -1 while approaching, retreating or done.
  int DwellingAt(double t_s) const;
  Vec3 Direction(int touch) const;     // n_i (at the middle of the dwell)
  Vec3 DirectionAt(double t_s) const;  // where the probe presses at t (with the slide)
  double duration_s() const;

 private:
  VerificationProbeConfig config_;
  Vec3 tip_centre_, axis_, across_;
  double tip_radius_;
  SphereShape sphere_;
};

}  // namespace tactus::sim
