#include "firmware/core/explore/recovery.h"

#include "firmware/core/explore/skill_configs.h"

namespace tactus::explore {

Status Recovery::Configure(const ExplorerConfig& config) {
  const Status s = escape_.Configure(EscapeConfigOf(config));
  if (s != Status::kOk) return s;
  return backoff_.Configure(BackOffConfigOf(config));
}

void Recovery::Reset() {
  escape_.Reset();
  from_ = PlaneSweep::BackedOffFrom::kPlane;
  escaping_ = false;
}

const Vec3& Recovery::target() const { return escaping_ ? escape_.Target() : backoff_.Target(); }

void Recovery::NewStep() {
  entered_ = false;
  escape_begun_ = false;
}

Recovery::Step Recovery::BeginBackOff(State state, const Vec3& commanded, const Vec3& away,
                                      const Vec3& pushing, const Vec3& fallback, double force_n,
                                      Event cause, const NearZone& zone) {
  NewStep();
  return BackOffFrom(state, commanded, away, pushing, fallback, force_n, cause, zone);
}

Recovery::Step Recovery::BeginEscape(State state, const Waypoint& commanded, const Vec3& force,
                                     const Vec3& outward, Event cause, const NearZone& zone) {
  NewStep();
  return EscapeFrom(state, commanded, force, outward, cause, zone);
}

Recovery::Step Recovery::BackOffFrom(State state, const Vec3& commanded, const Vec3& away,
                                     const Vec3& pushing, const Vec3& fallback, double force_n,
                                     Event cause, const NearZone& zone) {
  // A fresh back-off starts clean; one after an escape without a free path keeps what the
  // first one knew about the transit it came from.
  if (state != State::kBackOff && state != State::kEscape)
    from_ = PlaneSweep::BackedOffFrom::kPlane;
  backoff_.Begin(commanded, away, pushing, fallback, force_n, state == State::kBackOff);
  backoff_cause_ = cause;
  // Capped near the object as a transit's leg.
  capped_ = zone.Near(backoff_.Target()) || zone.Near(commanded);
  escaping_ = false;
  entered_ = true;
  entered_event_ = cause;
  return Step::kBackingOff;
}

Recovery::Step Recovery::EscapeFrom(State state, const Waypoint& commanded, const Vec3& force,
                                    const Vec3& outward, Event cause, const NearZone& zone) {
  // A back-off that meets the object again had the tool wedged (a tip between a handle and
  // its mug): what the follow still holds may have been measured with the shaft touching.
  escape_begun_ = true;
  switch (escape_.Begin(commanded, force.norm(), state == State::kEscape)) {
    case Escape::Start::kTrapped:
      return Step::kTrapped;
    case Escape::Start::kNoPath:  // along the force
      return BackOffFrom(state, commanded.position, force, Vec3::Zero(), outward, force.norm(),
                         cause, zone);
    case Escape::Start::kEscaping:
      break;
  }
  escaping_ = true;
  entered_ = true;
  entered_event_ = cause;
  return Step::kEscaping;
}

Recovery::Step Recovery::UpdateBackOff(const Waypoint& commanded, bool at_rest, bool in_contact,
                                       const Vec3& force, double dt, const Vec3& last_normal,
                                       const Vec3& outward, const NearZone& zone) {
  NewStep();
  switch (backoff_.Update(commanded.position, at_rest, in_contact, force.norm(), dt)) {
    case BackOff::Progress::kWedged:
      return EscapeFrom(State::kBackOff, commanded, force, outward, Event::kWedged, zone);
    case BackOff::Progress::kMoving:
      return Step::kBackingOff;
    case BackOff::Progress::kStillTouching:
      return BackOffFrom(State::kBackOff, commanded.position, force, Vec3::Zero(), last_normal,
                         force.norm(), backoff_cause_, zone);
    case BackOff::Progress::kClear:
      break;
  }
  return Step::kClear;
}

Recovery::Step Recovery::UpdateEscape(const Waypoint& commanded, bool at_rest, bool in_contact,
                                      const Vec3& force, double dt, const Vec3& outward,
                                      const NearZone& zone) {
  NewStep();
  switch (escape_.Update(commanded, at_rest, in_contact, force.norm(), dt)) {
    case Escape::Progress::kBlocked:
      return EscapeFrom(State::kEscape, commanded, force, outward, Event::kWedged, zone);
    case Escape::Progress::kMoving:
      return Step::kEscaping;
    case Escape::Progress::kOut:
      break;
  }
  return Step::kEscaped;
}

}  // namespace tactus::explore
