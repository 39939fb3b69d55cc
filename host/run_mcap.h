// A run as MCAP with Foxglove's JSON schemas, so that it opens and scrubs in Foxglove:
//   /tf        foxglove.FrameTransform  world -> sensor (100 Hz), sensor -> tip (once)
//   /wrench    tactus.Wrench            the conditioned wrench, sensor frame (100 Hz)
//   /contacts  foxglove.PointCloud      every contact so far, world frame (each robot second)
//   /state     tactus.State             every explorer transition, with its reason and trip
// Log and publish times are robot time in nanoseconds from the run's start.
#pragma once

#include <string>

#include "host/explore_run.h"

namespace tactus::host {

// `sensor_rotation`: the sensor frame's orientation in the world, held while exploring;
// `tip_centre`: the tip's centre in the sensor frame (m).
std::string RunMcap(const ExploreResult& r, const Mat3& sensor_rotation, const Vec3& tip_centre);

}  // namespace tactus::host
