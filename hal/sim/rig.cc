#include "hal/sim/rig.h"

#include <cmath>

#include "firmware/core/kinematics/forward.h"

namespace tactus::sim {

Status RigConfig::Validate() const {
  for (Status s : {arm.Validate(), sensor.Validate(), material.Validate(), tool.Validate()}) {
    if (s != Status::kOk) return s;
  }
  if (!std::isfinite(tool_mass_kg) || !tool_centre_of_mass.allFinite() ||
      !gravity_world.allFinite()) {
    return Status::kNotFinite;
  }
  if (tool_mass_kg < 0.0) return Status::kInvalidArgument;
  return Status::kOk;
}

Rig::Rig(const RigConfig& config, const Scene& scene, const JointVector& initial)
    : config_(config),
      scene_(scene),
      arm_(config.arm, initial),
      physics_(config.tool, config.material),
      sensor_(config.sensor),
      period_ns_(static_cast<std::uint64_t>(std::llround(1e9 / config.sensor.rate_hz))),
      cycle_ns_(static_cast<std::uint64_t>(std::llround(config.arm.cycle_s * 1e9))),
      period_s_(static_cast<double>(period_ns_) * 1e-9) {}

Iso3 Rig::WorldFromSensor() const {
  return kinematics::Flange(config_.arm.model, arm_.position()) * config_.tool.flange_from_sensor;
}

Vec3 Rig::GravityInSensor() const {
  return WorldFromSensor().linear().transpose() * config_.gravity_world;
}

Status Rig::Step() {
  const std::uint64_t before = now_ns_;
  now_ns_ += period_ns_;
  arm_cycle_due_ = before / cycle_ns_ != now_ns_ / cycle_ns_;
  arm_.Step(period_s_);
  const Iso3 pose = WorldFromSensor();
  const ContactState& contact = physics_.Step(scene_, pose, period_s_);
  const Vec3 g = pose.linear().transpose() * config_.gravity_world;
  const Wrench weight{config_.tool_mass_kg * g,
                      (config_.tool_mass_kg * config_.tool_centre_of_mass).cross(g)};
  sensor_.SetTrueWrench(contact.at_sensor + weight);
  return sensor_.Read(now_ns_, sample_);
}

}  // namespace tactus::sim
