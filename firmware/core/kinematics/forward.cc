#include "firmware/core/kinematics/forward.h"

namespace tactus::kinematics {

JointFrames Frames(const ArmModel& arm, const JointVector& q) {
  JointFrames out;
  Iso3 t = Iso3::Identity();
  for (int i = 0; i < kJoints; ++i) {
    const Joint& j = arm.joints[static_cast<std::size_t>(i)];
    t.translate(j.origin);
    t.rotate(Eigen::AngleAxisd(q(i), j.axis));
    out.frames[static_cast<std::size_t>(i)] = t;
  }
  return out;
}

Iso3 Flange(const ArmModel& arm, const JointVector& q) { return Frames(arm, q).frames[5]; }

Eigen::Matrix<double, 6, kJoints> Jacobian(const ArmModel& arm, const JointVector& q,
                                           const Vec3& point_in_flange) {
  const JointFrames f = Frames(arm, q);
  const Vec3 point = f.frames[5] * point_in_flange;
  Eigen::Matrix<double, 6, kJoints> jacobian;
  for (int i = 0; i < kJoints; ++i) {
    const Iso3& frame = f.frames[static_cast<std::size_t>(i)];
    const Vec3 axis = frame.linear() * arm.joints[static_cast<std::size_t>(i)].axis;
    jacobian.block<3, 1>(0, i) = axis.cross(point - frame.translation());
    jacobian.block<3, 1>(3, i) = axis;
  }
  return jacobian;
}

}  // namespace tactus::kinematics
