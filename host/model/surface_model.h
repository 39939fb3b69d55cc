// A surface of any topology from oriented contacts, with an uncertainty at every point
// (issue 24, item 1; a first form, not yet a Gaussian process): the implicit moving-least-
// squares distance of Kolluri (2008),
//
//     f(x) = sum_i w_i(x) n_i . (x - p_i) / sum_i w_i(x),   w_i = exp(-|x - p_i|^2 / h^2),
//
// over the contacts within `support` bandwidths of x (a hash grid of buckets, so one query
// and one added contact stay cheap at thousands of contacts). Beyond every contact's support
// f is the nearest contact's tangent-plane distance (Hoppe et al. 1992): the far inside of a
// large object stays inside, and a band the sweep left untouched is bridged by planes. The
// uncertainty (one standard deviation of f, m) is the contact noise, the spread of the neighbours'
// tangent-plane predictions about f (large at edges and where contacts disagree), and how far a
// surface no more curved than `curvature_radius` R can bend away from the nearest contact's tangent
// plane at the distance d from it (capped at the prior; the prior beyond every contact's support):
//
//     sigma^2 = noise^2 + sum_i w_i (n_i . (x - p_i) - f)^2 / W + min(prior, d^2 / (2 R))^2,
//
// W the weights' sum. Below the table is outside. The mesh is
// the zero level on a grid, by marching tetrahedra (watertight; a handle's hole stays one).
#pragma once

#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include "host/model/loft.h"
#include "host/model/mesh.h"

namespace tactus::host::model {

// The grid surface.stl is contoured on, and its margin round the contacts (m).
inline constexpr double kSurfaceCell = 0.002;
inline constexpr double kSurfaceMargin = 0.004;

struct SurfaceModelOptions {
  // m, h. The sweep's planes are 15 mm apart: wider bridges them more smoothly but bulges
  // convex surfaces out (each neighbour's tangent plane passes outside); on the default
  // bottle h = 2.5, 3, 3.5, 4, 6, 8 mm gave Chamfer 0.102, 0.100, 0.112, 0.142, 0.336,
  // 0.612 mm and volume +0.25, +0.46, +0.74, +1.0, +2.6, +4.7 % (docs/model.md).
  double bandwidth = 0.003;
  double support = 3.0;            // bandwidths: contacts further away do not count
  double noise = 1e-4;             // m, a contact's own error
  double prior = 0.01;             // m, the spread of f where no contact is near
  double curvature_radius = 0.01;  // m, the tightest bend assumed between contacts
  double table_z = 0.0;            // m, world: below is outside
};

struct SurfaceEstimate {
  double distance = 0.0;  // m, f: negative inside
  double sigma = 0.0;     // m
  double weight = 0.0;    // W, in full contact weights (0: no contact within the support)
};

class SurfaceModel {
 public:
  // m: no contact is further from the world's origin than this (a kilometre).
  static constexpr double kFarthest = 1000.0;

  explicit SurfaceModel(const SurfaceModelOptions& options = SurfaceModelOptions{});
  // False (and counted, not kept) for a point that is not finite or beyond kFarthest, or a
  // normal that is not a unit vector.
  bool Add(const SurfacePoint& contact);
  std::size_t size() const { return points_.size(); }
  std::size_t refused() const { return refused_; }
  SurfaceEstimate Query(const Vec3& x) const;
  // The zero level on a grid of `cell` over the contacts' box and `margin` round it (not
  // below the table). `SurfaceEstimate::distance` is infinite for x not finite or beyond
  // kFarthest. "" or why not (too few contacts, a grid beyond 40 million points).
  std::string Mesh(double cell, double margin, TriMesh& mesh) const;

 private:
  using Key = std::int64_t;
  struct Sums {
    double w = 0.0, wv = 0.0, wv2 = 0.0;  // the weights, and their moments of n . (x - p)
    double nearest2 = 0.0;                // the nearest contact's squared distance (support)
  };
  // Over the contacts within the support of `bandwidth` (at most the model's) round x.
  Sums Accumulate(const Vec3& x, double bandwidth) const;
  Key KeyOf(long i, long j, long k) const;
  long CellOf(double v) const;
  // The nearest contact's tangent-plane distance (no contact within the support).
  double FarDistance(const Vec3& x) const;

  SurfaceModelOptions options_;
  double radius_;  // the support, m: also the buckets' size
  std::vector<SurfacePoint> points_;
  std::size_t refused_ = 0;
  std::unordered_map<Key, std::vector<std::uint32_t>> buckets_;
};

// The model of `points` (each added in order) with its table at `table_z`, and its mesh at the
// product's cell and margin (kSurfaceCell, kSurfaceMargin): what surface.stl is made of, for
// `tactus explore` and `replay` and for the benchmarks that compare with it. "" or why there
// is no mesh (the model is built either way).
std::string BuildSurface(const std::vector<SurfacePoint>& points, double table_z,
                         SurfaceModel& model, TriMesh& mesh);

}  // namespace tactus::host::model
