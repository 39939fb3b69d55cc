// A 6R serial arm described URDF-style: each joint's origin is a translation in the
// previous joint's frame (at zero angle), followed by a rotation about the joint's axis.
// The flange frame is joint 6's frame. World (base) frame: joint 1's frame at zero.
//
// Built-in models: Mitsubishi MELFA RV-2FR, RV-4FR and RV-7FL (public URDFs; axes z, y, y,
// z, y, z; zero = arm straight up). The default is the RV-7FL: it is the one whose joint
// limits come from the same public source as its link lengths (REFERENCE.md section 4),
// and its 0.9 m reach leaves room for a bottle on a table in front of it. The RV-2FR and
// RV-4FR limits are the vendor catalogue values and should be checked on hardware.
#pragma once

#include <array>

#include "common/math.h"
#include "common/status.h"

namespace tactus::kinematics {

inline constexpr int kJoints = 6;
using JointVector = Eigen::Matrix<double, kJoints, 1>;

struct Joint {
  Vec3 origin = Vec3::Zero();              // m, in the previous joint's frame
  Vec3 axis = Vec3::UnitZ();               // unit, in this joint's frame
  double lower = -3.14159265358979323846;  // rad
  double upper = 3.14159265358979323846;   // rad
};

enum class ArmId : std::uint8_t { kRv2fr, kRv4fr, kRv7fl };

struct ArmModel {
  const char* name = "custom";
  std::array<Joint, kJoints> joints;

  static ArmModel Builtin(ArmId id);
  static ArmModel Default() { return Builtin(ArmId::kRv7fl); }

  // kInvalidArgument for a non-unit axis, inverted or non-finite limits.
  Status Validate() const;
  // True when the closed-form inverse kinematics applies: axes z, y, y, z, y, z, joint 1
  // at the origin, the shoulder on the z axis, every offset in the arm's x-z plane, and
  // joints 4-6 meeting in a spherical wrist (the MELFA layout).
  bool HasMelfaLayout() const;
  bool WithinLimits(const JointVector& q, double tolerance = 0.0) const;
};

}  // namespace tactus::kinematics
