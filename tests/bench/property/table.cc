#include "tests/bench/property/table.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

#include "host/run_reader.h"

namespace tactus::property {
namespace {

constexpr int kColumns = 24;

std::string Number(double v) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.6g", v);
  return buffer;
}

std::string Clean(std::string text) {
  std::replace(text.begin(), text.end(), ',', ';');
  std::replace(text.begin(), text.end(), '\n', ' ');
  return text;
}

// The nearest-rank percentile of sorted values (p in (0, 1]).
double Percentile(const std::vector<double>& sorted, double p) {
  if (sorted.empty()) return 0.0;
  const auto rank = static_cast<std::size_t>(std::ceil(p * static_cast<double>(sorted.size())));
  return sorted[std::min(sorted.size(), std::max<std::size_t>(rank, 1)) - 1];
}

bool ToDouble(const std::string& s, double& v) {
  char* end = nullptr;
  v = std::strtod(s.c_str(), &end);
  return !s.empty() && end == s.c_str() + s.size() && std::isfinite(v);
}

bool ToUnsigned(const std::string& s, unsigned long long& v) {
  if (s.empty() || s.find_first_not_of("0123456789") != std::string::npos || s.size() > 19)
    return false;
  v = std::stoull(s);
  return true;
}

}  // namespace

const char* const kTableHeader =
    "run_seed,object,family,stiffness_n_per_m,friction,started,max_force_n,max_force_state,"
    "max_penetration_mm,terminated,trip,complete,planes,planes_given_up,shaft_points,held,"
    "jumps,largest_step_n,largest_step_fraction,worst_error_mm,robot_s,wall_s,force_limit_n,"
    "max_force_shaft_n";

std::string FormatRow(const RunRow& r) {
  std::ostringstream o;
  o << r.run_seed << ',' << r.object << ',' << r.family << ',' << Number(r.stiffness) << ','
    << Number(r.friction) << ',' << (r.started ? 1 : 0) << ',' << Number(r.max_force_n) << ','
    << (r.max_force_state.empty() ? "-" : r.max_force_state) << ',' << Number(r.max_penetration_mm)
    << ',' << (r.terminated ? 1 : 0) << ',' << (r.started ? r.trip : Clean(r.problem)) << ','
    << (r.complete ? 1 : 0) << ',' << r.planes << ',' << r.planes_given_up << ',' << r.shaft_points
    << ',' << r.held << ',' << r.jumps << ',' << Number(r.largest_step_n) << ','
    << Number(r.largest_step_fraction) << ',' << Number(r.worst_error_mm) << ','
    << Number(r.robot_s) << ',' << Number(r.wall_s) << ',' << Number(r.force_limit_n) << ','
    << Number(r.max_force_shaft_n);
  return o.str();
}

std::string ReadTable(const std::string& path, std::vector<RunRow>& rows) {
  std::ifstream in(path);
  if (!in) return "cannot open '" + path + "'";
  std::string line;
  long number = 0;
  if (!std::getline(in, line) || line != kTableHeader)
    return path + ":1: not a property-run table (the header differs)";
  ++number;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty()) continue;
    const std::vector<std::string> f = host::SplitCsvLine(line);
    const std::string at = path + ":" + std::to_string(number) + ": ";
    if (static_cast<int>(f.size()) != kColumns)
      return at + std::to_string(f.size()) + " fields, not " + std::to_string(kColumns);
    RunRow r;
    unsigned long long seed = 0, flags[3] = {}, counts[5] = {};
    double d[12] = {};
    bool ok = ToUnsigned(f[0], seed) && ToUnsigned(f[5], flags[0]) && ToUnsigned(f[9], flags[1]) &&
              ToUnsigned(f[11], flags[2]);
    for (std::size_t k = 0; k < 5 && ok; ++k) ok = ToUnsigned(f[12 + k], counts[k]);
    const int doubles[] = {3, 4, 6, 8, 17, 18, 19, 20, 21, 22, 23};
    for (int k = 0; k < 11 && ok; ++k) ok = ToDouble(f[static_cast<std::size_t>(doubles[k])], d[k]);
    if (!ok || flags[0] > 1 || flags[1] > 1 || flags[2] > 1) return at + "a field is not a number";
    r.run_seed = seed;
    r.object = f[1];
    r.family = f[2];
    r.stiffness = d[0];
    r.friction = d[1];
    r.started = flags[0] == 1;
    r.max_force_n = d[2];
    r.max_force_state = f[7];
    r.max_penetration_mm = d[3];
    r.terminated = flags[1] == 1;
    (r.started ? r.trip : r.problem) = f[10];
    r.complete = flags[2] == 1;
    r.planes = static_cast<std::uint32_t>(counts[0]);
    r.planes_given_up = static_cast<std::uint32_t>(counts[1]);
    r.shaft_points = static_cast<std::uint32_t>(counts[2]);
    r.held = static_cast<std::uint32_t>(counts[3]);
    r.jumps = static_cast<std::uint32_t>(counts[4]);
    r.largest_step_n = d[4];
    r.largest_step_fraction = d[5];
    r.worst_error_mm = d[6];
    r.robot_s = d[7];
    r.wall_s = d[8];
    r.force_limit_n = d[9];
    r.max_force_shaft_n = d[10];
    rows.push_back(r);
  }
  return "";
}

std::string CheckCoverage(std::vector<RunRow>& rows, std::uint64_t& base_seed, long& count) {
  if (rows.empty()) return "no runs";
  std::sort(rows.begin(), rows.end(),
            [](const RunRow& a, const RunRow& b) { return a.run_seed < b.run_seed; });
  for (std::size_t i = 1; i < rows.size(); ++i) {
    if (rows[i].run_seed == rows[i - 1].run_seed)
      return "run seed " + std::to_string(rows[i].run_seed) + " appears twice";
    if (rows[i].run_seed != rows[i - 1].run_seed + 1)
      return "runs " + std::to_string(rows[i - 1].run_seed + 1) + " to " +
             std::to_string(rows[i].run_seed - 1) + " are missing";
  }
  base_seed = rows.front().run_seed;
  count = static_cast<long>(rows.size());
  return "";
}

Summary Summarize(const std::vector<RunRow>& rows) {
  Summary s;
  std::vector<double> forces;
  for (const RunRow& r : rows) {
    ++s.runs;
    s.wall_s += r.wall_s;
    if (!r.started) {
      ++s.not_started;
      continue;
    }
    forces.push_back(r.max_force_n);
    if (r.max_force_n > s.max_force) {
      s.max_force = r.max_force_n;
      s.worst_seed = r.run_seed;
      s.worst_object = r.object;
    }
    s.force_limit_n = std::fmax(s.force_limit_n, r.force_limit_n);
    s.over_limit += r.max_force_n > r.force_limit_n ? 1 : 0;
    if (r.max_force_n > kNominalPeakN) {
      ++s.over_nominal;
      s.over_nominal_shaft += r.max_force_shaft_n >= host::kShaftLoadN ? 1 : 0;
    }
    s.not_terminated += r.terminated ? 0 : 1;
    s.tripped += r.trip != "none" ? 1 : 0;
    s.incomplete += r.complete ? 0 : 1;
    s.shaft_points += r.shaft_points;
    s.held += r.held;
    s.jumps += r.jumps;
    s.jump_runs += r.jumps > 0 ? 1 : 0;
    s.max_penetration_mm = std::fmax(s.max_penetration_mm, r.max_penetration_mm);
    s.worst_error_mm = std::fmax(s.worst_error_mm, r.worst_error_mm);
    s.robot_s += r.robot_s;
    s.largest_step_n = std::fmax(s.largest_step_n, r.largest_step_n);
    s.largest_fraction = std::fmax(s.largest_fraction, r.largest_step_fraction);
  }
  std::sort(forces.begin(), forces.end());
  s.p999 = Percentile(forces, 0.999);
  s.p99 = Percentile(forces, 0.99);
  s.p50 = Percentile(forces, 0.5);
  return s;
}

std::string FormatSummary(const Summary& s, const std::string& title) {
  char buffer[2048];
  std::snprintf(
      buffer, sizeof buffer,
      "%s: %ld runs (%.0f s robot, %.1f s wall): peak true contact force max %.2f N, p99.9 %.2f "
      "N, p99 %.2f N, median %.2f N (hard limit %.1f N, %ld above; %ld above the nominal %.1f "
      "N, %ld of them with the shaft touching at the peak); max penetration %.2f mm; %ld "
      "did not terminate, %ld tripped the supervisor, %ld incomplete, %ld shaft points recorded, "
      "%ld failed to start, %ld F/T samples held as outliers; worst surface error %.3f mm\n"
      "force reading: largest one-sample step taken %.2f N; in a follow, largest step %.2f of "
      "the jump threshold, %ld follows left on a jump in %ld runs\n",
      title.c_str(), s.runs, s.robot_s, s.wall_s, s.max_force, s.p999, s.p99, s.p50,
      s.force_limit_n, s.over_limit, s.over_nominal, kNominalPeakN, s.over_nominal_shaft,
      s.max_penetration_mm, s.not_terminated, s.tripped, s.incomplete, s.shaft_points,
      s.not_started, s.held, s.worst_error_mm, s.largest_step_n, s.largest_fraction, s.jumps,
      s.jump_runs);
  std::string out = buffer;
  if (s.runs > s.not_started) {
    std::snprintf(buffer, sizeof buffer,
                  "largest force in run seed %llu, %s (replay: --seed %llu --runs 1 --verbose)\n",
                  static_cast<unsigned long long>(s.worst_seed), s.worst_object.c_str(),
                  static_cast<unsigned long long>(s.worst_seed));
    out += buffer;
  }
  return out;
}

std::string FormatFamilyTable(const std::vector<RunRow>& rows) {
  std::map<std::string, std::vector<RunRow>> by_family;
  for (const RunRow& r : rows) by_family[r.family].push_back(r);
  std::string out =
      "| objects | runs | max force | p99.9 | p99 | above limit | not terminated | tripped | "
      "incomplete | shaft points | failed to start | robot s |\n"
      "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  auto line = [&](const std::string& name, const std::vector<RunRow>& group) {
    const Summary s = Summarize(group);
    char buffer[512];
    std::snprintf(buffer, sizeof buffer,
                  "| %s | %ld | %.2f N | %.2f N | %.2f N | %ld | %ld | %ld | %ld | %ld | %ld | "
                  "%.0f |\n",
                  name.c_str(), s.runs, s.max_force, s.p999, s.p99, s.over_limit, s.not_terminated,
                  s.tripped, s.incomplete, s.shaft_points, s.not_started, s.robot_s);
    out += buffer;
  };
  for (const auto& [family, group] : by_family) line(family, group);
  line("all", rows);
  return out;
}

}  // namespace tactus::property
