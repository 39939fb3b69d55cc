// Reading a saved run folder back (tactus replay, tactus export): summary.json and
// contacts.csv as `tactus explore` writes them (docs/host.md). Errors name the file and,
// in a CSV, the line.
#pragma once

#include <istream>
#include <string>
#include <vector>

#include "host/model/loft.h"
#include "host/run_folder.h"

namespace tactus::host {

// One CSV line's comma-separated fields (a trailing comma gives an empty last field).
std::vector<std::string> SplitCsvLine(const std::string& line);

// summary.json's object, seed and place. "" or the problem.
std::string ReadRunSummary(const std::string& path, RunInfo& info);
std::string ParseRunSummary(const std::string& text, const std::string& name, RunInfo& info);

// contacts.csv's points (mm -> m), normals and planes. "" or "file:line: problem". A last
// line without its newline is a record cut by a crash: skipped, and counted in
// `incomplete` when given.
std::string ReadContactsCsv(const std::string& path, std::vector<model::SurfacePoint>& points,
                            std::size_t* incomplete = nullptr);
std::string ParseContactsCsv(std::istream& in, const std::string& name,
                             std::vector<model::SurfacePoint>& points,
                             std::size_t* incomplete = nullptr);

}  // namespace tactus::host
