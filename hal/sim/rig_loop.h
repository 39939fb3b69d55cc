// The simulated rig and the core's Controller in lock-step, shared by every run of the
// exploration: `tactus explore` on the host, the firmware-in-the-loop image on the M7, and
// the tests. Heap-free; builds for both.
#pragma once

#include <cstdint>

#include "firmware/core/controller.h"
#include "hal/sim/rig.h"

namespace tactus::sim {

// The rig and controller configurations of the default run (docs/explore.md), seeded.
RigConfig DefaultRigConfig(std::uint64_t seed);
ControllerConfig DefaultControllerConfig(const RigConfig& rig, const Scene& scene);

// The arm's joints at the exploration's start: the tip at the explorer's safe height over
// its search circle, in the configuration nearest a fixed elbow-up seed.
Result<kinematics::JointVector> StartJoints(const Controller& controller);

// The rig's step and the controller's inputs from it: the F/T sample, the MXT cycle with
// its joint feedback, the arm's answer to the last command (`arm_status`); `start` sends
// Command::kStart. Shared by the lock-step below and the processor-in-the-loop link.
ControllerInputs StepRig(Rig& rig, bool start, Status arm_status);

// One lock-step: the rig's step, the controller's inputs from it (the F/T sample, the MXT
// cycle with its joint feedback, the arm's answer to the last command), the controller's
// step, and its command back to the arm. `start` sends Command::kStart; `arm_status`
// carries the arm's answer from one call to the next. With a `counter`, `cost` receives
// its difference across Controller::Step alone (the target's instruction counter).
ControllerOutputs StepRigAndController(Rig& rig, Controller& controller, bool start,
                                       Status& arm_status, std::uint64_t (*counter)() = nullptr,
                                       std::uint64_t* cost = nullptr);

}  // namespace tactus::sim
