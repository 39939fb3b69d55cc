// Google Benchmark: one trajectory-generator update for 1, 3 and 6 DoF towards a target that
// changes every 500 updates (both sync modes occur). BM_Update feeds the generator its own
// output (the closed loop of the explorer: the kept plan is followed); BM_Replan moves the
// state by one ulp first, as a measured state would, so every update plans afresh.
//   build/host-release/tests/bench/motion_gbench
#include <benchmark/benchmark.h>

#include <cmath>

#include "common/random.h"
#include "firmware/core/motion/trajectory_generator.h"

namespace {

template <int N, bool kReplan>
void Updates(benchmark::State& bench_state) {
  using Gen = tactus::motion::TrajectoryGenerator<N>;
  Gen gen;
  std::array<tactus::motion::Limits, static_cast<std::size_t>(N)> limits;
  for (auto& l : limits) l = tactus::motion::Limits{0.1, 0.5, 5.0};
  static_cast<void>(gen.SetLimits(limits));
  tactus::Random random(3);
  typename Gen::State s;
  typename Gen::Vec target = Gen::Vec::Zero();
  long k = 0;
  for (auto _ : bench_state) {
    if (k++ % 500 == 0) {
      for (int i = 0; i < N; ++i) target(i) = random.Uniform(-0.1, 0.1);
    }
    const typename Gen::Step step = gen.ToPosition(s, target, 0.001);
    s = step.next;
    if (kReplan) s.position(0) = std::nextafter(s.position(0), 1.0);
    benchmark::DoNotOptimize(s);
  }
}

template <int N>
void BM_Update(benchmark::State& s) {
  Updates<N, false>(s);
}
template <int N>
void BM_Replan(benchmark::State& s) {
  Updates<N, true>(s);
}

BENCHMARK(BM_Update<1>);
BENCHMARK(BM_Update<3>);
BENCHMARK(BM_Update<6>);
BENCHMARK(BM_Replan<1>);
BENCHMARK(BM_Replan<3>);
BENCHMARK(BM_Replan<6>);

}  // namespace

BENCHMARK_MAIN();
