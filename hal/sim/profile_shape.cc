#include "hal/sim/profile_shape.h"

#include <cmath>

namespace tactus::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Closest point on segment a-b to q, in the (rho, z) half plane.
struct Closest {
  double distance_sq;
  double rho;
  double z;
};

Closest ClosestOnSegment(double qr, double qz, double ar, double az, double br, double bz) {
  const double dr = br - ar;
  const double dz = bz - az;
  const double len_sq = dr * dr + dz * dz;
  double t = len_sq > 0.0 ? ((qr - ar) * dr + (qz - az) * dz) / len_sq : 0.0;
  t = std::fmin(1.0, std::fmax(0.0, t));
  const double cr = ar + t * dr;
  const double cz = az + t * dz;
  return {(qr - cr) * (qr - cr) + (qz - cz) * (qz - cz), cr, cz};
}

}  // namespace

Status ProfileShape::Set(const ProfilePoint* points, std::size_t count, std::size_t* bad_index) {
  auto fail = [&](std::size_t i) {
    if (bad_index != nullptr) *bad_index = i;
    return Status::kInvalidArgument;
  };
  if (points == nullptr || count < 2) return fail(count);
  if (count > kMaxPoints) return fail(kMaxPoints);
  double max_r = 0.0;
  for (std::size_t i = 0; i < count; ++i) {
    const ProfilePoint& p = points[i];
    if (!std::isfinite(p.z) || !std::isfinite(p.r) || p.r < 0.0) return fail(i);
    if (i > 0 && !(p.z > points[i - 1].z)) return fail(i);
    max_r = std::fmax(max_r, p.r);
  }
  if (max_r <= 0.0) return fail(0);
  for (std::size_t i = 0; i < count; ++i) points_[i] = points[i];
  count_ = count;
  max_radius_ = max_r;
  return Status::kOk;
}

std::size_t ProfileShape::Segment(double z) const {
  std::size_t lo = 0;
  std::size_t hi = count_ - 1;  // points_[lo].z <= z < points_[hi].z after the search
  if (z <= points_[0].z) return 0;
  if (z >= points_[hi].z) return count_ - 2;
  while (hi - lo > 1) {
    const std::size_t mid = (lo + hi) / 2;
    if (points_[mid].z <= z) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  return lo;
}

double ProfileShape::SectionRadius(double z) const {
  if (count_ < 2 || z < points_[0].z || z > points_[count_ - 1].z) return -1.0;
  const std::size_t k = Segment(z);
  const ProfilePoint& a = points_[k];
  const ProfilePoint& b = points_[k + 1];
  const double t = (z - a.z) / (b.z - a.z);
  return a.r + t * (b.r - a.r);
}

SurfaceQuery ProfileShape::Query(const Vec3& p) const {
  const double rho = std::hypot(p.x(), p.y());
  const double z = p.z();
  const ProfilePoint& first = points_[0];
  const ProfilePoint& last = points_[count_ - 1];
  // The base and top discs, then the side segments outwards from z's segment, stopping
  // once a segment's z range is farther than the best distance so far.
  Closest best = ClosestOnSegment(rho, z, 0.0, first.z, first.r, first.z);
  const Closest top = ClosestOnSegment(rho, z, 0.0, last.z, last.r, last.z);
  if (top.distance_sq < best.distance_sq) best = top;
  const std::size_t k = Segment(z);
  for (std::size_t i = k + 1; i-- > 0;) {
    const double gap = z - points_[i + 1].z;
    if (gap > 0.0 && gap * gap > best.distance_sq) break;
    const Closest c =
        ClosestOnSegment(rho, z, points_[i].r, points_[i].z, points_[i + 1].r, points_[i + 1].z);
    if (c.distance_sq < best.distance_sq) best = c;
  }
  for (std::size_t i = k + 1; i + 1 < count_; ++i) {
    const double gap = points_[i].z - z;
    if (gap > 0.0 && gap * gap > best.distance_sq) break;
    const Closest c =
        ClosestOnSegment(rho, z, points_[i].r, points_[i].z, points_[i + 1].r, points_[i + 1].z);
    if (c.distance_sq < best.distance_sq) best = c;
  }
  const double section = SectionRadius(z);
  const bool inside = section >= 0.0 && rho < section && z > first.z && z < last.z;
  const double d = std::sqrt(best.distance_sq);
  SurfaceQuery out;
  out.distance = inside ? -d : d;
  // Outward normal in the (rho, z) plane, from the closest point towards the query
  // (flipped inside); on the surface itself, from the segment's own normal.
  double nr = rho - best.rho;
  double nz = z - best.z;
  if (d > 1e-12) {
    nr /= d;
    nz /= d;
    if (inside) {
      nr = -nr;
      nz = -nz;
    }
  } else {
    const ProfilePoint& a = points_[k];
    const ProfilePoint& b = points_[k + 1];
    const double len = std::hypot(b.r - a.r, b.z - a.z);
    nr = (b.z - a.z) / len;
    nz = -(b.r - a.r) / len;
  }
  const Vec3 radial = rho > 1e-12 ? Vec3(p.x() / rho, p.y() / rho, 0.0) : Vec3::UnitX();
  out.normal = nr * radial + nz * Vec3::UnitZ();
  return out;
}

Bounds ProfileShape::Box() const {
  return {Vec3(-max_radius_, -max_radius_, points_[0].z),
          Vec3(max_radius_, max_radius_, points_[count_ - 1].z)};
}

double ProfileShape::Volume() const {
  // Frustum per segment: pi h (a^2 + a b + b^2) / 3.
  double v = 0.0;
  for (std::size_t i = 0; i + 1 < count_; ++i) {
    const double a = points_[i].r;
    const double b = points_[i + 1].r;
    v += (points_[i + 1].z - points_[i].z) * (a * a + a * b + b * b);
  }
  return kPi * v / 3.0;
}

}  // namespace tactus::sim
