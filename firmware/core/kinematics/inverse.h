// Closed-form inverse kinematics for arms with the MELFA layout (ArmModel::HasMelfaLayout):
// a spherical wrist at joint 5, so the wrist centre fixes joints 1-3 (shoulder front or
// back, elbow one way or the other) and the orientation fixes joints 4-6 (wrist flipped
// or not). Each of the 8 branches is expanded over every 2*pi-equivalent that the joint
// limits allow (J1 +-240, J4 +-200 and J6 +-360 deg on a MELFA admit more than one).
#pragma once

#include <array>
#include <cstdint>

#include "firmware/core/kinematics/arm_model.h"

namespace tactus::kinematics {

// The branch of a solution, as MELFA's configuration flags (FLG1) name it:
//   reverse      the wrist centre is behind joint 1's direction (MELFA "L" vs "R": check)
//   elbow_below  the elbow angle is negative in the arm's plane ("B" vs "A": check)
//   flip         joint 5 is negative ("F" vs "N")
struct Configuration {
  bool reverse = false;
  bool elbow_below = false;
  bool flip = false;
};

struct IkSolution {
  JointVector q = JointVector::Zero();
  Configuration configuration;
};

// Which singularities the target is near (a joint angle is then not determined by the
// pose: the solver keeps the current value of the free joint).
enum SingularityFlags : std::uint8_t {
  kNoSingularity = 0,
  kShoulderSingular = 1 << 0,  // wrist centre on joint 1's axis: joint 1 free
  kElbowSingular = 1 << 1,     // arm stretched or folded: the two elbow branches merge
  kWristSingular = 1 << 2,     // joints 4 and 6 aligned: only their sum is determined
};

struct IkOptions {
  // Closer than these to a singularity counts as singular.
  double shoulder_margin_m = 1e-3;  // wrist centre distance from joint 1's axis
  double elbow_margin = 1e-3;       // |sin| of the elbow angle
  double wrist_margin = 1e-3;       // |sin| of joint 5
};

inline constexpr int kMaxIkSolutions = 96;

struct IkSolutions {
  // kOk; kSingular (solutions given, see singularities); kUnreachable; kJointLimit (reachable
  // only outside the limits); kInvalidArgument (not a MELFA layout, non-finite input).
  Status status = Status::kUnreachable;
  std::uint8_t singularities = kNoSingularity;
  int count = 0;
  std::array<IkSolution, kMaxIkSolutions> solutions;
};

// Every configuration reaching the flange pose within the joint limits. `current` picks
// the free joint's value at a singularity.
IkSolutions SolveAll(const ArmModel& arm, const Iso3& flange, const JointVector& current,
                     const IkOptions& options = {});

// The solution nearest to `current` (Euclidean in joint space), with SolveAll's status;
// on failure the value is `current`, so a caller that holds on error holds still.
Result<JointVector> SolveNearest(const ArmModel& arm, const Iso3& flange,
                                 const JointVector& current, const IkOptions& options = {});

}  // namespace tactus::kinematics
