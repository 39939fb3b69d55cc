// Random objects for the property runs and for users (`tactus object --seed N`): solids built
// from primitives by union and difference (hal/sim/csg.h) in families chosen to be hard for
// a fingertip: handles, overhangs, undercuts, open containers, necks with lips, sharp edges,
// thin stems, elliptical and non-convex sections. Each seed gives one object, the same on
// every platform (common/random.h); the family can be fixed or drawn. Sizes fit the
// explorer's envelope round the object's origin (GeneratorLimits); the solid stands on
// z = 0, sunk a fraction of a millimetre so that it has a foot.
#pragma once

#include <cstdint>

#include "common/status.h"
#include "hal/sim/csg.h"

namespace tactus::sim {

enum class ShapeFamily : std::uint8_t {
  kMug,       // a cylindrical cup with a torus handle
  kBowl,      // a spherical shell cut at its rim, on a foot: wider above than below
  kCup,       // a conical tumbler, open, wider at the top
  kBottle,    // body, shoulder, neck, and a lip wider than the neck
  kEgg,       // two half-ellipsoids, on its narrow end or lying on its side
  kVase,      // a round body, a waist, a flared and open top
  kOverhang,  // a block with a slab on top that reaches out over one side
  kMushroom,  // a thin stem on a foot under a wide cap
  kBlob,      // 2-5 random primitives in union, with 0-2 cut away
  kRing,      // a torus lying on the table
  kPrism,     // rotated boxes or an elliptic cylinder: sharp-edged, non-convex sections
  kCount,
};

const char* FamilyName(ShapeFamily family);
// kInvalidArgument for an unknown name.
Status FamilyFromName(const char* name, ShapeFamily& family);

struct GeneratorLimits {
  double max_radius = 0.068;   // m, of the solid's box corners from the origin (horizontal)
  double max_height = 0.200;   // m
  double min_feature = 0.003;  // m, the thinnest wall or stem
};

struct GeneratedShape {
  CsgSolid solid;
  ShapeFamily family = ShapeFamily::kBlob;
  std::uint64_t seed = 0;
};

// The family drawn from the seed, then the object.
Status GenerateShape(std::uint64_t seed, const GeneratorLimits& limits, GeneratedShape& out);
// The given family's object for the seed.
Status GenerateShape(std::uint64_t seed, ShapeFamily family, const GeneratorLimits& limits,
                     GeneratedShape& out);

}  // namespace tactus::sim
