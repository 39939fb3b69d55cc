// The robot a run drives: the arm, the tool on its F/T sensor, the sensor's rate, gravity,
// and the arm controller's timing. One description with one set of defaults (the lab's
// default set-up: a MELFA RV-7FL on a CR800, a Mini45 on a Net CAN OEM board, the 10 mm
// fingertip on a 100 mm shaft; docs/hardware.md), read by tactus-fw, the processor-in-the-
// loop image and the simulated rig, whose defaults are these (hal/sim takes them from here,
// so that the simulator and the real firmware cannot drift apart, and a simulator default is
// never what the real robot runs). Allocation-free; builds for the M7 and Linux.
#pragma once

#include <cstdint>

#include "common/math.h"
#include "common/status.h"
#include "firmware/core/contact/tool_geometry.h"
#include "firmware/core/controller.h"
#include "firmware/core/kinematics/arm_model.h"

namespace tactus::config {

struct Robot {
  kinematics::ArmModel arm = kinematics::ArmModel::Default();  // links and joint limits
  contact::ToolGeometry tool;  // tip radius, shaft, the tip centre in the sensor frame
  // The probe below the sensor as `tactus calibrate` measures it: 60 g, its centre of mass
  // half way down (an estimate for the 100 mm probe until a calibration says otherwise).
  double tool_mass_kg = 0.060;
  Vec3 tool_centre_of_mass{0.0, 0.0, 0.050};  // m, sensor frame
  double arm_cycle_s = 0.0035;                // MXT cycle: 0.0035 (CR800) or 0.00711 (CR750)
  // From a target the controller accepts to the arm moving: two MXT cycles of the
  // controller's filter and communication, and its servo's 4 ms.
  double arm_latency_s = 2 * 0.0035 + 0.004;
  // rad/s per joint the controller commands at most (a larger step is refused before it
  // goes out: a wrist turning over near a singularity); RV-7FL catalogue speeds are
  // 288-720 deg/s, far above what exploration uses: conservative servo limits.
  JointVector max_joint_speed = JointVector::Constant(3.0);
  double sensor_rate_hz = 1000.0;  // the Net CAN OEM board's output rate
  Vec3 gravity_world{0.0, 0.0, -kStandardGravity};
  // Samples in a row that must differ before the F/T reading counts as alive (the Mini45's
  // noise makes equal samples unlikely).
  std::uint32_t stuck_samples = 10;
  double rezero_s = 0.1;  // the bias re-zero's averaging window
  // The sensor's one-sample noise (standard deviation per axis, N and N*m), its zero drift
  // (the standard deviation of the random walk after 10 minutes, F then T) and its range (an
  // axis at or beyond it reads as saturated): the Mini45 SI-145-5's. The contact solver weighs
  // the wrench by them; the simulated sensor has them.
  contact::WrenchNoise sensor_noise = contact::WrenchNoise::Mini45Sample();
  Vec6 sensor_drift_10min = contact::WrenchNoise::Mini45Drift10Min();
  Vec6 sensor_range = contact::WrenchNoise::Mini45Range();
  Status Validate() const;
};

// The robot's tool and sensor (noise and range) in a contact solver's configuration; its
// gates are left as they are.
void DescribeToolAndSensor(const Robot& robot, contact::SolverConfig& solver);

// The controller's configuration for `robot` with the object expected at `object_at` (world:
// the middle of its footprint on the table; the paper places the tip near the object by
// hand): the explorer's search centre and first plane, the workspace box around it, the
// table the tip stays off. The other parameters at their defaults (parameters.h's
// Settings names them all).
ControllerConfig ControllerConfigFor(const Robot& robot, const Vec3& object_at);

}  // namespace tactus::config
