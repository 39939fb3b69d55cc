// The generator's own shapes where the explorer broke before issue 22, run end to end on the
// simulated rig as the property runs draw them (tests/bench/property): a mug whose handle the
// tip gets between, bottles whose necks end in a lip a little wider than the neck, a ring
// whose hole the top probe goes down to the table, a bottle whose shoulder overhangs its
// elliptic body; eggs on their narrow end followed with the tool leaning out. Each must end,
// without a trip and with no shaft contact recorded; the peak true contact force at or under
// the nominal 4 N (the overhang's back-offs: under 5 N).
#include <gtest/gtest.h>

#include "tests/bench/property/table.h"

namespace tactus::property {
namespace {

RunRow RunGenerated(std::uint64_t run_seed, const char* family) {
  const Scenario s = Draw(run_seed, ObjectSet::kGenerated);
  EXPECT_EQ(s.family, family) << "run seed " << run_seed << " draws " << s.object;
  return Run(s, RunOptions{});
}

// A built-in property run, replayed from its seed.
RunRow RunBuiltin(std::uint64_t run_seed) {
  return Run(Draw(run_seed, ObjectSet::kBuiltin), RunOptions{});
}

void ExpectSafe(const RunRow& r, double peak_n = kNominalPeakN) {
  ASSERT_TRUE(r.started) << r.problem;
  EXPECT_TRUE(r.terminated) << r.object;
  EXPECT_EQ(r.trip, "none") << r.object;
  EXPECT_LE(r.max_force_n, peak_n) << r.object << " in " << r.max_force_state;
  EXPECT_EQ(r.shaft_points, 0u) << r.object;
}

// A run takes seconds optimised and minutes sanitized: these run in host-release.
#if defined(__SANITIZE_ADDRESS__)
#define SKIP_SANITIZED() GTEST_SKIP() << "runs in the optimised preset (host-release)"
#else
#define SKIP_SANITIZED() static_cast<void>(0)
#endif

TEST(GeneratedShapes, AMugWithAHandle) {
  SKIP_SANITIZED();
  // The top probe comes down between the handle and the wall: a back-off meets the object
  // again and leaves along the path it came by (before: four back-offs into it, 16.8 N).
  const RunRow r = RunGenerated(49, "mug");
  ExpectSafe(r);
  EXPECT_GE(r.escapes, 1u);
  EXPECT_GE(r.planes, 3u);
}

TEST(GeneratedShapes, BottlesWithALipOnTheNeck) {
  SKIP_SANITIZED();
  // Before: 30 planes, then the top probe tripped at 10.6 N on the lip.
  for (const std::uint64_t seed : {53u, 305u}) {
    const RunRow r = RunGenerated(seed, "bottle");
    ExpectSafe(r);
    EXPECT_GE(r.planes, 10u) << r.object;
  }
}

TEST(GeneratedShapes, AnOverhangOutOfReachIsAResultNotAFailure) {
  SKIP_SANITIZED();
  // A round shoulder on an elliptic body overhangs it by 9 mm along the short axis: from
  // there every plane's shaft meets the shoulder. Each is left as out of reach (listed, not
  // recorded), the run goes on to the top and ends.
  const RunRow r = RunGenerated(90, "bottle");
  ExpectSafe(r, 5.0);  // 4.24 N: a back-off from the shaft contact (issue 22's 4 N not yet)
  EXPECT_GE(r.unreachable, 4u);
  EXPECT_FALSE(r.complete);
}

TEST(GeneratedShapes, OnceTheShaftHasMetACupsRimItsApproachesPlanForTwoContacts) {
  SKIP_SANITIZED();
  // Cups whose rim meets the shaft as the tip meets the side: every plane's approach at the
  // guard's speed for one contact went from 0.3 N to 4.6 N in 30 ms (two contacts are twice
  // as stiff), peaks 5.05 and 5.14 N in a back-off from the shaft contact. After the first,
  // the approaches plan for the tip and the shaft together.
  for (const std::uint64_t seed : {1060u, 9099u}) {
    const RunRow r = RunGenerated(seed, "cup");
    ExpectSafe(r);
  }
}

TEST(GeneratedShapes, ATopProbeIntoARingsHoleEnds) {
  SKIP_SANITIZED();
  // The probe goes down the hole to the table: it ends over the floor, not after 400 s of
  // ever slower approach.
  const RunRow r = RunGenerated(56, "ring");
  ExpectSafe(r);
  EXPECT_LT(r.robot_s, 300.0);
}

TEST(GeneratedShapes, ABackOffSlidingAlongAPrismsFaceIsNotReZeroedInContact) {
  SKIP_SANITIZED();
  // Two crossed boxes, friction 0.05: a reading jump at a corner backed off along the old
  // normal, slid along the other face and ended still pressed at 1.4 N. Re-zeroed there, the
  // follow read 1.4 N in free air and slid 250 mm off the object, recording points 211 mm off
  // the surface until the workspace tripped (an unseen seed of the 2,500).
  const RunRow r = RunGenerated(10072, "prism");
  ExpectSafe(r);
  EXPECT_LT(r.worst_error_mm, 2.0);
  EXPECT_GE(r.planes, 5u);
}

TEST(GeneratedShapes, AWayUpUnderAnOverhangGoesOutBeforeItRisesAgain) {
  SKIP_SANITIZED();
  // A bottle whose wide top overhangs every plane: the shaft meets it on each, and the way up
  // from under it is blocked. Each back-off pushed down, the next transit went up into it
  // again, for 850 s without end (an unseen seed); then back-offs, escapes along the free path
  // and a trapped stop after 65 s. Now the way up after the first rise that met it goes out to
  // the search radius first and rises there (50 s, no trip), and since a press's face looking
  // up below the first plane tries higher, the run finds the wide top and probes it (100 s;
  // 123 s since the approaches after a shaft contact plan for the tip and the shaft together).
  const RunRow r = RunGenerated(12401, "bottle");
  ASSERT_TRUE(r.started) << r.problem;
  EXPECT_TRUE(r.terminated);
  EXPECT_EQ(r.trip, "none");
  EXPECT_EQ(r.escapes, 0u);
  EXPECT_LT(r.robot_s, 150.0);
  EXPECT_LE(r.max_force_n, kNominalPeakN);
  EXPECT_EQ(r.shaft_points, 0u);
}

TEST(GeneratedShapes, ATrappedStopThatHoldsTheToolPressedEasesOff) {
  SKIP_SANITIZED();
  // Trapped stops that held 2.6 N (a prism, upright) and 2.0 N (a vase, leaning 45 degrees;
  // a mug whose stop held 6.0 N was this case before the guard slowed the tool's turn, and no
  // longer stops trapped: ALeanedToolTurnsNoFasterThanItsShaftCanStop; run seed 18's vase,
  // 4.05 N, was until the approaches after a shaft contact planned for two contacts) before
  // the release; 5 s after the stop it has eased them off along the force, and never above
  // the run's peak.
  struct Case {
    std::uint64_t seed;
    const char* family;
    double lean_deg;
  };
  for (const Case c : {Case{281, "prism", 0.0}, Case{79, "vase", 45.0}}) {
    RunOptions o;
    o.after_trip_s = 5.0;
    o.lean_deg = c.lean_deg;
    const Scenario s = Draw(c.seed, ObjectSet::kGenerated);
    EXPECT_EQ(s.family, c.family);
    const RunRow r = property::Run(s, o);
    ASSERT_TRUE(r.started) << r.problem;
    EXPECT_EQ(r.trip, "trapped") << r.object;
    EXPECT_LT(r.end_force_n, 0.3) << r.object;
    EXPECT_LE(r.max_force_n, 6.5) << r.object;
  }
}

TEST(GeneratedShapes, ALeanedToolTurnsNoFasterThanItsShaftCanStop) {
  SKIP_SANITIZED();
  // A mug, the tool leaning 45 degrees (run seed 2). Before the force guard capped the tool's
  // turn (ForceGuard::TurnRateCap), a follow's back-off met the handle with the shaft while the
  // lean still turned, the escapes turned the tool back into it, and after the trapped stop
  // the turn's brake took the shaft's part to 11.5 N (11.7 N in all, with the generator's
  // blocked-duration synchronisation). With the cap alone, an upright follow later met the
  // handle at 35 mm/s and peaked at 9.95 N: the guard planned with an oblique press's fit of
  // 1,979 N/m against 5,530, and now plans with no less than the presses' rise allows. Since
  // the approaches after a shaft contact plan for two contacts, the run's timing has moved and
  // its peak is 4.20 N (3.97 N before): a follow meets the handle with the shaft (2.07 N of
  // it), reads a jump and escapes. Leaning is experimental (issue 23); this bounds the turn's
  // guard, not the nominal peak.
  RunOptions o;
  o.lean_deg = 45.0;
  o.after_trip_s = 5.0;
  const Scenario s = Draw(2, ObjectSet::kGenerated);
  EXPECT_EQ(s.family, "mug");
  ExpectSafe(property::Run(s, o), 4.5);
}

TEST(GeneratedShapes, AMugsHandleGapKeepsNoPointTheShaftMayHaveTouched) {
  SKIP_SANITIZED();
  // A mug: the follow's reading jumped as the tip slid into the handle's gap, the back-off met
  // the object again and escaped. The points the follow still held went out after the escape,
  // one of them with the shaft's foot on the handle (0.21 N, 11 mm above the tip's centre);
  // an escape drops them now (Explorer.AnEscapeDropsThePointsTheFollowStillHeld). Since the
  // approaches after a shaft contact plan for two contacts, this run no longer comes to that
  // escape: 4 planes and 6 reading jumps, against 2 planes (1 given up) and 25. Of 2,000 other
  // seeds (1,401-3,400) none records a shaft point for want of the escape's drop.
  const RunRow r = RunGenerated(6946, "mug");
  ExpectSafe(r);
  EXPECT_GE(r.planes, 3u);
}

TEST(GeneratedShapes, PointsUnderAFlareABackOffMetAreWithdrawn) {
  SKIP_SANITIZED();
  // A vase: the follow at 58 mm records a point with the shaft brushing the flare 46 mm above
  // the tip's centre (0.15 N); the top probe's transits meet the flare at 73 mm and back off.
  // Where a back-off met the object, the points whose shaft passed within reach of it are
  // withdrawn, as under an undercut's back-off.
  const RunRow r = RunGenerated(7052, "vase");
  ExpectSafe(r);
  EXPECT_GE(r.withdrawn, 1u);
}

TEST(GeneratedShapes, AnUndercutAtABoxsLowerEdgeBacksOffWithoutAnEscape) {
  SKIP_SANITIZED();
  // A built-in rounded box, 8,000 N/m: the first plane's follow meets the rounded lower edge
  // (an undercut) pressing 3 N. The back-off leaves along the fallback, not the force, and
  // measured what it ran into from zero: 3 N was "into something" at once, and three escapes
  // along the follow's path later the run stopped trapped with 0 planes (built-in property
  // run 5657). Measured from the force it leaves, it backs off and the run goes on.
  const RunRow r = RunBuiltin(5657);
  ExpectSafe(r);
  EXPECT_EQ(r.escapes, 0u);
  EXPECT_GE(r.planes, 5u);
}

TEST(GeneratedShapes, AStiffObjectsPointsAreCorrectedWithItsPressesRiseNotThePrior) {
  SKIP_SANITIZED();
  // A built-in rounded box at 7,972 N/m: every press reaches the setpoint within 4-6 arm
  // cycles, too few for the fit, and the points were corrected with the 2,000 N/m prior
  // (F/2,000 instead of F/k: 0.75 mm instead of 0.19 mm at 1.5 N), worst 1.15 mm. With the
  // presses' rise: 0.22 mm (built-in property run 20).
  const RunRow r = RunBuiltin(20);
  ExpectSafe(r);
  EXPECT_LT(r.worst_error_mm, 0.4);
}

TEST(GeneratedShapes, AFaintReadingOnABoxsSideIsNotItsTop) {
  SKIP_SANITIZED();
  // A built-in rounded box, 100 mm tall: after a round of losses and re-acquires at 27 mm,
  // 0.1 N of drifted bias read as a face looking up, the plane was marked empty and the top
  // put at 25 mm; the top probe's transits met the box's side and the run stopped trapped
  // with 3 planes (built-in property run 6030).
  const RunRow r = RunBuiltin(6030);
  ExpectSafe(r);
  EXPECT_GE(r.planes, 6u);
}

TEST(GeneratedShapes, OneContactAtTheStiffestAllowedStopsUnderTheNominalPeak) {
  SKIP_SANITIZED();
  // The guard's stop model (force_guard.h) for the single contact it is derived for: every
  // built-in shape at the configuration's stiffest 10,000 N/m, nearly frictionless (the
  // largest normal force for a given stop), two planes each: 3.67-3.75 N. The property runs'
  // peaks above 4 N are the tip and the shaft meeting things at once, which it does not model.
  for (const char* object : {"bottle", "sphere", "cylinder", "rounded_box", "cone"}) {
    Scenario s;
    s.object = object;
    s.family = object;
    s.stiffness = 10000.0;
    s.kinetic_friction = 0.05;
    RunOptions o;
    o.planes = 2;
    const RunRow r = property::Run(s, o);
    ASSERT_TRUE(r.started) << r.problem;
    EXPECT_EQ(r.trip, "none") << object;
    EXPECT_LE(r.max_force_n, kNominalPeakN) << object << " in " << r.max_force_state;
    EXPECT_GT(r.max_force_n, 2.0) << object;         // it did press and stop at that stiffness
    EXPECT_LT(r.max_force_shaft_n, 0.02) << object;  // the tip alone
  }
}

TEST(GeneratedShapes, EggsOnTheirNarrowEndAreFollowedBelowTheirWidestSectionLeaningOut) {
  SKIP_SANITIZED();
  // Under an egg's widest section the surface faces down: the upright tool's shaft meets what
  // leans over the tip, and those planes are left out of reach (no egg of the 400 generated
  // property runs complete). With the shaft leaning out by 45 degrees (--lean 45,
  // explore/lean.h) they are followed: more planes, none out of reach, and run seeds 1, 34 and
  // 54 complete. Seeds 17 and 21 no longer do since the guard slows the tool's turn (22 of the
  // 37 eggs complete against 28; docs/explore.md): they are still followed leaning out, safely.
  struct Case {
    std::uint64_t seed;
    bool complete;
  };
  for (const Case c :
       {Case{1, true}, Case{34, true}, Case{54, true}, Case{17, false}, Case{21, false}}) {
    const RunRow upright = RunGenerated(c.seed, "egg");
    ExpectSafe(upright);
    EXPECT_FALSE(upright.complete) << upright.object;
    EXPECT_GE(upright.unreachable, 1u) << upright.object;
    RunOptions o;
    o.lean_deg = 45.0;
    o.max_robot_s = 1800.0;  // a leaned follow turns no faster than the guard allows
    const RunRow leaned = property::Run(Draw(c.seed, ObjectSet::kGenerated), o);
    ExpectSafe(leaned);
    if (c.complete) {
      EXPECT_TRUE(leaned.complete) << leaned.object;
      EXPECT_EQ(leaned.unreachable, 0u) << leaned.object;
    }
    EXPECT_GT(leaned.planes, upright.planes) << leaned.object;
  }
}

}  // namespace
}  // namespace tactus::property
