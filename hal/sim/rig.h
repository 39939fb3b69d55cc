// The simulated rig: the arm, the probe's contact with the scene, and the wrist F/T
// sensor, advanced in lock-step at the sensor's rate, faster than real time.
//
// One Step() is one sensor period: the arm's servo moves, the contact is resolved at the
// new pose, the sensor's true wrench (contact plus the tool's weight at the current
// orientation) is set and a sample taken. The arm accepts one joint target per MXT cycle:
// ArmCycleDue() says whether the step just taken began a cycle.
#pragma once

#include <cstdint>

#include "firmware/config/robot.h"
#include "firmware/core/contact/tool_geometry.h"
#include "hal/sim/arm_sim.h"
#include "hal/sim/contact_physics.h"
#include "hal/sim/ft_sensor_sim.h"
#include "hal/sim/objects.h"

namespace tactus::sim {

struct RigConfig {
  ArmSimConfig arm;
  FtSensorSimConfig sensor;
  ContactMaterial material;
  // The default robot's (firmware/config/robot.h): the tool, the probe's mass and its centre
  // of mass in the sensor frame, gravity.
  contact::ToolGeometry tool = config::Robot().tool;
  double tool_mass_kg = config::Robot().tool_mass_kg;
  Vec3 tool_centre_of_mass = config::Robot().tool_centre_of_mass;  // m, sensor frame
  Vec3 gravity_world = config::Robot().gravity_world;

  Status Validate() const;
};

class Rig {
 public:
  Rig(const RigConfig& config, const Scene& scene, const JointVector& initial);

  // One sensor period. Returns the sample's status (kOk unless the sensor is saturated or
  // produced nothing).
  Status Step();

  std::uint64_t now_ns() const { return now_ns_; }
  double period_s() const { return period_s_; }
  bool ArmCycleDue() const { return arm_cycle_due_; }
  Status CommandJoints(const JointVector& target) { return arm_.Command(target); }
  // Moves the object (the verification probe's sphere moves; the table does not).
  void SetObjectPose(const Iso3& world_from_object) {
    scene_.SetObject(scene_.object(), world_from_object);
    physics_.SceneMoved();
  }
  JointVector JointFeedback() { return arm_.Feedback(); }

  const hal::FtSample& sample() const { return sample_; }
  const ContactState& contact() const { return physics_.state(); }
  const ArmSim& arm() const { return arm_; }
  const Scene& scene() const { return scene_; }
  const RigConfig& config() const { return config_; }
  Iso3 WorldFromSensor() const;
  // The gravity vector in the sensor frame (what the tool-gravity model needs).
  Vec3 GravityInSensor() const;

 private:
  RigConfig config_;
  Scene scene_;
  ArmSim arm_;
  ContactPhysics physics_;
  FtSensorSim sensor_;
  hal::FtSample sample_;
  std::uint64_t now_ns_ = 0;
  std::uint64_t period_ns_;
  std::uint64_t cycle_ns_;
  double period_s_;
  bool arm_cycle_due_ = true;
};

}  // namespace tactus::sim
