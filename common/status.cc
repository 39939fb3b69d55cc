#include "common/status.h"

namespace tactus {

const char* StatusName(Status status) {
  switch (status) {
    case Status::kOk:
      return "ok";
    case Status::kInvalidArgument:
      return "invalid_argument";
    case Status::kNotFinite:
      return "not_finite";
    case Status::kForceTooSmall:
      return "force_too_small";
    case Status::kSaturated:
      return "saturated";
    case Status::kOffTip:
      return "off_tip";
    case Status::kOutsideFrictionCone:
      return "outside_friction_cone";
    case Status::kInconsistent:
      return "inconsistent";
    case Status::kIllPosed:
      return "ill_posed";
    case Status::kNotEnoughData:
      return "not_enough_data";
    case Status::kUnreachable:
      return "unreachable";
    case Status::kJointLimit:
      return "joint_limit";
    case Status::kSingular:
      return "singular";
    case Status::kBusy:
      return "busy";
    case Status::kCorrupt:
      return "corrupt";
    case Status::kOffline:
      return "offline";
  }
  return "unknown";
}

}  // namespace tactus
