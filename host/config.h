// The host's configuration: every parameter of the commands in one TOML file, with the
// run's parameters (the robot, the core's tuning, the calibration, the devices:
// firmware/config/parameters.h) that tactus-fw reads from the same file. The host's
// defaults here; `--config FILE` reads a file over them, `--set section.key=VALUE` sets one key
// after that, and a command's own options come last. `tactus config --dump` prints every
// key with its default and meaning (docs/host.md lists them too).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "firmware/config/parameters.h"

namespace tactus::host {

struct HostConfig {
  struct Explore {
    std::string object = "bottle";
    std::uint64_t seed = 1;
    std::vector<double> at_mm = {450.0, 0.0};
    double yaw_deg = 0.0;
    double max_time_s = 900.0;
    std::uint64_t planes = 0;
    std::string out = "tactus-run";
    std::string rig = "sim";
    std::string image = "build/m7/firmware/pil_explore_m7.elf";
  } explore;
  struct Rig {
    double kinetic_friction = 0.30;
    double static_friction = 0.35;
    double stiffness_n_per_m = 2000.0;
  } rig;
  struct Model {
    std::uint64_t segments = 128;
    std::uint64_t subdivisions = 4;
    double base_chamfer_mm = 2.0;
    std::uint64_t samples = 20000;
  } model;
  struct Verify {
    std::vector<double> frictions = {0.0, 0.3};
    std::uint64_t arc_touches = 9;
    std::uint64_t hemisphere_arcs = 3;
    double slide_deg_per_s = 2.0;
    double window_s = 0.25;
    bool drift = true;
    std::string out = "tactus-verify";
  } verify;
  struct Teleop {
    double scale = 1.0;
    double force_scale = 1.0;
    double max_feedback_n = 3.3;
    double max_contact_force_n = 3.5;
    std::string out = "tactus-teleop";
  } teleop;
  struct Calibrate {
    std::uint64_t poses = 12;
    std::string save = "tactus.toml";
  } calibrate;
  // The run's parameters, tactus-fw's too: the robot, the workspace, the core's tuning,
  // the calibration `tactus calibrate` writes, the devices.
  config::Settings settings;
};

// Reads `path` over `config` (only the keys it names change). "" or one message
// "path:line: problem" (an unknown key, a wrong type, a value out of range, bad TOML);
// `config` is unchanged on failure.
std::string LoadConfigFile(const std::string& path, HostConfig& config);
// The same for TOML text already read; `name` stands for the file in messages.
std::string ParseConfigText(const std::string& text, const std::string& name, HostConfig& config);
// `assignment` is "section.key=VALUE" with VALUE in TOML syntax (a string may be bare).
std::string SetConfigKey(const std::string& assignment, HostConfig& config);
// The whole configuration as TOML, each key with its meaning as a comment; with
// `changed_only`, only the keys whose value is not the default (a file for another program
// to read the same configuration from).
std::string DumpConfig(const HostConfig& config, bool changed_only = false);
// Every key's name, in the dump's order.
std::vector<std::string> ConfigKeyNames();

// Takes --config FILE and --set K=V out of argv (wherever they are) and applies them to
// `config` in order. "" or the problem.
std::string ApplyGlobalOptions(int& argc, char** argv, HostConfig& config);

}  // namespace tactus::host
