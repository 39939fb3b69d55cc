// Two checks every contact state of the plane sweep shares (press, follow, dwell), each a
// count of cycles in a row so that one noisy solution does not end a touch. Allocation-free.
//
// - OffTipCheck: the wrench is not one contact on the tip (its line of action misses the
//   tip, or the fit's residual gate fails): the shaft or something else touches.
// - UndercutCheck: a side contact whose tip normal points up (the surface above the contact
//   leans over the tip): the shaft of a vertical tool meets what is above before long.
#pragma once

#include "common/status.h"

namespace tactus::explore {

class OffTipCheck {
 public:
  static constexpr int kCycles = 5;  // in a row

  void Reset() { cycles_ = 0; }
  // True once the contact has been off the tip for kCycles in a row.
  bool Update(bool in_contact, Status contact_status) {
    const bool off = in_contact &&
                     (contact_status == Status::kOffTip || contact_status == Status::kInconsistent);
    cycles_ = off ? cycles_ + 1 : 0;
    return cycles_ >= kCycles;
  }

 private:
  int cycles_ = 0;
};

class UndercutCheck {
 public:
  // Until the follow has settled, the tilt must last this many times as long: as a press
  // begins and as the slide starts, friction builds up and tilts the reading.
  static constexpr int kUnsettledFactor = 3;

  // `cycles` in a row with the tip normal's z above `normal_z` (issue 22's undercut rule).
  void Configure(int cycles, double normal_z) {
    cycles_needed_ = cycles;
    normal_z_ = normal_z;
  }
  void Reset() { cycles_ = 0; }
  // One cycle: `judged` whether this contact counts (a firm, solved side contact),
  // `tip_normal_z` its tip normal's z, `settled` whether the follow has settled. True (and
  // the count started again) when the contact is an undercut.
  bool Update(bool judged, double tip_normal_z, bool settled) {
    const int needed = settled ? cycles_needed_ : kUnsettledFactor * cycles_needed_;
    cycles_ = judged && tip_normal_z > normal_z_ ? cycles_ + 1 : 0;
    if (cycles_ < needed) return false;
    cycles_ = 0;
    return true;
  }

 private:
  int cycles_needed_ = 10;
  double normal_z_ = 0.10;
  int cycles_ = 0;
};

}  // namespace tactus::explore
