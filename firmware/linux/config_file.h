// The configuration file: TOML whose keys are declared once each, with their meaning, unit
// and range. The run's parameters (parameters.h) are keys here for tactus and tactus-fw
// alike; the host adds its commands' keys (host/config.h). A file names only what it
// changes; a key not declared, a value of the wrong type or out of its range is refused with
// the file and line, and nothing of that file is applied. Linux (toml++); not in the core.
#pragma once

#include <toml++/toml.h>

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "firmware/config/parameters.h"

namespace tactus::config {

// One key: its name (section.key), a line of help with its unit and range, how to print its
// value as TOML and how to take one ("" or what is wrong with it).
struct ConfigKey {
  std::string name;
  std::string help;
  std::function<std::string()> print;
  std::function<std::string(const toml::node&)> set;
};

// Keys for a host's own values.
ConfigKey TextKey(const std::string& name, const std::string& help, std::string& value);
ConfigKey CountKey(const std::string& name, const std::string& help, std::uint64_t& value,
                   std::uint64_t lower, std::uint64_t upper);
ConfigKey RealKey(const std::string& name, const std::string& help, double& value, double lower,
                  double upper);
ConfigKey FlagKey(const std::string& name, const std::string& help, bool& value);
// A list of numbers; `size` 0 for any length from 1.
ConfigKey ListKey(const std::string& name, const std::string& help, std::vector<double>& value,
                  std::size_t size, double lower, double upper);

// The run's parameters as keys bound to `settings`, in the table's order.
std::vector<ConfigKey> SettingsKeys(Settings& settings);

// Applies TOML `text` (`name` stands for the file in messages) to `keys`, in the order of
// `keys` (so an arm's model comes before the joint limits that change it). Every key of the
// text must be one of `keys`, except those in `foreign_sections` (another program's).
// "" or "name:line: problem".
std::string ApplyConfigText(const std::string& text, const std::string& name,
                            std::vector<ConfigKey>& keys,
                            const std::vector<std::string>& foreign_sections = {});
// `assignment` is "section.key=VALUE" with VALUE in TOML syntax (a string may be bare).
std::string ApplyConfigAssignment(const std::string& assignment, std::vector<ConfigKey>& keys);
// The keys as TOML, each with its help as a comment; with `defaults` (the same keys bound
// to default values), only those whose value differs.
std::string DumpConfigKeys(const std::vector<ConfigKey>& keys,
                           const std::vector<ConfigKey>* defaults = nullptr);
// A file's text, or "cannot open" into `problem`.
bool ReadConfigFile(const std::string& path, std::string& text, std::string& problem);
// "" when `settings` make a valid robot and controller configuration, else the message.
std::string SettingsProblem(const Settings& settings);
// A TOML basic string with its escapes.
std::string QuoteToml(const std::string& text);

// The sections the host's commands own (host/config.h): tactus-fw reads the same file and
// passes over them. A host test checks that every host key is in one of them.
const std::vector<std::string>& HostSections();

// tactus-fw's three: the file over `settings` (host sections passed over), one assignment,
// and the settings as TOML. On failure `settings` is unchanged; a file or assignment whose
// result is not a valid controller configuration is refused too.
std::string LoadSettingsFile(const std::string& path, Settings& settings);
std::string SetSetting(const std::string& assignment, Settings& settings);
std::string DumpSettings(const Settings& settings);

}  // namespace tactus::config
