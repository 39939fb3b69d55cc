// The way out of a contact nobody wanted (issue 22, item 2): the back-off
// (explore/back_off.h) and, when a back-off is wedged, the escape along the free path the tip
// came by (explore/escape.h), chained and bounded, ending trapped when every way out has run
// into something. It decides and keeps what the back-off backed off from; the explorer enters
// the state each step names and does what its end leads to (a re-zero, the next plane, the
// next top point). Allocation-free.
//
//   BeginBackOff ---------------------------------> kBackingOff --arrived, free--> kClear
//        ^   still touching: again, same cause       |  wedged (into something again)
//        +-------------------------------------------+         v
//   BeginEscape --path--> kEscaping --retraced, free--> kEscaped
//        |   no path: a back-off along the force     |  blocked: another escape
//        +-- past max_escapes: kTrapped <------------+
#pragma once

#include <cstdint>

#include "common/math.h"
#include "common/status.h"
#include "firmware/core/explore/back_off.h"
#include "firmware/core/explore/escape.h"
#include "firmware/core/explore/explorer_config.h"
#include "firmware/core/explore/plane_sweep.h"
#include "firmware/core/explore/types.h"

namespace tactus::explore {

class Recovery {
 public:
  // Where the tool is after a Begin or an Update.
  enum class Step : std::uint8_t {
    kBackingOff,  // State::kBackOff: a position move to target(), capped() or not
    kEscaping,    // State::kEscape: a position move to target() at near-transit speed
    kTrapped,     // every way out ran into something: stop and hold, never push harder
    kClear,       // the back-off arrived with the tip free: on with from()
    kEscaped,     // the escape retraced its distance with the tip free: the place is left
  };

  // The escape's and the back-off's shares of the explorer's configuration; the first
  // refusal is returned.
  Status Configure(const ExplorerConfig& config);
  // A new run: no failed escapes, no path, nothing backed off from.
  void Reset();
  // The tool's path, for an escape to retrace (not while escaping: its points are indexed
  // from the newest).
  void Remember(const Waypoint& commanded) { escape_.Remember(commanded); }
  // The next plane was planned: the failed escapes start again from zero.
  void Succeeded() { escape_.Succeeded(); }

  // Backs off along `away` (the measured force; zero to take `fallback`), along `fallback`
  // when the force is too small to give a direction, and straight back against `pushing`
  // (a press's direction; zero for none) when the direction would go on along it. `state`:
  // the explorer's state now; a back-off begun from a back-off repeats it, and one begun
  // from a back-off or an escape keeps what the first one backed off from.
  Step BeginBackOff(State state, const Vec3& commanded, const Vec3& away, const Vec3& pushing,
                    const Vec3& fallback, double force_n, Event cause, const NearZone& zone);
  // Leaves along the free path; without one, backs off along `force` (along `outward`, the
  // horizontal away from the plane's centre, when it is too small); trapped past
  // max_escapes. The points held back may have been the shaft's: escape_begun() says to
  // drop them.
  // `commanded`: the generator's pose (the tip centre and the tool's tilt).
  Step BeginEscape(State state, const Waypoint& commanded, const Vec3& force, const Vec3& outward,
                   Event cause, const NearZone& zone);
  // One update in State::kBackOff: `last_normal` is the follow's last firm normal, the
  // fallback of a back-off that is still touching. The back-off keeps the tool's tilt.
  Step UpdateBackOff(const Waypoint& commanded, bool at_rest, bool in_contact, const Vec3& force,
                     double dt, const Vec3& last_normal, const Vec3& outward, const NearZone& zone);
  // One update in State::kEscape.
  Step UpdateEscape(const Waypoint& commanded, bool at_rest, bool in_contact, const Vec3& force,
                    double dt, const Vec3& outward, const NearZone& zone);

  // Of the last step: whether it entered its state (for event(): the transition table gives
  // the reason) rather than going on in it, and whether an escape began (the held contacts
  // are dropped). A back-off begun again still touching is entered for what the first one
  // began for; a wedged one's escape, or the back-off an escape without a path makes, for
  // Event::kWedged.
  bool entered() const { return entered_; }
  Event event() const { return entered_event_; }
  bool escape_begun() const { return escape_begun_; }
  // The position the step moves to, and whether at near-transit speed (a back-off near the
  // object; an escape always is).
  const Vec3& target() const;
  bool capped() const { return escaping_ || capped_; }
  // An escape's point headed for, with the tool's tilt and lean azimuth there (the escape
  // turns the tool back as it was; a back-off keeps the tilt it began with).
  const Waypoint& escape_target() const { return escape_.TargetPose(); }

  // What the back-off backed off from (PlaneSweep::BackedOff decides what comes after it):
  // a plane unless the caller says otherwise after BeginBackOff.
  PlaneSweep::BackedOffFrom from() const { return from_; }
  void set_from(PlaneSweep::BackedOffFrom from) { from_ = from; }
  // What the back-off began for (a shaft contact or an undercut leaves the plane out of
  // reach).
  Event backoff_cause() const { return backoff_cause_; }
  // Escapes along the free path since Reset.
  std::uint32_t escapes() const { return escape_.total(); }

 private:
  void NewStep();  // clears what the last step entered and began
  Step BackOffFrom(State state, const Vec3& commanded, const Vec3& away, const Vec3& pushing,
                   const Vec3& fallback, double force_n, Event cause, const NearZone& zone);
  Step EscapeFrom(State state, const Waypoint& commanded, const Vec3& force, const Vec3& outward,
                  Event cause, const NearZone& zone);

  BackOff backoff_;
  Escape escape_;
  PlaneSweep::BackedOffFrom from_ = PlaneSweep::BackedOffFrom::kPlane;
  Event backoff_cause_ = Event::kUnexpectedContact;
  bool capped_ = false;    // the back-off runs at near-transit speed
  bool escaping_ = false;  // target() is the escape's
  bool entered_ = false;
  Event entered_event_ = Event::kUnexpectedContact;
  bool escape_begun_ = false;
};

}  // namespace tactus::explore
