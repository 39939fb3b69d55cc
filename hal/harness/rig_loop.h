// The harness: the simulated rig and the core's Controller in lock-step, shared by every run
// of the exploration on the simulator: `tactus explore` on the host, the firmware-in-the-loop
// image on the M7, and the tests. It sits above both (hal/sim does not know the controller's
// configuration; tactus-fw and the processor-in-the-loop image link neither this nor the
// simulator). Heap-free; builds for both.
#pragma once

#include <cstdint>

#include "firmware/config/parameters.h"
#include "firmware/config/robot.h"
#include "firmware/core/controller.h"
#include "hal/sim/rig.h"

namespace tactus::harness {

// The rig of the default run (docs/explore.md), seeded: the default robot
// (firmware/config/robot.h) as the simulator models it.
sim::RigConfig DefaultRigConfig(std::uint64_t seed);
// The rig that simulates `robot` (a configuration's arm, tool and rates), seeded.
sim::RigConfig RigConfigFor(const config::Robot& robot, std::uint64_t seed);
// The robot the controller is told it drives, from the rig: its arm, tool, rates and the
// simulated arm's latency; the rest from `base`.
config::Robot RobotOf(const sim::RigConfig& rig, const config::Robot& base = config::Robot());
// The controller's configuration for the rig with the object where the scene places it:
// the parameters of `settings` (the defaults unless told), the robot as the rig has it.
ControllerConfig DefaultControllerConfig(const sim::RigConfig& rig, const sim::Scene& scene,
                                         const config::Settings& settings = config::Settings());

// The arm's joints at the exploration's start: the tip at the explorer's safe height over
// its search circle, in the configuration nearest a fixed elbow-up seed.
Result<kinematics::JointVector> StartJoints(const Controller& controller);

// The rig's step and the controller's inputs from it: the F/T sample, the MXT cycle with
// its joint feedback, the arm's answer to the last command (`arm_status`); `start` sends
// Command::kStart. Shared by the lock-step below and the processor-in-the-loop link.
ControllerInputs StepRig(sim::Rig& rig, bool start, Status arm_status);

// One lock-step: the rig's step, the controller's inputs from it (the F/T sample, the MXT
// cycle with its joint feedback, the arm's answer to the last command), the controller's
// step, and its command back to the arm. `start` sends Command::kStart; `arm_status`
// carries the arm's answer from one call to the next. With a `counter`, `cost` receives
// its difference across Controller::Step alone (the target's instruction counter).
ControllerOutputs StepRigAndController(sim::Rig& rig, Controller& controller, bool start,
                                       Status& arm_status, std::uint64_t (*counter)() = nullptr,
                                       std::uint64_t* cost = nullptr);

}  // namespace tactus::harness
