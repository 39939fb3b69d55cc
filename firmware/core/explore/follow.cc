#include "firmware/core/explore/follow.h"

#include <cmath>

namespace tactus::explore {
namespace {

constexpr double kTwoPi = 2.0 * 3.14159265358979323846;

}  // namespace

Status FollowConfig::Validate() const {
  const double positive[] = {
      gains.setpoint_n, gains.proportional,   gains.integral,    gains.reference_stiffness,
      tangent_speed,    curvature_radius_ref, record_spacing,    record_force_band,
      close_distance,   undercut_normal_z,    top_face_normal_z, weak_contact_n,
      weak_contact_s};
  for (double v : positive) {
    if (!std::isfinite(v)) return Status::kNotFinite;
    if (v <= 0.0) return Status::kInvalidArgument;
  }
  const double non_negative[] = {jump_floor_n, jump_stiffness_margin, jump_settle_s};
  for (double v : non_negative) {
    if (!std::isfinite(v)) return Status::kNotFinite;
    if (v < 0.0) return Status::kInvalidArgument;
  }
  if (record_settle_cycles < 0) return Status::kInvalidArgument;
  return Status::kOk;
}

Status Follow::Configure(const FollowConfig& config) {
  const Status s = config.Validate();
  if (s != Status::kOk) return s;
  config_ = config;
  undercut_normal_z_ = config.undercut_normal_z;
  speed_cap_ = 0.0;
  force_loop_.set_gains(config.gains);
  return Status::kOk;
}

void Follow::BeginPlane(const Vec3& tip, int sense) {
  sense_ = sense < 0 ? -1 : 1;
  leaning_cycles_ = 0;
  first_follow_ = tip;
  turned_ = 0.0;
  travel_since_record_ = config_.record_spacing;
  curvature_ = 0.0;
  force_loop_.Reset();
  bend_turn_ = 0.0;
  bend_travel_ = 0.0;
}

void Follow::Resume(const Vec3& tip, const Vec3& tip_normal, int top_face_cycles) {
  lost_cycles_ = 0;
  settled_cycles_ = 0;
  top_face_cycles_ = top_face_cycles;
  weak_s_ = 0.0;
  follow_s_ = 0.0;
  const Vec3 u = Horizontal(-tip_normal);
  if (u.norm() > 1e-6) last_normal_ = u.normalized();
  last_tip_ = tip;
}

bool Follow::ReadingJumped(const ExplorerInputs& in, double stiffness) {
  if (config_.jump_floor_n <= 0.0) return false;  // off
  const double threshold = config_.jump_floor_n + config_.jump_stiffness_margin * stiffness *
                                                      in.commanded_velocity.norm() *
                                                      in.force_step_s;
  const double fraction = in.force_step_n / threshold;
  largest_step_fraction_ = std::fmax(largest_step_fraction_, fraction);
  return fraction > 1.0;
}

Follow::Progress Follow::Update(const ExplorerInputs& in, double stiffness, double plane_z) {
  record_ = false;
  velocity_ = Vec3::Zero();
  if (!in.in_contact) return ++lost_cycles_ >= kLostCycles ? Progress::kLost : Progress::kFollowing;
  lost_cycles_ = 0;
  follow_s_ += in.dt;
  // Before anything is recorded from a new reading.
  if (follow_s_ > config_.jump_settle_s && ReadingJumped(in, stiffness))
    return Progress::kReadingJumped;
  const bool solved = in.contact_status == Status::kOk;
  const double fn = solved ? in.normal_force : in.force.norm();
  weak_s_ = fn < config_.weak_contact_n ? weak_s_ + in.dt : 0.0;
  if (weak_s_ >= config_.weak_contact_s) return Progress::kFaint;
  // Sliding onto a face that looks up: this plane runs over the object's top here.
  top_face_cycles_ = solved && fn >= config_.weak_contact_n &&
                             std::abs(in.tip_normal.z()) > config_.top_face_normal_z
                         ? top_face_cycles_ + 1
                         : 0;
  if (top_face_cycles_ >= kTopFaceCycles) return Progress::kTopFace;
  // The normal from a faint force is its noise's direction: the follow keeps the last firm
  // one (explore_property --seed 1200, a stiff rounded box: 9.82 N when the follow turned
  // to the noise after a near loss of contact, 3.81 N with this).
  if (solved && fn >= config_.weak_contact_n) {
    if (in.tip_normal.z() > config_.undercut_normal_z) ++leaning_cycles_;
    const Vec3 u = Horizontal(-in.tip_normal);
    if (u.norm() > 1e-3) {
      const Vec3 un = u.normalized();
      const double turn = TurnBetween(last_normal_, un);
      turned_ += turn;
      last_normal_ = un;
      bend_turn_ += turn;
      bend_travel_ += Horizontal(in.tip - last_tip_).norm();
      if (bend_travel_ >= kBendTravel) {
        curvature_ = std::abs(bend_turn_) / bend_travel_;
        bend_turn_ = 0.0;
        bend_travel_ = 0.0;
      }
    }
  }
  travel_since_record_ += Horizontal(in.tip - last_tip_).norm();
  last_tip_ = in.tip;

  // The force regulated along the normal, the tangent speed slowed on tight curves and while
  // the force is far from its setpoint, and the plane's z held.
  const double vn = force_loop_.Update(fn, in.dt, stiffness);
  const double error = force_loop_.error();
  double speed = config_.tangent_speed;
  const double bend = curvature_ * config_.curvature_radius_ref;
  if (bend > 1.0) speed /= bend;
  speed *= force_loop_.TangentShare();
  if (speed_cap_ > 0.0) speed = std::fmin(speed, speed_cap_);
  Vec3 tangent = Vec3::UnitZ().cross(last_normal_);
  if (sense_ < 0) tangent = -tangent;
  const double vz = ForceLoop::HeightSpeed(plane_z, in.commanded.z());
  velocity_ = speed * tangent + vn * last_normal_ + vz * Vec3::UnitZ();

  // Recorded once the force has stayed in its band for a while: a settling force tilts the
  // normal estimate (friction changing between stick and slip).
  const bool in_band = solved &&
                       std::abs(error) < config_.record_force_band * config_.gains.setpoint_n &&
                       in.tip_normal.z() <= undercut_normal_z_;
  settled_cycles_ = in_band ? settled_cycles_ + 1 : 0;
  if (in_band && settled_cycles_ >= config_.record_settle_cycles &&
      travel_since_record_ >= config_.record_spacing) {
    record_ = true;
    travel_since_record_ = 0.0;
  }
  const double home = Horizontal(in.tip - first_follow_).norm();
  const double turned = sense_ * turned_;
  if ((turned >= kTwoPi - kCloseTurnShort && home < config_.close_distance) ||
      turned >= kTwoPi + kCloseTurnOver)
    return Progress::kRound;
  return Progress::kFollowing;
}

}  // namespace tactus::explore
