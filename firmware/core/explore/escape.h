// The way out of a place a back-off ran into (issue 22): back along the free path the tip
// came by (explore/path_memory.h), which is known to be empty, newest point first, the tool
// turned at each as it was there, its points merged into straight legs. A leg that runs into
// something again, or that the force guard holds back, makes the escape start again from where the
// tip stands, further back along the path; after max_escapes of those the explorer stops trapped
// rather than push harder.
//
// The explorer owns the state machine (entering kEscape, what comes after): this class
// keeps the free path, the escape's leg and its counts, and says what happened each cycle.
// Allocation-free.
#pragma once

#include <cstdint>

#include "common/math.h"
#include "common/status.h"
#include "firmware/core/explore/path_memory.h"

namespace tactus::explore {

struct EscapeConfig {
  double distance = 0.020;      // m of path retraced before the tip counts as out
  int max_escapes = 3;          // failed escapes before trapped
  double path_spacing = 0.002;  // m between the free path's points
  // Into something again: the force rises past the larger of twice the setpoint and the
  // force the escape began with plus the setpoint.
  double force_setpoint_n = 1.5;
};

class Escape {
 public:
  // An escape merges path points that lie this close to one straight leg: round a convex
  // corner a chord cuts in by no more than this (0.2 mm at 8,000 N/m: 1.6 N).
  static constexpr double kStraightness = 0.0002;  // m
  // Nor does a leg merge points whose tilts differ from its start's by more than this: the
  // tool turns along a leg from one end's tilt to the other's.
  static constexpr double kTiltStraightness = 0.1;  // rad
  // A leg the guard holds back this long (pressed where the path was free) has failed.
  static constexpr double kLegTimeoutS = 3.0;

  enum class Start : std::uint8_t {
    kEscaping,  // heading for Target()
    kNoPath,    // no free path known yet (the first approach): the explorer backs off
    kTrapped,   // every way out it knows ran into something
  };
  enum class Progress : std::uint8_t {
    kMoving,   // heading for Target()
    kBlocked,  // into something again, or held back: the explorer begins another escape
    kOut,      // the path retraced far enough, the tip free: the place is left
  };

  Status Configure(const EscapeConfig& config);
  // On the explorer's Start: no path, no escapes.
  void Reset();
  // Where the tool went this cycle (not while escaping: the path's points are indexed from
  // the newest).
  void Remember(const Waypoint& commanded) { path_.Add(commanded); }
  // The failed escapes count from zero again (out, or on to a new plane).
  void Succeeded() { failed_ = 0; }

  // Begins an escape from `commanded` (the generator's pose) with `force_n` on the tip;
  // `again`: the explorer is escaping already and that escape failed.
  Start Begin(const Waypoint& commanded, double force_n, bool again);
  // One cycle of an escape: `commanded` the generator's pose and `at_rest` whether it has
  // stopped; the contact detector's `in_contact` and the force on the tip. A point is reached
  // once the tool has turned to its tilt too.
  Progress Update(const Waypoint& commanded, bool at_rest, bool in_contact, double force_n,
                  double dt);

  // The point headed for: its position, and the tool's tilt and lean azimuth there.
  const Vec3& Target() const { return path_.Newest(point_).position; }
  const Waypoint& TargetPose() const { return path_.Newest(point_); }
  // Escapes begun since Reset (the retries of one escape count once).
  std::uint32_t total() const { return total_; }

 private:
  // The next point to head for from point `from` (-1: from `commanded`): the oldest that the
  // straight line from there passes within kStraightness of every point between.
  int NextPoint(int from, const Waypoint& commanded) const;

  EscapeConfig config_;
  PathMemory path_;
  int point_ = 0;       // the free path's point the escape heads for (0: the newest)
  int failed_ = 0;      // failed escapes since the last that got out
  double force_ = 0.0;  // N, |force| as the escape began
  double travel_ = 0.0;
  double leg_s_ = 0.0;  // s on the current leg
  Vec3 last_ = Vec3::Zero();
  std::uint32_t total_ = 0;
};

}  // namespace tactus::explore
