// Contact-solver benchmark: Monte Carlo over random contacts on the lower and lateral
// tip, against each solver's own Cramer-Rao bound.
//
//   contact_bench [--trials N] [--seed S] [--iterations K] [--json] [--check]
//
// R = 10 mm, sensor-to-tip 100 mm, ATI Mini45 noise (one sample, and a 0.1 s window),
// |F| in {0.5, 2, 5} N, friction ratio mu in {0, 0.3} with the tip sliding. Reports per
// solver and case: RMS 3-D point error, RMS distance to the true tangent plane, the
// bound, their ratio, the share of contacts the solver flagged, and ns per solve.
// --check exits 1 unless the figures of docs/contact.md hold.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "firmware/core/contact/fusion_solver.h"
#include "firmware/core/contact/paper_rule.h"
#include "firmware/core/contact/wrench_solver.h"
#include "tests/bench/contact_crb.h"
#include "tests/support/contact_fixtures.h"

namespace tactus::bench {
namespace {

using contact::ContactEstimate;
using contact::SolverConfig;
using contact::WrenchNoise;

enum class Solver { kPaper, kWrench, kFusion, kFusionSlide };
const char* Name(Solver s) {
  switch (s) {
    case Solver::kPaper:
      return "paper";
    case Solver::kWrench:
      return "wrench";
    case Solver::kFusion:
      return "fusion";
    case Solver::kFusionSlide:
      return "fusion_slide";
  }
  return "?";
}
CrbModel ModelOf(Solver s) {
  switch (s) {
    case Solver::kPaper:
      return CrbModel::kForceOnlyFrictionless;
    case Solver::kWrench:
    case Solver::kFusion:
      return CrbModel::kFreeForce;
    case Solver::kFusionSlide:
      return CrbModel::kSliding;
  }
  return CrbModel::kFreeForce;
}

struct Options {
  int trials = 20000;
  std::uint64_t seed = 1;
  int iterations = SolverConfig{}.max_iterations;
  bool json = false;
  bool check = false;
};

struct Row {
  Solver solver;
  double window_s, force_n, mu;
  int trials = 0, ok = 0;
  double rms_mm = 0, plane_mm = 0, crb_mm = 0, ns = 0;
  double ratio() const { return crb_mm > 0 ? rms_mm / crb_mm : 0.0; }
  double flagged_pct() const { return 100.0 * (trials - ok) / std::max(trials, 1); }
};

struct Case {
  TrueContact truth;
  Wrench measured;
};

ContactEstimate Solve(Solver solver, const SolverConfig& config, const Case& c) {
  switch (solver) {
    case Solver::kPaper:
      return contact::SolvePaperRule(config, c.measured);
    case Solver::kWrench:
      return contact::SolveFullWrench(config, c.measured);
    case Solver::kFusion:
      return contact::SolveFusion(config, c.measured);
    case Solver::kFusionSlide: {
      contact::FusionOptions told;
      told.friction = contact::FrictionModel::kSlidingDirection;
      told.tip_velocity = c.truth.slide;
      return contact::SolveFusion(config, c.measured, told);
    }
  }
  return {};
}

std::vector<Case> MakeCases(const SolverConfig& config, double force_n, double mu, int trials,
                            Random& random) {
  std::vector<Case> cases(static_cast<std::size_t>(trials));
  for (Case& c : cases) {
    const Vec3 n = testing::RandomNormalInCap(random, config.tool.Axis(), -0.3);
    const Vec3 slide = testing::RandomTangent(random, n);
    const double lambda = force_n / std::sqrt(1.0 + mu * mu);
    c.truth = {n, slide, lambda, mu * lambda};
    c.measured = testing::AddNoise(
        random, testing::TipContactWrench(config.tool, n, slide, force_n, mu), config.noise);
  }
  return cases;
}

Row Measure(Solver solver, const SolverConfig& config, const std::vector<Case>& cases,
            double window_s, double force_n, double mu) {
  Row row{solver, window_s, force_n, mu};
  double sq = 0, plane_sq = 0, crb_sq = 0;
  for (const Case& c : cases) {
    const ContactEstimate e = Solve(solver, config, c);
    ++row.trials;
    crb_sq += PointCrbSq(ModelOf(solver), config.tool, config.noise, c.truth);
    if (!e.ok()) continue;
    ++row.ok;
    const Vec3 truth = config.tool.tip_centre + config.tool.tip_radius * c.truth.normal;
    const Vec3 error = e.point - truth;
    sq += error.squaredNorm();
    plane_sq += std::pow(error.dot(c.truth.normal), 2);
  }
  row.rms_mm = 1e3 * std::sqrt(sq / std::max(row.ok, 1));
  row.plane_mm = 1e3 * std::sqrt(plane_sq / std::max(row.ok, 1));
  row.crb_mm = 1e3 * std::sqrt(crb_sq / row.trials);
  // Timing: the same cases again, nothing but the solve in the loop.
  double sink = 0.0;
  const auto start = std::chrono::steady_clock::now();
  for (const Case& c : cases) sink += Solve(solver, config, c).point.x();
  const auto stop = std::chrono::steady_clock::now();
  row.ns = std::chrono::duration<double, std::nano>(stop - start).count() /
           static_cast<double>(cases.size());
  if (!std::isfinite(sink)) std::fprintf(stderr, "non-finite result\n");
  return row;
}

struct ShaftResult {
  const char* solver;
  int trials = 0, flagged = 0, reported_on_tip = 0;
};

std::vector<ShaftResult> ShaftTouches(const Options& options) {
  SolverConfig config;
  config.noise = WrenchNoise::Mini45Window100ms();
  config.max_iterations = options.iterations;
  Random random(options.seed + 7);
  const double junction = config.tool.tip_centre.norm() - config.tool.tip_radius;
  std::vector<ShaftResult> results = {{"wrench"}, {"fusion"}, {"fusion_slide"}};
  const int trials = std::max(options.trials / 4, 1000);
  for (int i = 0; i < trials; ++i) {
    const double height = random.Uniform(0.01, junction - 0.001);
    const Vec3 slide = testing::RandomTangent(random, config.tool.Axis());
    const Wrench w = testing::AddNoise(
        random,
        testing::ShaftContactWrench(config.tool, height, random.Uniform(0.0, 6.2831853),
                                    random.Uniform(0.5, 5.0), random.Uniform(0.0, 0.3), slide),
        config.noise);
    contact::FusionOptions told;
    told.friction = contact::FrictionModel::kSlidingDirection;
    told.tip_velocity = slide;
    const ContactEstimate estimates[] = {contact::SolveFullWrench(config, w),
                                         contact::SolveFusion(config, w),
                                         contact::SolveFusion(config, w, told)};
    for (std::size_t k = 0; k < 3; ++k) {
      ++results[k].trials;
      if (!estimates[k].ok()) ++results[k].flagged;
      if (estimates[k].ok()) ++results[k].reported_on_tip;
    }
  }
  return results;
}

bool ParseArgs(int argc, char** argv, Options& o) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&](const char* name) -> const char* {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "contact_bench: %s needs a value\n", name);
        return nullptr;
      }
      return argv[++i];
    };
    if (a == "--json") {
      o.json = true;
    } else if (a == "--check") {
      o.check = true;
    } else if (a == "--trials" || a == "--seed" || a == "--iterations") {
      const char* v = value(a.c_str());
      if (v == nullptr) return false;
      char* end = nullptr;
      const long long n = std::strtoll(v, &end, 10);
      if (*end != '\0' || n < 1) {
        std::fprintf(stderr, "contact_bench: %s wants a positive integer, not '%s'\n", a.c_str(),
                     v);
        return false;
      }
      if (a == "--trials") o.trials = static_cast<int>(n);
      if (a == "--seed") o.seed = static_cast<std::uint64_t>(n);
      if (a == "--iterations") o.iterations = static_cast<int>(std::min(n, 50LL));
    } else {
      std::fprintf(stderr,
                   "usage: contact_bench [--trials N] [--seed S] [--iterations K] [--json] "
                   "[--check]\n  unknown argument '%s'\n",
                   a.c_str());
      return false;
    }
  }
  return true;
}

int Run(const Options& options) {
  std::vector<Row> rows;
  const struct {
    double window_s;
    WrenchNoise noise;
  } windows[] = {{0.001, WrenchNoise::Mini45Sample()}, {0.1, WrenchNoise::Mini45Window100ms()}};
  const Solver solvers[] = {Solver::kPaper, Solver::kWrench, Solver::kFusion, Solver::kFusionSlide};
  Random random(options.seed);
  for (const auto& window : windows) {
    for (double force : {0.5, 2.0, 5.0}) {
      for (double mu : {0.0, 0.3}) {
        SolverConfig config;
        config.noise = window.noise;
        config.max_iterations = options.iterations;
        const std::vector<Case> cases = MakeCases(config, force, mu, options.trials, random);
        for (Solver s : solvers)
          rows.push_back(Measure(s, config, cases, window.window_s, force, mu));
        if (!options.json) std::fprintf(stderr, "\rcontact_bench: %zu/48 rows", rows.size());
      }
    }
  }
  const std::vector<ShaftResult> shaft = ShaftTouches(options);
  if (!options.json) std::fprintf(stderr, "\r%40s\r", "");

  if (options.json) {
    std::printf("{\"trials\": %d, \"seed\": %llu, \"iterations\": %d, \"rows\": [\n",
                options.trials, static_cast<unsigned long long>(options.seed), options.iterations);
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const Row& r = rows[i];
      std::printf(
          "  {\"solver\": \"%s\", \"force_n\": %.1f, \"mu\": %.1f, \"window_s\": %.3f, "
          "\"rms_mm\": %.5f, \"plane_mm\": %.5f, \"crb_mm\": %.5f, \"ratio\": %.4f, "
          "\"flagged_pct\": %.3f, \"ns_per_solve\": %.1f}%s\n",
          Name(r.solver), r.force_n, r.mu, r.window_s, r.rms_mm, r.plane_mm, r.crb_mm, r.ratio(),
          r.flagged_pct(), r.ns, i + 1 < rows.size() ? "," : "");
    }
    std::printf("], \"shaft\": [\n");
    for (std::size_t i = 0; i < shaft.size(); ++i) {
      std::printf(
          "  {\"solver\": \"%s\", \"trials\": %d, \"flagged_pct\": %.3f, "
          "\"reported_on_tip\": %d}%s\n",
          shaft[i].solver, shaft[i].trials, 100.0 * shaft[i].flagged / shaft[i].trials,
          shaft[i].reported_on_tip, i + 1 < shaft.size() ? "," : "");
    }
    std::printf("]}\n");
  } else {
    std::printf("contact_bench: %d trials per row, seed %llu, fusion iterations %d\n",
                options.trials, static_cast<unsigned long long>(options.seed), options.iterations);
    std::printf(
        "| window | F (N) | mu  | solver       | RMS 3-D (mm) | plane (mm) | CRB (mm) | "
        "RMS/CRB | flagged | ns/solve |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|---|\n");
    for (const Row& r : rows) {
      std::printf(
          "| %s | %.1f | %.1f | %-12s | %12.4f | %10.5f | %8.4f | %7.3f | %6.2f%% | %8.0f |\n",
          r.window_s < 0.01 ? "1 sample" : "0.1 s", r.force_n, r.mu, Name(r.solver), r.rms_mm,
          r.plane_mm, r.crb_mm, r.ratio(), r.flagged_pct(), r.ns);
    }
    std::printf(
        "\nShaft touches (0.1 s window, 0.5-5 N, mu 0-0.3, heights 10 mm to 1 mm "
        "below the tip):\n| solver | touches | flagged | reported as tip contacts |\n"
        "|---|---|---|---|\n");
    for (const ShaftResult& s : shaft) {
      std::printf("| %s | %d | %.2f%% | %d |\n", s.solver, s.trials, 100.0 * s.flagged / s.trials,
                  s.reported_on_tip);
    }
  }

  if (!options.check) return 0;
  int failures = 0;
  auto fail = [&](const char* what, const Row& r) {
    std::fprintf(stderr,
                 "check failed: %s (%s, %.1f N, mu %.1f, window %.3f s: RMS %.4f mm, "
                 "CRB %.4f mm, plane %.5f mm)\n",
                 what, Name(r.solver), r.force_n, r.mu, r.window_s, r.rms_mm, r.crb_mm, r.plane_mm);
    ++failures;
  };
  for (const Row& r : rows) {
    const bool fusion = r.solver == Solver::kFusion || r.solver == Solver::kFusionSlide;
    if (fusion && r.ratio() > 1.25) fail("fusion RMS above 1.25x its Cramer-Rao bound", r);
    if (r.solver == Solver::kFusionSlide && r.force_n == 2.0 && r.mu == 0.3 && r.window_s > 0.01) {
      if (r.rms_mm > 0.25) fail("fusion RMS above 0.25 mm at 2 N, mu 0.3, 0.1 s", r);
      if (r.plane_mm > 0.02) fail("fusion plane distance above 0.02 mm at 2 N, mu 0.3, 0.1 s", r);
    }
    if (r.solver == Solver::kPaper && r.mu == 0.3 && r.window_s > 0.01 && r.force_n == 5.0 &&
        std::abs(r.rms_mm - 2.9) > 0.15) {
      fail("paper rule friction bias not near R*atan(mu) = 2.9 mm", r);
    }
  }
  for (const ShaftResult& s : shaft) {
    if (s.flagged < 0.99 * s.trials || s.reported_on_tip != s.trials - s.flagged) {
      std::fprintf(stderr, "check failed: %s flagged %d of %d shaft touches\n", s.solver, s.flagged,
                   s.trials);
      ++failures;
    }
  }
  if (failures == 0) std::fprintf(stderr, "contact_bench: all checks hold\n");
  return failures == 0 ? 0 : 1;
}

}  // namespace
}  // namespace tactus::bench

int main(int argc, char** argv) {
  tactus::bench::Options options;
  if (!tactus::bench::ParseArgs(argc, argv, options)) return 2;
  return tactus::bench::Run(options);
}
