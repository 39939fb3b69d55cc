// The supervisor: the checks that stop the arm whatever the explorer asks for.
//
// Every sensor step it checks the contact force against a hard limit, every input for NaN
// and Inf, and the age of the last F/T sample, arm feedback and host-link message
// (watchdogs); every arm cycle it checks the commanded tip position against the workspace
// box and its speed and acceleration against their limits. The first failure latches a
// safe stop with its reason (IEC 60204-1 category 2: a controlled stop, then hold with
// power on); only Reset() clears it, and only once the cause is gone. Limits can be set
// lower than their compiled maxima, never higher.
#pragma once

#include <cstdint>

#include "common/math.h"
#include "common/status.h"

namespace tactus::safety {

enum class Trip : std::uint8_t {
  kNone,
  kForceLimit,
  kWorkspace,
  kSpeed,
  kAcceleration,
  kFtTimeout,
  kArmTimeout,
  kLinkTimeout,
  kNotFinite,
  kSensorFault,   // the F/T device's status word, or a saturated axis
  kArmRefused,    // the arm refused a command (joint limit, speed)
  kUnreachable,   // no inverse kinematics for the commanded pose, or none the arm reaches within
                  // a cycle at its joint speeds (the wrist turning over near its singularity)
  kCommanded,     // an explicit stop request
  kTrapped,       // the explorer's every escape ran into something: held, never pushing
  kNoTransition,  // the explorer met an event its transition table does not list: a defect
};

const char* TripName(Trip t);

// The compiled maxima: no configuration can raise a limit beyond these.
inline constexpr double kMaxForceLimitN = 20.0;       // libfranka's contact reflex upper bound
inline constexpr double kMaxSpeedLimit = 0.25;        // m/s at the tip
inline constexpr double kMaxAccelerationLimit = 2.0;  // m/s^2
inline constexpr std::uint64_t kMaxWatchdogNs = 100'000'000;  // 100 ms

struct SupervisorLimits {
  double force_limit_n = 10.0;
  double speed_limit = 0.15;                 // m/s
  double acceleration_limit = 1.5;           // m/s^2
  Vec3 workspace_lower{0.20, -0.30, 0.008};  // m, tip centre, world
  Vec3 workspace_upper{0.75, 0.30, 0.60};
  // m, world: the table's top. With the tool set (Supervisor::SetTool), no part of it, the tip
  // sphere or the shaft, may go below.
  double table_z = 0.0;
  std::uint64_t ft_timeout_ns = 5'000'000;    // 5 sensor periods at 1 kHz
  std::uint64_t arm_timeout_ns = 30'000'000;  // about 4 MXT cycles at 7.11 ms
  std::uint64_t link_timeout_ns = 0;          // 0: no host link watched (the sim rig)
  // kInvalidArgument for a limit above its compiled maximum, non-positive, or an empty box.
  Status Validate() const;
};

struct SupervisorInputs {
  std::uint64_t now_ns = 0;
  bool inputs_finite = true;
  double force_n = 0.0;  // |F| of the conditioned wrench
  bool sensor_fault = false;
  std::uint64_t last_ft_ns = 0;
  std::uint64_t last_arm_ns = 0;
  std::uint64_t last_link_ns = 0;
};

// The tool as the supervisor checks it: a capsule from the tip centre (with the tip sphere's
// radius) to the shaft's far end at the sensor (with the shaft's radius). The workspace box
// holds both ends (the box is convex: the segment between them stays inside too), and the
// capsule's lowest point stays over the table: a tilted tool's shaft can reach what its tip
// centre does not.
struct ToolCapsule {
  double tip_radius = 0.0;    // m
  double shaft_radius = 0.0;  // m
  Status Validate() const;
};

struct MotionCheck {
  Vec3 position = Vec3::Zero();  // the tip centre, world
  Vec3 velocity = Vec3::Zero();
  Vec3 acceleration = Vec3::Zero();
  // The shaft's far end (world, where it meets the sensor), when the tool is checked as a
  // capsule; without it, the tip centre alone.
  bool has_tool_end = false;
  Vec3 tool_end = Vec3::Zero();
};

class Supervisor {
 public:
  Status SetLimits(const SupervisorLimits& limits);
  const SupervisorLimits& limits() const { return limits_; }

  // The sensor-rate checks. Returns the latched trip (kNone while healthy).
  Trip Check(const SupervisorInputs& in);
  // The arm-cycle checks on the commanded motion.
  Trip CheckMotion(const MotionCheck& m);
  // The tool's capsule for the motion checks that give its far end (kInvalidArgument for a
  // negative or non-finite radius; the tool is unchanged then).
  Status SetTool(const ToolCapsule& tool);
  // Latches the first trip (the checks above, an arm refusal, no IK, a stop request); kNone
  // and later trips change nothing.
  void Latch(Trip t) {
    if (trip_ == Trip::kNone && t != Trip::kNone) {
      trip_ = t;
      ++trips_;
    }
  }
  // Clears the latch if the last inputs were healthy; kBusy otherwise.
  Status Reset(const SupervisorInputs& now);

  bool tripped() const { return trip_ != Trip::kNone; }
  Trip trip() const { return trip_; }
  std::uint32_t trip_count() const { return trips_; }

 private:
  ToolCapsule tool_;
  Trip Evaluate(const SupervisorInputs& in) const;
  // The tool's capsule (m's tip centre and far end) reaches below the table.
  bool BelowTable(const MotionCheck& m) const;

  SupervisorLimits limits_;
  Trip trip_ = Trip::kNone;
  std::uint32_t trips_ = 0;
};

}  // namespace tactus::safety
