// The run's report: SVG plots (top view of the contours, radius profile against the truth,
// force and state over time) and one HTML page with them, the summary, the metrics and an
// interactive 3-D view of the points and the mesh (three.js, embedded: the page works
// offline). Built from the run folder's files alone, so `tactus report` and `tactus
// replay` make the same report as `tactus explore`.
#pragma once

#include <string>

namespace tactus::host::report {

// Reads RUN_DIR (summary.json, contacts.csv, contours.csv, primitives.json, log.csv,
// events.csv, model.ply, metrics.json when present) and writes report.html, top_view.svg,
// radius_profile.svg and force_state.svg into `out_dir`, all or none. `truth_object`
// overrides summary.json's object for the true radius profile ("" keeps it); `model_dir`
// holds the model's files (metrics.json, primitives.json, contours.csv, model.ply) when
// they are not in RUN_DIR (tactus replay --out). "" or the problem, naming the file (and
// line).
std::string WriteReport(const std::string& run_dir, const std::string& out_dir,
                        const std::string& truth_object = "", const std::string& model_dir = "");

}  // namespace tactus::host::report
