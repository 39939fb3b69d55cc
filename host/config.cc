#include "host/config.h"

#include <limits>

#include "firmware/linux/config_file.h"

namespace tactus::host {
namespace {

using config::ConfigKey;
using Key = config::ConfigKey;

// The host's keys, in the names their list below reads best with.
constexpr auto Str = &config::TextKey;
constexpr auto UInt = &config::CountKey;
constexpr auto Num = &config::RealKey;
constexpr auto Bool = &config::FlagKey;
constexpr auto List = &config::ListKey;

std::vector<Key> Keys(HostConfig& c) {
  std::vector<Key> keys = {
      Str("explore.object", "bottle, sphere, cylinder, rounded_box, cone, a profile CSV or an STL",
          c.explore.object),
      UInt("explore.seed", "seeds every noise source of the simulated rig", c.explore.seed, 0,
           std::numeric_limits<std::int64_t>::max()),
      List("explore.at_mm", "where the object stands on the table, [x, y] mm, robot base frame",
           c.explore.at_mm, 2, -2000.0, 2000.0),
      Num("explore.yaw_deg", "the object's turn about the vertical, degrees", c.explore.yaw_deg,
          -360.0, 360.0),
      Num("explore.max_time_s", "robot seconds before giving up", c.explore.max_time_s, 1.0,
          86400.0),
      UInt("explore.planes", "stop once this many planes have closed (0: all)", c.explore.planes, 0,
           96),
      Str("explore.out", "the run folder", c.explore.out),
      Str("explore.rig", "sim (the core in this process) or qemu (on the M7 in QEMU)",
          c.explore.rig),
      Str("explore.image", "the processor-in-the-loop image for rig = qemu", c.explore.image),
      Num("rig.kinetic_friction", "friction of fingertip on object while sliding",
          c.rig.kinetic_friction, 0.0, 2.0),
      Num("rig.static_friction", "friction before sliding (at least the kinetic)",
          c.rig.static_friction, 0.0, 2.0),
      Num("rig.stiffness_n_per_m", "the object's contact stiffness", c.rig.stiffness_n_per_m, 100.0,
          1e6),
      UInt("model.segments", "points per contour", c.model.segments, 3, 4096),
      UInt("model.subdivisions", "rings per gap between contours", c.model.subdivisions, 1, 64),
      Num("model.base_chamfer_mm", "the 45-degree chamfer closing the base (0: sharp)",
          c.model.base_chamfer_mm, 0.0, 50.0),
      UInt("model.samples", "surface samples each way for the metrics", c.model.samples, 100,
           10000000),
      List("verify.frictions", "friction ratios to verify at", c.verify.frictions, 0, 0.0, 1.0),
      UInt("verify.arc_touches", "touches on the paper's arc", c.verify.arc_touches, 3, 200),
      UInt("verify.hemisphere_arcs", "arcs over the apex (17 touches each; 0: none)",
           c.verify.hemisphere_arcs, 0, 24),
      Num("verify.slide_deg_per_s", "how fast the probe rolls on while it dwells (friction acts)",
          c.verify.slide_deg_per_s, -90.0, 90.0),
      Num("verify.window_s", "the wrench is averaged over this long for each point",
          c.verify.window_s, 0.01, 2.5),
      Bool("verify.drift", "the simulated sensor drifts", c.verify.drift),
      Str("verify.out", "the verification's folder", c.verify.out),
      Num("teleop.scale", "tip metres per stylus metre", c.teleop.scale, 1e-3, 100.0),
      Num("teleop.force_scale", "stylus newtons per contact newton", c.teleop.force_scale, 0.0,
          100.0),
      Num("teleop.max_feedback_n", "feedback clipped here (the Omni's peak is 3.3 N)",
          c.teleop.max_feedback_n, 0.0, 3.3),
      Num("teleop.max_contact_force_n",
          "the core's force guard: the tip slowed to stop below this on whatever it meets",
          c.teleop.max_contact_force_n, 0.1, 10.0),
      Str("teleop.out", "the teleoperation's folder", c.teleop.out),
      UInt("calibrate.poses", "orientations the calibration visits", c.calibrate.poses, 4, 200),
      Str("calibrate.save", "the configuration file it writes", c.calibrate.save),
  };
  std::vector<Key> run = config::SettingsKeys(c.settings);
  keys.insert(keys.end(), run.begin(), run.end());
  return keys;
}

std::string CheckConsistency(const HostConfig& c) {
  std::string run = config::SettingsProblem(c.settings);
  if (!run.empty()) return run;
  if (c.rig.static_friction < c.rig.kinetic_friction)
    return "rig.static_friction must be at least rig.kinetic_friction";
  if (c.explore.rig != "sim" && c.explore.rig != "qemu") return "explore.rig must be sim or qemu";
  return "";
}

}  // namespace

std::string LoadConfigFile(const std::string& path, HostConfig& config) {
  std::string text, problem;
  if (!config::ReadConfigFile(path, text, problem)) return problem;
  return ParseConfigText(text, path, config);
}

std::string ParseConfigText(const std::string& text, const std::string& name, HostConfig& config) {
  HostConfig next = config;
  std::vector<Key> keys = Keys(next);
  std::string problem = config::ApplyConfigText(text, name, keys);
  if (!problem.empty()) return problem;
  const std::string inconsistent = CheckConsistency(next);
  if (!inconsistent.empty()) return name + ": " + inconsistent;
  config = next;
  return "";
}

std::string SetConfigKey(const std::string& assignment, HostConfig& config) {
  HostConfig next = config;
  std::vector<Key> keys = Keys(next);
  std::string problem = config::ApplyConfigAssignment(assignment, keys);
  if (!problem.empty()) return problem;
  const std::string inconsistent = CheckConsistency(next);
  if (!inconsistent.empty()) return "--set: " + inconsistent;
  config = next;
  return "";
}

std::string DumpConfig(const HostConfig& config, bool changed_only) {
  HostConfig copy = config, defaults;
  const std::vector<Key> keys = Keys(copy);
  const std::vector<Key> default_keys = Keys(defaults);
  std::string out =
      "# tactus configuration (tactus config --dump). Every key is optional: a file names\n"
      "# only what it changes. Read with --config FILE; --set section.key=VALUE after it.\n"
      "# tactus-fw reads the same file (its keys: arm to devices; it passes over the host's).\n";
  return out + config::DumpConfigKeys(keys, changed_only ? &default_keys : nullptr);
}

std::vector<std::string> ConfigKeyNames() {
  HostConfig c;
  std::vector<std::string> names;
  for (const Key& k : Keys(c)) names.push_back(k.name);
  return names;
}

std::string ApplyGlobalOptions(int& argc, char** argv, HostConfig& config) {
  int out = 1;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--config" || a == "--set") {
      if (i + 1 >= argc) return a + " needs a value";
      const std::string v = argv[++i];
      std::string problem = a == "--config" ? LoadConfigFile(v, config) : SetConfigKey(v, config);
      if (!problem.empty()) return problem;
      continue;
    }
    argv[out++] = argv[i];
  }
  argc = out;
  return "";
}

}  // namespace tactus::host
