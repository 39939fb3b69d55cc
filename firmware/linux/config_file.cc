#include "firmware/linux/config_file.h"

#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

namespace tactus::config {
namespace {

std::string Real(double v) {
  std::ostringstream o;
  o.precision(12);
  o << v;
  std::string s = o.str();
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";  // TOML floats need a point
  return s;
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

std::string Range(double lower, double upper) { return Real(lower) + " to " + Real(upper); }

// A parameter as a key: numbers (one or a list) in its unit, or its text.
ConfigKey KeyOf(const Parameter& p, Settings& s) {
  std::string help = p.help;
  const bool text = p.type == ParameterType::kText || p.type == ParameterType::kArmModel;
  const bool integral = p.type != ParameterType::kReal && !text;
  if (!text) {
    help += " (";
    if (p.unit[0] != '\0') help += std::string(p.unit) + ", ";
    help += p.type == ParameterType::kFlag ? "true or false" : Range(p.lower, p.upper);
    if (p.size > 1) help += ", " + std::to_string(p.size) + " numbers";
    help += ")";
  }
  ConfigKey k;
  k.name = p.name;
  k.help = help;
  k.print = [&p, &s, text, integral] {
    if (text) return QuoteToml(GetText(p, s));
    double v[6] = {};
    GetParameter(p, s, v);
    if (p.type == ParameterType::kFlag) return std::string(v[0] != 0.0 ? "true" : "false");
    const auto one = [integral](double x) {
      return integral ? std::to_string(static_cast<long long>(std::llround(x))) : Real(x);
    };
    if (p.size == 1) return one(v[0]);
    std::string out = "[";
    for (int i = 0; i < p.size; ++i) out += (i ? ", " : "") + one(v[i]);
    return out + "]";
  };
  k.set = [&p, &s, text, integral](const toml::node& n) -> std::string {
    if (p.type == ParameterType::kArmModel) {
      std::string want = "wants one of";
      for (std::size_t a = 0; a < ArmModelCount(); ++a) want += std::string(" ") + ArmModelKey(a);
      if (!n.is_string() || SetText(p, n.as_string()->get().c_str(), s) != Status::kOk) return want;
      return "";
    }
    if (text) {
      if (!n.is_string() || SetText(p, n.as_string()->get().c_str(), s) != Status::kOk)
        return "wants a string of at most " + std::to_string(kAddressChars - 1) + " characters";
      return "";
    }
    if (p.type == ParameterType::kFlag) {
      if (!n.is_boolean()) return "wants true or false";
      const double v = n.as_boolean()->get() ? 1.0 : 0.0;
      SetParameter(p, &v, 1, s);
      return "";
    }
    std::string want =
        p.size > 1 ? "wants " + std::to_string(p.size) + (integral ? " integers" : " numbers")
                   : std::string(integral ? "wants an integer" : "wants a number");
    want += " from " + Range(p.lower, p.upper) + (p.size > 1 ? " in [ ]" : "");
    if (p.unit[0] != '\0') want += std::string(" (") + p.unit + ")";
    double v[6] = {};
    if (p.size == 1) {
      if (!AsReal(n, v[0]) || (integral && !n.is_integer())) return want;
    } else {
      if (!n.is_array() || n.as_array()->size() != p.size) return want;
      int i = 0;
      for (const toml::node& e : *n.as_array()) {
        if (!AsReal(e, v[i]) || (integral && !e.is_integer())) return want;
        ++i;
      }
    }
    if (SetParameter(p, v, p.size, s) != Status::kOk) return want;
    return "";
  };
  return k;
}

// Every leaf of `table` under `prefix`: its name and node.
void Leaves(const toml::table& table, const std::string& prefix,
            std::vector<std::pair<std::string, const toml::node*>>& out) {
  for (const auto& [k, node] : table) {
    const std::string name =
        prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
    if (node.is_table()) {
      Leaves(*node.as_table(), name, out);
    } else {
      out.emplace_back(name, &node);
    }
  }
}

bool Foreign(const std::string& name, const std::vector<std::string>& sections) {
  for (const std::string& s : sections) {
    if (name.size() > s.size() && name.compare(0, s.size(), s) == 0 && name[s.size()] == '.')
      return true;
  }
  return false;
}

}  // namespace

std::string SettingsProblem(const Settings& s) {
  const char* part = "";
  switch (InvalidPart(s)) {
    case SettingsPart::kNone:
      return "";
    case SettingsPart::kArm:
      part = "the arm (arm.*: inverted joint limits?)";
      break;
    case SettingsPart::kTool:
      part = "the tool (tool.*: a shaft as thick as its tip, a tip inside the sensor?)";
      break;
    case SettingsPart::kRobot:
      part = "the robot (arm.*, tool.*, sensor.*)";
      break;
    case SettingsPart::kWorkspace:
      part = "the workspace (workspace.height_mm must be above workspace.lowest_mm)";
      break;
    case SettingsPart::kDetector:
      part = "the contact detector (contact.off_threshold_n must be below contact.on_threshold_n)";
      break;
    case SettingsPart::kFriction:
      part = "the friction learner (friction.memory must be at least friction.min_samples)";
      break;
    case SettingsPart::kSolver:
      part = "the contact solver (contact.*, sensor.*)";
      break;
    case SettingsPart::kConditioner:
      part = "the wrench filter (filter.*)";
      break;
    case SettingsPart::kExplorer:
      part = "the explorer (explorer.*, planes.*)";
      break;
    case SettingsPart::kLimits:
      part = "the supervisor's limits (limits.*)";
      break;
    case SettingsPart::kGuard:
      part = "the force guard (guard.*)";
      break;
    case SettingsPart::kController:
      part = "limits the controller refuses together (motion.*, limits.*, arm.*)";
      break;
  }
  return std::string("the run's parameters do not make a valid configuration: ") + part;
}

std::string QuoteToml(const std::string& s) {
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

ConfigKey TextKey(const std::string& name, const std::string& help, std::string& v) {
  return {name, help, [&v] { return QuoteToml(v); },
          [&v](const toml::node& n) -> std::string {
            if (!n.is_string() || n.as_string()->get().empty()) return "wants a non-empty string";
            v = n.as_string()->get();
            return "";
          }};
}

ConfigKey CountKey(const std::string& name, const std::string& help, std::uint64_t& v,
                   std::uint64_t lo, std::uint64_t hi) {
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

ConfigKey RealKey(const std::string& name, const std::string& help, double& v, double lo,
                  double hi) {
  return {name, help, [&v] { return Real(v); },
          [&v, lo, hi](const toml::node& n) -> std::string {
            double d = 0.0;
            if (!AsReal(n, d) || d < lo || d > hi) return "wants a number from " + Range(lo, hi);
            v = d;
            return "";
          }};
}

ConfigKey FlagKey(const std::string& name, const std::string& help, bool& v) {
  return {name, help, [&v] { return std::string(v ? "true" : "false"); },
          [&v](const toml::node& n) -> std::string {
            if (!n.is_boolean()) return "wants true or false";
            v = n.as_boolean()->get();
            return "";
          }};
}

ConfigKey ListKey(const std::string& name, const std::string& help, std::vector<double>& v,
                  std::size_t size, double lo, double hi) {
  return {name, help,
          [&v] {
            std::string s = "[";
            for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + Real(v[i]);
            return s + "]";
          },
          [&v, size, lo, hi](const toml::node& n) -> std::string {
            std::string want =
                size ? "wants " + std::to_string(size) + " numbers" : "wants numbers";
            want += " from " + Range(lo, hi) + " in [ ]";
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

std::vector<ConfigKey> SettingsKeys(Settings& settings) {
  std::vector<ConfigKey> keys;
  keys.reserve(ParameterCount());
  for (std::size_t i = 0; i < ParameterCount(); ++i)
    keys.push_back(KeyOf(ParameterAt(i), settings));
  return keys;
}

std::string ApplyConfigText(const std::string& text, const std::string& name,
                            std::vector<ConfigKey>& keys,
                            const std::vector<std::string>& foreign_sections) {
  toml::table table;
  try {
    table = toml::parse(text, name);
  } catch (const toml::parse_error& e) {
    return name + ":" + std::to_string(e.source().begin.line) + ": " + std::string(e.description());
  }
  std::vector<std::pair<std::string, const toml::node*>> leaves;
  Leaves(table, "", leaves);
  std::map<std::string, const toml::node*> given;
  for (const auto& [key_name, node] : leaves) {
    if (Foreign(key_name, foreign_sections)) continue;
    bool known = false;
    for (const ConfigKey& k : keys) known = known || k.name == key_name;
    if (!known) {
      std::string message = name + ":" + std::to_string(node->source().begin.line);
      message += ": unknown key '";
      message += key_name;
      message += "' (tactus config --dump lists them)";
      return message;
    }
    given[key_name] = node;
  }
  for (ConfigKey& k : keys) {
    const auto it = given.find(k.name);
    if (it == given.end()) continue;
    const std::string problem = k.set(*it->second);
    if (!problem.empty()) {
      std::string message = name + ":" + std::to_string(it->second->source().begin.line);
      message += ": '";
      message += k.name;
      message += "' ";
      message += problem;
      return message;
    }
  }
  return "";
}

std::string ApplyConfigAssignment(const std::string& assignment, std::vector<ConfigKey>& keys) {
  const std::size_t eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    return "--set wants section.key=VALUE, not '" + assignment + "'";
  const std::string name = assignment.substr(0, eq);
  const std::string value = assignment.substr(eq + 1);
  ConfigKey* key = nullptr;
  for (ConfigKey& candidate : keys) {
    if (candidate.name == name) key = &candidate;
  }
  if (key == nullptr) return "--set: unknown key '" + name + "' (tactus config --dump lists them)";
  toml::table table;
  try {
    table = toml::parse("v = " + value);
  } catch (const toml::parse_error&) {
    try {  // a bare word is a string
      table = toml::parse("v = " + QuoteToml(value));
    } catch (const toml::parse_error& e) {
      return "--set " + name + ": " + std::string(e.description());
    }
  }
  const toml::node* node = table.get("v");
  const std::string problem = key->set(*node);
  if (!problem.empty()) return "--set: '" + name + "' " + problem;
  return "";
}

std::string DumpConfigKeys(const std::vector<ConfigKey>& keys,
                           const std::vector<ConfigKey>* defaults) {
  std::ostringstream o;
  std::string section;
  for (std::size_t i = 0; i < keys.size(); ++i) {
    const ConfigKey& k = keys[i];
    const std::string value = k.print();
    if (defaults != nullptr && i < defaults->size() && (*defaults)[i].print() == value) continue;
    const std::string s = k.name.substr(0, k.name.find('.'));
    if (s != section) {
      o << "\n[" << s << "]\n";
      section = s;
    }
    o << "# " << k.help << "\n" << k.name.substr(k.name.find('.') + 1) << " = " << value << "\n";
  }
  return o.str();
}

bool ReadConfigFile(const std::string& path, std::string& text, std::string& problem) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    problem = "cannot open '" + path + "'";
    return false;
  }
  std::ostringstream o;
  o << in.rdbuf();
  text = o.str();
  return true;
}

const std::vector<std::string>& HostSections() {
  static const std::vector<std::string> kSections = {"explore", "rig",    "model",
                                                     "verify",  "teleop", "calibrate"};
  return kSections;
}

std::string LoadSettingsFile(const std::string& path, Settings& settings) {
  std::string text, problem;
  if (!ReadConfigFile(path, text, problem)) return problem;
  Settings next = settings;
  std::vector<ConfigKey> keys = SettingsKeys(next);
  problem = ApplyConfigText(text, path, keys, HostSections());
  if (!problem.empty()) return problem;
  problem = SettingsProblem(next);
  if (!problem.empty()) return path + ": " + problem;
  settings = next;
  return "";
}

std::string SetSetting(const std::string& assignment, Settings& settings) {
  Settings next = settings;
  std::vector<ConfigKey> keys = SettingsKeys(next);
  std::string problem = ApplyConfigAssignment(assignment, keys);
  if (!problem.empty()) return problem;
  problem = SettingsProblem(next);
  if (!problem.empty()) return "--set " + assignment + ": " + problem;
  settings = next;
  return "";
}

std::string DumpSettings(const Settings& settings) {
  Settings copy = settings;
  const std::vector<ConfigKey> keys = SettingsKeys(copy);
  return DumpConfigKeys(keys);
}

}  // namespace tactus::config
