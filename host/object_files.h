// Objects for the simulated rig from files: a revolved profile CSV (`z_mm,r_mm` rows,
// base at z = 0, z strictly increasing). Errors name the file and line.
#pragma once

#include <string>

#include "hal/sim/profile_shape.h"

namespace tactus::host {

// Fills `shape`; returns "" or one message "file:line: problem" (shape untouched then).
std::string LoadProfileCsv(const std::string& path, sim::ProfileShape& shape);

}  // namespace tactus::host
