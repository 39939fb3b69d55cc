#include "host/shadow_filter.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace tactus::host {
namespace {

using Vec2 = Eigen::Vector2d;

double SegmentDistance(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 d = b - a;
  const double len2 = d.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(d) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + t * d)).norm();
}

// A plane's section as its points were recorded: in order round the contour.
struct Section {
  std::vector<Vec2> points;
  double z_low = 1e9, z_high = -1e9;  // of the surface points
  bool closed = false;                // a loop: its inside is the object
};

bool Inside(const Section& s, const Vec2& p) {
  bool in = false;
  const std::size_t n = s.points.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Vec2& a = s.points[i];
    const Vec2& b = s.points[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) &&
        p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x())
      in = !in;
  }
  return in;
}

double Distance(const Section& s, const Vec2& p) {
  double best = 1e9;
  for (std::size_t i = 0; i + 1 < s.points.size(); ++i)
    best = std::fmin(best, SegmentDistance(p, s.points[i], s.points[i + 1]));
  if (s.points.size() == 1) best = (p - s.points[0]).norm();
  if (s.closed) best = std::fmin(best, SegmentDistance(p, s.points.back(), s.points.front()));
  return best;
}

}  // namespace

std::size_t WithdrawShadowed(std::vector<RecordedContact>& contacts,
                             std::vector<RecordedContact>& withdrawn, const ShadowOptions& o) {
  // Closing a loop: at least this many points, the last within this of the first.
  constexpr std::size_t kLoopPoints = 8;
  constexpr double kLoopGap = 0.010;  // m
  std::map<std::uint16_t, Section> sections;
  // The sweep's planes only: the top probe's and the host's touches are no section.
  const auto sweep_plane = [](std::uint16_t p) {
    return p != explore::Explorer::kTopPlane && p != explore::HostMission::kHostPlane;
  };
  for (const RecordedContact& c : contacts) {
    if (!sweep_plane(c.contact.plane)) continue;
    Section& s = sections[c.contact.plane];
    s.points.push_back(c.contact.point.head<2>());
    s.z_low = std::fmin(s.z_low, c.contact.point.z());
    s.z_high = std::fmax(s.z_high, c.contact.point.z());
  }
  for (auto& [plane, s] : sections)
    s.closed =
        s.points.size() >= kLoopPoints && (s.points.front() - s.points.back()).norm() < kLoopGap;
  const double reach = o.shaft_radius + o.margin;
  std::vector<RecordedContact> kept;
  kept.reserve(contacts.size());
  for (const RecordedContact& c : contacts) {
    bool shadowed = false;
    if (sweep_plane(c.contact.plane)) {
      const Vec2 axis = c.tip_centre.head<2>();
      const double low = c.tip_centre.z() + o.shaft_bottom, high = c.tip_centre.z() + o.shaft_top;
      for (const auto& [plane, s] : sections) {
        if (plane == c.contact.plane || s.z_high < low || s.z_low > high) continue;
        if ((s.closed && Inside(s, axis)) || Distance(s, axis) < reach) {
          shadowed = true;
          break;
        }
      }
      // The undercut's surface lies within the tip's radius of its tip centre, above it.
      for (const Vec3& u : o.undercut_tips) {
        if (shadowed) break;
        shadowed = u.z() + o.tip_radius >= low && u.z() <= high &&
                   (u.head<2>() - axis).norm() < reach + o.tip_radius;
      }
    }
    (shadowed ? withdrawn : kept).push_back(c);
  }
  const std::size_t n = contacts.size() - kept.size();
  contacts.swap(kept);
  return n;
}

}  // namespace tactus::host
