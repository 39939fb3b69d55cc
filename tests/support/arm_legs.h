// A transit's leg through the controller's inverse kinematics, cut into arm cycles, for the
// wrist's plan (firmware/core/explore/lean.h): its test and tests/bench/wrist_reach.
#pragma once

#include <cmath>

#include "firmware/core/controller.h"
#include "firmware/core/explore/lean.h"

namespace tactus::testing {

// From `at` and `tilt` with the joints `q` to the waypoint `w` at 25 mm/s and 0.5 rad/s of tilt
// (the near-object speed and the controller's angular limit), one JointsForPose a 3.5 ms arm
// cycle, each from the last: the largest joint step of a cycle (1e9 when a pose has no
// solution). `q`, `at` and `tilt` end at the waypoint.
inline double ArmLeg(const Controller& c, JointVector& q, Vec3& at, Vec3& tilt,
                     const explore::Waypoint& w) {
  const double s =
      std::fmax((w.position - at).norm() / 0.025, (w.tilt - tilt).cwiseAbs().maxCoeff() / 0.5);
  const int cycles = static_cast<int>(s / 0.0035) + 1;
  double worst = 0.0;
  for (int i = 1; i <= cycles; ++i) {
    const double f = static_cast<double>(i) / cycles;
    const Result<JointVector> next =
        c.JointsForPose(at + f * (w.position - at), tilt + f * (w.tilt - tilt), q);
    if (!next.ok()) return 1e9;
    worst = std::fmax(worst, (next.value() - q).cwiseAbs().maxCoeff());
    q = next.value();
  }
  at = w.position;
  tilt = w.tilt;
  return worst;
}

}  // namespace tactus::testing
