// Points recorded under an overhang that the exploration found later. A vertical tool's
// shaft rises above the tip: under an overhang it can brush the overhang while the tip takes
// a point, with a force too faint for the wrench to show (0.01-0.36 N at 20-45 mm above the
// tip in the property runs, against the sensor's 0.02 N noise). Once a plane above is known,
// every point whose tool axis passed within the shaft's radius (and a margin) of that plane's
// section, at a height the shaft reached, is withdrawn from the model: it may be the shaft's;
// so is every point whose shaft passed within reach of an undercut, or of a place a back-off
// or an escape met the object.
#pragma once

#include <cstddef>
#include <vector>

#include "host/explore_run.h"

namespace tactus::host {

struct ShadowOptions {
  double shaft_radius = 0.004;  // m
  double margin = 0.001;        // m, beyond the shaft's radius
  double shaft_top = 0.100;     // m above the tip centre: the shaft's length (to the sensor)
  double shaft_bottom = 0.009;  // m above the tip centre: where the shaft leaves the tip sphere
  // Where the exploration met the object off a plane's follow (the tip centres of its
  // `undercut` back-offs, and of its back-offs and escapes on an `unexpected_contact`): the
  // surface there is within the tip's radius of that centre, whether or not a plane was
  // closed there (a vase's flare 94 mm over a wall it followed; a flare the top probe's
  // transits met 15 mm above the last plane).
  std::vector<Vec3> undercut_tips;
  double tip_radius = 0.010;  // m
};

// Moves the withdrawn contacts from `contacts` to `withdrawn` (in order); returns how many.
std::size_t WithdrawShadowed(std::vector<RecordedContact>& contacts,
                             std::vector<RecordedContact>& withdrawn, const ShadowOptions& options);

}  // namespace tactus::host
