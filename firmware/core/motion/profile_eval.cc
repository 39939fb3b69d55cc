// Evaluating a planned Profile (jerk_profile.h): the state at a time and the peak
// magnitudes, segment by segment, with the pinned segment ends.
#include <cmath>

#include "firmware/core/motion/jerk_profile.h"

namespace tactus::motion {

State Profile::At(double t) const {
  State s = start_;
  double remaining = t > 0.0 ? t : 0.0;
  for (int i = 0; i < count_; ++i) {
    const Segment& seg = segments_[static_cast<std::size_t>(i)];
    if (remaining <= seg.duration) return Integrate(s, seg.jerk, remaining);
    s = Integrate(s, seg.jerk, seg.duration);
    s.acceleration = seg.end_acceleration;
    if (seg.pins_velocity) s.velocity = seg.end_velocity;
    if (seg.pins_position) s.position = seg.end_position;
    remaining -= seg.duration;
  }
  s.acceleration = 0.0;  // past the end: coast (the final acceleration is zero)
  s.position += s.velocity * remaining;
  return s;
}

double Profile::PeakVelocity() const {
  State s = start_;
  double peak = std::fabs(s.velocity);
  for (int i = 0; i < count_; ++i) {
    const Segment& seg = segments_[static_cast<std::size_t>(i)];
    // Inside a segment the velocity is extremal where a + j t = 0.
    if (seg.jerk != 0.0) {
      const double t = -s.acceleration / seg.jerk;
      if (t > 0.0 && t < seg.duration)
        peak = std::fmax(peak, std::fabs(Integrate(s, seg.jerk, t).velocity));
    }
    s = Integrate(s, seg.jerk, seg.duration);
    s.acceleration = seg.end_acceleration;
    if (seg.pins_velocity) s.velocity = seg.end_velocity;
    peak = std::fmax(peak, std::fabs(s.velocity));
  }
  return peak;
}

double Profile::PeakAcceleration() const {
  State s = start_;
  double peak = std::fabs(s.acceleration);
  for (int i = 0; i < count_; ++i) {
    peak = std::fmax(peak, std::fabs(segments_[static_cast<std::size_t>(i)].end_acceleration));
  }
  return peak;
}

}  // namespace tactus::motion
