// Teleoperation on the simulated rig: the paper's manual exploration. A Phantom Omni (here
// the simulated one, scripted or replayed) moves the fingertip: while the clutch (the grey
// button) is held, the tip follows the stylus's motion, scaled and turned into the robot's
// frame; released, the tip holds and the stylus can be repositioned. The measured contact
// force is fed back to the stylus, scaled, clipped to the Omni's 3.3 N and dropped to zero
// as soon as the stylus stream goes stale (the device itself would keep the last force).
// Contacts are recorded as in exploration (the fusion solver on the conditioned wrench).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "common/math.h"
#include "firmware/config/parameters.h"
#include "firmware/core/safety/supervisor.h"
#include "hal/haptic_device.h"
#include "host/explore_run.h"

namespace tactus::host {

class RunMcap;  // host/run_mcap.h

struct TeleopOptions {
  std::uint64_t seed = 1;
  config::Settings settings;  // the robot the rig models and the core's parameters
  std::string object = "bottle";
  Vec3 object_at = Vec3(0.45, 0.0, 0.0);  // m, world
  double scale = 1.0;                     // tip metres per stylus metre
  double force_scale = 1.0;               // stylus newtons per contact newton
  double max_feedback_n = 3.3;            // the Omni's peak force
  double stale_s = 0.05;                  // no stylus sample for this long: feedback off, tip holds
  double max_tip_speed = 0.05;            // m/s
  // The core's force guard's stop force (safety/force_guard.h): the tip slowed so that it
  // stops below this on whatever it meets, pressing in only by what is left of it.
  double max_contact_force_n = 3.5;
  // The supervisor's hard limit: above it the core trips, retracts and stays stopped.
  double force_limit_n = 10.0;
  double record_period_s = 0.01;     // at most one contact this often
  double contact_threshold_n = 0.5;  // |F| above: a contact to record
  // The tool turns as the stylus turns (with the clutch held, from where the clutch closed,
  // 1:1, the core bounding the tilt to 60 degrees); false keeps it pointing down.
  bool follow_orientation = true;
  // Paced to the wall clock (as with a real Omni); otherwise as fast as it computes.
  bool realtime = false;
  // The run's log rows (100 Hz), contacts and the core's transitions go to `mcap` as they
  // come (run.mcap and, with one attached, the live view: host/run_mcap.h); nullptr: none.
  RunMcap* mcap = nullptr;
};

struct TeleopContact {
  double t_s = 0.0;
  Vec3 point = Vec3::Zero();   // world
  Vec3 normal = Vec3::Zero();  // the object's outward normal, world
  double normal_force = 0.0;
  double surface_error = 0.0;  // distance to the true surface (ground truth)
};

struct FeedbackRow {
  double t_s = 0.0;
  Vec3 commanded = Vec3::Zero();  // device frame, as sent (after scaling and clipping)
  Vec3 rendered = Vec3::Zero();   // what the device renders
  bool stale = false;
  bool clutch = false;
};

struct TeleopResult {
  std::vector<TeleopContact> contacts;
  std::vector<FeedbackRow> feedback;  // at 100 Hz
  double robot_time_s = 0.0;
  double max_contact_force = 0.0;           // true, N
  double max_feedback = 0.0;                // rendered, N
  std::uint64_t stale_steps = 0;            // 1 kHz steps with the stream stale
  double stale_max_rendered = 0.0;          // the largest force rendered while stale (must be 0)
  std::uint64_t held_steps = 0;             // arm cycles the core's force guard slowed the tip
  safety::Trip trip = safety::Trip::kNone;  // the supervisor's latched stop, if any
  double max_tilt_rad = 0.0;                // the tool's largest tilt off pointing down, measured
  ExploreResult record;  // what went to `mcap` (rows, contacts, events), for its Finish
};

// The stylus's script for the default demonstration: three touches on the default bottle's
// side at three heights, each sliding 60 degrees round it with the clutch held, the clutch
// released between them, and one 0.3 s gap in the stream. Device frame, Omni-like.
std::vector<hal::StylusSample> DemoStylusScript(const TeleopOptions& options);

// Runs the stylus samples through the rig. "" or why not.
std::string RunTeleop(const TeleopOptions& options, const std::vector<hal::StylusSample>& stylus,
                      TeleopResult& result);

// The device -> world rotation: the Omni's +x (right) is the robot's -y, +y (up) is +z,
// +z (towards the operator) is -x: the operator faces the robot along +x.
Mat3 DeviceToWorld();

// The tool's tilt (a rotation vector off pointing down, world frame) when the stylus has
// turned from `anchor` to `now` (device frame) with the clutch held, starting from the tilt
// `anchor_tilt` the tool had when the clutch closed: the same turn, in the world.
Vec3 TiltFromStylus(const Quat& anchor, const Quat& now, const Vec3& anchor_tilt);

}  // namespace tactus::host
