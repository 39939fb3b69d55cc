// F/T bias and tool-gravity calibration on the simulated rig: the arm moves the tool
// through a set of orientations, and at each, still and touching nothing, the mean wrench
// and the gravity vector in the sensor frame (from the arm's pose) give 6 equations of the
// core's 10-parameter least squares (firmware/core/contact/gravity_calibration.h): the mass
// below the sensor, its centre of mass and the sensor's six offsets.
#pragma once

#include <cstdint>
#include <string>

#include "firmware/config/robot.h"
#include "firmware/core/contact/gravity_calibration.h"

namespace tactus::host {

struct CalibrateOptions {
  std::uint64_t seed = 1;
  config::Robot robot;    // the robot the simulated rig models (the configuration's)
  int poses = 12;         // orientations: tilts of 0-60 degrees from tool-down, turned about z
  double settle_s = 0.5;  // still before averaging
  double average_s = 1.0;
  bool drift = true;  // the simulated sensor drifts
};

struct CalibrateResult {
  contact::CalibrationResult fit;
  contact::ToolGravity truth;  // the simulated tool and sensor
  int poses_used = 0;
  double robot_time_s = 0.0;
};

// "" or why not (bad options, an ill-posed pose set, a pose out of reach for all).
std::string RunCalibration(const CalibrateOptions& options, CalibrateResult& result);

}  // namespace tactus::host
