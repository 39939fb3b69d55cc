// The output folder of `tactus explore` (docs/host.md lists every file and column).
#pragma once

#include <string>

#include "host/explore_run.h"

namespace tactus::host {

struct RunInfo {
  std::string object;  // name or file
  std::uint64_t seed = 1;
};

// Writes every file of the run into `dir` (created if missing). Each file is written
// beside its final name and renamed into place once all are written, so a failed run leaves
// nothing half-written. Returns "" or the problem.
std::string WriteRunFolder(const std::string& dir, const RunInfo& info, const ExploreResult& r);

}  // namespace tactus::host
