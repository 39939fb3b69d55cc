// `tactus explore` on the simulated rig: the core's Controller and the rig in lock-step,
// faster than real time, collecting what the run folder needs (host/run_folder.h writes it).
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "common/pil_messages.h"
#include "firmware/core/controller.h"
#include "hal/harness/rig_loop.h"
#include "hal/sim/rig.h"
#include "host/skill_script.h"

namespace tactus::host {

class RunJournal;  // host/run_journal.h

struct ExploreOptions {
  std::uint64_t seed = 1;
  double max_robot_time_s = 900.0;  // gives up after this much simulated time
  double log_period_s = 0.01;       // the paper's record, decimated to 100 Hz
  Iso3 world_from_object = Iso3(Eigen::Translation3d(0.45, 0.0, 0.0));
  std::uint32_t max_planes = 0;   // stop once this many planes have closed (0: explore all)
  RunJournal* journal = nullptr;  // the run folder written as the run goes (crash-safe)
  // Paced to the wall clock (robot time never ahead of it), as a real rig runs; otherwise
  // as fast as it computes.
  bool realtime = false;
  // The rig runs on this long after a supervisor trip (the latched stop's hold, a force
  // trip's retract, a trapped stop's release), its forces still in the figures.
  double after_trip_s = 0.0;
  // The host's mission instead of the plane sweep (`tactus explore --skills`): the script's
  // skills one at a time; the run ends when every one has ended (or the core refused one).
  // In-process only (no backend).
  SkillScript* skills = nullptr;
};

struct RecordedContact {
  double t_s = 0.0;
  explore::ContactPoint contact;
  Vec3 tip_point = Vec3::Zero();  // on the tip sphere, before the deformation correction
  Vec3 tip_centre = Vec3::Zero();
  Wrench wrench;  // conditioned, sensor frame
  Status status = Status::kOk;
  double point_sigma_m = 0.0;
  double residual_chi2 = 0.0;       // the solver's
  double friction_ratio = 0.0;      // the solver's
  double surface_error_m = 0.0;     // |distance to the true surface| (ground truth)
  bool shaft_touching = false;      // the rig's shaft was in contact then (ground truth)
  double shaft_force_n = 0.0;       // its force then, N (ground truth)
  Vec3 shaft_point = Vec3::Zero();  // where it touched, world (ground truth)
};

struct LogRow {  // the paper's record
  double t_s;
  Vec3 sensor_origin;  // m, world
  Wrench wrench;       // conditioned, sensor frame
  // Beyond the paper's record, for run.mcap: the sensor's orientation in the world and the
  // arm's joints (rad), where the rig has them (the loopback's wire carries neither).
  bool has_pose = false;
  Quat sensor_rotation = Quat::Identity();
  kinematics::JointVector joints = kinematics::JointVector::Zero();
};

struct Event {
  double t_s;
  explore::State state;
  explore::Reason reason;
  safety::Trip trip;
  Vec3 tip;  // measured tip centre, world
  // A device's notice the host saw (the F/T board's "ft_watchdog_reset", "ft_invalid_config"),
  // written in the reason column in place of the reason; nullptr for a transition.
  const char* note = nullptr;
};

// The event's reason column: its note, or the reason's name.
const char* EventReasonName(const Event& e);

// A point counts as recorded with the shaft touching (ground truth, for the tests and
// summary.json), and a peak as the tip's and the shaft's, when the rig's shaft pressed with
// at least this: the Mini45's one-sample noise in Fx (docs/REFERENCE: 0.020 N, 1 sigma).
inline constexpr double kShaftLoadN = 0.02;

struct ExploreResult {
  std::vector<RecordedContact> contacts;
  // Recorded, then withdrawn: under an overhang found later, where the shaft may have brushed
  // it (host/shadow_filter.h). Not in the model; in withdrawn.csv.
  std::vector<RecordedContact> withdrawn;
  std::vector<LogRow> log;
  std::vector<Event> events;
  std::vector<explore::PlaneSummary> plane_summaries;  // closed planes, by z
  double robot_time_s = 0.0;
  double wall_time_s = 0.0;
  double max_force_n = 0.0;    // largest true contact force on the probe
  double max_force_t_s = 0.0;  // robot time of it
  explore::State max_force_state = explore::State::kIdle;  // the explorer's state then
  // The shaft's part of it (ground truth, N): above 0 the peak was the tip and the shaft at
  // once, where the force guard's stop model (one new contact) does not hold.
  double max_force_shaft_n = 0.0;
  double max_penetration_m = 0.0;  // deepest true penetration of tip, shaft or table
  double end_force_n = 0.0;        // the true contact force at the run's last step (ground truth)
  std::uint32_t supervisor_trips = 0;
  safety::Trip trip = safety::Trip::kNone;
  std::uint32_t planes = 0;
  std::uint32_t planes_given_up = 0;
  std::uint32_t top_contacts = 0;
  std::uint32_t shaft_contacts_recorded = 0;
  std::uint32_t arm_refusals = 0;
  // F/T samples the conditioner held back as one-sample outliers (the in-process
  // controller's count; 0 when the controller runs elsewhere, as tactus-fw).
  std::uint32_t ft_outliers = 0;
  // Also the in-process controller's only: the largest one-sample change of the force
  // reading it took (N), the follows it left on a jump of the reading, and the largest
  // one-sample step a follow saw as a fraction of that rule's threshold.
  double largest_ft_step_n = 0.0;
  std::uint32_t reading_jumps = 0;
  double largest_step_fraction = 0.0;
  double stiffness_n_per_m = 0.0;
  double stiffest_n_per_m = 0.0;           // the in-process controller's: its stiffest press
  std::uint32_t guard_limited_cycles = 0;  // arm cycles the force guard slowed (in-process)
  // In-process too: planes left as unreachable from here (shaft contacts, undercuts), recorded
  // contacts dropped as possibly the shaft's, escapes along the free path.
  std::uint32_t unreachable = 0;
  std::uint32_t contacts_dropped = 0;
  std::uint32_t escapes = 0;
  // The F/T board's non-critical status seen on the run (tactus-fw's telemetry): it reset by
  // its watchdog (ATI status bit 0: the manual says replace the board), its configuration
  // invalid (bit 8). The samples came through.
  bool ft_watchdog_reset = false;
  bool ft_invalid_config = false;
  bool finished = false;
  // How much of the surface the contacts know (host/model/coverage.h, from the surface
  // model after the run; has_coverage false until then or where it could not be measured).
  struct Coverage {
    double known_pct = 0.0;
    double area_cm2 = 0.0, unknown_cm2 = 0.0, unreachable_cm2 = 0.0;
    Vec3 unknown_centroid = Vec3::Zero();             // m, world
    double unknown_z_min = 0.0, unknown_z_max = 0.0;  // m, world
    double lowest_contact_z = 0.0;                    // m, world
    double reach_z = 0.0;  // m, world: below it a vertical wall is out of the tip's reach
  };
  Coverage coverage;
  bool has_coverage = false;
  // Everything the tool could reach explored (planes out of its reach aside), and everything.
  bool complete_within_reach = false;
  bool complete = false;
  // A skills run's: how each skill ended (skills.csv), and why the script stopped early.
  std::vector<SkillEnd> skill_ends;
  std::string skill_error;
  double SurfaceErrorRms() const;
  double SurfaceErrorMax() const;
};

// Progress: called about once a second of wall time with a one-line status.
using ProgressFn = std::function<void(const std::string&)>;

// Where the Controller runs: in this process (the default), or behind a link (the
// processor in the loop, host/pil_rig.h). Either way the rig is simulated here.
class ControllerBackend {
 public:
  virtual ~ControllerBackend() = default;
  // One lock-step with the rig, as harness::StepRigAndController. `want_pose`: this step's
  // outputs must carry the tip, the sensor pose and the wrench (a log row).
  virtual ControllerOutputs Step(sim::Rig& rig, bool start, bool want_pose, Status& arm_status) = 0;
  // The explorer's counters at the end (planes, top contacts, stiffness, trips). Empty, or
  // why they could not be had.
  virtual std::string Finish(ExploreResult& result) = 0;
};

// The link's outputs (kPilOutputs, common/pil_messages.h) back in the host's types: a vector,
// the pose's wrench, the recorded contact. Shared by the PIL and loopback rigs.
Vec3 Vec3FromWire(const std::array<float, 3>& a);
Wrench WrenchFromWire(const std::array<float, 6>& w);
explore::ContactPoint ContactFromWire(const link::PilContact& c);

// A link's summary (the core's counters at the end) into the result.
void ApplySummary(const link::PilSummary& s, ExploreResult& result);
// Sets result.complete_within_reach: with options.max_planes, that many planes closed without a
// trip or a plane given up; else the exploration finished with its top found and no trip. And
// result.complete: that, with no plane left out of reach (unreachable).
void SetComplete(const ExploreOptions& options, ExploreResult& result);
// A complete run's surface must be known over kCompleteKnownPct of its reachable area: with
// the coverage measured, complete_within_reach and complete also need that (not with
// options.max_planes: a run asked for N planes is complete when they closed). 90 %, not more,
// for now: the top probe's five touches leave 6-7 % of a wide flat top (the built-in
// cylinder's and rounded box's) unknown; every run measured below 90 % has a region the
// sweep never came near (a ring's hole, a bowl's inside, an egg's underside: docs/model.md).
inline constexpr double kCompleteKnownPct = 90.0;
void ApplyCoverage(const ExploreOptions& options, const ExploreResult::Coverage& coverage,
                   ExploreResult& result);

// Runs the exploration of `scene` with the given rig and controller configuration. Returns
// an empty string, or why it could not start (bad configuration, the start unreachable).
// `backend`: where the Controller runs (nullptr: in this process, configured with
// `controller_config`; a link's backend must run the same configuration). With
// options.max_planes, `complete` means that many planes closed without a trip.
std::string RunExplore(const sim::RigConfig& rig_config, const ControllerConfig& controller_config,
                       const sim::Scene& scene, const ExploreOptions& options,
                       const ProgressFn& progress, ExploreResult& result,
                       ControllerBackend* backend = nullptr);

}  // namespace tactus::host
