#include "hal/sim/csg.h"

#include <cmath>

namespace tactus::sim {
namespace {

bool IsPrimitive(CsgKind k) { return k < CsgKind::kUnion; }

// The exact distance for a solid that is the intersection of two slabs-like conditions on
// orthogonal variables (a cylinder's radius and height): inside, the larger; outside, the
// Euclidean norm of the positive parts.
double Combine2(double across, double along) {
  return std::fmin(std::fmax(across, along), 0.0) +
         std::hypot(std::fmax(across, 0.0), std::fmax(along, 0.0));
}

}  // namespace

const char* CsgKindName(CsgKind kind) {
  switch (kind) {
    case CsgKind::kSphere:
      return "sphere";
    case CsgKind::kBox:
      return "box";
    case CsgKind::kCylinder:
      return "cylinder";
    case CsgKind::kEllipticCylinder:
      return "elliptic_cylinder";
    case CsgKind::kEllipsoid:
      return "ellipsoid";
    case CsgKind::kFrustum:
      return "frustum";
    case CsgKind::kTorus:
      return "torus";
    case CsgKind::kCapsule:
      return "capsule";
    case CsgKind::kUnion:
      return "union";
    case CsgKind::kDifference:
      return "difference";
    case CsgKind::kIntersection:
      return "intersection";
  }
  return "unknown";
}

double EvaluatePrimitive(const CsgNode& n, const Vec3& p) {
  switch (n.kind) {
    case CsgKind::kSphere:
      return p.norm() - n.a;
    case CsgKind::kBox: {
      const Vec3 q = p.cwiseAbs() - (Vec3(n.a, n.b, n.c) - Vec3::Constant(n.d));
      return q.cwiseMax(0.0).norm() + std::fmin(q.maxCoeff(), 0.0) - n.d;
    }
    case CsgKind::kCylinder:
      return Combine2(std::hypot(p.x(), p.y()) - n.a, std::abs(p.z()) - n.b);
    case CsgKind::kEllipticCylinder: {
      // |grad| of the normalised radius is at most 1 / min(a, b).
      const double e = (std::hypot(p.x() / n.a, p.y() / n.b) - 1.0) * std::fmin(n.a, n.b);
      return Combine2(e, std::abs(p.z()) - n.c);
    }
    case CsgKind::kEllipsoid: {
      const double m = std::fmin(n.a, std::fmin(n.b, n.c));
      return (Vec3(p.x() / n.a, p.y() / n.b, p.z() / n.c).norm() - 1.0) * m;
    }
    case CsgKind::kFrustum: {
      const double slope = (n.a - n.b) / (2.0 * n.c);  // radius lost per metre of height
      const double r = 0.5 * (n.a + n.b) - slope * p.z();
      const double side = (std::hypot(p.x(), p.y()) - r) / std::sqrt(1.0 + slope * slope);
      return std::fmax(side, std::abs(p.z()) - n.c);
    }
    case CsgKind::kTorus:
      return std::hypot(std::hypot(p.x(), p.y()) - n.a, p.z()) - n.b;
    case CsgKind::kCapsule: {
      const double z = std::fmax(-n.a, std::fmin(n.a, p.z()));
      return std::sqrt(p.x() * p.x() + p.y() * p.y() + (p.z() - z) * (p.z() - z)) - n.b;
    }
    default:
      return 0.0;
  }
}

int CsgSolid::Add(CsgKind primitive, double a, double b, double c, const Vec3& centre,
                  const Mat3& rotation, double d) {
  const bool finite = std::isfinite(a) && std::isfinite(b) && std::isfinite(c) &&
                      std::isfinite(d) && centre.allFinite() && rotation.allFinite();
  bool ok = finite && IsPrimitive(primitive) && count_ < kMaxNodes && a >= 0.0 && b >= 0.0 &&
            c >= 0.0 && d >= 0.0 && (rotation * rotation.transpose()).isIdentity(1e-9);
  if (ok) {
    switch (primitive) {
      case CsgKind::kBox:
        ok = a > d && b > d && c > d;
        break;
      case CsgKind::kFrustum:
        ok = c > 0.0 && (a > 0.0 || b > 0.0);
        break;
      case CsgKind::kSphere:
        ok = a > 0.0;
        break;
      case CsgKind::kCapsule:
      case CsgKind::kTorus:
        ok = b > 0.0;
        break;
      default:  // cylinders and the ellipsoid
        ok = a > 0.0 && b > 0.0 && (primitive == CsgKind::kCylinder || c > 0.0);
        break;
    }
  }
  if (!ok) {
    refused_ = true;
    return -1;
  }
  CsgNode& n = nodes_[static_cast<std::size_t>(count_)];
  n = CsgNode{};
  n.kind = primitive;
  n.a = a;
  n.b = b;
  n.c = c;
  n.d = d;
  n.rotation = rotation;
  n.centre = centre;
  return count_++;
}

int CsgSolid::Combine(CsgKind operation, int left, int right) {
  if (IsPrimitive(operation) || count_ >= kMaxNodes || left < 0 || right < 0 || left >= count_ ||
      right >= count_) {
    refused_ = true;
    return -1;
  }
  CsgNode& n = nodes_[static_cast<std::size_t>(count_)];
  n = CsgNode{};
  n.kind = operation;
  n.left = static_cast<std::int16_t>(left);
  n.right = static_cast<std::int16_t>(right);
  return count_++;
}

Status CsgSolid::status() const {
  if (refused_) return Status::kInvalidArgument;
  if (count_ == 0) return Status::kNotEnoughData;
  return Status::kOk;
}

double CsgSolid::EvaluateNode(int i, const Vec3& p) const {
  const CsgNode& n = node(i);
  switch (n.kind) {
    case CsgKind::kUnion:
      return std::fmin(EvaluateNode(n.left, p), EvaluateNode(n.right, p));
    case CsgKind::kDifference:
      return std::fmax(EvaluateNode(n.left, p), -EvaluateNode(n.right, p));
    case CsgKind::kIntersection:
      return std::fmax(EvaluateNode(n.left, p), EvaluateNode(n.right, p));
    default:
      return EvaluatePrimitive(n, n.rotation.transpose() * (p - n.centre));
  }
}

double CsgSolid::Evaluate(const Vec3& p) const {
  if (count_ == 0) return 1.0;
  return std::fmax(EvaluateNode(count_ - 1, p), -p.z());
}

Bounds CsgSolid::NodeBox(int i) const {
  const CsgNode& n = node(i);
  if (n.kind == CsgKind::kUnion || n.kind == CsgKind::kIntersection) {
    const Bounds l = NodeBox(n.left), r = NodeBox(n.right);
    if (n.kind == CsgKind::kUnion) return {l.lower.cwiseMin(r.lower), l.upper.cwiseMax(r.upper)};
    return {l.lower.cwiseMax(r.lower), l.upper.cwiseMin(r.upper)};
  }
  if (n.kind == CsgKind::kDifference) return NodeBox(n.left);
  Vec3 half;
  switch (n.kind) {
    case CsgKind::kSphere:
      half = Vec3::Constant(n.a);
      break;
    case CsgKind::kBox:
    case CsgKind::kEllipsoid:
      half = Vec3(n.a, n.b, n.c);
      break;
    case CsgKind::kCylinder:
      half = Vec3(n.a, n.a, n.b);
      break;
    case CsgKind::kEllipticCylinder:
      half = Vec3(n.a, n.b, n.c);
      break;
    case CsgKind::kFrustum: {
      const double r = std::fmax(n.a, n.b);
      half = Vec3(r, r, n.c);
      break;
    }
    case CsgKind::kTorus:
      half = Vec3(n.a + n.b, n.a + n.b, n.b);
      break;
    default:  // capsule
      half = Vec3(n.b, n.b, n.a + n.b);
      break;
  }
  // The rotated box's extent along each world axis.
  const Vec3 extent = n.rotation.cwiseAbs() * half;
  return {n.centre - extent, n.centre + extent};
}

void CsgSolid::ScaleAndShift(double scale, const Vec3& shift) {
  for (int i = 0; i < count_; ++i) {
    CsgNode& n = nodes_[static_cast<std::size_t>(i)];
    if (!IsPrimitive(n.kind)) continue;
    n.a *= scale;
    n.b *= scale;
    n.c *= scale;
    n.d *= scale;
    n.centre = scale * n.centre + shift;
  }
}

Bounds CsgSolid::Box() const {
  if (count_ == 0) return {};
  Bounds b = NodeBox(count_ - 1);
  b.lower.z() = std::fmax(b.lower.z(), 0.0);
  return b;
}

}  // namespace tactus::sim
