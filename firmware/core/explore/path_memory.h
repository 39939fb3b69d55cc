// The path the tip has travelled: its commanded positions, a point every `spacing` of travel,
// the last kCapacity kept. The space its sphere swept there was free (but for the surface's
// deformation where it pressed, which the same positions give back at the same force), so a
// tool that runs into something again while backing off leaves the way it came, along these
// points, newest first (issue 22). Contiguous: a chord between two stretches of free path
// could cut through the object between them. Allocation-free.
#pragma once

#include <array>

#include "common/math.h"

namespace tactus::explore {

class PathMemory {
 public:
  static constexpr int kCapacity = 64;

  void Reset() { size_ = 0; }
  void SetSpacing(double spacing) { spacing_ = spacing; }
  // The tip's commanded position this cycle.
  void Add(const Vec3& p) {
    if (size_ > 0 && (p - Newest(0)).norm() < spacing_) return;
    head_ = (head_ + 1) % kCapacity;
    points_[static_cast<std::size_t>(head_)] = p;
    if (size_ < kCapacity) ++size_;
  }
  int size() const { return size_; }
  // The i-th newest point (0: the newest); i < size().
  const Vec3& Newest(int i) const {
    return points_[static_cast<std::size_t>((head_ - i + kCapacity) % kCapacity)];
  }

 private:
  std::array<Vec3, kCapacity> points_{};
  int head_ = 0;
  int size_ = 0;
  double spacing_ = 0.002;
};

}  // namespace tactus::explore
