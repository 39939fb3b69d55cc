#include "hal/sim/objects.h"

#include <cmath>
#include <cstring>

namespace tactus::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kMm = 1e-3;

class ProfileWriter {
 public:
  ProfileWriter(ProfilePoint* out, std::size_t capacity) : out_(out), capacity_(capacity) {}
  // Adds (z, r) in millimetres, skipping a point that would not raise z.
  void Add(double z_mm, double r_mm) {
    if (count_ > 0 && !(z_mm * kMm > last_z_ + 1e-9)) return;
    if (count_ < capacity_ && out_ != nullptr) out_[count_] = {z_mm * kMm, r_mm * kMm};
    last_z_ = z_mm * kMm;
    ++count_;
  }
  // A convex quarter arc of radius a (mm) about (zc, rc), from angle t0 to t1 (rad, measured
  // from the +r axis towards +z).
  void Arc(double zc, double rc, double a, double t0, double t1, int steps) {
    for (int i = 0; i <= steps; ++i) {
      const double t = t0 + (t1 - t0) * i / steps;
      Add(zc + a * std::sin(t), rc + a * std::cos(t));
    }
  }
  std::size_t count() const { return count_; }

 private:
  ProfilePoint* out_;
  std::size_t capacity_;
  std::size_t count_ = 0;
  double last_z_ = 0.0;
};

}  // namespace

std::size_t BottleProfile(ProfilePoint* out, std::size_t capacity) {
  ProfileWriter w(out, capacity);
  // Base: 4 mm rounding into the 32.5 mm body.
  w.Arc(4.0, 28.5, 4.0, -kPi / 2.0, 0.0, 9);
  w.Add(125.0, 32.5);
  // Shoulder: a cosine from the body's 32.5 mm to the neck's 13.5 mm over 40 mm (its
  // tightest concave bend has a 17 mm radius, wider than the fingertip).
  for (int i = 1; i <= 40; ++i) {
    const double s = i / 40.0;
    w.Add(125.0 + 40.0 * s, 13.5 + 19.0 * (1.0 + std::cos(kPi * s)) / 2.0);
  }
  w.Add(173.0, 13.5);
  // The cap flares out 1 mm over 8 mm (again no bend tighter than the fingertip).
  for (int i = 1; i <= 8; ++i) {
    const double s = i / 8.0;
    w.Add(173.0 + 8.0 * s, 13.5 + (1.0 - std::cos(kPi * s)) / 2.0);
  }
  w.Add(195.5, 14.5);
  // The cap's top edge: 1.5 mm rounding into the flat top at 197 mm.
  w.Arc(195.5, 13.0, 1.5, 0.0, kPi / 2.0, 6);
  return w.count();
}

BuiltinObjects::BuiltinObjects()
    : sphere_(0.040, Vec3::Zero()), box_(Vec3(0.040, 0.030, 0.050), 0.008) {
  ProfilePoint points[ProfileShape::kMaxPoints];
  const std::size_t n = BottleProfile(points, ProfileShape::kMaxPoints);
  static_cast<void>(bottle_.Set(points, n));
  const ProfilePoint cylinder[] = {{0.0, 0.035}, {0.120, 0.035}};
  static_cast<void>(cylinder_.Set(cylinder, 2));
  const ProfilePoint cone[] = {{0.0, 0.040}, {0.090, 0.0}};
  static_cast<void>(cone_.Set(cone, 2));
}

const char* BuiltinObjects::Name(std::size_t i) {
  static const char* const kNames[kCount] = {"bottle", "sphere", "cylinder", "rounded_box", "cone"};
  return i < kCount ? kNames[i] : nullptr;
}

const Shape* BuiltinObjects::Find(const char* name) const {
  if (name == nullptr) return nullptr;
  const Shape* shapes[kCount] = {&bottle_, &sphere_, &cylinder_, &box_, &cone_};
  for (std::size_t i = 0; i < kCount; ++i) {
    if (std::strcmp(name, Name(i)) == 0) return shapes[i];
  }
  return nullptr;
}

const ProfileShape* BuiltinObjects::FindProfile(const char* name) const {
  const Shape* shape = Find(name);
  for (const ProfileShape* p : {&bottle_, &cylinder_, &cone_}) {
    if (shape == p) return p;
  }
  return nullptr;
}

SurfaceQuery Scene::QueryObject(const Vec3& world) const {
  if (shape_ == nullptr) return {1e9, Vec3::UnitZ()};
  SurfaceQuery q = shape_->Query(object_from_world_ * world);
  q.normal = world_from_object_.linear() * q.normal;
  return q;
}

SurfaceQuery Scene::QueryTable(const Vec3& world) const {
  if (!has_table) return {1e9, Vec3::UnitZ()};
  return {world.z() - table_z, Vec3::UnitZ()};
}

double Scene::ObjectBoundDistance(const Vec3& world) const {
  if (shape_ == nullptr) return 1e9;
  return shape_->Box().DistanceTo(object_from_world_ * world);
}

}  // namespace tactus::sim
