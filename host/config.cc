#include "host/config.h"

#include <toml++/toml.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <limits>
#include <sstream>

namespace tactus::host {
namespace {

// One key: its name, meaning, how to print it and how to take a TOML value for it.
struct Key {
  std::string name;  // section.key
  std::string help;
  std::function<std::string()> print;
  std::function<std::string(const toml::node&)> set;  // "" or what is wrong with the value
};

// A TOML basic string: quote and backslash escaped, control characters as \uXXXX (a value
// read from "\r" or "\u0001" must dump to something that reads back: fuzz_config found it).
std::string Quote(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (u < 0x20 || u == 0x7F) {
      static const char kHex[] = "0123456789ABCDEF";
      out += "\\u00";
      out += kHex[u >> 4];
      out += kHex[u & 0xF];
    } else {
      out += c;
    }
  }
  return out + "\"";
}

std::string Real(double v) {
  std::ostringstream o;
  o.precision(12);
  o << v;
  std::string s = o.str();
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";  // TOML floats need a point
  return s;
}

Key Str(const std::string& name, const std::string& help, std::string& v) {
  return {name, help, [&v] { return Quote(v); },
          [&v](const toml::node& n) -> std::string {
            if (!n.is_string() || n.as_string()->get().empty()) return "wants a non-empty string";
            v = n.as_string()->get();
            return "";
          }};
}

Key UInt(const std::string& name, const std::string& help, std::uint64_t& v, std::uint64_t lo,
         std::uint64_t hi) {
  return {name, help, [&v] { return std::to_string(v); },
          [&v, lo, hi](const toml::node& n) -> std::string {
            if (!n.is_integer() || n.as_integer()->get() < 0 ||
                static_cast<std::uint64_t>(n.as_integer()->get()) < lo ||
                static_cast<std::uint64_t>(n.as_integer()->get()) > hi)
              return "wants an integer from " + std::to_string(lo) + " to " + std::to_string(hi);
            v = static_cast<std::uint64_t>(n.as_integer()->get());
            return "";
          }};
}

bool AsReal(const toml::node& n, double& out) {
  if (n.is_floating_point()) {
    out = n.as_floating_point()->get();
  } else if (n.is_integer()) {
    out = static_cast<double>(n.as_integer()->get());
  } else {
    return false;
  }
  return std::isfinite(out);
}

Key Num(const std::string& name, const std::string& help, double& v, double lo, double hi) {
  return {name, help, [&v] { return Real(v); },
          [&v, lo, hi](const toml::node& n) -> std::string {
            double d = 0.0;
            if (!AsReal(n, d) || d < lo || d > hi)
              return "wants a number from " + Real(lo) + " to " + Real(hi);
            v = d;
            return "";
          }};
}

Key Bool(const std::string& name, const std::string& help, bool& v) {
  return {name, help, [&v] { return std::string(v ? "true" : "false"); },
          [&v](const toml::node& n) -> std::string {
            if (!n.is_boolean()) return "wants true or false";
            v = n.as_boolean()->get();
            return "";
          }};
}

// A list of numbers; `size` 0 for any length from 1.
Key List(const std::string& name, const std::string& help, std::vector<double>& v, std::size_t size,
         double lo, double hi) {
  return {name, help,
          [&v] {
            std::string s = "[";
            for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + Real(v[i]);
            return s + "]";
          },
          [&v, size, lo, hi](const toml::node& n) -> std::string {
            std::string want =
                size ? "wants " + std::to_string(size) + " numbers" : "wants numbers";
            want += " from ";
            want += Real(lo);
            want += " to ";
            want += Real(hi);
            want += " in [ ]";
            if (!n.is_array()) return want;
            const toml::array& a = *n.as_array();
            if (a.empty() || (size && a.size() != size)) return want;
            std::vector<double> out;
            for (const toml::node& e : a) {
              double d = 0.0;
              if (!AsReal(e, d) || d < lo || d > hi) return want;
              out.push_back(d);
            }
            v = out;
            return "";
          }};
}

std::vector<Key> Keys(HostConfig& c) {
  constexpr double kBig = 1e6;
  return {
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
      Num("explore.lean_deg",
          "a plane out of reach upright is tried again with the shaft leaning out by this, "
          "degrees (0: never)",
          c.explore.lean_deg, 0.0, 60.0),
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
      Num("teleop.stale_ms", "no stylus sample for this long: feedback off, tip holds",
          c.teleop.stale_ms, 1.0, 10000.0),
      Num("teleop.max_tip_speed_mm_s", "the tip's speed limit", c.teleop.max_tip_speed_mm_s, 1.0,
          500.0),
      Num("teleop.max_contact_force_n",
          "the core's force guard: the tip slowed to stop below this on whatever it meets",
          c.teleop.max_contact_force_n, 0.1, 10.0),
      Str("teleop.out", "the teleoperation's folder", c.teleop.out),
      UInt("calibrate.poses", "orientations the calibration visits", c.calibrate.poses, 4, 200),
      Str("calibrate.save", "the configuration file it writes", c.calibrate.save),
      Bool("calibration.valid", "the values below come from `tactus calibrate` and are used",
           c.calibration.valid),
      Num("calibration.tool_mass_kg", "the mass below the sensor", c.calibration.tool_mass_kg, 0.0,
          50.0),
      List("calibration.tool_com_mm", "its centre of mass, sensor frame, mm",
           c.calibration.tool_com_mm, 3, -kBig, kBig),
      List("calibration.force_offset_n", "the sensor's force offsets (bias), N",
           c.calibration.force_offset_n, 3, -kBig, kBig),
      List("calibration.torque_offset_nm", "the sensor's torque offsets (bias), N*m",
           c.calibration.torque_offset_nm, 3, -kBig, kBig),
      UInt("calibration.poses", "how many poses the calibration used", c.calibration.poses, 0,
           100000),
  };
}

// Applies every leaf of `table` (under `prefix`) to `c`; "" or "line: problem".
std::string Apply(const toml::table& table, const std::string& prefix, std::vector<Key>& keys) {
  for (const auto& [k, node] : table) {
    const std::string name =
        prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
    const std::string line = std::to_string(node.source().begin.line);
    if (node.is_table()) {
      std::string problem = Apply(*node.as_table(), name, keys);
      if (!problem.empty()) return problem;
      continue;
    }
    Key* key = nullptr;
    for (Key& candidate : keys) {
      if (candidate.name == name) key = &candidate;
    }
    std::string message = line;
    if (key == nullptr) {
      message += ": unknown key '";
      message += name;
      message += "' (tactus config --dump lists them)";
      return message;
    }
    const std::string problem = key->set(node);
    if (!problem.empty()) {
      message += ": '";
      message += name;
      message += "' ";
      message += problem;
      return message;
    }
  }
  return "";
}

std::string CheckConsistency(const HostConfig& c) {
  if (c.rig.static_friction < c.rig.kinetic_friction)
    return "rig.static_friction must be at least rig.kinetic_friction";
  if (c.explore.rig != "sim" && c.explore.rig != "qemu") return "explore.rig must be sim or qemu";
  return "";
}

}  // namespace

std::string LoadConfigFile(const std::string& path, HostConfig& config) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return "cannot open '" + path + "'";
  std::ostringstream text;
  text << in.rdbuf();
  return ParseConfigText(text.str(), path, config);
}

std::string ParseConfigText(const std::string& text, const std::string& name, HostConfig& config) {
  toml::table table;
  try {
    table = toml::parse(text, name);
  } catch (const toml::parse_error& e) {
    return name + ":" + std::to_string(e.source().begin.line) + ": " + std::string(e.description());
  }
  HostConfig next = config;
  std::vector<Key> keys = Keys(next);
  const std::string problem = Apply(table, "", keys);
  if (!problem.empty()) return name + ":" + problem;
  const std::string inconsistent = CheckConsistency(next);
  if (!inconsistent.empty()) return name + ": " + inconsistent;
  config = next;
  return "";
}

std::string SetConfigKey(const std::string& assignment, HostConfig& config) {
  const std::size_t eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    return "--set wants section.key=VALUE, not '" + assignment + "'";
  const std::string name = assignment.substr(0, eq);
  std::string value = assignment.substr(eq + 1);
  HostConfig next = config;
  std::vector<Key> keys = Keys(next);
  Key* key = nullptr;
  for (Key& candidate : keys) {
    if (candidate.name == name) key = &candidate;
  }
  if (key == nullptr) return "--set: unknown key '" + name + "' (tactus config --dump lists them)";
  toml::table table;
  try {
    table = toml::parse("v = " + value);
  } catch (const toml::parse_error&) {
    try {  // a bare word is a string
      table = toml::parse("v = " + Quote(value));
    } catch (const toml::parse_error& e) {
      return "--set " + name + ": " + std::string(e.description());
    }
  }
  const toml::node* node = table.get("v");
  const std::string problem = key->set(*node);
  if (!problem.empty()) return "--set: '" + name + "' " + problem;
  const std::string inconsistent = CheckConsistency(next);
  if (!inconsistent.empty()) return "--set: " + inconsistent;
  config = next;
  return "";
}

std::string DumpConfig(const HostConfig& config) {
  HostConfig copy = config;
  std::ostringstream o;
  o << "# tactus configuration (tactus config --dump). Every key is optional: a file names\n"
    << "# only what it changes. Read with --config FILE; --set section.key=VALUE after it.\n";
  std::string section;
  for (const Key& k : Keys(copy)) {
    const std::string s = k.name.substr(0, k.name.find('.'));
    if (s != section) {
      o << "\n[" << s << "]\n";
      section = s;
    }
    o << "# " << k.help << "\n"
      << k.name.substr(k.name.find('.') + 1) << " = " << k.print() << "\n";
  }
  return o.str();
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
