// The host's mission (issue 23, item 3): the core runs the skills the host sends, one at a
// time, and the host chooses the next from what each returned (issue 24's active touch plans
// on it). Two skills:
//
//   move   a position move of the tip centre to a target, the tool turning to a tilt with it
//          (synchronised, motion/pose_generator.h). A contact on the way ends it: the tool
//          backs off along the force (outcome `hit`).
//   touch  from where the tool is: a re-zero, a guarded move along a direction for at most a
//          travel, a press to the force setpoint, a dwell whose contact solutions are averaged
//          and recorded as one contact, then a back-off along the way it came (`touched`).
//          Nothing within the travel: `missed`, and the tool stays there. A contact off the tip
//          records nothing and backs off (`shaft_contact`); one lost before it was held backs
//          off too (`lost`).
//
// Each skill is checked before it is taken: a move's target inside the supervisor's workspace
// box less kWorkspaceMargin, a touch's direction finite and not zero, its travel within
// max_travel, every tilt finite and within max_tilt_rad. One that fails is refused
// (kInvalidArgument, counted) and the tool stays in await. Sequence numbers: the first skill
// after Start may carry any; after it only the next of the last taken (mod 2^16) is; the one
// taken last, sent again, changes nothing (a host resends until it sees it taken), and a new
// one while a skill runs waits (kBusy). A host that is late costs only time (the tool holds in
// await); one that is gone trips the supervisor's link watchdog. Every motion goes through the
// controller's force guard, supervisor and stop, as the plane sweep's does.
//
// The states are the explorer's (types.h) and every transition is a row of its table
// (explore/transitions.h). Allocation-free.
#pragma once

#include <cstdint>

#include "common/math.h"
#include "common/status.h"
#include "firmware/core/explore/back_off.h"
#include "firmware/core/explore/contact_checks.h"
#include "firmware/core/explore/contact_recorder.h"
#include "firmware/core/explore/dwell.h"
#include "firmware/core/explore/explorer_config.h"
#include "firmware/core/explore/guarded_move.h"
#include "firmware/core/explore/press.h"
#include "firmware/core/explore/rezero.h"
#include "firmware/core/explore/skill_port.h"
#include "firmware/core/explore/transit.h"
#include "firmware/core/explore/types.h"

namespace tactus::explore {

enum class SkillKind : std::uint8_t { kMove = 1, kTouch = 2 };

// How the last skill ended.
enum class SkillOutcome : std::uint8_t {
  kNone,          // none has ended since Start
  kArrived,       // a move at its target
  kHit,           // a move met something on the way and backed off clear
  kTouched,       // a touch recorded its contact and backed off clear
  kMissed,        // a touch's travel used up without a contact
  kLost,          // a touch lost its contact before it was held, and backed off clear
  kShaftContact,  // a touch met something off the tip (nothing recorded), and backed off clear
  kNotFree,       // a touch begun touching (its re-zero would take the contact for the bias)
  kTrapped,       // a back-off ran into something: stopped safe (the controller latches it)
};
const char* SkillOutcomeName(SkillOutcome o);

struct SkillCommand {
  std::uint16_t sequence = 0;
  SkillKind kind = SkillKind::kMove;
  Vec3 target = Vec3::Zero();     // move: the tip centre's target, world, m
  Vec3 tilt = Vec3::Zero();       // move: the tool's tilt there (ExplorerOutputs::tilt), rad
  Vec3 direction = Vec3::Zero();  // touch: the approach, world (any length but zero)
  double travel = 0.0;            // touch: m along it at most
};

// What the host reads back each step: the last skill taken (when any), the last that ended and
// how, and the skills refused since Start.
struct SkillReport {
  bool any_taken = false;
  std::uint16_t taken = 0;
  std::uint16_t ended = 0;
  SkillOutcome outcome = SkillOutcome::kNone;
  std::uint32_t refused = 0;
};

struct HostMissionLimits {
  // The supervisor's workspace box for the tip centre (world, m).
  Vec3 lower = Vec3::Zero();
  Vec3 upper = Vec3::Zero();
  double max_travel = 0.15;                  // m, a touch's
  double max_tilt_rad = 1.0471975511965976;  // the controller's max_tilt_rad
  Status Validate() const;
};

class HostMission {
 public:
  static constexpr double kWorkspaceMargin = 0.002;  // m inside the workspace box
  // Recorded contacts carry this plane number (the plane sweep's are counted from 0; its top
  // probe's are Explorer::kTopPlane).
  static constexpr std::uint16_t kHostPlane = 0xFFFE;

  Status Configure(const ExplorerConfig& config, const HostMissionLimits& limits);
  // Begins in await with the tool at `tilt` (the generator's).
  void Start(const Vec3& tilt);
  void Stop();
  // kOk: taken (or the last one taken, again); kBusy: a skill runs, send it again later;
  // kInvalidArgument: refused (out of bounds, not the next sequence, not started).
  Status Offer(const SkillCommand& skill);
  ExplorerOutputs Update(const ExplorerInputs& in);

  State state() const { return state_; }
  bool WantsContact() const { return state_ == State::kPress || state_ == State::kDwell; }
  bool trapped() const { return trapped_; }
  std::uint32_t unlisted() const { return unlisted_; }
  // The last skill taken, whether one has been, and the last that ended with how.
  std::uint16_t taken() const { return taken_; }
  bool any_taken() const { return any_taken_; }
  std::uint16_t ended() const { return ended_; }
  SkillOutcome outcome() const { return outcome_; }
  std::uint32_t refused() const { return refused_; }
  SkillReport Report() const { return {any_taken_, taken_, ended_, outcome_, refused_}; }
  std::uint32_t touches() const { return touches_; }
  // As Explorer::TipAndShaftMayMeet: since Start a touch has met the shaft, and the tool now
  // moves into space nothing has touched yet.
  bool TipAndShaftMayMeet() const { return shaft_met_ && MovesIntoUnknown(state_); }
  // The presses' pooled stiffness, or 0 before the first (the force guard plans with it).
  double stiffness_measured() const { return pool_.presses() > 0 ? pool_.value() : 0.0; }

 private:
  bool Valid(const SkillCommand& skill) const;
  void Fire(Event event, State to, ExplorerOutputs& out);
  void Begin(const ExplorerInputs& in, ExplorerOutputs& out);
  void End(SkillOutcome outcome, Event event, State to, ExplorerOutputs& out);
  // Backs off along `away` (the force), or `fallback` where it cannot be trusted; the skill
  // ends with `outcome` once clear.
  void BeginBackOff(const ExplorerInputs& in, const Vec3& away, const Vec3& pushing,
                    const Vec3& fallback, Event event, SkillOutcome outcome, ExplorerOutputs& out);
  void UpdateTransit(const ExplorerInputs& in, ExplorerOutputs& out);
  void UpdateGuarded(const ExplorerInputs& in, ExplorerOutputs& out);
  void UpdatePress(const ExplorerInputs& in, ExplorerOutputs& out);
  void UpdateDwell(const ExplorerInputs& in, ExplorerOutputs& out);
  void UpdateBackOff(const ExplorerInputs& in, ExplorerOutputs& out);

  ExplorerConfig config_;
  HostMissionLimits limits_;
  State state_ = State::kIdle;
  SkillCommand skill_;    // the one running (or the last)
  bool pending_ = false;  // taken, begins on the next update
  bool any_taken_ = false;
  std::uint16_t taken_ = 0;
  std::uint16_t ended_ = 0;
  SkillOutcome outcome_ = SkillOutcome::kNone;
  SkillOutcome after_backoff_ = SkillOutcome::kNone;
  std::uint32_t refused_ = 0;
  std::uint32_t touches_ = 0;
  bool shaft_met_ = false;
  bool trapped_ = false;
  std::uint32_t unlisted_ = 0;
  Vec3 tilt_ = Vec3::Zero();
  Transit transit_;
  Rezero rezero_;
  GuardedMove guarded_;
  Press press_;
  Dwell dwell_;
  BackOff back_off_;
  OffTipCheck off_tip_;
  StiffnessPool pool_;
  ContactRecorder recorder_;
};

}  // namespace tactus::explore
