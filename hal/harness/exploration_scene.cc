#include "hal/harness/exploration_scene.h"

#include "hal/harness/rig_loop.h"

namespace tactus::harness {

sim::SceneLimits ExplorationLimits(const Controller& configured, const sim::Rig& at_start) {
  sim::SceneLimits limits;
  limits.world_from_sensor = at_start.WorldFromSensor();
  limits.tool = at_start.config().tool;
  const safety::ForceGuardConfig& guard = configured.config().guard;
  limits.envelope_centre = guard.envelope_centre;
  limits.envelope_radius = guard.envelope_radius;
  limits.envelope_top = guard.envelope_top;
  return limits;
}

std::string CheckExplorationScene(const sim::RigConfig& rig, const ControllerConfig& config,
                                  const sim::Scene& scene) {
  static Controller controller;  // static: the core's state is large for a stack
  const Status configured = controller.Configure(config);
  if (configured != Status::kOk)
    return std::string("the controller configuration is invalid (") + StatusName(configured) + ")";
  const Result<kinematics::JointVector> q0 = StartJoints(controller);
  if (!q0.ok())
    return std::string("the start position is out of the arm's reach (") + StatusName(q0.status()) +
           ")";
  return sim::CheckScene(scene, ExplorationLimits(controller, sim::Rig(rig, scene, q0.value())));
}

}  // namespace tactus::harness
