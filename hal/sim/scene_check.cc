#include "hal/sim/scene_check.h"

#include <cmath>
#include <cstdio>
#include <limits>

namespace tactus::sim {
namespace {

// The search for object material in a forbidden region stops at cells this small (half
// diagonal, m): the object is refused when it comes this close to the region.
constexpr double kFinestHalfDiagonal = 0.0008;
constexpr int kMaxDepth = 24;         // cells of 2^-24 of the box: never reached before the above
constexpr double kShaftStep = 0.002;  // m between the shaft's checked points

std::string Mm(double metres) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f", metres * 1e3);
  return text;
}

std::string MmPoint(const Vec3& p) {
  char text[96];
  std::snprintf(text, sizeof text, "(%.1f, %.1f, %.1f) mm", p.x() * 1e3, p.y() * 1e3, p.z() * 1e3);
  return text;
}

enum class Region { kNone, kBase, kOutsideEnvelope };

// The parts of space the object must not reach, as tests on points and on axis-aligned
// cells (world frame).
class Forbidden {
 public:
  explicit Forbidden(const SceneLimits& l) : l_(l) {}

  // Which region p is in.
  Region At(const Vec3& p) const {
    if (p.head<2>().norm() < l_.base_clearance) return Region::kBase;
    if (l_.envelope_radius > 0.0 &&
        ((p.head<2>() - l_.envelope_centre).norm() > l_.envelope_radius || p.z() > l_.envelope_top))
      return Region::kOutsideEnvelope;
    return Region::kNone;
  }

  // True when no point of the cell [lo, hi] is forbidden.
  bool CellAllowed(const Vec3& lo, const Vec3& hi) const {
    // The base cylinder: the cell's nearest xy point to the axis.
    const Eigen::Vector2d nearest =
        Eigen::Vector2d::Zero().cwiseMax(lo.head<2>()).cwiseMin(hi.head<2>());
    if (nearest.norm() < l_.base_clearance) return false;
    if (l_.envelope_radius <= 0.0) return true;
    if (hi.z() > l_.envelope_top) return false;
    // Inside the (convex) cylinder when its four xy corners are.
    for (int k = 0; k < 4; ++k) {
      const Eigen::Vector2d c((k & 1) ? hi.x() : lo.x(), (k & 2) ? hi.y() : lo.y());
      if ((c - l_.envelope_centre).norm() > l_.envelope_radius) return false;
    }
    return true;
  }

 private:
  const SceneLimits& l_;
};

// Searches the cell for a point of the object in a forbidden region: the signed distance is
// 1-Lipschitz, so a cell whose centre is further from the surface than its half diagonal
// holds no surface and, being outside, no material.
bool FindForbidden(const Scene& scene, const Forbidden& forbidden, const Vec3& lo, const Vec3& hi,
                   int depth, Vec3& found, Region& why) {
  if (forbidden.CellAllowed(lo, hi)) return false;
  const Vec3 centre = 0.5 * (lo + hi);
  const double half_diagonal = 0.5 * (hi - lo).norm();
  const double d = scene.QueryObject(centre).distance;
  if (d > half_diagonal) return false;
  if (half_diagonal <= kFinestHalfDiagonal || depth >= kMaxDepth) {
    // Material (or the surface) within the cell: forbidden if the cell's centre is.
    why = forbidden.At(centre);
    if (why == Region::kNone) return false;
    found = centre;
    return true;
  }
  for (int k = 0; k < 8; ++k) {
    Vec3 a = lo, b = centre;
    for (int axis = 0; axis < 3; ++axis) {
      if ((k >> axis) & 1) {
        a(axis) = centre(axis);
        b(axis) = hi(axis);
      }
    }
    if (FindForbidden(scene, forbidden, a, b, depth + 1, found, why)) return true;
  }
  return false;
}

// The object's box in the world: the eight corners of its own box moved.
void WorldBox(const Scene& scene, Vec3& lo, Vec3& hi) {
  const Bounds b = scene.object()->Box();
  lo = Vec3::Constant(std::numeric_limits<double>::infinity());
  hi = -lo;
  for (int k = 0; k < 8; ++k) {
    const Vec3 c((k & 1) ? b.upper.x() : b.lower.x(), (k & 2) ? b.upper.y() : b.lower.y(),
                 (k & 4) ? b.upper.z() : b.lower.z());
    const Vec3 w = scene.world_from_object() * c;
    lo = lo.cwiseMin(w);
    hi = hi.cwiseMax(w);
  }
}

}  // namespace

std::string CheckScene(const Scene& scene, const SceneLimits& limits) {
  if (scene.object() == nullptr) return "there is no object";
  Vec3 lo, hi;
  WorldBox(scene, lo, hi);
  if (!lo.allFinite() || !hi.allFinite()) return "the object's extent is not finite";
  // Standing on the table: the lowest point on the table top or below it (the table hides a
  // part below it, as it does the built-in sphere's lower half). The box is exact at the
  // bottom for every shape: the analytic ones stand at z = 0, a mesh's box is its vertices'.
  if (scene.has_table) {
    const double gap = lo.z() - scene.table_z;
    if (gap > limits.table_tolerance)
      return "the object does not stand on the table: its lowest point is " + Mm(gap) +
             " mm above it (an STL's base must be at z = 0)";
  }
  // The envelope must keep clear of the base itself, or the check below could not tell.
  if (limits.envelope_radius > 0.0 &&
      limits.envelope_centre.norm() - limits.envelope_radius < limits.base_clearance)
    return "the object is placed too close to the arm's base: the exploration's envelope (" +
           Mm(limits.envelope_radius) + " mm about its place) comes within " +
           Mm(limits.base_clearance) + " mm of the base's axis; place it further out (--at)";
  const Forbidden forbidden(limits);
  Vec3 found = Vec3::Zero();
  Region why = Region::kNone;
  if (FindForbidden(scene, forbidden, lo, hi, 0, found, why)) {
    if (why == Region::kOutsideEnvelope)
      return "the object is too large for the exploration: it reaches " + MmPoint(found) +
             ", outside the envelope it keeps clear (" + Mm(limits.envelope_radius) + " mm about " +
             MmPoint(Vec3(limits.envelope_centre.x(), limits.envelope_centre.y(), 0.0)) +
             ", up to z = " + Mm(limits.envelope_top) + " mm)";
    return "the object reaches " + MmPoint(found) + ", within " + Mm(limits.base_clearance) +
           " mm of the arm's base axis; place it further out (--at)";
  }
  // The tool's start pose: the tip sphere and the shaft up to the sensor.
  const Vec3 tip = limits.world_from_sensor * limits.tool.tip_centre;
  const Vec3 sensor = limits.world_from_sensor.translation();
  const double tip_gap = scene.QueryObject(tip).distance - limits.tool.tip_radius;
  if (tip_gap < limits.start_clearance)
    return "the tool's start pose overlaps the object: the tip at " + MmPoint(tip) + " is " +
           Mm(tip_gap) + " mm from its surface";
  const double length = (tip - sensor).norm();
  const int steps = static_cast<int>(std::ceil(length / kShaftStep));
  for (int i = 0; i <= steps; ++i) {
    const Vec3 p = tip + (sensor - tip) * (static_cast<double>(i) / steps);
    const double gap = scene.QueryObject(p).distance - limits.tool.shaft_radius;
    if (gap < limits.start_clearance)
      return "the tool's start pose overlaps the object: its shaft at " + MmPoint(p) + " is " +
             Mm(gap) + " mm from its surface";
  }
  return "";
}

}  // namespace tactus::sim
