// Whether the simulated rig can start a scene: the object stands on the table, stays inside
// the envelope the exploration keeps its paths clear of (the force guard treats the space
// outside it as free), keeps clear of the arm's base, and leaves the tool's start pose free.
// A scene that fails any of these is refused with one line saying which and where (the
// command lines exit 2 on it), never run: a tip that starts inside the object reads thousands
// of newtons.
#pragma once

#include <string>

#include "firmware/core/contact/tool_geometry.h"
#include "hal/sim/objects.h"
#include "hal/sim/rig.h"

namespace tactus::sim {

struct SceneLimits {
  // The tool at its start: the tip sphere and the shaft from its centre to the sensor.
  Iso3 world_from_sensor = Iso3::Identity();
  contact::ToolGeometry tool;
  // The envelope (world): a vertical cylinder about `envelope_centre` from the table up to
  // `envelope_top`. A radius of 0: no envelope (teleoperation).
  Eigen::Vector2d envelope_centre = Eigen::Vector2d::Zero();
  double envelope_radius = 0.0;  // m
  double envelope_top = 0.0;     // m, world z
  // No part of the object within this distance of the base's vertical axis (world x = y = 0):
  // the arm's base and its first links sweep there.
  double base_clearance = 0.20;  // m
  // The object's lowest point no higher than this over the table top (lower is fine: the
  // table hides what is below it).
  double table_tolerance = 0.001;  // m
  // Free space kept around the tool's start pose.
  double start_clearance = 0.001;  // m
};

// "" when the rig can start `scene`, or the one line that says why not.
std::string CheckScene(const Scene& scene, const SceneLimits& limits);

}  // namespace tactus::sim
