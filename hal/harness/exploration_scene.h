// Whether an exploration can start a scene on the simulated rig: the scene check
// (hal/sim/scene_check.h) with the limits the configured controller keeps (its envelope) and
// the tool where the run starts it.
#pragma once

#include <string>

#include "firmware/core/controller.h"
#include "hal/sim/objects.h"
#include "hal/sim/rig.h"
#include "hal/sim/scene_check.h"

namespace tactus::harness {

// The limits of an exploration: the configured controller's envelope, and the tool as the
// rig holds it at the start.
sim::SceneLimits ExplorationLimits(const Controller& configured, const sim::Rig& at_start);

// CheckScene for an exploration with this configuration: configures a controller and puts
// the rig at its start (hal/harness/rig_loop.h StartJoints) to find the limits. "" or the line.
std::string CheckExplorationScene(const sim::RigConfig& rig, const ControllerConfig& config,
                                  const sim::Scene& scene);

}  // namespace tactus::harness
