// Google Benchmark: the surface model (host/model/surface_model.h) at 5,000 contacts, swept
// as the plane sweep takes them (a 35 mm cylinder, rings 4 mm apart, a contact every 2 mm).
// BM_Add: one contact added; BM_Query: one distance and uncertainty; BM_LocalUpdate: a
// contact added and the model's grid (2 mm) evaluated again over its support, all that one
// contact changes; BM_Mesh: the whole mesh.
//   build/host-release/tests/bench/surface_gbench
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <vector>

#include "host/model/surface_model.h"

namespace {

using tactus::Vec3;
using tactus::host::model::SurfaceModel;
using tactus::host::model::SurfacePoint;

constexpr double kPi = 3.14159265358979323846;
constexpr std::size_t kContacts = 5000;

std::vector<SurfacePoint> Sweep(std::size_t count) {
  std::vector<SurfacePoint> out;
  const double r = 0.035;
  const int per_ring = static_cast<int>(2 * kPi * r / 0.002);
  for (int k = 0; out.size() < count; ++k) {
    for (int i = 0; i < per_ring && out.size() < count; ++i) {
      const double a = 2 * kPi * (i + 0.5 * k) / per_ring;
      const Vec3 n(std::cos(a), std::sin(a), 0.0);
      out.push_back({Vec3(0.45, 0.0, 0.012 + 0.004 * k) + r * n, n, k});
    }
  }
  return out;
}

SurfaceModel Filled(std::size_t count) {
  SurfaceModel m;
  for (const SurfacePoint& p : Sweep(count)) m.Add(p);
  return m;
}

// Timed by hand: the copy made for each addition (and its destruction) is left out.
void BM_Add(benchmark::State& state) {
  const std::vector<SurfacePoint> points = Sweep(kContacts + 1);
  const SurfaceModel m = Filled(kContacts);
  for (auto _ : state) {
    SurfaceModel copy = m;
    const auto start = std::chrono::steady_clock::now();
    copy.Add(points.back());
    const auto end = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(copy.size());
    state.SetIterationTime(std::chrono::duration<double>(end - start).count());
  }
}
BENCHMARK(BM_Add)->UseManualTime()->Iterations(2000);

void BM_Query(benchmark::State& state) {
  const SurfaceModel m = Filled(kContacts);
  double z = 0.02;
  for (auto _ : state) {
    z = z > 0.2 ? 0.02 : z + 1e-4;
    benchmark::DoNotOptimize(m.Query(Vec3(0.45 + 0.036, 0.001, z)));
  }
}
BENCHMARK(BM_Query);

void BM_LocalUpdate(benchmark::State& state) {
  SurfaceModel m = Filled(kContacts);
  const SurfacePoint extra{Vec3(0.485, 0.0, 0.1), Vec3::UnitX(), 0};
  const tactus::host::model::SurfaceModelOptions options;
  const double reach = options.support * options.bandwidth;  // each way
  const double cell = tactus::host::model::kSurfaceCell;
  for (auto _ : state) {
    m.Add(extra);
    const int steps = static_cast<int>(reach / cell);
    double sum = 0.0;
    for (int k = -steps; k <= steps; ++k)
      for (int j = -steps; j <= steps; ++j)
        for (int i = -steps; i <= steps; ++i)
          sum += m.Query(extra.point + cell * Vec3(i, j, k)).distance;
    benchmark::DoNotOptimize(sum);
  }
}
BENCHMARK(BM_LocalUpdate)->Unit(benchmark::kMillisecond);

void BM_Mesh(benchmark::State& state) {
  const SurfaceModel m = Filled(kContacts);
  tactus::host::model::TriMesh mesh;
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        m.Mesh(tactus::host::model::kSurfaceCell, tactus::host::model::kSurfaceMargin, mesh));
  }
}
BENCHMARK(BM_Mesh)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
