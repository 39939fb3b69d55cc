// Forward kinematics and the geometric Jacobian of an ArmModel. The paper's eq. 3:
// P_G = T_GH(q) * T_H1 * P, with T_GH = Flange(q) here and T_H1 from the tool geometry.
#pragma once

#include "firmware/core/kinematics/arm_model.h"

namespace tactus::kinematics {

// Every joint's frame in the base frame; frames[5] is the flange.
struct JointFrames {
  std::array<Iso3, kJoints> frames;
};

JointFrames Frames(const ArmModel& arm, const JointVector& q);
Iso3 Flange(const ArmModel& arm, const JointVector& q);

// 6x6 geometric Jacobian of a point fixed to the flange (given in the flange frame):
// rows 0-2 its linear velocity, rows 3-5 the flange's angular velocity, both in the base
// frame, per unit joint rate.
Eigen::Matrix<double, 6, kJoints> Jacobian(const ArmModel& arm, const JointVector& q,
                                           const Vec3& point_in_flange = Vec3::Zero());

}  // namespace tactus::kinematics
