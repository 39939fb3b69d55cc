#include "hal/sim/shape_generator.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "common/random.h"

namespace tactus::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kMm = 1e-3;
// Flat bases reach this far below the table, so the table's plane cuts them cleanly; round
// bottoms are sunk by a fraction of a millimetre to a small flat foot.
constexpr double kBelow = 1.0 * kMm;
constexpr double kBig = 0.5;  // m, half extent of the boxes that stand for half-spaces

Mat3 AboutX(double a) { return Eigen::AngleAxisd(a, Vec3::UnitX()).toRotationMatrix(); }
Mat3 AboutY(double a) { return Eigen::AngleAxisd(a, Vec3::UnitY()).toRotationMatrix(); }
Mat3 AboutZ(double a) { return Eigen::AngleAxisd(a, Vec3::UnitZ()).toRotationMatrix(); }

// Adds primitives in a frame (rotation, then translation) of the solid's.
struct Builder {
  CsgSolid& solid;
  Random& random;
  Mat3 rotation = Mat3::Identity();
  Vec3 origin = Vec3::Zero();

  double Mm(double lo, double hi) { return random.Uniform(lo, hi) * kMm; }
  bool Chance(double p) { return random.Uniform() < p; }
  int Prim(CsgKind kind, double a, double b, double c, const Vec3& centre,
           const Mat3& turn = Mat3::Identity(), double d = 0.0) {
    return solid.Add(kind, a, b, c, origin + rotation * centre, rotation * turn, d);
  }
  // A cylinder (or frustum) on the z axis from z0 to z1.
  int Cylinder(double r, double z0, double z1) {
    return Prim(CsgKind::kCylinder, r, 0.5 * (z1 - z0), 0.0, {0.0, 0.0, 0.5 * (z0 + z1)});
  }
  int Frustum(double r0, double r1, double z0, double z1) {
    return Prim(CsgKind::kFrustum, r0, r1, 0.5 * (z1 - z0), {0.0, 0.0, 0.5 * (z0 + z1)});
  }
  int Below(double z) { return Prim(CsgKind::kBox, kBig, kBig, kBig, {0.0, 0.0, z - kBig}); }
  int Above(double z) { return Prim(CsgKind::kBox, kBig, kBig, kBig, {0.0, 0.0, z + kBig}); }
  int Intersect(int a, int b) { return solid.Combine(CsgKind::kIntersection, a, b); }
  int Union(int a, int b) { return solid.Union(a, b); }
  int Minus(int a, int b) { return solid.Difference(a, b); }
};

// The frustum's radius at z, from its radii r0 at z0 and r1 at z1.
double RadiusAt(double r0, double z0, double r1, double z1, double z) {
  return r0 + (r1 - r0) * (z - z0) / (z1 - z0);
}

void Mug(Builder& b) {
  const double r = b.Mm(28, 45), h = b.Mm(70, 115), wall = b.Mm(3, 6), floor = b.Mm(4, 8);
  const int outer = b.Cylinder(r, -kBelow, h);
  const int inner = b.Cylinder(r - wall, floor, h + 10 * kMm);
  // A torus handle in the xz plane, half inside the wall (the cavity is cut out after).
  const double tube = b.Mm(3.5, 6.5);
  double ring = b.Mm(14, 28);
  double zc = b.random.Uniform(0.35, 0.65) * h;
  ring = std::fmin(ring, std::fmin(zc - tube - 4 * kMm, h - zc - tube - 3 * kMm));
  ring = std::fmax(ring, tube + 4 * kMm);
  zc = std::clamp(zc, ring + tube + 3 * kMm, h - ring - tube - 2 * kMm);
  const double reach = b.random.Uniform(0.25, 0.7) * ring;
  const int handle =
      b.Prim(CsgKind::kTorus, ring, tube, 0.0, {r + reach, 0.0, zc}, AboutX(kPi / 2));
  b.Minus(b.Union(outer, handle), inner);
}

void Bowl(Builder& b) {
  const double rs = b.Mm(40, 68), wall = b.Mm(3, 6);
  const bool footed = b.Chance(0.6);
  const double foot = footed ? b.Mm(3, 10) : 0.0;
  const double zc = rs + foot - (footed ? 0.0 : 1.5 * kMm);
  const double rim = zc + rs * b.random.Uniform(-0.3, 0.55);
  const int outer = b.Prim(CsgKind::kSphere, rs, 0.0, 0.0, {0.0, 0.0, zc});
  const int inner = b.Prim(CsgKind::kSphere, rs - wall, 0.0, 0.0, {0.0, 0.0, zc});
  int bowl = b.Intersect(b.Minus(outer, inner), b.Below(rim));
  if (footed) {
    const double rf = b.random.Uniform(0.35, 0.6) * rs;
    bowl = b.Union(bowl, b.Cylinder(rf, -kBelow, foot + 2 * kMm));
  }
}

void Cup(Builder& b) {
  const double rb = b.Mm(18, 35), rt = rb + b.Mm(6, 30), h = b.Mm(60, 130);
  const double wall = b.Mm(2.5, 5), floor = b.Mm(3, 8);
  const int outer = b.Frustum(rb, rt, -kBelow, h);
  // The cavity: the outer cone offset inwards by the wall (along the normal).
  const double slope = (rt - rb) / (h + kBelow);
  const double in = wall * std::sqrt(1.0 + slope * slope);
  const double top = h + 10 * kMm;
  const int inner = b.Frustum(RadiusAt(rb, -kBelow, rt, h, floor) - in,
                              RadiusAt(rb, -kBelow, rt, h, top) - in, floor, top);
  b.Minus(outer, inner);
}

void Bottle(Builder& b) {
  const bool elliptic = b.Chance(0.3);
  const double rb = b.Mm(24, 42), body = b.Mm(50, 115);
  const double neck_r = b.Mm(7, 15), shoulder = b.Mm(8, 40), neck = b.Mm(12, 45);
  int s = elliptic ? b.Prim(CsgKind::kEllipticCylinder, rb, rb * b.random.Uniform(0.6, 0.9),
                            0.5 * (body + kBelow), {0.0, 0.0, 0.5 * (body - kBelow)})
                   : b.Cylinder(rb, -kBelow, body);
  s = b.Union(s, b.Frustum(rb, neck_r, body - 0.5 * kMm, body + shoulder));
  const double top = body + shoulder + neck;
  s = b.Union(s, b.Cylinder(neck_r, body + shoulder - 1.0 * kMm, top));
  // The lip: a band or a rounded bead, slightly wider than the neck.
  const double lip = b.Mm(1.5, 4.5);
  if (b.Chance(0.5)) {
    s = b.Union(s, b.Cylinder(neck_r + lip, top - b.Mm(2, 6), top));
  } else {
    const double bead = 0.5 * lip + 1.0 * kMm;
    s = b.Union(s, b.Prim(CsgKind::kTorus, neck_r + lip - bead, bead, 0.0, {0.0, 0.0, top - bead}));
  }
  // Sometimes a collar half way up the neck.
  if (b.Chance(0.4)) {
    s = b.Union(s, b.Prim(CsgKind::kTorus, neck_r, b.Mm(1.5, 3), 0.0,
                          {0.0, 0.0, body + shoulder + 0.5 * neck}));
  }
}

// Two half-ellipsoids joined at their common equator (radius a), the pointed half down.
void EggPieces(Builder& b, double a, double up, double down) {
  const int upper = b.Intersect(b.Prim(CsgKind::kEllipsoid, a, a, up, Vec3::Zero()), b.Above(0.0));
  const int lower =
      b.Intersect(b.Prim(CsgKind::kEllipsoid, a, a, down, Vec3::Zero()), b.Below(0.0));
  b.Union(upper, lower);
}

void Egg(Builder& b) {
  const double a = b.Mm(18, 36), up = a * b.random.Uniform(1.0, 1.35);
  const double down = a * b.random.Uniform(1.15, 1.75), sink = b.Mm(0.5, 2.0);
  if (b.Chance(0.55)) {  // on its narrow end
    b.origin = Vec3(0.0, 0.0, down - sink);
  } else {  // on its side
    b.origin = Vec3(0.0, 0.0, a - sink);
    b.rotation = AboutX(kPi / 2) * AboutY(b.random.Uniform(-0.3, 0.3));
  }
  EggPieces(b, a, up, down);
}

void Vase(Builder& b) {
  const double rb = b.Mm(25, 46), cb = rb * b.random.Uniform(0.8, 1.3);
  const double waist = std::fmax(b.Mm(9, 12), b.random.Uniform(0.25, 0.55) * rb);
  const double zw = 2.0 * cb - b.Mm(2, 10) + b.Mm(0, 25);
  const double flare = b.Mm(15, 50), rt = waist + b.Mm(10, 35);
  int s = b.Prim(CsgKind::kEllipsoid, rb, rb, cb, {0.0, 0.0, cb - 1.5 * kMm});
  s = b.Union(s, b.Cylinder(waist, cb, zw + 1.0 * kMm));
  const int top = b.Frustum(waist, rt, zw, zw + flare);
  s = b.Union(s, top);
  if (b.Chance(0.6)) {  // an open top: the flare hollowed
    const double wall = b.Mm(2.5, 4);
    const double slope = (rt - waist) / flare;
    const double in = wall * std::sqrt(1.0 + slope * slope);
    const double z0 = zw + b.Mm(4, 10), z1 = zw + flare + 10 * kMm;
    b.Minus(s, b.Frustum(RadiusAt(waist, zw, rt, zw + flare, z0) - in,
                         RadiusAt(waist, zw, rt, zw + flare, z1) - in, z0, z1));
  }
}

void Overhang(Builder& b) {
  const double round = b.Chance(0.5) ? 0.0 : b.Mm(0.3, 2.0);
  const double bx = b.Mm(12, 25), by = b.Mm(12, 25), h = b.Mm(35, 100);
  const double slab = b.Mm(8, 25), reach = b.Mm(12, 40);
  auto box = [&](double hx, double hy, double z0, double z1, double x) {
    return b.Prim(CsgKind::kBox, hx, hy, 0.5 * (z1 - z0), {x, 0.0, 0.5 * (z0 + z1)},
                  Mat3::Identity(),
                  std::fmin(round, 0.9 * std::fmin(hx, std::fmin(hy, 0.5 * (z1 - z0)))));
  };
  int s = box(bx, by, -kBelow, h, 0.0);
  const double variant = b.random.Uniform();
  if (variant < 0.4) {  // L: reaches out over one side
    s = b.Union(s, box(bx + 0.5 * reach, by, h - slab, h, 0.5 * reach));
  } else if (variant < 0.7) {  // T: over both sides
    s = b.Union(s, box(bx + reach, by + b.Mm(0, 10), h - slab, h, 0.0));
  } else {  // C: a foot plate, the column at one side, the slab over the foot
    const double plate = b.Mm(6, 15);
    s = b.Union(s, box(bx + 0.5 * reach, by, -kBelow, plate, 0.5 * reach));
    s = b.Union(s, box(bx + 0.5 * reach, by, h - slab, h, 0.5 * reach));
  }
}

void Mushroom(Builder& b) {
  const double foot = b.Mm(3, 10), rf = b.Mm(18, 35);
  const double stem = b.Mm(4, 9), h = b.Mm(35, 100);
  int s = b.Cylinder(rf, -kBelow, foot);
  const double tilt = b.random.Uniform(-0.25, 0.25);
  const Vec3 axis = AboutY(tilt) * Vec3::UnitZ();
  const double len = h / std::cos(tilt);
  s = b.Union(s, b.Prim(CsgKind::kCapsule, 0.5 * len, stem, 0.0, 0.5 * len * axis, AboutY(tilt)));
  const Vec3 top = len * axis;
  const double cap = b.Mm(22, 55);
  if (b.Chance(0.6)) {
    const double thick = b.Mm(6, 22);
    s = b.Union(s, b.Prim(CsgKind::kEllipsoid, cap, cap * b.random.Uniform(0.7, 1.0), thick,
                          top + Vec3(0.0, 0.0, 0.3 * thick)));
  } else {
    const double thick = b.Mm(4, 12);
    s = b.Union(s, b.Prim(CsgKind::kCylinder, cap, 0.5 * thick, 0.0,
                          top + Vec3(0.0, 0.0, 0.5 * thick - 1.0 * kMm)));
  }
}

Mat3 RandomRotation(Random& r) {
  const Vec3 axis = Vec3(r.Normal(), r.Normal(), r.Normal()).normalized();
  return Eigen::AngleAxisd(r.Uniform(0.0, kPi), axis).toRotationMatrix();
}

// A random primitive of size about `size`, centred at `at`.
int RandomPrimitive(Builder& b, double size, const Vec3& at, const Mat3& turn) {
  const double s1 = size * b.random.Uniform(0.6, 1.0), s2 = size * b.random.Uniform(0.4, 1.0),
               s3 = size * b.random.Uniform(0.4, 1.0);
  switch (static_cast<int>(b.random.Uniform(0.0, 6.0))) {
    case 0:
      return b.Prim(CsgKind::kSphere, s1, 0.0, 0.0, at);
    case 1:
      return b.Prim(CsgKind::kBox, s1, s2, s3, at, turn,
                    b.Chance(0.5) ? 0.0 : 0.3 * std::fmin(s2, s3));
    case 2:
      return b.Prim(CsgKind::kEllipsoid, s1, s2, s3, at, turn);
    case 3:
      return b.Prim(CsgKind::kCylinder, s2, s1, 0.0, at, turn);
    case 4:
      return b.Prim(CsgKind::kCapsule, s1, std::fmax(0.3 * s2, 4 * kMm), 0.0, at, turn);
    default:
      return b.Prim(CsgKind::kFrustum, s2, 0.3 * s3, s1, at, turn);
  }
}

// A point where the solid is negative (inside) or near its surface, by rejection in its box.
bool SamplePoint(const CsgSolid& solid, Random& r, double lo, double hi, Vec3& out) {
  const Bounds box = solid.Box();
  for (int k = 0; k < 400; ++k) {
    const Vec3 p(r.Uniform(box.lower.x(), box.upper.x()), r.Uniform(box.lower.y(), box.upper.y()),
                 r.Uniform(box.lower.z(), box.upper.z()));
    const double f = solid.Evaluate(p);
    if (f >= lo && f <= hi) {
      out = p;
      return true;
    }
  }
  return false;
}

void Blob(Builder& b) {
  const int parts = 2 + static_cast<int>(b.random.Uniform(0.0, 4.0));
  const double size = b.Mm(15, 35);
  // The first part stands on the table.
  int s = RandomPrimitive(b, size, Vec3::Zero(), Mat3::Identity());
  const Bounds first = b.solid.Box();
  b.solid.ScaleAndShift(1.0, Vec3(0.0, 0.0, -first.lower.z() - kBelow));
  for (int i = 1; i < parts; ++i) {
    Vec3 at;
    if (!SamplePoint(b.solid, b.random, -1.0, -2.0 * kMm, at)) break;
    at.z() = std::fmax(at.z(), 3.0 * kMm);
    s = b.Union(s, RandomPrimitive(b, b.Mm(10, 30), at, RandomRotation(b.random)));
  }
  const int cuts = static_cast<int>(b.random.Uniform(0.0, 3.0));
  for (int i = 0; i < cuts; ++i) {
    Vec3 at;
    if (!SamplePoint(b.solid, b.random, -3.0 * kMm, 3.0 * kMm, at)) break;
    s = b.Minus(s, RandomPrimitive(b, b.Mm(7, 18), at, RandomRotation(b.random)));
  }
}

void Ring(Builder& b) {
  const double major = b.Mm(22, 48), minor = b.Mm(5, 14), sink = b.Mm(0.5, 1.5);
  if (b.Chance(0.65)) {  // lying on the table
    b.Prim(CsgKind::kTorus, major, minor, 0.0, {0.0, 0.0, minor - sink});
  } else {  // standing on its edge: a hole above the table
    b.Prim(CsgKind::kTorus, major, minor, 0.0, {0.0, 0.0, major + minor - sink},
           AboutX(kPi / 2) * AboutZ(0.0));
  }
}

void Prism(Builder& b) {
  const double h = b.Mm(40, 140), round = b.Chance(0.6) ? 0.0 : b.Mm(0.3, 1.5);
  const double variant = b.random.Uniform();
  if (variant < 0.45) {  // a star or a cross: rotated boxes
    const int arms = 2 + static_cast<int>(b.random.Uniform(0.0, 2.0));
    int s = -1;
    for (int i = 0; i < arms; ++i) {
      const double hx = b.Mm(20, 45), hy = b.Mm(5, 14);
      const int arm =
          b.Prim(CsgKind::kBox, hx, hy, 0.5 * (h + kBelow), {0.0, 0.0, 0.5 * (h - kBelow)},
                 AboutZ(kPi * i / arms + b.random.Uniform(-0.2, 0.2)), std::fmin(round, 0.9 * hy));
      s = s < 0 ? arm : b.Union(s, arm);
    }
  } else if (variant < 0.75) {  // an elliptic cylinder with a sharp top edge
    b.Prim(CsgKind::kEllipticCylinder, b.Mm(20, 55), b.Mm(10, 32), 0.5 * (h + kBelow),
           {0.0, 0.0, 0.5 * (h - kBelow)});
  } else {  // a channel standing up: a box with a slot down one side
    const double hx = b.Mm(20, 40), hy = b.Mm(15, 35), slot = b.Mm(11, 0.8 * hy / kMm);
    const int block = b.Prim(CsgKind::kBox, hx, hy, 0.5 * (h + kBelow),
                             {0.0, 0.0, 0.5 * (h - kBelow)}, Mat3::Identity(), round);
    const double depth = b.random.Uniform(0.4, 0.9) * 2.0 * hx;
    b.Minus(block, b.Prim(CsgKind::kBox, 0.5 * depth + 2 * kMm, 0.5 * slot, h,
                          {hx - 0.5 * depth + 2 * kMm, 0.0, 0.5 * h + b.Mm(3, 10)}));
  }
}

// Centres the solid's box on the origin (horizontally) and scales it down into the limits.
void Fit(CsgSolid& solid, const GeneratorLimits& limits) {
  Bounds box = solid.Box();
  const Vec3 centre = 0.5 * (box.lower + box.upper);
  solid.ScaleAndShift(1.0, Vec3(-centre.x(), -centre.y(), 0.0));
  box = solid.Box();
  const double radius = std::hypot(std::fmax(-box.lower.x(), box.upper.x()),
                                   std::fmax(-box.lower.y(), box.upper.y()));
  const double scale =
      std::fmin(1.0, std::fmin(limits.max_radius / radius, limits.max_height / box.upper.z()));
  if (scale < 1.0) solid.ScaleAndShift(scale, Vec3::Zero());
}

constexpr const char* kNames[] = {"mug",      "bowl",     "cup",  "bottle", "egg",  "vase",
                                  "overhang", "mushroom", "blob", "ring",   "prism"};
static_assert(std::size(kNames) == static_cast<std::size_t>(ShapeFamily::kCount));

}  // namespace

const char* FamilyName(ShapeFamily family) {
  const auto i = static_cast<std::size_t>(family);
  return i < std::size(kNames) ? kNames[i] : "unknown";
}

Status FamilyFromName(const char* name, ShapeFamily& family) {
  for (std::size_t i = 0; i < std::size(kNames); ++i) {
    if (std::strcmp(name, kNames[i]) == 0) {
      family = static_cast<ShapeFamily>(i);
      return Status::kOk;
    }
  }
  return Status::kInvalidArgument;
}

Status GenerateShape(std::uint64_t seed, const GeneratorLimits& limits, GeneratedShape& out) {
  Random r(seed ^ 0xC5A1'6E0B'0B1E'C7ull);
  const auto family = static_cast<ShapeFamily>(
      static_cast<int>(r.Uniform(0.0, static_cast<double>(ShapeFamily::kCount))));
  return GenerateShape(seed, family, limits, out);
}

Status GenerateShape(std::uint64_t seed, ShapeFamily family, const GeneratorLimits& limits,
                     GeneratedShape& out) {
  if (family >= ShapeFamily::kCount || !(limits.max_radius > 0.0) || !(limits.max_height > 0.0))
    return Status::kInvalidArgument;
  out.solid.Clear();
  out.family = family;
  out.seed = seed;
  Random r(seed * 0x9E37'79B9'7F4A'7C15ull + static_cast<std::uint64_t>(family) + 1);
  Builder b{out.solid, r};
  switch (family) {
    case ShapeFamily::kMug:
      Mug(b);
      break;
    case ShapeFamily::kBowl:
      Bowl(b);
      break;
    case ShapeFamily::kCup:
      Cup(b);
      break;
    case ShapeFamily::kBottle:
      Bottle(b);
      break;
    case ShapeFamily::kEgg:
      Egg(b);
      break;
    case ShapeFamily::kVase:
      Vase(b);
      break;
    case ShapeFamily::kOverhang:
      Overhang(b);
      break;
    case ShapeFamily::kMushroom:
      Mushroom(b);
      break;
    case ShapeFamily::kBlob:
      Blob(b);
      break;
    case ShapeFamily::kRing:
      Ring(b);
      break;
    case ShapeFamily::kPrism:
      Prism(b);
      break;
    case ShapeFamily::kCount:
      break;
  }
  const Status s = out.solid.status();
  if (s != Status::kOk) return s;
  Fit(out.solid, limits);
  return Status::kOk;
}

}  // namespace tactus::sim
