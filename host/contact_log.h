// The paper's record (timestamp + x, y, z, Fx, Fy, Fz, Tx, Ty, Tz) turned into contact
// points: its section IV post-processing ("filtered to include the useful data only",
// then the contact model and the world transform), with any of the core's solvers.
#pragma once

#include <istream>
#include <ostream>
#include <string>

#include "firmware/core/contact/solver_config.h"

namespace tactus::host {

enum class SolverChoice { kPaper, kWrench, kFusion };

struct ContactLogOptions {
  SolverChoice solver = SolverChoice::kFusion;
  contact::SolverConfig config;
  // The sensor frame's orientation in the world, constant over the log (the record has no
  // orientation): roll, pitch, yaw in degrees; 180, 0, 0 is the tool pointing down.
  Vec3 rpy_deg{180.0, 0.0, 0.0};
  double min_force_n = 0.3;  // rows below this are not contacts (the paper's filtering)
};

struct ContactLogSummary {
  long rows = 0, contacts = 0, flagged = 0;
};

// Reads the log from `in` (`name` is used in messages), writes one CSV row per contact to
// `out`. Returns an empty string, or one message "name:line: problem" on bad input (and
// writes nothing after the header then).
std::string ConvertContactLog(std::istream& in, const std::string& name,
                              const ContactLogOptions& options, std::ostream& out,
                              ContactLogSummary& summary);

}  // namespace tactus::host
