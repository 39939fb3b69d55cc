// Property runs: randomised explorations on the simulated rig, each checked against what
// must hold whatever the object and the conditions (issues 10 and 22; property/scenario.h says
// what a run draws).
//
//   explore_property [--runs N] [--seed S] [--objects builtin|generated|all] [--planes P]
//                    [--shard K/N] [--table FILE] [--families]
//                    [--check] [--check-force] [--check-peak NEWTONS]
//                    [--verbose] [--around T] [--jump-settle S] [--lean DEG] [--after-trip S]
//                    [--max-robot-s S]
//   explore_property --merge TABLE... [--families] [--check] [--check-force] [--check-peak N]
//
// Run i of seed S is run 0 of seed S + i: `--seed 18 --runs 1 --verbose` replays run 17
// (with the same --objects). Reported over all runs: the largest true contact force and its
// distribution (max, p99.9, p99, median), the deepest penetration, the runs that did not
// terminate (no end before the robot-time limit, 900 s unless --max-robot-s), that tripped the
// supervisor, the points recorded while the shaft touched (a contact from bad data).
//
// --shard K/N runs only the K-th of N contiguous slices of the runs (K from 1), for one task
// of a job array; --table FILE writes one CSV row per run (property/table.h); --merge reads
// the shards' tables, checks that together they hold every run of one seed range exactly
// once, and reports on them as one run would (docs/reliability.md has the Slurm and
// Kubernetes command lines). --families adds a markdown table per object family.
//
// --after-trip S runs the rig on S seconds after a supervisor trip (a trapped stop's release);
// --verbose then prints the true contact force at the end.
//
// --check fails on a run that did not terminate, a shaft point or a run that could not
// start; --check-force on a force above the hard limit; --check-peak on a peak force above
// the given bound. The ctest entries run them (docs/reliability.md).
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include "tests/bench/property/scenario.h"
#include "tests/bench/property/table.h"

namespace tactus::property {
namespace {

struct Options {
  long runs = 200;
  std::uint64_t seed = 1;
  ObjectSet objects = ObjectSet::kAll;
  RunOptions run;
  long shard = 1, shards = 1;
  std::string table;
  std::vector<std::string> merge;
  bool families = false;
  bool check = false, check_force = false;
  double check_peak = -1.0;
};

const char* const kUsage =
    "usage: explore_property [--runs N] [--seed S] [--objects builtin|generated|all] "
    "[--planes P] [--shard K/N] [--table FILE] [--families] [--check] [--check-force] "
    "[--check-peak N] [--verbose] [--around T] [--jump-settle S] [--lean DEG] "
    "[--after-trip S] [--max-robot-s S]\n"
    "       explore_property --merge TABLE... [--families] [--check] [--check-force] "
    "[--check-peak N]\n";

bool ParseNumber(const char* text, double& v) {
  char* end = nullptr;
  v = std::strtod(text, &end);
  return end != text && *end == '\0' && v >= 0.0;
}

bool ParseWhole(const char* text, unsigned long long& v) {
  const std::string s = text;
  if (s.empty() || s.size() > 19 || s.find_first_not_of("0123456789") != std::string::npos)
    return false;
  v = std::stoull(s);
  return true;
}

bool Bad(const std::string& message) {
  std::fprintf(stderr, "explore_property: %s\n%s", message.c_str(), kUsage);
  return false;
}

bool Parse(int argc, char** argv, Options& o) {
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const bool has_value = i + 1 < argc;
    unsigned long long whole = 0;
    double number = 0.0;
    if ((arg == "--runs" || arg == "--seed" || arg == "--planes") && has_value) {
      if (!ParseWhole(argv[++i], whole)) return Bad(arg + " takes a whole number");
      if (arg == "--runs") o.runs = static_cast<long>(whole);
      if (arg == "--seed") o.seed = whole;
      if (arg == "--planes") o.run.planes = static_cast<std::uint32_t>(whole);
    } else if (arg == "--objects" && has_value) {
      if (!ObjectSetFromName(argv[++i], o.objects))
        return Bad("--objects is builtin, generated or all");
    } else if (arg == "--shard" && has_value) {
      const std::string v = argv[++i];
      const std::size_t slash = v.find('/');
      unsigned long long k = 0, n = 0;
      if (slash == std::string::npos || !ParseWhole(v.substr(0, slash).c_str(), k) ||
          !ParseWhole(v.substr(slash + 1).c_str(), n) || k < 1 || k > n || n > 100000)
        return Bad("--shard is K/N with 1 <= K <= N");
      o.shard = static_cast<long>(k);
      o.shards = static_cast<long>(n);
    } else if (arg == "--table" && has_value) {
      o.table = argv[++i];
    } else if (arg == "--merge") {
      while (i + 1 < argc && argv[i + 1][0] != '-') o.merge.push_back(argv[++i]);
      if (o.merge.empty()) return Bad("--merge takes one or more tables");
    } else if (arg == "--families") {
      o.families = true;
    } else if (arg == "--check") {
      o.check = true;
    } else if (arg == "--check-force") {
      o.check_force = true;
    } else if (arg == "--check-peak" && has_value) {
      if (!ParseNumber(argv[++i], o.check_peak)) return Bad("--check-peak takes newtons, >= 0");
    } else if (arg == "--verbose") {
      o.run.verbose = true;
    } else if (arg == "--all-points") {
      o.run.all_points = true;
    } else if (arg == "--lean" && has_value) {
      if (!ParseNumber(argv[++i], number) || number > 60.0)
        return Bad("--lean takes degrees, 0 to 60");
      o.run.lean_deg = number;
    } else if (arg == "--max-robot-s" && has_value) {
      if (!ParseNumber(argv[++i], number) || !(number > 0.0))
        return Bad("--max-robot-s takes a robot time in s, > 0");
      o.run.max_robot_s = number;
    } else if ((arg == "--around" || arg == "--jump-settle" || arg == "--after-trip") &&
               has_value) {
      if (!ParseNumber(argv[++i], number)) return Bad(arg + " takes a time in s, >= 0");
      (arg == "--around" ? o.run.around_s
                         : (arg == "--jump-settle" ? o.run.jump_settle_s : o.run.after_trip_s)) =
          number;
    } else {
      return Bad("unknown or incomplete option '" + arg + "'");
    }
  }
  if (o.runs < 1) return Bad("--runs must be at least 1");
  return true;
}

void PrintRun(const Scenario& s, const RunRow& r) {
  if (!r.started) {
    std::printf("run seed %llu (%s): did not start: %s\n",
                static_cast<unsigned long long>(r.run_seed), r.object.c_str(), r.problem.c_str());
    return;
  }
  std::printf(
      "run seed %llu: %s x%.2f at %.1f %.1f mm yaw %.2f friction %.2f stiffness %.0f: max force "
      "%.2f N in %s, %s, trip %s, %u planes (%u given up), %u shaft points, %u reading jumps\n",
      static_cast<unsigned long long>(r.run_seed), r.object.c_str(), s.scale, s.x * 1e3, s.y * 1e3,
      s.yaw, r.friction, r.stiffness, r.max_force_n, r.max_force_state.c_str(),
      r.terminated ? "ended" : "DID NOT TERMINATE", r.trip.c_str(), r.planes, r.planes_given_up,
      r.shaft_points, r.jumps);
}

int Verdict(const Options& o, const Summary& s) {
  int rc = 0;
  if (o.check && (s.not_terminated > 0 || s.shaft_points > 0 || s.not_started > 0)) rc = 1;
  if (o.check_force && s.over_limit > 0) rc = 1;
  if (o.check_peak >= 0.0 && s.max_force > o.check_peak) {
    std::printf("explore_property: the peak force %.2f N is above --check-peak %.2f N\n",
                s.max_force, o.check_peak);
    rc = 1;
  }
  return rc;
}

int Merge(const Options& o) {
  std::vector<RunRow> rows;
  for (const std::string& path : o.merge) {
    const std::string problem = ReadTable(path, rows);
    if (!problem.empty()) {
      std::fprintf(stderr, "explore_property: %s\n", problem.c_str());
      return 2;
    }
  }
  std::uint64_t base = 0;
  long count = 0;
  const std::string problem = CheckCoverage(rows, base, count);
  if (!problem.empty()) {
    std::fprintf(stderr, "explore_property: the tables do not make one set of runs: %s\n",
                 problem.c_str());
    return 2;
  }
  const Summary s = Summarize(rows);
  std::printf("%s",
              FormatSummary(s, "explore_property: merged " + std::to_string(o.merge.size()) +
                                   " tables, seeds " + std::to_string(base) + " to " +
                                   std::to_string(base + static_cast<std::uint64_t>(count) - 1))
                  .c_str());
  if (o.families) std::printf("%s", FormatFamilyTable(rows).c_str());
  return Verdict(o, s);
}

int RunAll(const Options& o) {
  const long begin = (o.shard - 1) * o.runs / o.shards, end = o.shard * o.runs / o.shards;
  std::ofstream table;
  if (!o.table.empty()) {
    table.open(o.table);
    if (!table) {
      std::fprintf(stderr, "explore_property: cannot write '%s'\n", o.table.c_str());
      return 2;
    }
    table << kTableHeader << "\n";
  }
  std::vector<RunRow> rows;
  for (long i = begin; i < end; ++i) {
    const auto started = std::chrono::steady_clock::now();
    const Scenario s = Draw(o.seed + static_cast<std::uint64_t>(i), o.objects);
    RunRow r = Run(s, o.run);
    r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    const bool notable = !r.started || !r.terminated || r.shaft_points > 0 || r.trip != "none" ||
                         r.max_force_n > r.force_limit_n || r.jumps > 0 ||
                         (o.check_peak >= 0.0 && r.max_force_n > o.check_peak);
    if (notable || o.run.verbose) PrintRun(s, r);
    if (table) table << FormatRow(r) << "\n" << std::flush;
    rows.push_back(r);
    const long done = i - begin + 1;
    if (done % 50 == 0) std::fprintf(stderr, "explore_property: %ld/%ld runs\n", done, end - begin);
  }
  const Summary s = Summarize(rows);
  std::string title = "explore_property: seed " + std::to_string(o.seed) + ", objects " +
                      (o.objects == ObjectSet::kAll       ? "all"
                       : o.objects == ObjectSet::kBuiltin ? "builtin"
                                                          : "generated") +
                      ", planes each " + std::to_string(o.run.planes) + " (0 = all)";
  if (o.shards > 1)
    title += ", shard " + std::to_string(o.shard) + "/" + std::to_string(o.shards) + " (runs " +
             std::to_string(begin) + " to " + std::to_string(end - 1) + ")";
  std::printf("%s", FormatSummary(s, title).c_str());
  if (o.families) std::printf("%s", FormatFamilyTable(rows).c_str());
  return Verdict(o, s);
}

}  // namespace
}  // namespace tactus::property

int main(int argc, char** argv) {
  tactus::property::Options o;
  if (!tactus::property::Parse(argc, argv, o)) return 2;
  return o.merge.empty() ? tactus::property::RunAll(o) : tactus::property::Merge(o);
}
