#include "host/explore_run.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <deque>
#include <thread>

#include "hal/harness/exploration_scene.h"
#include "host/run_journal.h"
#include "host/shadow_filter.h"

namespace tactus::host {

const char* EventReasonName(const Event& e) {
  return e.note != nullptr ? e.note : explore::ReasonName(e.reason);
}

double ExploreResult::SurfaceErrorRms() const {
  if (contacts.empty()) return 0.0;
  double sum = 0.0;
  for (const RecordedContact& c : contacts) sum += c.surface_error_m * c.surface_error_m;
  return std::sqrt(sum / static_cast<double>(contacts.size()));
}

double ExploreResult::SurfaceErrorMax() const {
  double m = 0.0;
  for (const RecordedContact& c : contacts) m = std::fmax(m, c.surface_error_m);
  return m;
}

Vec3 Vec3FromWire(const std::array<float, 3>& a) {
  return {static_cast<double>(a[0]), static_cast<double>(a[1]), static_cast<double>(a[2])};
}

Wrench WrenchFromWire(const std::array<float, 6>& w) {
  Wrench out;
  for (int i = 0; i < 3; ++i) {
    out.force(i) = static_cast<double>(w[static_cast<std::size_t>(i)]);
    out.torque(i) = static_cast<double>(w[static_cast<std::size_t>(i) + 3]);
  }
  return out;
}

explore::ContactPoint ContactFromWire(const link::PilContact& c) {
  explore::ContactPoint p;
  p.point = Vec3FromWire(c.point);
  p.normal = Vec3FromWire(c.normal);
  p.normal_force = static_cast<double>(c.normal_force);
  p.deformation = static_cast<double>(c.deformation);
  p.stiffness = static_cast<double>(c.stiffness);
  p.plane = c.plane;
  return p;
}

void ApplySummary(const link::PilSummary& s, ExploreResult& result) {
  result.planes = s.planes_closed;
  result.planes_given_up = s.planes_given_up;
  result.top_contacts = s.top_contacts;
  result.stiffness_n_per_m = static_cast<double>(s.stiffness);
  result.supervisor_trips = s.supervisor_trips;
  result.trip = static_cast<safety::Trip>(s.trip);
  result.finished = s.done;
}

void SetComplete(const ExploreOptions& options, ExploreResult& result) {
  if (options.skills != nullptr) {  // every skill ended, none refused, no trip
    result.complete_within_reach =
        result.finished && result.supervisor_trips == 0 && result.trip == safety::Trip::kNone;
  } else if (options.max_planes > 0) {
    result.complete_within_reach = result.planes >= options.max_planes &&
                                   result.planes_given_up == 0 && result.supervisor_trips == 0 &&
                                   result.trip == safety::Trip::kNone;
  } else {
    result.complete_within_reach = result.finished && result.planes_given_up == 0 &&
                                   result.top_contacts > 0 && result.supervisor_trips == 0 &&
                                   result.planes > 0;
  }
  // Complete: all of it, nothing left out of reach.
  result.complete = result.complete_within_reach && result.unreachable == 0;
}

void ApplyCoverage(const ExploreOptions& options, const ExploreResult::Coverage& coverage,
                   ExploreResult& result) {
  result.coverage = coverage;
  result.has_coverage = true;
  if (options.max_planes == 0 && options.skills == nullptr &&
      coverage.known_pct < kCompleteKnownPct) {
    result.complete_within_reach = false;
    result.complete = false;
  }
}

namespace {

// The Controller in this process.
class LocalBackend final : public ControllerBackend {
 public:
  LocalBackend(Controller& controller, SkillScript* skills)
      : controller_(controller), skills_(skills) {}
  ControllerOutputs Step(sim::Rig& rig, bool start, bool, Status& arm_status) override {
    if (skills_ == nullptr)
      return harness::StepRigAndController(rig, controller_, start, arm_status);
    // The host's mission: started on the first step, then the current skill every step (a
    // resend changes nothing) until the core reports its end.
    ControllerInputs in = harness::StepRig(rig, start, arm_status);
    if (start) in.command = Command::kStartSkills;
    in.skill_new = !start && skills_->Current(in.skill);
    ControllerOutputs out = controller_.Step(in);
    arm_status = out.arm_command_valid ? rig.CommandJoints(out.arm_command) : Status::kOk;
    skills_->Take(out.skill, out.host_mission, in.skill_new, out.skill_offer, out.state,
                  static_cast<double>(rig.now_ns()) * 1e-9, out.tip);
    return out;
  }
  std::string Finish(ExploreResult& result) override {
    const explore::Explorer& e = controller_.explorer();
    result.planes = e.planes_closed();
    for (std::size_t i = 0; i < e.planner().count(); ++i)
      result.plane_summaries.push_back(e.planner().plane(i));
    result.planes_given_up = e.planes_given_up();
    result.top_contacts = e.top_contacts();
    result.stiffness_n_per_m = e.stiffness();
    result.supervisor_trips = controller_.supervisor().trip_count();
    result.trip = controller_.supervisor().trip();
    result.finished = e.done();
    if (skills_ != nullptr) {
      result.finished = skills_->finished() && skills_->error().empty();
      result.skill_ends = skills_->ends();
      result.skill_error = skills_->error();
    }
    return "";
  }

 private:
  Controller& controller_;
  SkillScript* skills_ = nullptr;
};

}  // namespace

std::string RunExplore(const sim::RigConfig& rig_config, const ControllerConfig& controller_config,
                       const sim::Scene& scene, const ExploreOptions& options,
                       const ProgressFn& progress, ExploreResult& result,
                       ControllerBackend* backend) {
  if (rig_config.Validate() != Status::kOk) return "the rig configuration is invalid";
  Controller controller;
  const Status configured = controller.Configure(controller_config);
  if (configured != Status::kOk) {
    return std::string("the controller configuration is invalid (") + StatusName(configured) + ")";
  }
  const Result<JointVector> q0 = harness::StartJoints(controller);
  if (!q0.ok()) {
    return std::string("the start position is out of the arm's reach (") + StatusName(q0.status()) +
           ")";
  }
  sim::Rig rig(rig_config, scene, q0.value());
  const std::string refused = sim::CheckScene(scene, harness::ExplorationLimits(controller, rig));
  if (!refused.empty()) return "the rig refuses the scene: " + refused;
  if (options.skills != nullptr && backend != nullptr)
    return "a skill script runs in this process (--rig sim) or over the link (--rig loopback)";
  LocalBackend local(controller, options.skills);
  ControllerBackend& run = backend != nullptr ? *backend : local;
  std::uint32_t planes_closed = 0;

  const auto wall_start = std::chrono::steady_clock::now();
  auto last_progress = wall_start;
  const std::uint64_t log_every = std::max<std::uint64_t>(
      1, static_cast<std::uint64_t>(std::llround(options.log_period_s / rig.period_s())));
  const std::uint64_t max_steps =
      static_cast<std::uint64_t>(options.max_robot_time_s / rig.period_s());
  Status arm_status = Status::kOk;
  safety::Trip last_trip = safety::Trip::kNone;
  struct ShaftTruth {
    std::uint64_t t_ns;
    bool active;
    double force_n;
    Vec3 point;
  };
  constexpr std::size_t kShaftHistory = 20000;  // 20 s of 1 kHz steps
  std::deque<ShaftTruth> shafts;
  int after_last = 0;  // steps since the last plane wanted closed
  const auto after_trip_steps =
      static_cast<std::uint64_t>(std::fmax(0.0, options.after_trip_s) / rig.period_s());
  std::uint64_t trip_step = 0;  // 1 + the step the first trip showed on (0: none yet)
  for (std::uint64_t step = 0; step < max_steps; ++step) {
    const bool log_row = step % log_every == 0;
    const ControllerOutputs out = run.Step(rig, step == 0, log_row, arm_status);
    const double t = static_cast<double>(rig.now_ns()) * 1e-9;
    if (arm_status != Status::kOk) ++result.arm_refusals;

    const sim::ContactState& truth = rig.contact();
    const Vec3 total = truth.tip.force + truth.shaft.force + truth.table.force;
    if (total.norm() > result.max_force_n) {
      result.max_force_n = total.norm();
      result.max_force_t_s = t;
      result.max_force_state = out.state;
      result.max_force_shaft_n = truth.shaft.force.norm();
    }
    result.max_penetration_m =
        std::fmax(result.max_penetration_m,
                  std::fmax(truth.tip.penetration,
                            std::fmax(truth.shaft.penetration, truth.table.penetration)));
    if (out.transitioned && out.reason == explore::Reason::kPlaneClosed) ++planes_closed;
    if (out.transitioned || out.trip != last_trip) {
      result.events.push_back({t, out.state, out.reason, out.trip, out.tip});
      last_trip = out.trip;
    }
    // The shaft's ground truth of the last seconds: a recorded contact goes out a few points
    // after it was measured (explore/pending_contacts.h) and is judged at its measurement.
    shafts.push_back(
        {rig.now_ns(), truth.shaft.active, truth.shaft.force.norm(), truth.shaft.point});
    if (shafts.size() > kShaftHistory) shafts.pop_front();
    if (out.contact_recorded) {
      RecordedContact c;
      c.t_s = t;
      c.contact = out.contact;
      const bool carried = out.contact.measured_ns > 0;  // the link's contacts carry no time
      // On the tip sphere before the deformation was taken off, and the sphere's centre.
      c.tip_point = out.contact.point - out.contact.deformation * out.contact.normal;
      c.tip_centre =
          carried ? Vec3(c.tip_point + rig_config.tool.tip_radius * out.contact.normal) : out.tip;
      c.wrench = out.wrench;
      c.status = carried ? Status::kOk : out.estimate.status;
      c.point_sigma_m = carried ? out.contact.point_sigma : out.estimate.point_sigma;
      c.residual_chi2 = out.estimate.residual_chi2;
      c.friction_ratio = out.estimate.friction_ratio;
      c.surface_error_m = std::abs(scene.QueryObject(out.contact.point).distance);
      const ShaftTruth* at = &shafts.back();
      if (carried) {
        for (auto it = shafts.rbegin(); it != shafts.rend(); ++it) {
          at = &*it;
          if (it->t_ns <= out.contact.measured_ns) break;
        }
      }
      // A brush below the sensor's one-sample noise moves neither the wrench nor the point
      // (a vase's flare at 0.004 N, 50 mm up the shaft: 0.00 mm off the surface).
      c.shaft_touching = at->active && at->force_n >= kShaftLoadN;
      c.shaft_force_n = at->force_n;
      c.shaft_point = at->point;
      if (c.shaft_touching) ++result.shaft_contacts_recorded;
      result.contacts.push_back(c);
    }
    if (log_row && options.realtime)
      std::this_thread::sleep_until(wall_start + std::chrono::nanoseconds(rig.now_ns()));
    if (log_row) {
      result.log.push_back({t, out.world_from_sensor.translation(), out.wrench, true,
                            Quat(out.world_from_sensor.rotation()), rig.arm().position()});
      if (options.journal != nullptr) options.journal->Update(result);
    }
    if (progress && (step & 1023) == 0) {
      const auto now = std::chrono::steady_clock::now();
      if (now - last_progress > std::chrono::seconds(1)) {
        last_progress = now;
        char line[200];
        std::snprintf(line, sizeof line, "robot %6.1f s  planes %3u  contacts %5zu  z %6.1f mm  %s",
                      t, planes_closed, result.contacts.size(), out.tip.z() * 1e3,
                      explore::StateName(out.state));
        progress(line);
      }
    }
    result.end_force_n = total.norm();
    if (out.trip != safety::Trip::kNone && trip_step == 0) trip_step = step + 1;
    if (out.done || (trip_step > 0 && step + 1 - trip_step >= after_trip_steps)) break;
    if (options.skills != nullptr && options.skills->finished()) break;
    // The last plane closes on the arm cycle after its event: a few steps more (the arm
    // cycle is at most 7.11 ms), then the counters have it.
    if (options.max_planes > 0 && planes_closed >= options.max_planes && ++after_last > 8) break;
  }
  if (options.journal != nullptr) {
    options.journal->Update(result);
    options.journal->Flush();
  }
  const auto wall_end = std::chrono::steady_clock::now();
  result.wall_time_s = std::chrono::duration<double>(wall_end - wall_start).count();
  result.robot_time_s = static_cast<double>(rig.now_ns()) * 1e-9;
  if (backend == nullptr) {
    result.ft_outliers = controller.ft_outliers();
    result.largest_ft_step_n = controller.largest_ft_step_n();
    result.reading_jumps = controller.explorer().reading_jumps();
    result.largest_step_fraction = controller.explorer().largest_step_fraction();
    result.stiffest_n_per_m = controller.explorer().stiffest();
    result.guard_limited_cycles = controller.guard_limited_cycles();
    result.unreachable = controller.explorer().unreachable();
    result.contacts_dropped = controller.explorer().contacts_dropped();
    result.escapes = controller.explorer().escapes();
  }
  std::string finished = run.Finish(result);
  if (!finished.empty()) return finished;
  // Points the shaft may have brushed an overhang for, now that the overhang is known.
  ShadowOptions shadow;
  shadow.shaft_radius = rig_config.tool.shaft_radius;
  shadow.shaft_top = rig_config.tool.tip_centre.norm();
  shadow.shaft_bottom =
      std::sqrt(std::fmax(0.0, rig_config.tool.tip_radius * rig_config.tool.tip_radius -
                                   rig_config.tool.shaft_radius * rig_config.tool.shaft_radius));
  shadow.tip_radius = rig_config.tool.tip_radius;
  for (const Event& e : result.events)
    if ((e.state == explore::State::kBackOff || e.state == explore::State::kEscape) &&
        (e.reason == explore::Reason::kUndercut || e.reason == explore::Reason::kUnexpectedContact))
      shadow.undercut_tips.push_back(e.tip);
  WithdrawShadowed(result.contacts, result.withdrawn, shadow);
  result.shaft_contacts_recorded = 0;
  for (const RecordedContact& c : result.contacts)
    result.shaft_contacts_recorded += c.shaft_touching;
  SetComplete(options, result);
  return "";
}

}  // namespace tactus::host
