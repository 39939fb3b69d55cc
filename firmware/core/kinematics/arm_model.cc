#include "firmware/core/kinematics/arm_model.h"

namespace tactus::kinematics {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

ArmModel Melfa(const char* name, double shoulder, double upper_arm, double elbow_offset,
               double forearm, double flange, const double (&limits_deg)[kJoints][2]) {
  ArmModel m;
  m.name = name;
  const Vec3 origins[kJoints] = {Vec3::Zero(),          Vec3(0, 0, shoulder),
                                 Vec3(0, 0, upper_arm), Vec3(elbow_offset, 0, 0),
                                 Vec3(0, 0, forearm),   Vec3(0, 0, flange)};
  const Vec3 axes[kJoints] = {Vec3::UnitZ(), Vec3::UnitY(), Vec3::UnitY(),
                              Vec3::UnitZ(), Vec3::UnitY(), Vec3::UnitZ()};
  for (int i = 0; i < kJoints; ++i) {
    auto& j = m.joints[static_cast<std::size_t>(i)];
    j.origin = origins[i];
    j.axis = axes[i];
    j.lower = limits_deg[i][0] * kDeg;
    j.upper = limits_deg[i][1] * kDeg;
  }
  return m;
}

}  // namespace

ArmModel ArmModel::Builtin(ArmId id) {
  switch (id) {
    case ArmId::kRv2fr: {
      static constexpr double kLimits[kJoints][2] = {{-240, 240}, {-120, 120}, {0, 160},
                                                     {-200, 200}, {-120, 120}, {-360, 360}};
      return Melfa("RV-2FR", 0.295, 0.230, -0.050, 0.270, 0.070, kLimits);
    }
    case ArmId::kRv4fr: {
      static constexpr double kLimits[kJoints][2] = {{-240, 240}, {-120, 120}, {0, 161},
                                                     {-200, 200}, {-120, 120}, {-360, 360}};
      return Melfa("RV-4FR", 0.350, 0.235, -0.050, 0.275, 0.085, kLimits);
    }
    case ArmId::kRv7fl: {
      static constexpr double kLimits[kJoints][2] = {{-240, 240}, {-110, 130}, {0, 162},
                                                     {-200, 200}, {-120, 120}, {-360, 360}};
      return Melfa("RV-7FL", 0.400, 0.435, -0.050, 0.470, 0.085, kLimits);
    }
  }
  return {};
}

Status ArmModel::Validate() const {
  for (const Joint& j : joints) {
    if (!j.origin.allFinite() || !j.axis.allFinite() || !std::isfinite(j.lower) ||
        !std::isfinite(j.upper)) {
      return Status::kNotFinite;
    }
    if (std::abs(j.axis.norm() - 1.0) > 1e-9 || !(j.lower < j.upper)) {
      return Status::kInvalidArgument;
    }
  }
  return Status::kOk;
}

bool ArmModel::HasMelfaLayout() const {
  constexpr double kTol = 1e-12;
  const Vec3 expected_axes[kJoints] = {Vec3::UnitZ(), Vec3::UnitY(), Vec3::UnitY(),
                                       Vec3::UnitZ(), Vec3::UnitY(), Vec3::UnitZ()};
  for (int i = 0; i < kJoints; ++i) {
    if ((joints[static_cast<std::size_t>(i)].axis - expected_axes[i]).norm() > kTol) return false;
  }
  const auto& o = joints;
  auto is_zero = [](double v) { return std::abs(v) <= kTol; };
  return o[0].origin.norm() <= kTol && is_zero(o[1].origin.x()) && is_zero(o[1].origin.y()) &&
         is_zero(o[2].origin.y()) && is_zero(o[3].origin.y()) && is_zero(o[4].origin.x()) &&
         is_zero(o[4].origin.y()) && is_zero(o[5].origin.x()) && is_zero(o[5].origin.y());
}

bool ArmModel::WithinLimits(const JointVector& q, double tolerance) const {
  for (int i = 0; i < kJoints; ++i) {
    const Joint& j = joints[static_cast<std::size_t>(i)];
    if (!(q(i) >= j.lower - tolerance && q(i) <= j.upper + tolerance)) return false;
  }
  return true;
}

}  // namespace tactus::kinematics
