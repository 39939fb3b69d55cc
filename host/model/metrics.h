// The model against the simulated ground truth: the true solid is the rig's object above
// the table (its signed distance clipped by the table's half-space). Distances both ways
// between the model mesh and that surface, from area-uniform samples of each:
//   model -> truth: the true signed distance at each mesh sample (exact);
//   truth -> model: the exact point-to-mesh distance at each true-surface sample.
// chamfer = the mean of the two directions' mean distances; hausdorff = the largest
// distance either way; p95 = the 95th percentile of both directions' distances pooled.
#pragma once

#include <cstdint>
#include <string>

#include "hal/sim/objects.h"
#include "host/model/loft.h"

namespace tactus::host::model {

struct MetricsOptions {
  std::size_t samples = 20000;  // each way
  std::uint64_t seed = 1;
};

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
};

// The true object's volume above the table (m^3), or a negative value where it cannot be
// had (an object that is not a solid of revolution and reaches under the table).
double TrueVolumeAboveTable(const sim::Scene& scene);

// "" or why the metrics cannot be computed (no object, empty mesh).
std::string ComputeMetrics(const Model& model, const sim::Scene& scene,
                           const MetricsOptions& options, Metrics& out);

}  // namespace tactus::host::model
