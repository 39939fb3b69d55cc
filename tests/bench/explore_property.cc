// Property runs: randomised explorations on the simulated rig, each checked against what
// must hold whatever the object and the conditions (issue 10).
//
//   explore_property [--runs N] [--seed S] [--planes P] [--check] [--check-force] [--verbose]
//                    [--around T]   (with --verbose: the record around robot time T s, not
//                                    around the largest force)
//                    [--jump-settle S]  (the follow's jump rule waits S s, not 0.1 s:
//                                        ExplorerConfig::jump_settle_s)
// (run i of seed S is run 0 of seed S + i: `--seed 18 --runs 1 --verbose` replays run 17).
//
// Run i draws, from seed S + i: the object (bottle, sphere, cylinder, rounded box, cone; the
// profile objects scaled by 0.8-1.25), its place on the table (x 420-480 mm, y +-40 mm, any
// yaw), the friction (kinetic 0-0.5, static 0.05 above it), the contact stiffness
// (1,000-8,000 N/m) and the sensor's noise seed. It explores the whole object (or up to P
// planes; 0, the default: all). Reported, over all runs: the largest
// true contact force against the supervisor's hard limit, the deepest penetration, the runs
// that did not terminate (no end before the robot-time limit), the runs that tripped the
// supervisor, and the points recorded while the shaft touched (a contact from bad data).
// Terminated: the explorer ended, the plane count was reached, or the supervisor latched a
// safe stop; not terminated: still going at the robot-time limit (900 s).
// --check fails on a run that did not terminate, a shaft point or a run that could not
// start; --check-force on a force above the hard limit. The ctest entry runs both
// (docs/reliability.md).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "common/random.h"
#include "hal/sim/objects.h"
#include "hal/sim/rig_loop.h"
#include "host/explore_run.h"

namespace tactus {
namespace {

struct Options {
  long runs = 200;
  std::uint64_t seed = 1;
  std::uint32_t planes = 0;
  bool check = false;
  bool check_force = false;
  bool verbose = false;
  double around_s = -1.0;       // < 0: around the largest force
  double jump_settle_s = -1.0;  // < 0: the explorer's default
};

bool Parse(int argc, char** argv, Options& o) {
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const bool has_value = i + 1 < argc;
    if (arg == "--runs" && has_value) {
      o.runs = std::strtol(argv[++i], nullptr, 10);
    } else if (arg == "--seed" && has_value) {
      o.seed = std::strtoull(argv[++i], nullptr, 10);
    } else if (arg == "--planes" && has_value) {
      o.planes = static_cast<std::uint32_t>(std::strtoul(argv[++i], nullptr, 10));
    } else if (arg == "--check") {
      o.check = true;
    } else if (arg == "--check-force") {
      o.check_force = true;
    } else if (arg == "--verbose") {
      o.verbose = true;
    } else if ((arg == "--around" || arg == "--jump-settle") && has_value) {
      char* end = nullptr;
      const double s = std::strtod(argv[++i], &end);
      if (end == argv[i] || *end != '\0' || !(s >= 0.0)) {
        std::fprintf(stderr, "explore_property: %s takes a time in s, >= 0\n", arg.c_str());
        return false;
      }
      (arg == "--around" ? o.around_s : o.jump_settle_s) = s;
    } else {
      std::fprintf(stderr,
                   "usage: explore_property [--runs N] [--seed S] [--planes P] [--check] "
                   "[--check-force] [--verbose] [--around T] [--jump-settle S]\n");
      return false;
    }
  }
  if (o.runs < 1) {
    std::fprintf(stderr, "explore_property: --runs must be at least 1\n");
    return false;
  }
  return true;
}

struct Totals {
  long runs = 0, not_terminated = 0, tripped = 0, incomplete = 0, over_limit = 0, failed = 0;
  long shaft_points = 0, worst_run = -1, held = 0, jumps = 0, jump_runs = 0;
  double max_force = 0.0, max_penetration = 0.0, worst_error = 0.0, force_limit = 0.0;
  double largest_step = 0.0, largest_fraction = 0.0;
  double wall = 0.0, robot = 0.0;
};

int Run(const Options& o) {
  sim::BuiltinObjects builtins;
  constexpr std::array<const char*, 5> kObjects = {"bottle", "sphere", "cylinder", "rounded_box",
                                                   "cone"};
  Totals t;
  for (long i = 0; i < o.runs; ++i) {
    Random r(o.seed + static_cast<std::uint64_t>(i));
    const char* name = kObjects[static_cast<std::size_t>(r.Uniform(0.0, 5.0)) % kObjects.size()];
    // The profile objects come in sizes; the sphere and the rounded box as built.
    sim::ProfileShape scaled;
    const sim::Shape* shape = builtins.Find(name);
    const sim::ProfileShape* profile = builtins.FindProfile(name);
    double scale = 1.0;
    if (profile != nullptr) {
      scale = r.Uniform(0.8, 1.25);
      std::vector<sim::ProfilePoint> points;
      for (std::size_t k = 0; k < profile->size(); ++k)
        points.push_back({profile->point(k).z * scale, profile->point(k).r * scale});
      if (scaled.Set(points.data(), points.size()) != Status::kOk) {
        std::printf("run %ld: cannot scale %s\n", i, name);
        ++t.failed;
        continue;
      }
      shape = &scaled;
    }
    host::ExploreOptions options;
    options.seed = r.Next();
    options.max_planes = o.planes;
    options.world_from_object =
        Eigen::Translation3d(r.Uniform(0.42, 0.48), r.Uniform(-0.04, 0.04), 0.0) *
        Eigen::AngleAxisd(r.Uniform(0.0, 6.283185307179586), Vec3::UnitZ());
    sim::Scene scene;
    scene.SetObject(shape, options.world_from_object);
    sim::RigConfig rig = sim::DefaultRigConfig(options.seed);
    rig.material.kinetic_friction = r.Uniform(0.0, 0.5);
    rig.material.static_friction = rig.material.kinetic_friction + 0.05;
    rig.material.stiffness_n_per_m = r.Uniform(1000.0, 8000.0);
    ControllerConfig controller = sim::DefaultControllerConfig(rig, scene);
    if (o.jump_settle_s >= 0.0) controller.explorer.jump_settle_s = o.jump_settle_s;
    t.force_limit = controller.limits.force_limit_n;
    host::ExploreResult result;
    const std::string problem =
        host::RunExplore(rig, controller, scene, options, nullptr, result, nullptr);
    ++t.runs;
    if (!problem.empty()) {
      std::printf("run %ld (%s): did not start: %s\n", i, name, problem.c_str());
      ++t.failed;
      continue;
    }
    if (result.max_force_n > t.max_force) t.worst_run = i;
    t.max_force = std::fmax(t.max_force, result.max_force_n);
    t.max_penetration = std::fmax(t.max_penetration, result.max_penetration_m);
    t.worst_error = std::fmax(t.worst_error, result.SurfaceErrorMax());
    t.wall += result.wall_time_s;
    t.robot += result.robot_time_s;
    t.shaft_points += result.shaft_contacts_recorded;
    t.held += result.ft_outliers;
    t.jumps += result.reading_jumps;
    t.jump_runs += result.reading_jumps > 0 ? 1 : 0;
    t.largest_step = std::fmax(t.largest_step, result.largest_ft_step_n);
    t.largest_fraction = std::fmax(t.largest_fraction, result.largest_step_fraction);
    const bool over = result.max_force_n > controller.limits.force_limit_n;
    t.over_limit += over ? 1 : 0;
    const bool terminated = result.finished || (o.planes > 0 && result.planes >= o.planes) ||
                            result.trip != safety::Trip::kNone;
    t.not_terminated += terminated ? 0 : 1;
    t.tripped += result.supervisor_trips > 0 ? 1 : 0;
    t.incomplete += result.complete ? 0 : 1;
    if (over || !terminated || result.shaft_contacts_recorded > 0 || result.supervisor_trips > 0 ||
        result.reading_jumps > 0 || o.verbose) {
      std::printf(
          "run %ld: %s x%.2f friction %.2f stiffness %.0f: max force %.2f N, %s, trip %s, %u "
          "shaft points, %u reading jumps\n",
          i, name, scale, rig.material.kinetic_friction, rig.material.stiffness_n_per_m,
          result.max_force_n, terminated ? "ended" : "DID NOT TERMINATE",
          safety::TripName(result.trip), result.shaft_contacts_recorded, result.reading_jumps);
      // The last transitions before the end: where it went wrong.
      const std::size_t n = result.events.size();
      for (std::size_t k = n > 4 && !o.verbose ? n - 4 : 0; k < n; ++k) {
        const host::Event& e = result.events[k];
        std::printf("    t %.3f s %s (%s) trip %s, tip %.1f %.1f %.1f mm\n", e.t_s,
                    explore::StateName(e.state), explore::ReasonName(e.reason),
                    safety::TripName(e.trip), e.tip.x() * 1e3, e.tip.y() * 1e3, e.tip.z() * 1e3);
      }
    }
    if (o.verbose) {
      std::printf("    largest force %.2f N at %.3f s in %s\n", result.max_force_n,
                  result.max_force_t_s, explore::StateName(result.max_force_state));
      const double at = o.around_s >= 0.0 ? o.around_s : result.max_force_t_s;
      for (const host::LogRow& row : result.log) {
        if (row.t_s < at - 0.3 || row.t_s > at + 0.05) continue;
        std::printf(
            "      t %.3f s sensor origin %.1f %.1f %.1f mm, measured force %.2f N (%.2f %.2f "
            "%.2f)\n",
            row.t_s, row.sensor_origin.x() * 1e3, row.sensor_origin.y() * 1e3,
            row.sensor_origin.z() * 1e3, row.wrench.force.norm(), row.wrench.force.x(),
            row.wrench.force.y(), row.wrench.force.z());
      }
      for (const explore::PlaneSummary& p : result.plane_summaries)
        std::printf(
            "    plane z %.1f mm: radius %.1f mm, %u contacts (stiffness estimate %.0f N/m)\n",
            p.z * 1e3, p.radius * 1e3, p.contacts, result.stiffness_n_per_m);
    }
    if ((i + 1) % 50 == 0) std::fprintf(stderr, "explore_property: %ld/%ld runs\n", i + 1, o.runs);
  }
  std::printf(
      "explore_property: seed %llu, %ld runs (planes each: %u, 0 = all; %.0f s robot, %.1f s "
      "wall): "
      "max force %.2f N (hard limit %.1f N, %ld above), max penetration %.2f mm, %ld did not "
      "terminate, %ld tripped the supervisor, %ld incomplete, %ld shaft points recorded, %ld "
      "failed to start, %ld F/T samples held as outliers; worst surface error %.3f mm\n",
      static_cast<unsigned long long>(o.seed), t.runs, o.planes, t.robot, t.wall, t.max_force,
      t.force_limit, t.over_limit, t.max_penetration * 1e3, t.not_terminated, t.tripped,
      t.incomplete, t.shaft_points, t.failed, t.held, t.worst_error * 1e3);
  std::printf(
      "force reading: largest one-sample step taken %.2f N; in a follow, largest step %.2f of "
      "the jump threshold, %ld follows left on a jump in %ld runs\n",
      t.largest_step, t.largest_fraction, t.jumps, t.jump_runs);
  if (t.worst_run >= 0)
    std::printf(
        "largest force in run %ld (replay: --seed %llu --runs 1 --verbose)\n", t.worst_run,
        static_cast<unsigned long long>(o.seed) + static_cast<unsigned long long>(t.worst_run));
  if (o.check && (t.not_terminated > 0 || t.shaft_points > 0 || t.failed > 0)) return 1;
  if (o.check_force && t.over_limit > 0) return 1;
  return 0;
}

}  // namespace
}  // namespace tactus

int main(int argc, char** argv) {
  tactus::Options o;
  if (!tactus::Parse(argc, argv, o)) return 2;
  return tactus::Run(o);
}
