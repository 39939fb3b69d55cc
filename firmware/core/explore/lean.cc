#include "firmware/core/explore/lean.h"

#include <algorithm>
#include <cmath>

#include "firmware/core/explore/types.h"

namespace tactus::explore {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kOctant = kPi / 4.0;  // rad
constexpr double kHalfSqrt2 = 0.70710678118654752440;
constexpr int kFar = 4;  // octants from the lean side round to the far side

Eigen::Vector2d Turn45(const Eigen::Vector2d& v) {
  return {kHalfSqrt2 * (v.x() - v.y()), kHalfSqrt2 * (v.x() + v.y())};
}

// The octant (-4 .. 4) of an unwrapped azimuth.
int OctantOf(double phi) {
  const double k = std::round(phi / kOctant);
  return k < -kFar ? -kFar : (k > kFar ? kFar : static_cast<int>(k));
}

}  // namespace

Status LeanConfig::Validate() const {
  if (!std::isfinite(lean) || !std::isfinite(turn_rate) || !base_xy.allFinite() ||
      !std::isfinite(arc_radius) || !std::isfinite(safe_z) || !std::isfinite(undercut_normal_z) ||
      !wrist_limits.allFinite())
    return Status::kNotFinite;
  if (lean < 0.0 || lean > Lean::kMaxLean || turn_rate <= 0.0 || arc_radius <= 0.0 ||
      undercut_normal_z <= -1.0 || undercut_normal_z >= 1.0 || wrist_limits(0) > wrist_limits(1) ||
      wrist_limits(2) > wrist_limits(3))
    return Status::kInvalidArgument;
  return Status::kOk;
}

Status Lean::Configure(const LeanConfig& config) {
  const Status s = config.Validate();
  if (s != Status::kOk) return s;
  config_ = config;
  const double a = std::asin(config.undercut_normal_z) + config.lean;
  leaned_undercut_normal_z_ = a >= 0.5 * kPi ? 1.0 : std::sin(a);
  cos_back_ = std::cos(kFarBack);
  sin_back_ = std::sin(kFarBack);
  octant_centre_ = {1e9, 1e9};
  Reset();
  return Status::kOk;
}

void Lean::Reset() {
  leaned_ = false;
  tilt_ = Vec3::Zero();
  phi_ = 0.0;
  phi_track_ = 0.0;
  sense_ = 1;
  holding_ = false;
}

void Lean::Adopt(const Vec3& tilt, double azimuth) {
  leaned_ = tilt.squaredNorm() > 0.0;
  tilt_ = tilt;
  phi_ = leaned_ ? azimuth : 0.0;
  phi_track_ = phi_;
}

void Lean::SetOctants(const Eigen::Vector2d& centre) {
  if (centre == octant_centre_) return;
  octant_centre_ = centre;
  const Eigen::Vector2d to_base = config_.base_xy - centre;
  // On the base itself there is no near side: any direction will do.
  octants_[0] = to_base.norm() > 1e-6 ? Eigen::Vector2d(to_base / to_base.norm())
                                      : Eigen::Vector2d(-1.0, 0.0);
  for (std::size_t k = 1; k < octants_.size(); ++k) octants_[k] = Turn45(octants_[k - 1]);
  const Eigen::Vector2d& f = octants_[kFar];
  far_high_ = {f.x() * cos_back_ + f.y() * sin_back_, -f.x() * sin_back_ + f.y() * cos_back_};
  far_low_ = {f.x() * cos_back_ - f.y() * sin_back_, f.x() * sin_back_ + f.y() * cos_back_};
}

int Lean::NearestOctant(const Eigen::Vector2d& d) const {
  int best = 0;
  for (int k = 1; k < kOctants; ++k)
    if (Octant(k).dot(d) > Octant(best).dot(d)) best = k;
  return best;
}

Vec3 Lean::TiltAt(const Eigen::Vector2d& out) const {
  // About z x out: the shaft (up from the tip) turns towards `out`.
  return config_.lean * Vec3(-out.y(), out.x(), 0.0);
}

void Lean::Put(Ways& ways, int& n, const Vec3& p, const Vec3& tilt, double azimuth) const {
  if (n >= kMaxWays) return;
  ways[static_cast<std::size_t>(n)] = {p, tilt, azimuth};
  ++n;
}

int Lean::ToLeanedPlane(const Vec3& tip, const Eigen::Vector2d& centre, double z, double r_in,
                        const Wrist& wrist, Ways& ways) {
  SetOctants(centre);
  int n = 0;
  const Eigen::Vector2d from = tip.head<2>() - centre;
  const double r = std::fmax(config_.arc_radius, from.norm());
  const Eigen::Vector2d d = from.norm() > 1e-6 ? Eigen::Vector2d(from / from.norm()) : Octant(0);
  const double h = tip.z();
  const auto on_arc = [&](int k) { return At(centre + r * Octant(k), h); };
  const auto leaning = [&](int k) {  // round the arc leaning out at octant k
    Put(ways, n, on_arc(k), TiltAt(Octant(k)), k * kOctant);
  };
  Put(ways, n, At(centre + r * d, h), tilt_, phi_);  // out, as the tool is
  bool high = false;
  Eigen::Vector2d far;
  double phi = 0.0;
  if (leaned_ && std::abs(phi_) > 3.0 * kOctant + 0.5 * kOctant) {
    // At the far side already (the last leaned plane ended there): on from where it is.
    high = phi_ > 0.0;
    far = Eigen::Vector2d(tilt_.y(), -tilt_.x()) / config_.lean;
    phi = phi_;
  } else {
    int k = 0;
    if (leaned_) {
      k = OctantOf(phi_);
      high = k > 0 || (k == 0 && wrist.j6 < 0.0);
    } else {
      if (NearestOctant(d) != 0) {  // over to the lean side
        Put(ways, n, At(centre + r * d, config_.safe_z), tilt_, 0.0);
        Put(ways, n, At(centre + r * Octant(0), config_.safe_z), tilt_, 0.0);
      }
      Put(ways, n, on_arc(0), tilt_, 0.0);
      high = wrist.j6 < 0.0;
    }
    // Round to the far side, towards the end of the circle J6 is furthest from.
    const int end = high ? kFar - 1 : 1 - kFar;
    leaning(k);
    while (k != end) leaning(k += end > k ? 1 : -1);
    far = high ? far_high_ : far_low_;
    phi = high ? kPi - kFarBack : kFarBack - kPi;
  }
  const Vec3 far_tilt = TiltAt(far);
  Put(ways, n, At(centre + r * far, h), far_tilt, phi);
  Put(ways, n, At(centre + r * far, z), far_tilt, phi);
  Put(ways, n, At(centre + r_in * far, z), far_tilt, phi);
  leaned_ = true;
  holding_ = false;
  tilt_ = far_tilt;
  phi_ = phi;
  phi_track_ = phi;
  sense_ = high ? -1 : 1;
  last_dir_ = far;
  return n;
}

int Lean::ToUpright(const Vec3& tip, const Eigen::Vector2d& centre, Ways& ways) {
  if (!leaned_) return 0;
  SetOctants(centre);
  int n = 0;
  const Eigen::Vector2d from = tip.head<2>() - centre;
  const double r = std::fmax(config_.arc_radius, from.norm());
  const Eigen::Vector2d d = from.norm() > 1e-6 ? Eigen::Vector2d(from / from.norm()) : Octant(kFar);
  const double h = tip.z();
  const auto leaning = [&](int k) {
    Put(ways, n, At(centre + r * Octant(k), h), TiltAt(Octant(k)), k * kOctant);
  };
  Put(ways, n, At(centre + r * d, h), tilt_, phi_);
  // (Octants 4 and -4 are the far side, where the wrist may be at a limit: the way round
  // starts an octant nearer the lean side.)
  int k = std::min(std::max(OctantOf(phi_), 1 - kFar), kFar - 1);
  leaning(k);
  while (k != 0) leaning(k += k < 0 ? 1 : -1);
  Put(ways, n, At(centre + r * Octant(0), h), Vec3::Zero(), 0.0);
  Reset();
  return n;
}

bool Lean::NearLimit(const Wrist& wrist) const {
  const Eigen::Vector4d& l = config_.wrist_limits;
  if (l.isZero()) return false;
  const double d4 = wrist.j4 - last_wrist_.j4;
  const double d6 = wrist.j6 - last_wrist_.j6;
  return (wrist.j4 < l(0) + kJointMargin && d4 < 0.0) ||
         (wrist.j4 > l(1) - kJointMargin && d4 > 0.0) ||
         (wrist.j6 < l(2) + kJointMargin && d6 < 0.0) ||
         (wrist.j6 > l(3) - kJointMargin && d6 > 0.0);
}

Vec3 Lean::FarSide(const Eigen::Vector2d& centre, double z) {
  SetOctants(centre);
  return At(centre + config_.arc_radius * Octant(kFar), z);
}

void Lean::Track(const Vec3& tip, const Eigen::Vector2d& centre, const Wrist& wrist) {
  if (!leaned_) return;
  const bool near_limit = NearLimit(wrist);
  last_wrist_ = wrist;
  const Eigen::Vector2d from = tip.head<2>() - centre;
  if (from.norm() < 1e-3) return;
  const Eigen::Vector2d d = from / from.norm();
  const double turned = phi_track_ + TurnBetween(At(last_dir_, 0.0), At(d, 0.0));
  const double step = turned - phi_track_;
  last_dir_ = d;
  phi_track_ = turned;
  if (holding_) {
    // Held until the tip comes back before where the hold began.
    if ((turned - hold_phi_) * hold_sense_ > 0.0) return;
    holding_ = false;
  } else if (near_limit && step != 0.0) {
    holding_ = true;
    hold_phi_ = phi_;
    hold_sense_ = step > 0.0 ? 1.0 : -1.0;
    return;
  }
  if (std::abs(turned) > kPi + kOverTurn) return;  // held past the circle's end
  phi_ = turned;
  tilt_ = TiltAt(d);
}

double Lean::SpeedCap(const Vec3& tip, const Eigen::Vector2d& centre, double guard_rate) const {
  if (!leaned_) return 0.0;
  const double r = (tip.head<2>() - centre).norm();
  const double rate =
      guard_rate > 0.0 ? std::fmin(config_.turn_rate, guard_rate) : config_.turn_rate;
  return std::fmax(rate * r / config_.lean, kLeastSpeedCap);
}

}  // namespace tactus::explore
