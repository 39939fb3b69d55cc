// Trajectory-generator benchmark: correctness over random cases and time per update.
//
//   motion_bench [--cases N] [--seed S] [--json] [--check]
//
// 1 DoF: N random (limits, start inside the limits, target) cases: the final state
// (1e-8), the limits (exact peaks, 1e-9 relative), and for rest-to-rest starts the
// textbook minimum time (1e-9 relative). 3 DoF: N/1000 closed-loop moves at 1 kHz
// re-planned every cycle: arrival at the first plan's end time, limits every cycle.
// Time: mean, p99 and max nanoseconds per update (1, 3, 6 DoF, this machine).
#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "common/random.h"
#include "firmware/core/motion/trajectory_generator.h"
#include "tests/support/motion_fixtures.h"

namespace tactus::motion {
namespace {

using testing::AnalyticRestToRest;
using testing::RandomFeasibleState;
using testing::RandomLimits;

struct Figures {
  long cases = 0, failures = 0, rest_cases = 0;
  double worst_position = 0, worst_velocity = 0, worst_acceleration = 0, worst_limit = 0,
         worst_analytic = 0;
  long moves = 0, move_failures = 0, sync_plans = 0, partial_syncs = 0;
  double worst_move_error = 0, worst_move_limit = 0;
};

void OneDof(long n, Random& r, Figures& f) {
  for (long i = 0; i < n; ++i) {
    const Limits l = RandomLimits(r);
    const bool rest = i % 4 == 0;
    const State start = rest ? State{r.Uniform(-1.0, 1.0), 0.0, 0.0} : RandomFeasibleState(r, l);
    const double target = r.Uniform(-1.0, 1.0);
    const Result<Profile> p = Profile::ToPosition(start, target, l);
    ++f.cases;
    const State end = p.value().End();
    const double e_p = std::fabs(end.position - target) / (1.0 + std::fabs(target));
    const double e_v = std::fabs(end.velocity), e_a = std::fabs(end.acceleration);
    const double limit = std::fmax(p.value().PeakVelocity() / l.velocity,
                                   p.value().PeakAcceleration() / l.acceleration) -
                         1.0;
    f.worst_position = std::fmax(f.worst_position, e_p);
    f.worst_velocity = std::fmax(f.worst_velocity, e_v);
    f.worst_acceleration = std::fmax(f.worst_acceleration, e_a);
    f.worst_limit = std::fmax(f.worst_limit, limit);
    bool bad = !p.ok() || e_p > 1e-8 || e_v > 1e-8 || e_a > 1e-8 || limit > 1e-9;
    if (rest && target != start.position) {
      ++f.rest_cases;
      const double expected = AnalyticRestToRest(std::fabs(target - start.position), l);
      const double rel = std::fabs(p.value().duration() - expected) / expected;
      f.worst_analytic = std::fmax(f.worst_analytic, rel);
      bad = bad || rel > 1e-9;
    }
    if (bad) ++f.failures;
  }
}

void ThreeDofMoves(long n, Random& r, Figures& f) {
  using Gen = TrajectoryGenerator<3>;
  Gen gen;
  static_cast<void>(
      gen.SetLimits({Limits{0.10, 0.5, 5.0}, Limits{0.08, 0.4, 4.0}, Limits{0.05, 0.3, 3.0}}));
  constexpr double kDt = 0.001;
  for (long m = 0; m < n; ++m) {
    Gen::State s;
    s.position = Gen::Vec(r.Uniform(-0.1, 0.1), r.Uniform(-0.1, 0.1), r.Uniform(0.0, 0.1));
    if (m % 2 == 1)
      s.velocity = Gen::Vec(r.Uniform(-0.03, 0.03), r.Uniform(-0.03, 0.03), r.Uniform(-0.02, 0.02));
    const Gen::Vec target(r.Uniform(-0.1, 0.1), r.Uniform(-0.1, 0.1), r.Uniform(0.0, 0.1));
    const double planned = gen.ToPosition(s, target, kDt).remaining_s;
    const int cycles = static_cast<int>(std::ceil(planned / kDt - 1e-9));
    double limit = 0.0;
    for (int c = 0; c < cycles; ++c) {
      const Gen::Step step = gen.ToPosition(s, target, kDt);
      for (int i = 0; i < 3; ++i) {
        const Limits& l = gen.limits()[static_cast<std::size_t>(i)];
        limit = std::fmax(limit, std::fmax(std::fabs(step.next.velocity(i)) / l.velocity,
                                           std::fabs(step.next.acceleration(i)) / l.acceleration) -
                                     1.0);
      }
      s = step.next;
    }
    ++f.moves;
    const double error = (s.position - target).norm() + s.velocity.norm();
    f.worst_move_error = std::fmax(f.worst_move_error, error);
    f.worst_move_limit = std::fmax(f.worst_move_limit, limit);
    if (error > 1e-8 || limit > 1e-9) ++f.move_failures;
  }
}

// Fresh 3-DoF plans from random moving starts (each axis inside its limits, not on a common
// line: time synchronisation): how many leave an axis on its own time (Sync::kPartial),
// because no profile of its family takes the slowest axis's time (issue 27, item 3).
void SyncCounts(long n, Random& r, Figures& f) {
  using Gen = TrajectoryGenerator<3>;
  const std::array<Limits, 3> limits{Limits{0.10, 0.5, 5.0}, Limits{0.08, 0.4, 4.0},
                                     Limits{0.05, 0.3, 3.0}};
  Gen gen;
  static_cast<void>(gen.SetLimits(limits));
  for (long m = 0; m < n; ++m) {
    Gen::State s;
    for (int i = 0; i < 3; ++i) {
      const State a = RandomFeasibleState(r, limits[static_cast<std::size_t>(i)]);
      s.position(i) = 0.1 * a.position;
      s.velocity(i) = a.velocity;
      s.acceleration(i) = a.acceleration;
    }
    const Gen::Vec target(r.Uniform(-0.1, 0.1), r.Uniform(-0.1, 0.1), r.Uniform(-0.1, 0.1));
    const Gen::Step step = gen.ToPosition(s, target, 0.001);
    ++f.sync_plans;
    if (step.sync == Sync::kPartial) ++f.partial_syncs;
  }
}

struct Timing {
  int dof;
  double mean_ns, p99_ns, max_ns;
};

// replan: the state moved by one ulp before each update (a measured state), so the
// generator plans afresh every time instead of following its kept plan.
template <int N>
Timing TimeUpdates(Random& r, int updates, bool replan) {
  using Gen = TrajectoryGenerator<N>;
  Gen gen;
  std::array<Limits, static_cast<std::size_t>(N)> limits;
  for (auto& l : limits) l = Limits{0.1, 0.5, 5.0};
  static_cast<void>(gen.SetLimits(limits));
  std::vector<double> ns(static_cast<std::size_t>(updates));
  typename Gen::State s;
  typename Gen::Vec target = Gen::Vec::Zero();
  double sink = 0.0;
  for (int k = 0; k < updates; ++k) {
    if (k % 500 == 0) {  // a new target every half second, from wherever the arm is
      for (int i = 0; i < N; ++i) target(i) = r.Uniform(-0.1, 0.1);
    }
    const auto t0 = std::chrono::steady_clock::now();
    const typename Gen::Step step = gen.ToPosition(s, target, 0.001);
    const auto t1 = std::chrono::steady_clock::now();
    ns[static_cast<std::size_t>(k)] = std::chrono::duration<double, std::nano>(t1 - t0).count();
    s = step.next;
    if (replan) s.position(0) = std::nextafter(s.position(0), 1.0);
    sink += s.position(0);
  }
  if (!std::isfinite(sink)) std::fprintf(stderr, "non-finite\n");
  std::vector<double> sorted = ns;
  std::sort(sorted.begin(), sorted.end());
  double total = 0.0;
  for (double v : ns) total += v;
  return {N, total / updates, sorted[static_cast<std::size_t>(0.99 * (updates - 1))],
          sorted.back()};
}

}  // namespace
}  // namespace tactus::motion

int main(int argc, char** argv) {
  long cases = 1000000;
  std::uint64_t seed = 1;
  bool json = false, check = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--json") {
      json = true;
    } else if (a == "--check") {
      check = true;
    } else if ((a == "--cases" || a == "--seed") && i + 1 < argc) {
      char* end = nullptr;
      const long long v = std::strtoll(argv[++i], &end, 10);
      if (*end != '\0' || v < 1) {
        std::fprintf(stderr, "motion_bench: %s wants a positive integer\n", a.c_str());
        return 2;
      }
      (a == "--cases" ? cases : reinterpret_cast<long&>(seed)) = static_cast<long>(v);
    } else {
      std::fprintf(stderr, "usage: motion_bench [--cases N] [--seed S] [--json] [--check]\n");
      return 2;
    }
  }
  using namespace tactus::motion;
  tactus::Random random(seed);
  Figures f;
  OneDof(cases, random, f);
  ThreeDofMoves(std::max(1L, cases / 1000), random, f);
  SyncCounts(std::max(1L, cases / 10), random, f);
  // Closed loop (the plan kept), then re-planned every update (the state one ulp off).
  const Timing timings[] = {
      TimeUpdates<1>(random, 20000, false), TimeUpdates<3>(random, 20000, false),
      TimeUpdates<6>(random, 20000, false), TimeUpdates<1>(random, 20000, true),
      TimeUpdates<3>(random, 20000, true),  TimeUpdates<6>(random, 20000, true)};
  if (json) {
    std::printf(
        "{\"cases\": %ld, \"failures\": %ld, \"worst_position\": %.3g, \"worst_velocity\": %.3g, "
        "\"worst_acceleration\": %.3g, \"worst_limit_excess\": %.3g, \"rest_cases\": %ld, "
        "\"worst_analytic_time\": %.3g, \"moves\": %ld, \"move_failures\": %ld, "
        "\"worst_move_error\": %.3g, \"worst_move_limit_excess\": %.3g, \"sync_plans\": %ld, "
        "\"partial_syncs\": %ld, \"timing\": [",
        f.cases, f.failures, f.worst_position, f.worst_velocity, f.worst_acceleration,
        f.worst_limit, f.rest_cases, f.worst_analytic, f.moves, f.move_failures, f.worst_move_error,
        f.worst_move_limit, f.sync_plans, f.partial_syncs);
    for (int i = 0; i < 6; ++i) {
      std::printf(
          "%s{\"dof\": %d, \"replan\": %s, \"mean_ns\": %.0f, \"p99_ns\": %.0f, \"max_ns\": %.0f}",
          i ? ", " : "", timings[i].dof, i >= 3 ? "true" : "false", timings[i].mean_ns,
          timings[i].p99_ns, timings[i].max_ns);
    }
    std::printf("]}\n");
  } else {
    std::printf("motion_bench: seed %llu\n", static_cast<unsigned long long>(seed));
    std::printf(
        "1 DoF, %ld random cases: %ld failures; worst final position %.2e (relative), velocity "
        "%.2e, "
        "acceleration %.2e; worst limit excess %.2e (relative)\n",
        f.cases, f.failures, f.worst_position, f.worst_velocity, f.worst_acceleration,
        f.worst_limit);
    std::printf("  rest to rest, %ld cases: worst |T - T_analytic| / T_analytic = %.2e\n",
                f.rest_cases, f.worst_analytic);
    std::printf(
        "3 DoF, %ld closed-loop moves at 1 kHz: %ld failures; worst final error %.2e, worst limit "
        "excess %.2e\n",
        f.moves, f.move_failures, f.worst_move_error, f.worst_move_limit);
    std::printf(
        "3 DoF, %ld fresh plans from random moving starts: %ld left an axis on its own time "
        "(Sync::kPartial)\n",
        f.sync_plans, f.partial_syncs);
    std::printf("| DoF | update | mean ns | p99 | max |\n|---|---|---|---|---|\n");
    for (int i = 0; i < 6; ++i) {
      const Timing& t = timings[i];
      std::printf("| %d | %s | %.0f | %.0f | %.0f |\n", t.dof, i >= 3 ? "re-planned" : "plan kept",
                  t.mean_ns, t.p99_ns, t.max_ns);
    }
  }
  if (check && (f.failures != 0 || f.move_failures != 0)) {
    std::fprintf(stderr, "motion_bench: %ld of %ld cases and %ld of %ld moves failed\n", f.failures,
                 f.cases, f.move_failures, f.moves);
    return 1;
  }
  return 0;
}
