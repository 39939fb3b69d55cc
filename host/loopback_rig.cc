#include "host/loopback_rig.h"

#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <sstream>

#include "common/fw_messages.h"
#include "common/host_link.h"
#include "hal/linux/udp_port.h"
#include "hal/linux/unix_port.h"
#include "host/run_journal.h"

namespace tactus::host {
namespace {

using Clock = std::chrono::steady_clock;

// A child process with its standard output on a pipe (standard error is ours).
class Child {
 public:
  Child() = default;
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;
  ~Child() { Stop(); }

  std::string Start(std::vector<std::string> args) {
    int out[2];
    if (pipe(out) != 0) return std::string("pipe: ") + std::strerror(errno);
    pid_ = fork();
    if (pid_ < 0) return std::string("fork: ") + std::strerror(errno);
    if (pid_ == 0) {
      prctl(PR_SET_PDEATHSIG, SIGTERM);  // a killed host takes its processes with it
      dup2(out[1], STDOUT_FILENO);
      close(out[0]);
      close(out[1]);
      std::vector<char*> argv;
      argv.reserve(args.size() + 1);
      for (std::string& a : args) argv.push_back(a.data());
      argv.push_back(nullptr);
      execv(argv[0], argv.data());
      std::fprintf(stderr, "tactus: cannot run %s: %s\n", argv[0], std::strerror(errno));
      _exit(127);
    }
    close(out[1]);
    fd_ = out[0];
    return "";
  }

  // The next line of its output within `timeout_ms`; false on a time-out or its end.
  bool ReadLine(int timeout_ms, std::string& line) {
    const auto until = Clock::now() + std::chrono::milliseconds(timeout_ms);
    for (;;) {
      const std::size_t nl = buffer_.find('\n');
      if (nl != std::string::npos) {
        line = buffer_.substr(0, nl);
        buffer_.erase(0, nl + 1);
        return true;
      }
      const auto left =
          std::chrono::duration_cast<std::chrono::milliseconds>(until - Clock::now()).count();
      if (left <= 0) return false;
      pollfd p{fd_, POLLIN, 0};
      if (poll(&p, 1, static_cast<int>(left)) <= 0) continue;
      char chunk[512];
      const ssize_t n = read(fd_, chunk, sizeof chunk);
      if (n <= 0) return false;
      buffer_.append(chunk, static_cast<std::size_t>(n));
    }
  }

  // Waits up to `timeout_ms` for it to exit (then SIGTERM, then SIGKILL); the rest of its
  // output, and its exit status (-1 if killed).
  int Finish(int timeout_ms, std::string& rest) {
    int status = -1;
    if (pid_ > 0) {
      const auto until = Clock::now() + std::chrono::milliseconds(timeout_ms);
      int raw = 0;
      while (waitpid(pid_, &raw, WNOHANG) == 0) {
        if (Clock::now() > until) {
          kill(pid_, SIGTERM);
          if (!Reap(raw, 2000)) {
            kill(pid_, SIGKILL);
            waitpid(pid_, &raw, 0);
          }
          break;
        }
        usleep(5000);
      }
      status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
      pid_ = -1;
    }
    std::string line;
    while (ReadLine(200, line)) rest += line + "\n";
    return status;
  }
  void Terminate() {
    if (pid_ > 0) kill(pid_, SIGTERM);
  }

 private:
  bool Reap(int& raw, int timeout_ms) {
    for (int waited = 0; waited < timeout_ms; waited += 5) {
      if (waitpid(pid_, &raw, WNOHANG) != 0) return true;
      usleep(5000);
    }
    return false;
  }
  void Stop() {
    if (pid_ > 0) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
    if (fd_ >= 0) close(fd_);
  }
  int pid_ = -1;
  int fd_ = -1;
  std::string buffer_;
};

// The port at the end of "... HOST:PORT" after `key`.
bool PortAfter(const std::string& line, const std::string& key, std::uint16_t& port) {
  const std::size_t at = line.find(key);
  if (at == std::string::npos) return false;
  const std::size_t colon = line.find(':', at + key.size());
  if (colon == std::string::npos) return false;
  const long p = std::strtol(line.c_str() + colon + 1, nullptr, 10);
  if (p <= 0 || p > 65535) return false;
  port = static_cast<std::uint16_t>(p);
  return true;
}

double TruthValue(const std::string& truth, const std::string& key) {
  const std::size_t at = truth.find(key + "=");
  if (at == std::string::npos) return 0.0;
  return std::strtod(truth.c_str() + at + key.size() + 1, nullptr);
}

// The host's side of the run: telemetry in, into the result.
class Collector {
 public:
  Collector(const sim::Scene& scene, const LoopbackOptions& o, ExploreResult& r,
            SkillScript* skills)
      : scene_(scene), options_(o), result_(r), skills_(skills) {}

  void Take(const link::Telemetry& t) {
    const link::PilOutputs& o = t.outputs;
    TakeSkill(t);
    health_ = t.health;
    // The board's notices: in the summary, and a row of events.csv when first seen.
    const double seen_s = started_ ? static_cast<double>(t.now_ns - start_ns_) * 1e-9 : 0.0;
    if ((t.health & link::kHealthFtWatchdogReset) != 0 && !result_.ft_watchdog_reset) {
      result_.ft_watchdog_reset = true;
      result_.events.push_back(
          {seen_s, state_, explore::Reason::kNone, trip_, tip_, "ft_watchdog_reset"});
    }
    if ((t.health & link::kHealthFtInvalidConfig) != 0 && !result_.ft_invalid_config) {
      result_.ft_invalid_config = true;
      result_.events.push_back(
          {seen_s, state_, explore::Reason::kNone, trip_, tip_, "ft_invalid_config"});
    }
    rejected_ = t.rejected;
    state_ = static_cast<explore::State>(o.state);
    if (!started_ && state_ != explore::State::kIdle) {
      started_ = true;
      start_ns_ = t.now_ns;
    }
    const double time = started_ ? static_cast<double>(t.now_ns - start_ns_) * 1e-9 : 0.0;
    now_s_ = time;
    if (o.pose) {
      tip_ = Vec3FromWire(o.tip);
      origin_ = Vec3FromWire(o.sensor_origin);
      wrench_ = WrenchFromWire(o.wrench);
      if (started_) result_.log.push_back({time, origin_, wrench_});
    }
    const safety::Trip trip = static_cast<safety::Trip>(o.trip);
    if (o.transitioned || trip != trip_) {
      result_.events.push_back({time, state_, static_cast<explore::Reason>(o.reason), trip, tip_});
      if (o.transitioned && static_cast<explore::Reason>(o.reason) == explore::Reason::kPlaneClosed)
        ++planes_;
    }
    trip_ = trip;
    done_ = o.done;
    if (o.contact_recorded) {
      RecordedContact c;
      c.t_s = time;
      c.contact = ContactFromWire(o.contact);
      c.status = static_cast<Status>(o.contact.status);
      c.tip_centre = tip_;
      c.tip_point = tip_ - options_.tip_radius_m * c.contact.normal;
      c.wrench = wrench_;
      c.surface_error_m = std::abs(scene_.QueryObject(c.contact.point).distance);
      result_.contacts.push_back(c);
    }
  }

  // The host's mission's report: the script moves on when its current skill has ended; a
  // rise of the refused count refuses the skill being sent.
  void TakeSkill(const link::Telemetry& t) {
    if (skills_ == nullptr) return;
    explore::SkillReport report;
    report.any_taken = (t.skill_flags & link::kSkillTaken) != 0;
    report.taken = t.skill_taken;
    report.ended = t.skill_ended;
    report.outcome = static_cast<explore::SkillOutcome>(t.skill_outcome);
    report.refused = t.skills_refused;
    const bool refused = t.skills_refused != refused_skills_;
    refused_skills_ = t.skills_refused;
    const double time = started_ ? static_cast<double>(t.now_ns - start_ns_) * 1e-9 : 0.0;
    skills_->Take(report, (t.skill_flags & link::kSkillRuns) != 0, refused,
                  refused ? Status::kInvalidArgument : Status::kOk,
                  static_cast<explore::State>(t.outputs.state), time,
                  t.outputs.pose ? Vec3FromWire(t.outputs.tip) : tip_);
  }

  bool devices_up() const {
    return (health_ & link::kHealthSensor) != 0 && (health_ & link::kHealthArm) != 0;
  }
  bool started() const { return started_; }
  bool done() const { return done_; }
  safety::Trip trip() const { return trip_; }
  std::uint32_t planes() const { return planes_; }
  double now_s() const { return now_s_; }
  explore::State state() const { return state_; }
  const Vec3& tip() const { return tip_; }
  std::uint8_t rejected() const { return rejected_; }

 private:
  const sim::Scene& scene_;
  const LoopbackOptions& options_;
  ExploreResult& result_;
  SkillScript* skills_ = nullptr;
  std::uint8_t refused_skills_ = 0;
  std::uint8_t health_ = 0, rejected_ = 0;
  bool started_ = false, done_ = false;
  std::uint64_t start_ns_ = 0;
  double now_s_ = 0.0;
  explore::State state_ = explore::State::kIdle;
  safety::Trip trip_ = safety::Trip::kNone;
  std::uint32_t planes_ = 0;
  Vec3 tip_ = Vec3::Zero(), origin_ = Vec3::Zero();
  Wrench wrench_;
};

// A closed plane into planes.csv's rows: in its place (a new exploration after an
// operator's reset starts again from the first).
void TakePlane(const link::PlaneMessage& m, ExploreResult& result) {
  explore::PlaneSummary p;
  p.z = static_cast<double>(m.z);
  p.centroid =
      Eigen::Vector2d(static_cast<double>(m.centroid[0]), static_cast<double>(m.centroid[1]));
  p.radius = static_cast<double>(m.radius);
  p.tip_radius_max = static_cast<double>(m.tip_radius_max);
  p.contacts = m.contacts;
  std::vector<explore::PlaneSummary>& planes = result.plane_summaries;
  if (m.index < planes.size()) planes.resize(m.index);
  planes.push_back(p);
}

}  // namespace

std::string RunLoopback(const LoopbackOptions& loopback, const sim::Scene& scene,
                        const ExploreOptions& options, const ProgressFn& progress,
                        ExploreResult& result, LoopbackFigures& figures) {
  if (access(loopback.fw.c_str(), X_OK) != 0) {
    return "tactus-fw is not at '" + loopback.fw +
           "': build it (cmake --build --preset host-release --target tactus-fw) or give --fw";
  }
  signal(SIGPIPE, SIG_IGN);
  // The host's end of the link first: tactus-fw is told where it is.
  hal::UdpPort udp_link;
  hal::UnixPort unix_link;
  hal::DatagramPort* link_port = &udp_link;
  int link_fd = -1;
  std::vector<std::string> fw_link;
  std::string error;
  if (!loopback.unix_link_dir.empty()) {  // Unix-domain datagram sockets in that folder
    const std::string host_path = loopback.unix_link_dir + "/host.sock";
    const std::string fw_path = loopback.unix_link_dir + "/fw.sock";
    error = unix_link.Open({host_path, fw_path});
    link_port = &unix_link;
    link_fd = unix_link.fd();
    fw_link = {"--link-unix", fw_path, "--host-unix", host_path};
  } else {
    hal::UdpConfig lc;  // loopback, any port; replies to tactus-fw's port once it spoke
    error = udp_link.Open(lc);
    link_fd = udp_link.fd();
    fw_link = {"--link-port", "0", "--host", "127.0.0.1:" + std::to_string(udp_link.local_port())};
  }
  if (!error.empty()) return "the host link: " + error;

  Child peer, fw;
  std::vector<std::string> peer_args = {loopback.self, "peer",       "--mxt-port",
                                        "0",           "--can-port", "0"};
  peer_args.insert(peer_args.end(), loopback.peer_args.begin(), loopback.peer_args.end());
  error = peer.Start(peer_args);
  if (!error.empty()) return "tactus peer: " + error;
  std::string line;
  std::uint16_t mxt_port = 0, can_port = 0;
  if (!peer.ReadLine(20000, line) || !PortAfter(line, "mxt ", mxt_port) ||
      !PortAfter(line, "can ", can_port)) {
    return "tactus peer did not start (it said '" + line + "')";
  }
  // The simulated devices on loopback, whatever the configuration's [devices] say (a lab's
  // file names its real arm and bus).
  std::vector<std::string> fw_args = {loopback.fw,
                                      "--mxt",
                                      "127.0.0.1:" + std::to_string(mxt_port),
                                      "--can-udp",
                                      "127.0.0.1:" + std::to_string(can_port),
                                      "--device-bind",
                                      "127.0.0.1"};
  fw_args.insert(fw_args.end(), fw_link.begin(), fw_link.end());
  fw_args.insert(fw_args.end(), loopback.fw_args.begin(), loopback.fw_args.end());
  error = fw.Start(fw_args);
  if (!error.empty()) return "tactus-fw: " + error;
  std::uint16_t fw_port = 0;
  if (!fw.ReadLine(10000, line) ||
      (loopback.unix_link_dir.empty() ? !PortAfter(line, "link ", fw_port)
                                      : line.find("link unix ") == std::string::npos)) {
    return "tactus-fw did not start (it said '" + line + "')";
  }

  SkillScript* skills = options.skills;
  Collector collector(scene, loopback, result, skills);
  link::FrameDecoder decoder;
  std::uint8_t sequence = 0, expected = 0;
  bool have_sequence = false, have_summary = false, finishing = false;
  link::PilSummary summary;
  const auto wall_start = Clock::now();
  auto last_command = wall_start, last_progress = wall_start, finish_began = wall_start;
  const auto give_up = wall_start + std::chrono::duration<double>(options.max_robot_time_s + 30.0);
  auto send_frame = [&](link::FrameType type, const std::uint8_t* payload, std::size_t length) {
    std::uint8_t frame[link::kMaxFrameBytes];
    const std::size_t n = link::EncodeFrame(type, sequence++, payload, length, frame);
    if (link_port->Send(frame, n) == Status::kOk) ++figures.commands;
  };
  auto send = [&](const link::LinkCommand& c) {
    std::uint8_t payload[link::kMaxPayload];
    send_frame(link::FrameType::kCommand, payload, link::Encode(c, payload));
  };
  bool limit_sent = false;
  bool reset_waiting = false, restarting = false;
  int operator_resets = 0;
  auto reset_at = wall_start;
  for (;;) {
    pollfd p{link_fd, POLLIN, 0};
    poll(&p, 1, 5);
    std::uint8_t bytes[link::kMaxFrameBytes];
    std::size_t n = 0;
    while (link_port->Receive(bytes, sizeof bytes, n) == Status::kOk) {
      for (std::size_t i = 0; i < n; ++i) {
        if (decoder.Push(bytes[i]) != Status::kOk) continue;
        const link::Frame& f = decoder.frame();
        if (have_sequence && f.sequence != expected)
          figures.telemetry_lost += static_cast<std::uint8_t>(f.sequence - expected);
        expected = static_cast<std::uint8_t>(f.sequence + 1);
        have_sequence = true;
        if (f.type == link::FrameType::kTelemetry) {
          link::Telemetry t;
          if (link::Decode(f.payload.data(), f.length, t) == Status::kOk) {
            ++figures.telemetry;
            collector.Take(t);
          }
        } else if (f.type == link::FrameType::kPilSummary &&
                   link::Decode(f.payload.data(), f.length, summary) == Status::kOk) {
          have_summary = true;
        } else if (f.type == link::FrameType::kPlane) {
          link::PlaneMessage m;
          if (link::Decode(f.payload.data(), f.length, m) == Status::kOk) TakePlane(m, result);
        }
      }
    }
    if (options.journal != nullptr) options.journal->Update(result);
    const auto now = Clock::now();
    // The operator: once, a while after a trip, a reset and a start again.
    const bool tripped = collector.trip() != safety::Trip::kNone;
    if (tripped && operator_resets == 0 && loopback.operator_reset_s >= 0.0 && !reset_waiting) {
      reset_waiting = true;
      reset_at = now + std::chrono::duration_cast<Clock::duration>(
                           std::chrono::duration<double>(loopback.operator_reset_s));
    }
    if (restarting && !tripped && collector.state() != explore::State::kIdle) restarting = false;
    const bool ended = collector.done() || (tripped && !reset_waiting) ||
                       (options.max_planes > 0 && collector.planes() >= options.max_planes) ||
                       collector.now_s() > options.max_robot_time_s || now > give_up ||
                       (skills != nullptr && skills->finished());
    if (ended && !finishing) {
      finishing = true;
      finish_began = now;
    }
    if (have_summary || (finishing && now - finish_began > std::chrono::seconds(2))) break;
    if (have_sequence && now - last_command >= std::chrono::milliseconds(20)) {
      last_command = now;
      link::LinkCommand c;
      if ((!collector.started() || (restarting && !tripped)) && collector.devices_up() &&
          !finishing)
        c.command =
            static_cast<std::uint8_t>(skills != nullptr ? Command::kStartSkills : Command::kStart);
      if (reset_waiting && now >= reset_at && tripped && !finishing) {
        c.command = static_cast<std::uint8_t>(Command::kReset);
        if (!restarting) ++operator_resets;
        restarting = true;
      }
      if (reset_waiting && restarting && !tripped) reset_waiting = false;
      // A reset the controller keeps refusing (the device still silent): the run ends there.
      if (reset_waiting && now > reset_at + std::chrono::seconds(10)) reset_waiting = false;
      if (loopback.force_limit_n > 0.0 && !limit_sent) {
        c.set_force_limit = true;
        c.force_limit_n = static_cast<float>(loopback.force_limit_n);
        limit_sent = true;
      }
      c.want_summary = finishing;
      send(c);
      // The host's mission: the current skill with every command until its end is reported.
      explore::SkillCommand skill;
      if (skills != nullptr && collector.started() && !finishing && skills->Current(skill)) {
        const bool move = skill.kind == explore::SkillKind::kMove;
        link::SkillMessage m;
        m.sequence = skill.sequence;
        m.kind = static_cast<std::uint8_t>(skill.kind);
        const Vec3& v = move ? skill.target : skill.direction;
        for (int i = 0; i < 3; ++i) {
          m.vector[static_cast<std::size_t>(i)] = static_cast<float>(v(i));
          m.tilt[static_cast<std::size_t>(i)] = static_cast<float>(skill.tilt(i));
        }
        m.travel = static_cast<float>(skill.travel);
        std::uint8_t payload[link::kMaxPayload];
        send_frame(link::FrameType::kSkill, payload, link::Encode(m, payload));
      }
    }
    if (progress && now - last_progress > std::chrono::seconds(1)) {
      last_progress = now;
      char text[200];
      std::snprintf(text, sizeof text, "robot %6.1f s  planes %3u  contacts %5zu  z %6.1f mm  %s",
                    collector.now_s(), collector.planes(), result.contacts.size(),
                    collector.tip().z() * 1e3, explore::StateName(collector.state()));
      progress(text);
    }
  }
  if (options.journal != nullptr) options.journal->Flush();
  link::LinkCommand quit;
  quit.quit = true;
  for (int i = 0; i < 3; ++i) send(quit);
  fw.Finish(3000, figures.fw_report);
  peer.Terminate();
  std::string truth;
  peer.Finish(3000, truth);
  const std::size_t at = truth.find("truth ");
  figures.peer_truth = at == std::string::npos ? "" : truth.substr(at + 6);
  while (!figures.peer_truth.empty() && figures.peer_truth.back() == '\n')
    figures.peer_truth.pop_back();
  figures.rejected = collector.rejected();
  result.max_force_n = TruthValue(figures.peer_truth, "max_force_n");
  result.max_penetration_m = TruthValue(figures.peer_truth, "max_penetration_m");
  figures.largest_step_rad = TruthValue(figures.peer_truth, "largest_step_rad");
  figures.arm_stopped = TruthValue(figures.peer_truth, "arm_stopped") != 0.0;
  result.arm_refusals = static_cast<std::uint32_t>(TruthValue(figures.peer_truth, "arm_refused"));
  result.wall_time_s = std::chrono::duration<double>(Clock::now() - wall_start).count();
  result.robot_time_s = collector.now_s();
  if (!have_sequence) return "no telemetry from tactus-fw";
  if (have_summary) {
    ApplySummary(summary, result);
    // A summary taken in the cycle the last plane closed in counts it one cycle late; the
    // telemetry's plane_closed events count every one.
    result.planes = std::max(result.planes, collector.planes());
  } else {
    result.planes = collector.planes();
    result.trip = collector.trip();
  }
  if (skills != nullptr) {
    result.finished = skills->finished() && skills->error().empty();
    result.skill_ends = skills->ends();
    result.skill_error = skills->error();
  }
  SetComplete(options, result);
  return "";
}

}  // namespace tactus::host
