// Google Benchmark: one trajectory-generator update for 1, 3 and 6 DoF, re-planned from a
// moving state towards a target that changes every 500 updates (both sync modes occur).
//   build/host-release/tests/bench/motion_gbench
#include <benchmark/benchmark.h>

#include "common/random.h"
#include "firmware/core/motion/trajectory_generator.h"

namespace {

template <int N>
void BM_Update(benchmark::State& bench_state) {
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
    benchmark::DoNotOptimize(s);
  }
}

BENCHMARK(BM_Update<1>);
BENCHMARK(BM_Update<3>);
BENCHMARK(BM_Update<6>);

}  // namespace

BENCHMARK_MAIN();
