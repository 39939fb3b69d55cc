#include "host/pil_rig.h"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <vector>

namespace tactus::host {
namespace {

template <std::size_t N, typename V>
void ToFloats(std::array<float, N>& out, const V& v) {
  for (std::size_t i = 0; i < N; ++i) out[i] = static_cast<float>(v(static_cast<int>(i)));
}

}  // namespace

QemuPilBackend::~QemuPilBackend() {
  if (to_qemu_ >= 0) close(to_qemu_);
  if (from_qemu_ >= 0) close(from_qemu_);
  if (pid_ > 0) {
    int status = 0;
    if (waitpid(pid_, &status, WNOHANG) == 0) {
      kill(pid_, SIGTERM);
      waitpid(pid_, &status, 0);
    }
  }
}

std::string QemuPilBackend::Start(const std::string& image, const ControllerConfig& config) {
  if (!std::ifstream(image).good()) {
    return "the processor-in-the-loop image '" + image +
           "' is missing: build it with `cmake --preset m7 && cmake --build --preset m7`, or "
           "give --image FILE";
  }
  tool_orientation_ = config.tool_orientation;
  int in_pipe[2], out_pipe[2];
  if (pipe(in_pipe) != 0 || pipe(out_pipe) != 0)
    return std::string("pipe: ") + std::strerror(errno);
  pid_ = fork();
  if (pid_ < 0) return std::string("fork: ") + std::strerror(errno);
  if (pid_ == 0) {
    dup2(in_pipe[0], STDIN_FILENO);
    dup2(out_pipe[1], STDOUT_FILENO);
    close(in_pipe[1]);
    close(out_pipe[0]);
    std::vector<std::string> args = {"qemu-system-arm",
                                     "-machine",
                                     "mps2-an500",
                                     "-cpu",
                                     "cortex-m7",
                                     "-display",
                                     "none",
                                     "-monitor",
                                     "none",
                                     "-serial",
                                     "stdio",
                                     "-semihosting-config",
                                     "enable=on,target=native",
                                     "-kernel",
                                     image};
    std::vector<char*> argv;
    argv.reserve(args.size() + 1);
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    execvp(argv[0], argv.data());
    std::fprintf(stderr, "tactus: cannot run qemu-system-arm: %s\n", std::strerror(errno));
    _exit(127);
  }
  close(in_pipe[0]);
  close(out_pipe[1]);
  to_qemu_ = in_pipe[1];
  from_qemu_ = out_pipe[0];
  signal(SIGPIPE, SIG_IGN);  // a QEMU that died shows as a failed write, not a signal
  return "";
}

bool QemuPilBackend::Send(link::FrameType type, const std::uint8_t* payload, std::size_t length) {
  std::uint8_t frame[link::kMaxFrameBytes];
  const std::size_t n = link::EncodeFrame(type, sequence_++, payload, length, frame);
  std::size_t done = 0;
  while (done < n) {
    const ssize_t w = write(to_qemu_, frame + done, n - done);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) {
      error_ = "the link to QEMU closed (write failed)";
      return false;
    }
    done += static_cast<std::size_t>(w);
  }
  ++frames_sent_;
  bytes_sent_ += n;
  return true;
}

bool QemuPilBackend::Receive(link::Frame& frame) {
  std::uint8_t buffer[256];
  for (;;) {
    const ssize_t r = read(from_qemu_, buffer, 1);  // one at a time: never read past a frame
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) {
      error_ = "QEMU ended without answering (did the image start?)";
      return false;
    }
    ++bytes_received_;
    const Status s = decoder_.Push(buffer[0]);
    if (s == Status::kOk) {
      frame = decoder_.frame();
      return true;
    }
    if (s == Status::kCorrupt) {
      error_ = "a corrupt frame from the firmware";
      return false;
    }
  }
}

ControllerOutputs QemuPilBackend::Step(sim::Rig& rig, bool start, bool want_pose,
                                       Status& arm_status) {
  ControllerOutputs out;
  if (!error_.empty()) {
    out.trip = safety::Trip::kLinkTimeout;
    return out;
  }
  const ControllerInputs in = harness::StepRig(rig, start, arm_status);
  link::PilInputs m;
  m.now_ns = in.now_ns;
  m.ft_new = in.ft_new;
  Vec6 w;
  w << in.ft_raw.force, in.ft_raw.torque;
  ToFloats(m.ft_raw, w);
  m.ft_device_status = in.ft_device_status;
  m.joints_new = in.joints_new;
  if (m.joints_new) ToFloats(m.joints, in.joints);
  m.arm_cycle = in.arm_cycle;
  m.link_alive = in.link_alive;
  m.arm_status = static_cast<std::uint8_t>(in.arm_status);
  m.command = static_cast<std::uint8_t>(in.command);
  m.want_pose = want_pose;
  std::uint8_t payload[link::kMaxPayload];
  link::Frame frame;
  link::PilOutputs o;
  if (!Send(link::FrameType::kPilInputs, payload, link::Encode(m, payload)) || !Receive(frame)) {
    out.trip = safety::Trip::kLinkTimeout;
    return out;
  }
  if (frame.type != link::FrameType::kPilOutputs ||
      link::Decode(frame.payload.data(), frame.length, o) != Status::kOk) {
    error_ = "an unexpected frame from the firmware";
    out.trip = safety::Trip::kLinkTimeout;
    return out;
  }
  last_inputs_ = m;
  out.arm_command_valid = o.arm_command_valid;
  for (int i = 0; i < 6; ++i) {
    out.arm_command(i) = static_cast<double>(o.arm_command[static_cast<std::size_t>(i)]);
  }
  out.state = static_cast<explore::State>(o.state);
  out.reason = static_cast<explore::Reason>(o.reason);
  out.transitioned = o.transitioned;
  out.trip = static_cast<safety::Trip>(o.trip);
  out.contact_recorded = o.contact_recorded;
  if (o.contact_recorded) {
    out.contact = ContactFromWire(o.contact);
    out.estimate.status = static_cast<Status>(o.contact.status);
  }
  out.in_contact = o.in_contact;
  out.done = o.done;
  if (o.pose) {
    tip_ = Vec3FromWire(o.tip);
    world_from_sensor_.linear() = tool_orientation_;
    world_from_sensor_.translation() = Vec3FromWire(o.sensor_origin);
    wrench_ = WrenchFromWire(o.wrench);
  }
  out.tip = tip_;
  out.world_from_sensor = world_from_sensor_;
  out.wrench = wrench_;
  arm_status = out.arm_command_valid ? rig.CommandJoints(out.arm_command) : Status::kOk;
  return out;
}

std::string QemuPilBackend::Finish(ExploreResult& result) {
  if (!error_.empty()) return "processor in the loop: " + error_;
  // One more step's inputs (the rig held: no new sample) asking for the summary.
  link::PilInputs m = last_inputs_;
  m.ft_new = false;
  m.joints_new = false;
  m.arm_cycle = false;
  m.command = 0;
  m.want_summary = true;
  std::uint8_t payload[link::kMaxPayload];
  link::Frame frame;
  if (!Send(link::FrameType::kPilInputs, payload, link::Encode(m, payload)) || !Receive(frame) ||
      !Receive(frame)) {
    return "processor in the loop: " + error_;
  }
  link::PilSummary s;
  if (frame.type != link::FrameType::kPilSummary ||
      link::Decode(frame.payload.data(), frame.length, s) != Status::kOk) {
    return "processor in the loop: no summary from the firmware";
  }
  ApplySummary(s, result);
  int status = 0;
  waitpid(pid_, &status, 0);
  pid_ = -1;
  return "";
}

}  // namespace tactus::host
