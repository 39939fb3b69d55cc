// The output folder of `tactus explore` (docs/host.md lists every file and column).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "host/explore_run.h"

namespace tactus::host {

struct RunInfo {
  std::string object;  // name or file
  std::uint64_t seed = 1;
  double at_x_mm = 450.0, at_y_mm = 0.0, yaw_deg = 0.0;  // the object's place on the table
};

// The object's pose in the world: standing on the table at (x, y), turned by yaw.
Iso3 WorldFromObject(const RunInfo& info);

// Writes every file of the run into `dir` (created if missing). Each file is written
// beside its final name and renamed into place once all are written, so a failed run leaves
// nothing half-written. Returns "" or the problem.
// `extra`: more files (the model's) written and renamed with the rest.
std::string WriteRunFolder(const std::string& dir, const RunInfo& info, const ExploreResult& r,
                           const std::vector<std::pair<std::string, std::string>>& extra = {});

// Writes `files` into `dir` (created if missing), all or none: each beside its name, then
// renamed into place. "" or the problem.
std::string WriteFilesAtomically(const std::string& dir,
                                 const std::vector<std::pair<std::string, std::string>>& files);

}  // namespace tactus::host
