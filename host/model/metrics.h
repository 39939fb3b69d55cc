// The model against the simulated ground truth: the true solid is the rig's object above
// the table (its signed distance clipped by the table's half-space). Distances both ways
// between the model mesh and that surface, from area-uniform samples of each:
//   model -> truth: the true signed distance at each mesh sample (exact);
//   truth -> model: the exact point-to-mesh distance at each true-surface sample.
// chamfer = the mean of the two directions' mean distances; hausdorff = the largest
// distance either way; p95 = the 95th percentile of both directions' distances pooled.
// The figures the literature reports besides (Knapitsch et al. 2017's F-score; IoU; genus):
//   F-score at t = 2 P R / (P + R), P the share of model samples within t of the truth,
//   R the share of truth samples within t of the model;
//   IoU = |model & truth| / |model | truth|, the volumes by uniform points in the two boxes
//   (inside by ray parity: a closed model only; the truth's contour below);
//   genus: the model mesh's (MeshTopology) against the truth's.
// The truth's surface samples and genus come from its clipped signed distance contoured on a
// 1 mm grid (TruthSurface): area-uniform points on the contour, each projected onto the
// exact surface by one distance query; computed once and shared by the metrics of several
// meshes against the same truth.
#pragma once

#include <cstdint>
#include <string>

#include "hal/sim/objects.h"
#include "hal/sim/sdf_mesher.h"
#include "host/model/loft.h"

namespace tactus::host::model {

struct MetricsOptions {
  std::size_t samples = 20000;  // each way
  std::uint64_t seed = 1;
  std::size_t volume_samples = 100000;  // for the IoU
};

// The true surface as the metrics sample it (see above).
struct TruthSurface {
  TriMesh contour;             // m, world
  long genus = -1;             // -1 where the contour is not a closed surface
  sim::GridSpec grid;          // the grid it was contoured on (world)
  std::vector<double> values;  // the clipped distance there (far from the surface: its sign)
  // Inside the true solid by the grid's values, trilinear between them (outside the grid:
  // no).
  bool Inside(const Vec3& p) const;
};

// "" or why not (no object, nothing above the table at this cell). `cell` in metres; coarser
// where the object would need over 40 million grid points.
std::string ContourTruth(const sim::Scene& scene, double cell, TruthSurface& out);

struct Metrics {
  double chamfer_mm = 0.0;
  double hausdorff_mm = 0.0;
  double p95_mm = 0.0;
  Vec3 worst_at = Vec3::Zero();  // m, world: where the Hausdorff distance is (on either surface)
  double model_to_truth_mean_mm = 0.0;
  double truth_to_model_mean_mm = 0.0;
  double model_volume_ml = 0.0;
  double true_volume_ml = -1.0;   // negative where the truth's volume is not known
  double volume_error_pct = 0.0;  // (model - true) / true * 100; NaN where unknown
  bool watertight = false;
  std::size_t boundary_edges = 0;
  double radius_profile_rms_mm = -1.0;  // per contour: circle fit vs the true r(z); -1: not a
  double radius_profile_max_mm = -1.0;  // solid of revolution
  std::size_t contours = 0;
  std::size_t samples = 0;
  double fscore_1mm = 0.0;  // 0..1
  double fscore_5mm = 0.0;
  double iou = -1.0;      // 0..1; -1 where the model is not closed
  long model_genus = -1;  // -1 where the model is not closed
  long true_genus = -1;   // -1 where not known
};

// The true object's volume above the table (m^3), or a negative value where it cannot be
// had (an object that is not a solid of revolution and reaches under the table).
double TrueVolumeAboveTable(const sim::Scene& scene);

// The true object's genus above the table (ContourTruth's), -1 where not known.
long TrueGenus(const sim::Scene& scene, double cell = 0.001);

// "" or why the metrics cannot be computed (no object, empty mesh). `truth`: the scene's
// ContourTruth, or null to have it made here.
std::string ComputeMetrics(const Model& model, const sim::Scene& scene,
                           const MetricsOptions& options, Metrics& out,
                           const TruthSurface* truth = nullptr);

}  // namespace tactus::host::model
