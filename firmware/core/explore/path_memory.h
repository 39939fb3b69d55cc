// The path the tool has travelled: its commanded poses (the tip centre and the tool's tilt), a
// point every `spacing` of travel or kTiltSpacing of turn, the last kCapacity kept. The space
// its sphere and shaft swept there was free (but for the surface's deformation where it
// pressed, which the same poses give back at the same force), so a tool that runs into
// something again while backing off leaves the way it came, along these points, newest first,
// turned as it was at each (issue 22; a leaned tool retracing its path upright, or leaned the
// other way, swung its shaft into what it had gone round). Contiguous: a chord between two
// stretches of free path could cut through the object between them. Allocation-free.
#pragma once

#include <array>

#include "common/math.h"
#include "firmware/core/explore/types.h"

namespace tactus::explore {

class PathMemory {
 public:
  static constexpr int kCapacity = 64;
  // rad: a turn of the tool this large is a new point, however little the tip moved.
  static constexpr double kTiltSpacing = 0.035;

  void Reset() { size_ = 0; }
  void SetSpacing(double spacing) { spacing_ = spacing; }
  // The tool's commanded pose this cycle.
  void Add(const Waypoint& p) {
    if (size_ > 0 && (p.position - Newest(0).position).norm() < spacing_ &&
        (p.tilt - Newest(0).tilt).norm() < kTiltSpacing)
      return;
    head_ = (head_ + 1) % kCapacity;
    points_[static_cast<std::size_t>(head_)] = p;
    if (size_ < kCapacity) ++size_;
  }
  int size() const { return size_; }
  // The i-th newest point (0: the newest); i < size().
  const Waypoint& Newest(int i) const {
    return points_[static_cast<std::size_t>((head_ - i + kCapacity) % kCapacity)];
  }

 private:
  std::array<Waypoint, kCapacity> points_{};
  int head_ = 0;
  int size_ = 0;
  double spacing_ = 0.002;
};

}  // namespace tactus::explore
