// The surface points a run records (issue 22, item 3: no shaft contact recorded as a surface
// point): a contact on the tip becomes a point on the undeformed surface (the contact's
// deformation, its force over the pooled stiffness, removed along the normal), stamped with
// the update's time and the solver's point sigma, and is held back a few points of travel
// (explore/pending_contacts.h) so that what the shaft may have touched can still be dropped.
// Allocation-free.
#pragma once

#include <cstdint>

#include "common/math.h"
#include "firmware/core/explore/contact_point.h"
#include "firmware/core/explore/pending_contacts.h"

namespace tactus::explore {

class ContactRecorder {
 public:
  // The deformation removed is at most this: a larger one is a force reading, not a dent.
  static constexpr double kMaxDeformation = 0.003;  // m

  void SetDelay(int points) { pending_.SetDelay(points); }
  // A run begins: nothing held, nothing dropped.
  void Clear() {
    pending_.Clear();
    dropped_ = 0;
  }
  // This update's clock and the solver's point sigma, for the contacts it records.
  void Stamp(std::uint64_t now_ns, double point_sigma) {
    now_ns_ = now_ns;
    point_sigma_ = point_sigma;
  }
  // The surface point of a contact at `contact_point` (world) with the tip's normal
  // `tip_normal` (from the tip centre to the contact), `normal_force` N on a contact of
  // `stiffness` N/m, on plane `plane`.
  ContactPoint Make(const Vec3& contact_point, const Vec3& tip_normal, double normal_force,
                    double stiffness, std::uint16_t plane) const;
  // Holds `c`; true, with the contact that leaves in `out`, when one goes out. `at_once`:
  // everything held goes out (nothing of the shaft to wait for).
  bool Hold(const ContactPoint& c, bool at_once, ContactPoint& out) {
    const bool released = pending_.Push(c, out);
    if (at_once) pending_.Flush();
    return released;
  }
  // Everything held may go out, one per Release.
  void Flush() { pending_.Flush(); }
  bool Release(ContactPoint& out) { return pending_.Release(out); }
  // What is held may have been measured with the shaft touching: dropped, and counted.
  void Drop() { dropped_ += static_cast<std::uint32_t>(pending_.Drop()); }

  int held() const { return pending_.size(); }
  std::uint32_t dropped() const { return dropped_; }  // since Clear

 private:
  PendingContacts pending_;
  std::uint32_t dropped_ = 0;
  std::uint64_t now_ns_ = 0;
  double point_sigma_ = 0.0;
};

}  // namespace tactus::explore
