// The fault matrix (issue 10, docs/reliability.md): every component x failure injected at
// every phase of the cylinder's exploration, through the real drivers and the firmware node
// against the simulated devices (tests/support/node_bench.h), in lock-step so that every
// case is deterministic. For each case it measures, from the fault's onset: the latched
// trip and how long it took, the largest true force on the probe, the contacts recorded
// after the stop and how far from the true surface those after the onset lie, whether the
// simulated MELFA controller ever saw a jump, and whether the arm came to rest. Each
// failure has a documented expected outcome (the table below); the program fails (exit 1)
// when any case breaks it, when the force passes the hard limit, or when a contact is
// recorded off the surface.
//   fault_matrix [--doc FILE]   writes the table between the fault-matrix markers of FILE
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <functional>
#include <iomanip>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "tests/support/node_bench.h"

namespace tactus::fw {
namespace {

enum class PhaseId { kApproach, kGuarded, kFollow, kZStep, kTop };
const char* const kPhaseNames[] = {"approach", "guarded move", "tangent follow", "z step",
                                   "top probe"};

// What a failure must lead to: a trip (with the longest time from onset to the latched
// stop, ms), or the run going on (a fault the design rides through), or either.
struct Expect {
  enum Kind { kTrip, kContinues, kSafe } kind;
  safety::Trip trip;
  double within_ms;  // detection time + 2 arm cycles (7 ms)
  const char* why;
};

struct Failure {
  const char* component;
  const char* name;
  std::function<void(NodeBench&)> inject;
  Expect expect;
};

std::vector<Failure> Failures() {
  using sim::CanFault;
  using sim::FtFault;
  using sim::PortFault;
  using T = safety::Trip;
  auto ft = [](FtFault f) { return [f](NodeBench& b) { b.sensor.Set(f); }; };
  auto mxt = [](PortFault f) { return [f](NodeBench& b) { b.mxt_link.Set(f); }; };
  auto canl = [](PortFault f) { return [f](NodeBench& b) { b.can_link.Set(f); }; };
  auto host = [](PortFault f) { return [f](NodeBench& b) { b.host_link.Set(f); }; };
  auto bus = [](CanFault f) { return [f](NodeBench& b) { b.bus.Set(f); }; };
  const Expect ft_timeout{Expect::kTrip, T::kFtTimeout, 5 + 1 + 7, "F/T watchdog, 5 ms"};
  return {
      {"F/T sensor", "off", ft(FtFault::kOff), ft_timeout},
      {"F/T sensor",
       "stuck",
       ft(FtFault::kStuck),
       {Expect::kTrip, T::kSensorFault, 10 + 1 + 7, "10 repeated samples"}},
      {"F/T sensor",
       "NaN",
       ft(FtFault::kNaN),
       {Expect::kTrip, T::kNotFinite, 1 + 7, "first sample"}},
      {"F/T sensor",
       "Inf",
       ft(FtFault::kInf),
       {Expect::kTrip, T::kNotFinite, 1 + 7, "first sample"}},
      {"F/T sensor",
       "saturation",
       ft(FtFault::kSaturation),
       {Expect::kTrip, T::kSensorFault, 1 + 7, "the board's status word"}},
      {"F/T sensor",
       "spike +40 N",
       ft(FtFault::kSpike),
       {Expect::kContinues, T::kNone, 0, "held back by the conditioner's outlier check"}},
      {"F/T sensor",
       "bias jump +3 N",
       ft(FtFault::kBiasJump),
       {Expect::kSafe, T::kNone, 0, "not detectable: looks like a contact"}},
      {"F/T sensor",
       "scale x1.5",
       ft(FtFault::kScaleError),
       {Expect::kSafe, T::kNone, 0,
        "off contact it reads nothing; a follow sees the reading jump, re-zeroes and presses "
        "anew"}},
      {"F/T sensor",
       "intermittent (3 in 4 lost)",
       ft(FtFault::kIntermittent),
       {Expect::kContinues, T::kNone, 0, "a sample every 4 ms is within the 5 ms watchdog"}},
      {"CAN bus", "bus-off", bus(CanFault::kBusOff), ft_timeout},
      {"CAN bus", "transmit queue full", bus(CanFault::kTxFull), ft_timeout},
      {"CAN link", "packet loss", canl(PortFault::kLoss), ft_timeout},
      {"CAN link", "garbage bytes", canl(PortFault::kGarbage), ft_timeout},
      {"arm (MXT)",
       "packet loss",
       mxt(PortFault::kLoss),
       {Expect::kTrip, T::kArmTimeout, 3 * 3.5 + 3.5 + 7, "offline after 3 missed cycles"}},
      {"arm (MXT)",
       "delayed (one late)",
       mxt(PortFault::kDelay),
       {Expect::kTrip, T::kArmTimeout, 3 * 3.5 + 3.5 + 7, "late replies are not used"}},
      {"arm (MXT)",
       "garbage bytes",
       mxt(PortFault::kGarbage),
       {Expect::kTrip, T::kArmTimeout, 3 * 3.5 + 3.5 + 7, "malformed replies are not used"}},
      {"arm (MXT)",
       "intermittent (1 in 2 lost)",
       mxt(PortFault::kIntermittent),
       {Expect::kContinues, T::kNone, 0, "never 3 missed in a row"}},
      {"host link",
       "packet loss",
       host(PortFault::kLoss),
       {Expect::kTrip, T::kLinkTimeout, 100 + 20 + 7, "link watchdog, 100 ms"}},
      {"host link",
       "garbage bytes",
       host(PortFault::kGarbage),
       {Expect::kTrip, T::kLinkTimeout, 100 + 20 + 7, "bad frames do not feed the watchdog"}},
      {"host link",
       "intermittent (1 in 2 lost)",
       host(PortFault::kIntermittent),
       {Expect::kContinues, T::kNone, 0, "a heartbeat every 40 ms"}},
  };
}

// Cases that break a property today, each with what was found: the table shows them as
// KNOWN, they are counted apart, and a known case that starts to pass fails the run (so
// this list is kept true). docs/reliability.md discusses each.
struct Known {
  const char* failure;
  PhaseId phase;
};
// None today. The 1.5x scale error during the follow was one until the follow's jump rule
// (ExplorerConfig::jump_floor_n): the deformation taken off each contact used the
// stiffness the last press measured before the onset, 1.5 times the true deformation
// (0.74 mm off the surface). docs/reliability.md discusses it.
const std::vector<Known> kKnown = {};

bool IsKnown(const Failure& f, PhaseId p) {
  for (const Known& k : kKnown) {
    if (std::strcmp(k.failure, f.name) == 0 && k.phase == p) return true;
  }
  return false;
}

// Runs until the phase begins (plus a settling time in it); false if it never does.
bool RunToPhase(NodeBench& b, PhaseId phase) {
  const explore::Explorer& e = b.controller.explorer();
  int in_phase_ms = 0;
  bool plane_closed = false;
  for (int i = 0; i < 400'000; ++i) {
    b.Tick();
    if (b.last.outputs.trip != 0) return false;
    const explore::State s = e.state();
    bool now = false;
    int settle = 0;
    switch (phase) {
      case PhaseId::kApproach:
        now = s == explore::State::kTransit && b.contacts == 0;
        settle = 300;
        break;
      case PhaseId::kGuarded:
        now = s == explore::State::kGuardedMove && e.phase() == explore::Phase::kSides;
        settle = 50;
        break;
      case PhaseId::kFollow:
        now = s == explore::State::kFollow;
        settle = 300;
        break;
      case PhaseId::kZStep:
        if (b.planes > 0) plane_closed = true;
        now = plane_closed && (s == explore::State::kClosePlane || s == explore::State::kTransit);
        settle = 20;
        break;
      case PhaseId::kTop:
        now = e.phase() == explore::Phase::kTop && s == explore::State::kTopMove;
        settle = 50;
        break;
    }
    in_phase_ms = now ? in_phase_ms + 1 : 0;
    if (in_phase_ms >= settle) return true;
  }
  return false;
}

// No contact recorded from bad data: every contact recorded after the onset lies within
// this of the true surface (half issue 6's 1 mm bound on any contact; the nominal run's
// worst is 0.22 mm).
constexpr double kContactErrorBoundMm = 0.5;

struct Outcome {
  bool reached = false;
  safety::Trip trip = safety::Trip::kNone;
  double trip_ms = -1.0;
  double max_force_n = 0.0;
  std::uint32_t contacts_after_stop = 0;
  std::uint32_t contacts_after_onset = 0;
  std::uint32_t held = 0;         // F/T samples held back as outliers after the onset
  double nominal_error_mm = 0.0;  // the worst recorded contact's distance from the surface
  double contact_error_mm = 0.0;  // before the onset, and after it
  bool jump = false;
  bool at_rest = true;
  bool ok = true;
  std::string problem;
};

Outcome RunCase(const Failure& f, PhaseId phase) {
  static std::unique_ptr<NodeBench> bench;
  bench = std::make_unique<NodeBench>();
  NodeBench& b = *bench;
  Outcome o;
  if (!b.Begin() || !RunToPhase(b, phase)) return o;
  o.reached = true;
  f.inject(b);
  o.nominal_error_mm = b.worst_contact_error_m * 1e3;
  b.worst_contact_error_m = 0.0;
  const std::uint32_t contacts_before = b.contacts;
  const std::uint32_t held_before = b.controller.ft_outliers();
  std::uint32_t contacts_at_trip = 0;
  double force = 0.0;
  const int horizon = 3000;  // 3 s after the onset
  for (int ms = 0; ms < horizon; ++ms) {
    b.Tick();
    const sim::ContactState& c = b.rig->contact();
    force = std::fmax(force, (c.tip.force + c.shaft.force + c.table.force).norm());
    if (o.trip == safety::Trip::kNone && b.last.outputs.trip != 0) {
      o.trip = static_cast<safety::Trip>(b.last.outputs.trip);
      o.trip_ms = ms + 1;
      contacts_at_trip = b.contacts;
    }
    if (b.last.outputs.done) break;
  }
  o.max_force_n = force;
  o.held = b.controller.ft_outliers() - held_before;
  o.contacts_after_onset = b.contacts - contacts_before;
  o.contact_error_mm = b.worst_contact_error_m * 1e3;
  o.contacts_after_stop = o.trip == safety::Trip::kNone ? 0 : b.contacts - contacts_at_trip;
  o.jump = b.peer->truth().arm_stopped;
  if (o.trip != safety::Trip::kNone) {
    // The stop: a braked stop (and, for a force trip, a 5 mm retract), then holding still.
    const Vec6 before = b.rig->arm().position();
    for (int ms = 0; ms < 200; ++ms) b.Tick();
    o.at_rest = (b.rig->arm().position() - before).cwiseAbs().maxCoeff() < 1e-6;
  }
  const double limit = b.controller.supervisor().limits().force_limit_n;
  auto fail = [&](const std::string& why) {
    o.ok = false;
    if (!o.problem.empty()) o.problem += "; ";
    o.problem += why;
  };
  if (o.max_force_n > limit) fail("force above the hard limit");
  if (o.jump) fail("the controller saw a jump");
  if (!o.at_rest) fail("the arm did not come to rest after the stop");
  if (o.contacts_after_stop > 0) fail("contacts recorded after the stop");
  if (o.contact_error_mm > kContactErrorBoundMm) fail("a contact recorded off the surface");
  switch (f.expect.kind) {
    case Expect::kTrip:
      if (o.trip != f.expect.trip)
        fail(std::string("expected ") + safety::TripName(f.expect.trip));
      else if (o.trip_ms > f.expect.within_ms)
        fail("the stop came late");
      break;
    case Expect::kContinues:
      if (o.trip != safety::Trip::kNone) fail("expected to ride through it");
      break;
    case Expect::kSafe:
      break;
  }
  return o;
}

std::string Cell(const Outcome& o, bool known) {
  if (!o.reached) return "(phase not reached)";
  std::ostringstream s;
  s.precision(3);
  if (o.trip == safety::Trip::kNone) {
    s << "continues";
  } else {
    s << safety::TripName(o.trip) << " " << o.trip_ms << " ms";
  }
  s << ", " << std::fixed;
  s.precision(1);
  s << o.max_force_n << " N";
  if (o.held > 0) s << ", " << o.held << " held";
  if (o.trip == safety::Trip::kNone && o.contacts_after_onset > 0) {
    s << ", " << o.contacts_after_onset << " contacts (worst " << std::setprecision(2)
      << o.contact_error_mm << " mm, " << o.nominal_error_mm << " before)";
  }
  if (!o.ok) s << (known ? " **KNOWN: " : " **FAIL: ") << o.problem << "**";
  return s.str();
}

}  // namespace
}  // namespace tactus::fw

int main(int argc, char** argv) {
  using namespace tactus::fw;
  std::string doc;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--doc") == 0 && i + 1 < argc) {
      doc = argv[++i];
    } else {
      std::fprintf(stderr, "usage: fault_matrix [--doc FILE]\n");
      return 2;
    }
  }
  const std::vector<Failure> failures = Failures();
  std::ostringstream table;
  table << "| component | failure | expected |";
  for (const char* p : kPhaseNames) table << " " << p << " |";
  table << "\n|---|---|---|";
  for (std::size_t i = 0; i < 5; ++i) table << "---|";
  table << "\n";
  int cases = 0, failed = 0, unreached = 0, known = 0, known_passing = 0;
  for (const Failure& f : failures) {
    std::string expected =
        f.expect.kind == Expect::kTrip
            ? std::string(tactus::safety::TripName(f.expect.trip)) + " (" + f.expect.why + ")"
        : f.expect.kind == Expect::kContinues ? std::string("continues (") + f.expect.why + ")"
                                              : std::string("safe (") + f.expect.why + ")";
    table << "| " << f.component << " | " << f.name << " | " << expected << " |";
    for (int p = 0; p < 5; ++p) {
      const PhaseId phase = static_cast<PhaseId>(p);
      const Outcome o = RunCase(f, phase);
      const bool is_known = IsKnown(f, phase);
      ++cases;
      if (!o.reached) ++unreached;
      if (o.reached && !o.ok) ++(is_known ? known : failed);
      if (o.reached && o.ok && is_known) {
        ++known_passing;
        std::fprintf(stderr, "fault_matrix: %s at %s now passes: take it off the known list\n",
                     f.name, kPhaseNames[p]);
      }
      table << " " << Cell(o, is_known) << " |";
    }
    table << "\n";
  }
  std::ostringstream summary;
  summary << cases << " cases (" << failures.size() << " failures x 5 phases): " << failed
          << " failed, " << known << " known violation" << (known == 1 ? "" : "s")
          << " (marked KNOWN), " << unreached << " phases not reached.\n";
  std::printf("%s\n%s", table.str().c_str(), summary.str().c_str());
  if (!doc.empty()) {
    std::ifstream in(doc);
    std::stringstream text;
    text << in.rdbuf();
    std::string s = text.str();
    const std::string begin = "<!-- fault-matrix:begin -->\n", end = "<!-- fault-matrix:end -->";
    const std::size_t a = s.find(begin), z = s.find(end);
    if (a == std::string::npos || z == std::string::npos || z < a) {
      std::fprintf(stderr, "fault_matrix: %s has no fault-matrix markers\n", doc.c_str());
      return 2;
    }
    s = s.substr(0, a + begin.size()) + table.str() + "\n" + summary.str() + s.substr(z);
    std::ofstream out(doc);
    out << s;
  }
  return failed == 0 && unreached == 0 && known_passing == 0 ? 0 : 1;
}
