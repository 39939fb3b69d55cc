// One property run (issues 10 and 22): a randomised exploration on the simulated rig,
// drawn from a seed, and the figures it is judged by.
//
// Run i of base seed S draws from S + i, so `--seed S+i --runs 1` replays it. A run's object
// is one of the built-in five (profile objects scaled 0.8-1.25) or a generated one
// (hal/sim/shape_generator.h, any family); its place on the table (x 420-480 mm, y +-40 mm,
// any yaw; a generated object also stands up to 8 mm off the place the explorer is told),
// the friction (kinetic 0-0.5, static 0.05 above), the contact stiffness (1,000-8,000 N/m)
// and the sensor's noise seed are drawn too.
#pragma once

#include <cstdint>
#include <string>

#include "firmware/core/explore/explorer.h"
#include "firmware/core/safety/supervisor.h"

namespace tactus::property {

enum class ObjectSet : std::uint8_t { kBuiltin, kGenerated, kAll };
// "builtin", "generated", "all"; false for anything else.
bool ObjectSetFromName(const std::string& name, ObjectSet& set);

struct Scenario {
  std::uint64_t run_seed = 0;  // the base seed plus the run's index
  bool generated = false;
  std::string object;                   // the built-in's name, or generated:FAMILY:SEED
  std::string family;                   // the built-in's name, or the generator's family
  double scale = 1.0;                   // the profile objects' scale
  double x = 0.45, y = 0.0, yaw = 0.0;  // m, rad: the object's place
  double off_x = 0.0, off_y = 0.0;      // m: where it stands from the place the explorer is told
  double kinetic_friction = 0.3;
  double stiffness = 2000.0;  // N/m
  std::uint64_t sensor_seed = 1;
};

Scenario Draw(std::uint64_t run_seed, ObjectSet set);

struct RunOptions {
  std::uint32_t planes = 0;     // stop after this many planes (0: the whole object)
  double jump_settle_s = -1.0;  // < 0: the explorer's default
  double lean_deg = 0.0;        // ExplorerConfig::undercut_lean, degrees
  bool verbose = false;
  double around_s = -1.0;      // with verbose: the record round this robot time (< 0: the peak)
  bool all_points = false;     // with verbose: every recorded point, not only shaft points
  double after_trip_s = 0.0;   // the rig runs on this long after a trip (ExploreOptions)
  double max_robot_s = 900.0;  // a run that has not ended by this robot time did not terminate
};

// The figures of one run: one row of the run table (property/table.h).
struct RunRow {
  std::uint64_t run_seed = 0;
  std::string object, family;
  double stiffness = 0.0, friction = 0.0;
  bool started = false;  // false: the run could not start (`problem` says why)
  std::string problem;
  double max_force_n = 0.0;
  std::string max_force_state;
  double max_penetration_mm = 0.0;
  bool terminated = false;
  std::string trip = "none";
  bool complete = false;
  std::uint32_t planes = 0, planes_given_up = 0, shaft_points = 0;
  std::uint32_t held = 0, jumps = 0;
  // Not in the table: escapes along the free path, planes left out of reach, points withdrawn
  // under an overhang found later (host/explore_run.h).
  std::uint32_t escapes = 0, unreachable = 0, withdrawn = 0;
  double largest_step_n = 0.0, largest_step_fraction = 0.0;
  double worst_error_mm = 0.0;
  double robot_s = 0.0, wall_s = 0.0;
  double force_limit_n = 0.0;
  double max_force_shaft_n = 0.0;  // the shaft's part of max_force_n
  double end_force_n = 0.0;  // the true contact force at the last step (RunOptions::after_trip_s)
};

// Runs one scenario; with options.verbose it prints the run's transitions and the record
// round its largest force on stdout.
RunRow Run(const Scenario& scenario, const RunOptions& options);

}  // namespace tactus::property
