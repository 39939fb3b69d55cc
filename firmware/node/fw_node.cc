#include "firmware/node/fw_node.h"

namespace tactus::fw {
namespace {

template <std::size_t N, typename V>
void Put(std::array<float, N>& out, const V& v) {
  for (std::size_t i = 0; i < N; ++i) out[i] = static_cast<float>(v(static_cast<int>(i)));
}

}  // namespace

link::PilOutputs ToWire(const ControllerOutputs& o, bool pose) {
  link::PilOutputs m;
  m.arm_command_valid = o.arm_command_valid;
  m.transitioned = o.transitioned;
  m.contact_recorded = o.contact_recorded;
  m.in_contact = o.in_contact;
  m.done = o.done;
  m.state = static_cast<std::uint8_t>(o.state);
  m.reason = static_cast<std::uint8_t>(o.reason);
  m.trip = static_cast<std::uint8_t>(o.trip);
  if (o.arm_command_valid) Put(m.arm_command, o.arm_command);
  if (o.contact_recorded) {
    Put(m.contact.point, o.contact.point);
    Put(m.contact.normal, o.contact.normal);
    m.contact.normal_force = static_cast<float>(o.contact.normal_force);
    m.contact.deformation = static_cast<float>(o.contact.deformation);
    m.contact.stiffness = static_cast<float>(o.contact.stiffness);
    m.contact.plane = o.contact.plane;
    m.contact.status = static_cast<std::uint8_t>(o.estimate.status);
  }
  m.pose = pose;
  if (pose) {
    Put(m.tip, o.tip);
    Put(m.sensor_origin, o.world_from_sensor.translation());
    Vec6 w;
    w << o.wrench.force, o.wrench.torque;
    Put(m.wrench, w);
  }
  return m;
}

Status FwNode::Start(std::uint64_t now_ns) {
  if (config_.arm_cycle_ns == 0 || config_.pose_every == 0) return Status::kInvalidArgument;
  next_arm_ns_ = now_ns;
  ft_notices_ = 0;
  return arm_.Start();
}

void FwNode::Tick(std::uint64_t now_ns) {
  now_ns_ = now_ns;
  ++counters_.ticks;
  ControllerInputs in;
  in.now_ns = now_ns;

  hal::FtSample sample;
  if (sensor_.Read(now_ns, sample) == Status::kOk) {
    in.ft_new = true;
    in.ft_raw = sample.raw;
    in.ft_device_status = sample.device_status;
    ft_notices_ = static_cast<std::uint16_t>(ft_notices_ | sample.device_notice);
    sensor_running_ = true;
    ++counters_.samples;
  }

  if (now_ns >= next_arm_ns_) {
    next_arm_ns_ += config_.arm_cycle_ns;
    if (next_arm_ns_ <= now_ns) next_arm_ns_ = now_ns + config_.arm_cycle_ns;  // fell behind
    const Status arm = arm_.Cycle(have_command_ ? &command_ : nullptr);
    have_command_ = false;
    ++counters_.arm_cycles;
    if (arm_.ready()) {
      in.arm_cycle = true;
      if (arm == Status::kOk) {
        in.joints_new = true;
        in.joints = arm_.joints();
        ++counters_.arm_replies;
      }
      // A single missed reply is no status (joints_new stays false); a refused command is.
      if (arm == Status::kInvalidArgument) in.arm_status = arm;
    }
    // So is the lost link, ready or not (the driver waits for the handshake again).
    if (arm == Status::kOffline) {
      in.arm_cycle = true;
      in.arm_status = arm;
    }
  }

  TakeLink(in);
  const ControllerOutputs out = controller_.Step(in);
  if (out.arm_command_valid) {
    command_ = out.arm_command;
    have_command_ = true;
  }
  const bool event = out.transitioned || out.contact_recorded || out.trip != last_.trip ||
                     out.done != last_.done || out.state != last_.state ||
                     out.skill.taken != last_.skill.taken || out.skill.ended != last_.skill.ended ||
                     out.skill.refused != last_.skill.refused;
  const bool pose = ++since_pose_ >= config_.pose_every;
  if (pose) since_pose_ = 0;
  if (event || pose) SendTelemetry(out, pose || event);
  SendPlanes();
  if (summary_wanted_) {
    SendSummary();
    summary_wanted_ = false;
  }
  last_ = out;
}

void FwNode::TakeLink(ControllerInputs& in) {
  std::uint8_t bytes[link::kMaxFrameBytes];
  for (int datagrams = 0; datagrams < 8; ++datagrams) {
    std::size_t n = 0;
    if (link_.Receive(bytes, sizeof bytes, n) != Status::kOk) return;
    for (std::size_t i = 0; i < n; ++i) {
      const Status s = decoder_.Push(bytes[i]);
      if (s == Status::kOk) Handle(decoder_.frame(), in);
      if (s == Status::kCorrupt) ++counters_.link_corrupt;
    }
  }
}

void FwNode::Handle(const link::Frame& frame, ControllerInputs& in) {
  if (frame.type == link::FrameType::kSkill) {
    HandleSkill(frame, in);
    return;
  }
  if (frame.type != link::FrameType::kCommand) {
    ++counters_.rejected;
    last_rejected_ = true;
    return;
  }
  link::LinkCommand c;
  bool ok = link::Decode(frame.payload.data(), frame.length, c) == Status::kOk;
  // The limit first: a command whose limit the supervisor refuses is refused whole.
  if (ok && c.set_force_limit) {
    ok = controller_.SetForceLimit(static_cast<double>(c.force_limit_n)) == Status::kOk;
  }
  last_rejected_ = !ok;
  if (!ok) {
    ++counters_.rejected;
    return;
  }
  ++counters_.commands;
  in.link_alive = true;
  if (c.command != 0) in.command = static_cast<Command>(c.command);
  if (c.want_summary) summary_wanted_ = true;
  if (c.quit) quit_ = true;
}

// The host's mission's next skill: its layout checked here, its bounds by the mission (which
// refuses one out of the workspace, past the largest tilt or travel, or out of sequence). It
// does not feed the link watchdog: the commands do.
void FwNode::HandleSkill(const link::Frame& frame, ControllerInputs& in) {
  link::SkillMessage m;
  if (link::Decode(frame.payload.data(), frame.length, m) != Status::kOk) {
    ++counters_.rejected;
    last_rejected_ = true;
    return;
  }
  ++counters_.skills;
  in.skill_new = true;
  in.skill.sequence = m.sequence;
  in.skill.kind = static_cast<explore::SkillKind>(m.kind);
  const auto d = [](float x) { return static_cast<double>(x); };
  const Vec3 v(d(m.vector[0]), d(m.vector[1]), d(m.vector[2]));
  in.skill.target = in.skill.kind == explore::SkillKind::kMove ? v : Vec3(Vec3::Zero());
  in.skill.direction = in.skill.kind == explore::SkillKind::kTouch ? v : Vec3(Vec3::Zero());
  in.skill.tilt = Vec3(d(m.tilt[0]), d(m.tilt[1]), d(m.tilt[2]));
  in.skill.travel = static_cast<double>(m.travel);
}

void FwNode::SendTelemetry(const ControllerOutputs& out, bool pose) {
  link::Telemetry t;
  t.now_ns = now_ns_;
  t.health = static_cast<std::uint8_t>(
      (sensor_running_ ? link::kHealthSensor : 0) | (arm_.ready() ? link::kHealthArm : 0) |
      (config_.realtime ? link::kHealthRealtime : 0) |
      (last_rejected_ ? link::kHealthRejected : 0) |
      ((ft_notices_ & hal::kFtNoticeWatchdogReset) != 0 ? link::kHealthFtWatchdogReset : 0) |
      ((ft_notices_ & hal::kFtNoticeInvalidConfig) != 0 ? link::kHealthFtInvalidConfig : 0));
  t.rejected = static_cast<std::uint8_t>(counters_.rejected);
  t.skill_flags = static_cast<std::uint8_t>((out.host_mission ? link::kSkillRuns : 0) |
                                            (out.skill.any_taken ? link::kSkillTaken : 0));
  t.skill_taken = out.skill.taken;
  t.skill_ended = out.skill.ended;
  t.skill_outcome = static_cast<std::uint8_t>(out.skill.outcome);
  t.skills_refused = static_cast<std::uint8_t>(out.skill.refused);
  t.outputs = ToWire(out, pose);
  std::uint8_t payload[link::kMaxPayload];
  Send(link::FrameType::kTelemetry, payload, link::Encode(t, payload));
}

link::PilSummary SummaryOf(const Controller& controller) {
  const explore::Explorer& e = controller.explorer();
  link::PilSummary s;
  s.planes_closed = static_cast<std::uint8_t>(e.planes_closed());
  s.planes_given_up = static_cast<std::uint8_t>(e.planes_given_up());
  s.top_contacts = static_cast<std::uint8_t>(e.top_contacts());
  s.supervisor_trips = static_cast<std::uint16_t>(controller.supervisor().trip_count());
  s.trip = static_cast<std::uint8_t>(controller.supervisor().trip());
  s.stiffness = static_cast<float>(e.stiffness());
  s.done = e.done();
  return s;
}

void FwNode::SendSummary() {
  std::uint8_t payload[link::kMaxPayload];
  Send(link::FrameType::kPilSummary, payload, link::Encode(SummaryOf(controller_), payload));
}

void FwNode::SendPlanes() {
  const explore::PlanePlanner& planner = controller_.explorer().planner();
  if (planner.count() < planes_sent_) planes_sent_ = 0;  // a new exploration's planes
  for (; planes_sent_ < planner.count(); ++planes_sent_) {
    const explore::PlaneSummary& p = planner.plane(planes_sent_);
    link::PlaneMessage m;
    m.index = static_cast<std::uint8_t>(planes_sent_);
    m.z = static_cast<float>(p.z);
    m.centroid = {static_cast<float>(p.centroid.x()), static_cast<float>(p.centroid.y())};
    m.radius = static_cast<float>(p.radius);
    m.tip_radius_max = static_cast<float>(p.tip_radius_max);
    m.contacts = p.contacts;
    std::uint8_t payload[link::kMaxPayload];
    Send(link::FrameType::kPlane, payload, link::Encode(m, payload));
  }
}

void FwNode::Send(link::FrameType type, const std::uint8_t* payload, std::size_t length) {
  std::uint8_t frame[link::kMaxFrameBytes];
  const std::size_t n = link::EncodeFrame(type, sequence_++, payload, length, frame);
  if (link_.Send(frame, n) == Status::kOk) {
    if (type == link::FrameType::kTelemetry) ++counters_.telemetry;
  } else {
    ++counters_.telemetry_busy;
  }
}

}  // namespace tactus::fw
