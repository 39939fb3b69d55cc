// The shadow filter: a point whose tool axis passed under a section found later, at a height
// the shaft reached, is withdrawn; points beside a straight wall, or under a section too high
// for the shaft, are kept.
#include "host/shadow_filter.h"

#include <gtest/gtest.h>

#include <cmath>

namespace tactus::host {
namespace {

// A plane's contour: a circle of radius r about (0.45, 0) at height z, its tip centres R out.
void Ring(std::vector<RecordedContact>& out, std::uint16_t plane, double r, double z, int n = 40) {
  for (int i = 0; i < n; ++i) {
    const double a = 6.283185307179586 * i / n;
    const Vec3 dir(std::cos(a), std::sin(a), 0.0);
    RecordedContact c;
    c.contact.plane = plane;
    c.contact.point = Vec3(0.45, 0.0, z) + r * dir;
    c.contact.normal = dir;
    c.tip_centre = c.contact.point + 0.010 * dir;
    out.push_back(c);
  }
}

TEST(ShadowFilter, AWallWithNothingOverItKeepsEveryPoint) {
  std::vector<RecordedContact> contacts, withdrawn;
  for (std::uint16_t p = 0; p < 6; ++p) Ring(contacts, p, 0.035, 0.012 + 0.015 * p);
  EXPECT_EQ(WithdrawShadowed(contacts, withdrawn, ShadowOptions{}), 0u);
  EXPECT_EQ(contacts.size(), 240u);
}

TEST(ShadowFilter, PointsUnderAWiderSectionAreWithdrawn) {
  std::vector<RecordedContact> contacts, withdrawn;
  Ring(contacts, 0, 0.030, 0.020);  // a waist...
  Ring(contacts, 1, 0.048, 0.060);  // ...under a flare that reaches over its tool axis
  Ring(contacts, 2, 0.030, 0.200);  // far above the shaft's 100 mm: no shadow
  EXPECT_EQ(WithdrawShadowed(contacts, withdrawn, ShadowOptions{}), 40u);
  EXPECT_EQ(withdrawn.size(), 40u);
  for (const RecordedContact& c : withdrawn) EXPECT_EQ(c.contact.plane, 0);
  EXPECT_EQ(contacts.size(), 80u);
}

TEST(ShadowFilter, ASectionWithinTheShaftsReachOfTheAxisShadowsIt) {
  std::vector<RecordedContact> contacts, withdrawn;
  Ring(contacts, 0, 0.030, 0.020);
  // 4 mm shaft and 1 mm margin: an upper contour 4.5 mm inside the tool axis, not one 5.5 mm.
  Ring(contacts, 1, 0.030 + 0.010 - 0.0045, 0.050);
  EXPECT_EQ(WithdrawShadowed(contacts, withdrawn, ShadowOptions{}), 40u);
  std::vector<RecordedContact> more, none;
  Ring(more, 0, 0.030, 0.020);
  Ring(more, 1, 0.030 + 0.010 - 0.0055, 0.050);
  EXPECT_EQ(WithdrawShadowed(more, none, ShadowOptions{}), 0u);
}

TEST(ShadowFilter, PointsUnderAnUndercutMetAreWithdrawn) {
  // A wall followed at 42 mm; 90 mm over it the exploration met an undercut (a vase's flare)
  // and closed no plane there: the points whose shaft passed within reach of it go.
  std::vector<RecordedContact> contacts, withdrawn;
  Ring(contacts, 0, 0.030, 0.042);
  ShadowOptions o;
  const Vec3 tip_at_zero = Vec3(0.45, 0.0, 0.042) + 0.040 * Vec3::UnitX();
  o.undercut_tips.push_back(tip_at_zero + Vec3(0.004, 0.0, 0.090));
  EXPECT_EQ(WithdrawShadowed(contacts, withdrawn, o), 5u);  // the points within 15 mm of it
  for (const RecordedContact& c : withdrawn)
    EXPECT_LT((c.tip_centre.head<2>() - tip_at_zero.head<2>()).norm(), 0.019);
  // Beyond the shaft's top (100 mm), or below the points: nothing.
  std::vector<RecordedContact> again, none;
  Ring(again, 0, 0.030, 0.042);
  ShadowOptions high;
  high.undercut_tips.push_back(tip_at_zero + Vec3(0.0, 0.0, 0.105));
  high.undercut_tips.push_back(tip_at_zero + Vec3(0.0, 0.0, -0.030));
  EXPECT_EQ(WithdrawShadowed(again, none, high), 0u);
}

}  // namespace
}  // namespace tactus::host
