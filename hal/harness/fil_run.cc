#include "hal/harness/fil_run.h"

#include <cstring>
#include <optional>

#include "hal/harness/rig_loop.h"
#include "hal/sim/objects.h"

namespace tactus::harness {
namespace {

// The run's objects live in static storage: the Controller (~22 KB) and the rig would
// crowd the 64 KB stack of the M7 image.
struct FilState {
  sim::BuiltinObjects objects;
  sim::Scene scene;
  Controller controller;
  std::optional<sim::Rig> rig;  // emplaced in place: no heap
};
FilState& State() {
  static FilState state;
  return state;
}

void Emit(FilSink& sink, const char* begin, char* end) {
  *end++ = '\n';
  sink.Line(begin, static_cast<std::size_t>(end - begin));
}

}  // namespace

void AppendText(char*& out, const char* text) {
  while (*text != '\0') *out++ = *text++;
}

void AppendUnsigned(char*& out, std::uint64_t value) {
  char digits[20];
  int n = 0;
  do {
    digits[n++] = static_cast<char>('0' + value % 10);
    value /= 10;
  } while (value != 0);
  while (n > 0) *out++ = digits[--n];
}

void AppendHex(char*& out, double value) {
  std::uint64_t bits = 0;
  std::memcpy(&bits, &value, sizeof bits);
  static const char kHex[] = "0123456789abcdef";
  for (int shift = 60; shift >= 0; shift -= 4) *out++ = kHex[(bits >> shift) & 0xf];
}

std::size_t ControllerStateBytes() { return sizeof(Controller); }

Status RunFil(const FilOptions& options, FilSink& sink, CostCounter counter) {
  FilState& s = State();
  const sim::Shape* shape = s.objects.Find(options.object);
  if (shape == nullptr) return Status::kInvalidArgument;
  s.scene.SetObject(shape, Iso3(Eigen::Translation3d(0.45, 0.0, 0.0)));
  const sim::RigConfig rig_config = DefaultRigConfig(options.seed);
  if (s.controller.Configure(DefaultControllerConfig(rig_config, s.scene)) != Status::kOk) {
    return Status::kInvalidArgument;
  }
  const Result<kinematics::JointVector> q0 = StartJoints(s.controller);
  if (!q0.ok()) return q0.status();
  sim::Rig& rig = s.rig.emplace(rig_config, s.scene, q0.value());

  char line[256];
  Status arm_status = Status::kOk;
  std::uint64_t step = 0;
  std::uint32_t contacts = 0;
  ControllerOutputs out;
  for (; step < options.max_steps; ++step) {
    const explore::State before = s.controller.explorer().state();
    std::uint64_t cost = 0;
    out = StepRigAndController(rig, s.controller, step == 0, arm_status, counter, &cost);
    if (counter != nullptr) sink.StepCost(before, rig.ArmCycleDue(), cost);
    if (out.transitioned) {
      char* p = line;
      AppendText(p, "T ");
      AppendUnsigned(p, step);
      AppendText(p, " ");
      AppendText(p, explore::StateName(out.state));
      AppendText(p, " ");
      AppendText(p, explore::ReasonName(out.reason));
      Emit(sink, line, p);
    }
    if (out.contact_recorded) {
      ++contacts;
      char* p = line;
      AppendText(p, "C ");
      AppendUnsigned(p, step);
      const double values[] = {out.contact.point.x(),   out.contact.point.y(),
                               out.contact.point.z(),   out.contact.normal.x(),
                               out.contact.normal.y(),  out.contact.normal.z(),
                               out.contact.normal_force};
      for (double v : values) {
        AppendText(p, " ");
        AppendHex(p, v);
      }
      Emit(sink, line, p);
    }
    if (out.done || out.trip != safety::Trip::kNone ||
        s.controller.explorer().planes_closed() >= options.planes) {
      break;
    }
  }
  char* p = line;
  AppendText(p, "E ");
  AppendUnsigned(p, step);
  AppendText(p, " ");
  AppendUnsigned(p, s.controller.explorer().planes_closed());
  AppendText(p, " ");
  AppendUnsigned(p, contacts);
  AppendText(p, " ");
  AppendText(p, safety::TripName(out.trip));
  Emit(sink, line, p);
  return Status::kOk;
}

}  // namespace tactus::harness
