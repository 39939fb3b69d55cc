// The run's parameters, each declared once: its key (section.name), unit, range and a line
// of help (PX4's parameter metadata is the model). One table for everything a run is
// configured with: the robot (arm model and joint limits, tool, sensor, timing), the
// workspace around the object, the supervisor's limits, the force guard, the motion limits,
// the explorer and its planes, the tool's calibration and the devices' addresses. tactus and
// tactus-fw read them from one TOML file (firmware/linux/config_file.h, docs/host.md);
// `tactus config --dump` and `tactus-fw --dump-config` print them.
//
// Heap-free and without an OS: the table is constant data and the values live in Settings.
#pragma once

#include <cstddef>
#include <cstdint>

#include "common/math.h"
#include "common/status.h"
#include "firmware/config/robot.h"
#include "firmware/core/controller_config.h"

namespace tactus::config {

// The tool's weight and the sensor's offsets as `tactus calibrate` measured them; used only
// when `valid` (otherwise the tool's nominal mass, and the bias re-zeroed before each plane).
struct Calibration {
  bool valid = false;
  double tool_mass_kg = Robot().tool_mass_kg;
  Vec3 tool_centre_of_mass = Robot().tool_centre_of_mass;  // m, sensor frame
  Vec3 force_offset = Vec3::Zero();                        // N
  Vec3 torque_offset = Vec3::Zero();                       // N*m
  std::uint32_t poses = 0;
};

// The box the tip centre stays in, around the object's place on the table.
struct Workspace {
  double half_width_m = 0.25;  // each way in x and y from the object's place
  double height_m = 0.60;      // above the table
  double lowest_m = 0.008;     // the tip centre's lowest, above the table
};

// Where tactus-fw finds its devices (its command-line options override these).
inline constexpr std::size_t kAddressChars = 64;
struct Devices {
  char mxt[kAddressChars] = "192.168.0.20:10000";  // the MELFA controller's MXT HOST:PORT
  char can[kAddressChars] = "";                    // the F/T board's SocketCAN interface
  char can_udp[kAddressChars] = "";                // or its CAN frames in UDP at HOST:PORT
  char bind[kAddressChars] = "127.0.0.1";          // the device ports' local address
  // The CAN bus's bit rate tactus-fw runs at: 1 Mbit/s, the board set to it once with `tactus
  // ati --set-bitrate 1000000` (as it ships it runs 250 kbit/s, where one poll takes longer
  // than the 1 kHz loop's period). A SocketCAN interface at another rate is refused (0: not
  // checked).
  std::uint32_t can_bitrate = 1000000;
  std::uint32_t ati_base = 0x20;      // the board's base ID: (base << 4) | opcode
  std::uint32_t ati_calibration = 0;  // its active calibration, 0..15
  std::uint32_t rt_priority = 80;     // SCHED_FIFO priority of the 1 kHz loop
};

struct Settings {
  Robot robot;
  Workspace workspace;
  Calibration calibration;
  Devices devices;
  // The core's tuning: the fields the keys name (ControllerConfigFor sets the robot's and
  // the object's place over it).
  ControllerConfig controller;
  Status Validate() const;
};

// The part of a configuration that fails, first in this order (kNone: it is valid).
enum class SettingsPart : std::uint8_t {
  kNone,
  kArm,          // arm.*
  kTool,         // tool.*
  kRobot,        // the rest of the robot: arm.*, tool.*, sensor.*
  kWorkspace,    // workspace.*
  kDetector,     // contact.on_threshold_n, off_threshold_n, debounce_*
  kFriction,     // friction.*
  kSolver,       // contact.*, sensor.*
  kConditioner,  // filter.*
  kExplorer,     // explorer.*, planes.*
  kLimits,       // limits.*
  kGuard,        // guard.*
  kController,   // the parts together (motion.*, limits.*, arm.*)
};
SettingsPart InvalidPart(const Settings& settings);

enum class ParameterType : std::uint8_t {
  kReal,      // double
  kInt,       // int
  kCount,     // std::uint32_t
  kCount16,   // std::uint16_t
  kDuration,  // std::uint64_t nanoseconds
  kFlag,      // bool
  kText,      // char[kAddressChars]
  kArmModel,  // the built-in arm: setting it replaces the arm's links and joint limits
};

struct Parameter {
  const char* name;  // section.key
  const char* unit;  // of the value in the file ("" for none)
  const char* help;
  ParameterType type;
  std::uint8_t size;  // numbers in the value: 1, 3 or 6
  double scale;       // the stored value is the file's times this (mm to m: 0.001)
  double lower;       // the range in the file's unit
  double upper;
  void* (*field)(Settings& settings, int element);
};

// The table, in the order a file's keys are applied and the dump lists them.
std::size_t ParameterCount();
const Parameter& ParameterAt(std::size_t index);
// nullptr when no key has that name.
const Parameter* FindParameter(const char* name);

// Sets a numeric key from `count` values in its unit: kInvalidArgument for the wrong number
// of values, a value out of range or not finite, a fraction for an integer key, a flag not
// 0 or 1; `settings` is unchanged then.
Status SetParameter(const Parameter& p, const double* values, int count, Settings& settings);
// The key's values in its unit (size of them); for kArmModel the built-in's index.
void GetParameter(const Parameter& p, const Settings& settings, double* values);
// kText and kArmModel keys. A text longer than kAddressChars - 1, an arm not built in:
// kInvalidArgument.
Status SetText(const Parameter& p, const char* text, Settings& settings);
const char* GetText(const Parameter& p, const Settings& settings);

// The built-in arms' key values (rv2fr, rv4fr, rv7fl) and the one `arm` is, or nullptr.
std::size_t ArmModelCount();
const char* ArmModelKey(std::size_t index);
const char* ArmModelKeyOf(const kinematics::ArmModel& arm);

// The controller's configuration for `settings` with the object expected at `object_at`
// (world): the tuning, the robot, the workspace around the object and, when valid, the
// calibration.
ControllerConfig ControllerConfigFor(const Settings& settings, const Vec3& object_at);
// The calibration's tool weight and offsets into `config`'s gravity compensation.
void ApplyCalibration(const Calibration& calibration, ControllerConfig& config);

}  // namespace tactus::config
