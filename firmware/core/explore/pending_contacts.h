// Recorded contacts held back for a few points of travel before they go out: a contact
// recorded while the shaft was already brushing the object, before its wrench showed it, is
// dropped when the plane is left for a shaft contact or an undercut, instead of reaching the
// model (issue 22: no shaft contact recorded as a surface point). Allocation-free.
#pragma once

#include <array>

#include "firmware/core/explore/contact_point.h"

namespace tactus::explore {

class PendingContacts {
 public:
  static constexpr int kCapacity = 16;

  void SetDelay(int points) { delay_ = points < 0 ? 0 : (points > kCapacity ? kCapacity : points); }
  void Clear() {
    count_ = 0;
    releasing_ = 0;
  }
  // Holds `c`; true and the contact that leaves in `out` when one is released to make room.
  bool Push(const ContactPoint& c, ContactPoint& out) {
    bool released = false;
    if (count_ >= delay_) {
      released = Pop(out);
      if (delay_ == 0) {
        out = c;
        return true;
      }
    }
    points_[static_cast<std::size_t>((first_ + count_) % kCapacity)] = c;
    ++count_;
    return released;
  }
  // Everything held may go out (the plane closed, or was left for a reason that says nothing
  // about the shaft): one per call of Release.
  void Flush() { releasing_ = count_; }
  // The next contact of a flush, if any.
  bool Release(ContactPoint& out) {
    if (releasing_ == 0) return false;
    --releasing_;
    return Pop(out);
  }
  // The held contacts may have been the shaft's: dropped.
  int Drop() {
    const int dropped = count_;
    count_ = 0;
    releasing_ = 0;
    return dropped;
  }
  int size() const { return count_; }

 private:
  bool Pop(ContactPoint& out) {
    if (count_ == 0) return false;
    out = points_[static_cast<std::size_t>(first_)];
    first_ = (first_ + 1) % kCapacity;
    --count_;
    if (releasing_ > count_) releasing_ = count_;
    return true;
  }

  std::array<ContactPoint, kCapacity> points_{};
  int first_ = 0;
  int count_ = 0;
  int releasing_ = 0;
  int delay_ = 5;
};

}  // namespace tactus::explore
