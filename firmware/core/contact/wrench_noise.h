// Per-axis standard deviation of a wrench measurement.
#pragma once

#include "common/math.h"

namespace tactus::contact {

struct WrenchNoise {
  Vec3 force_sigma{0.020, 0.019, 0.050};         // N
  Vec3 torque_sigma{0.53e-3, 0.53e-3, 0.50e-3};  // N*m

  // ATI Mini45, one sample (public lab notes measured at 2 kHz; REFERENCE.md section 3).
  static WrenchNoise Mini45Sample() { return {}; }
  // ATI Mini45 averaged over 0.1 s (same source; Tx/Ty given as 0.13-0.20 mN*m, the
  // upper figure taken).
  static WrenchNoise Mini45Window100ms() {
    return {Vec3{0.0029, 0.0040, 0.0155}, Vec3{0.20e-3, 0.20e-3, 0.14e-3}};
  }

  // The Mini45's zero drift, the standard deviation of a random walk after 10 minutes, F
  // (N) then T (N*m): Fz 0.172 N and torque ~1.2 mN*m/min as measured; Fx, Fy assumed
  // smaller (REFERENCE.md section 3). One source for the sensor model and the solver.
  // The Mini45 SI-145-5's range, F (N) then T (N*m): Fxy 145 N, Fz 290 N, T 5 N*m. An axis at
  // or beyond it reads as saturated.
  static Vec6 Mini45Range() { return (Vec6() << 145.0, 145.0, 290.0, 5.0, 5.0, 5.0).finished(); }

  static Vec6 Mini45Drift10Min() {
    return (Vec6() << 0.05, 0.05, 0.172, 12e-3, 12e-3, 12e-3).finished();
  }

  // This noise with a random-walk drift added: its standard deviation after 600 s is
  // `drift_10min` per axis (F then T), so after `seconds` it is drift_10min sqrt(s / 600).
  WrenchNoise WithDrift(const Vec6& drift_10min, double seconds) const {
    const double scale = seconds > 0.0 ? seconds / 600.0 : 0.0;
    WrenchNoise n = *this;
    n.force_sigma =
        (force_sigma.cwiseAbs2() + scale * drift_10min.head<3>().cwiseAbs2()).cwiseSqrt();
    n.torque_sigma =
        (torque_sigma.cwiseAbs2() + scale * drift_10min.tail<3>().cwiseAbs2()).cwiseSqrt();
    return n;
  }

  // Standard deviation scale of |F| when no force acts: sqrt(sum of variances).
  double ForceMagnitudeSigma() const { return force_sigma.norm(); }
  bool Valid() const {
    return force_sigma.allFinite() && torque_sigma.allFinite() && force_sigma.minCoeff() > 0.0 &&
           torque_sigma.minCoeff() > 0.0;
  }
  Vec6 Weights() const {  // inverse variances
    Vec6 w;
    w << force_sigma.cwiseAbs2().cwiseInverse(), torque_sigma.cwiseAbs2().cwiseInverse();
    return w;
  }
};

}  // namespace tactus::contact
