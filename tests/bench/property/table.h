// The property runs' table: one CSV row per run (a shard writes its own), read back and
// merged, and the summary over any set of rows: the counts the runs are checked on, the
// peak-force distribution (max, p99.9, p99, p50), and the same per object family.
//
// The CSV (header first, one row per run, comma-separated, no quoting: no field holds a
// comma):
//   run_seed,object,family,stiffness_n_per_m,friction,started,max_force_n,max_force_state,
//   max_penetration_mm,terminated,trip,complete,planes,planes_given_up,shaft_points,held,
//   jumps,largest_step_n,largest_step_fraction,worst_error_mm,robot_s,wall_s,force_limit_n,
//   max_force_shaft_n
// `started` 0 rows carry the reason in `trip` (commas replaced by semicolons).
#pragma once

#include <string>
#include <vector>

#include "host/explore_run.h"
#include "tests/bench/property/scenario.h"

namespace tactus::property {

extern const char* const kTableHeader;
inline constexpr double kNominalPeakN = 4.0;  // issue 22: no fault, any object

std::string FormatRow(const RunRow& row);
// "" or "file:line: problem".
std::string ReadTable(const std::string& path, std::vector<RunRow>& rows);
// "" or the problem: the rows must be the runs base_seed .. base_seed + count - 1, each once
// (a merge of shards that left one out, or ran one twice, is refused).
std::string CheckCoverage(std::vector<RunRow>& rows, std::uint64_t& base_seed, long& count);

struct Summary {
  long runs = 0, not_started = 0, over_limit = 0, not_terminated = 0, tripped = 0, incomplete = 0,
       shaft_points = 0, held = 0, jumps = 0, jump_runs = 0;
  // Runs whose peak passed the nominal kNominalPeakN, and of those, the ones where the shaft
  // touched at the peak (at least host::kShaftLoadN of it).
  long over_nominal = 0, over_nominal_shaft = 0;
  double max_force = 0.0, p999 = 0.0, p99 = 0.0, p50 = 0.0;
  double max_penetration_mm = 0.0, worst_error_mm = 0.0, robot_s = 0.0, wall_s = 0.0;
  double largest_step_n = 0.0, largest_fraction = 0.0, force_limit_n = 0.0;
  std::uint64_t worst_seed = 0;
  std::string worst_object;
};

Summary Summarize(const std::vector<RunRow>& rows);
// The one-paragraph report the ctest entry and the docs quote.
std::string FormatSummary(const Summary& s, const std::string& title);
// A markdown table: one row per family (and "all"), with the counts and the force
// distribution.
std::string FormatFamilyTable(const std::vector<RunRow>& rows);

}  // namespace tactus::property
