// The model part of a run folder: built from the contacts, exported, fitted and, on the
// simulated rig, measured against the true object (docs/host.md lists the files).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "hal/sim/objects.h"
#include "host/config.h"
#include "host/explore_run.h"
#include "host/model/coverage.h"
#include "host/model/loft.h"
#include "host/model/metrics.h"

namespace tactus::host {

using NamedFile = std::pair<std::string, std::string>;  // file name, bytes

struct ModelFileOptions {
  model::LoftOptions loft;
  model::MetricsOptions metrics;
};
// The configuration's [model] keys.
ModelFileOptions ModelOptionsFrom(const HostConfig& config);

struct ModelOutputs {
  model::Model model;
  model::Metrics metrics;
  bool has_metrics = false;
  model::TriMesh surface;    // the unordered-cloud reconstruction (surface_model.h)
  model::Coverage coverage;  // of the surface: made even when the loft cannot be
  bool has_coverage = false;
  model::Metrics surface_metrics;  // its metrics (with a truth)
  // Only the surface's metrics (surface_metrics.json): the loft could not be built.
  bool has_surface_metrics = false;
  std::vector<NamedFile> files;  // model.{stl,obj,ply,glb}, contours.csv, primitives.json,
                                 // metrics.json (with a truth)
};

// `truth`: the simulated scene, or nullptr (a real rig: no metrics). "" or the problem.
std::string MakeModelFiles(const std::vector<model::SurfacePoint>& points, const sim::Scene* truth,
                           const ModelFileOptions& options, ModelOutputs& out);

// The contacts of a run as the model's input.
std::vector<model::SurfacePoint> ModelPoints(const ExploreResult& result);

// metrics.json's text (NaN and unknown values as null).
// `surface`: the unordered-cloud reconstruction's metrics, as surface_* keys.
std::string MetricsJson(const model::Metrics& m, const model::Metrics* surface = nullptr);

}  // namespace tactus::host
