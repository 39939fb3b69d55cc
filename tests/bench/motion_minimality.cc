// Independent check that the one-axis profiles are time-optimal from general starts.
//
//   motion_minimality [--cases N] [--seed S] [--intervals K] [--max-gap G] [--braking] [--check]
//
// For a random case (limits, a start inside the limits, moving or not, a target) the
// generator's duration T is compared with a lower bound on the true minimum found without
// any of its algebra: a linear program (GLPK) that every trajectory obeying the limits
// satisfies, sampled at K + 1 instants over a trial duration (a relaxation). If it is
// infeasible for a duration, no trajectory of that duration exists. Bisection on the duration
// finds the shortest one the relaxation admits, T_lb <= T_min <= T; the certified gap is
// 1 - T_lb / T. A generator slower than optimal by more than the relaxation's own looseness
// (about 1/K) shows as a gap above --max-gap; and T itself must be admitted (the generator's
// profile is a trajectory), else the case is inconsistent.
//
// The relaxation, for samples (p_k, v_k, a_k) h = T / K apart, from the start to (target,
// 0, 0). On every interval write a(t) = chord(t) + d(t), the chord joining a_k and a_k+1;
// any a(t) with |a'| <= J and |a| <= A gives, with e = integral of d and
// G = integral of (t - h/2) d:
//   |a_k| <= A, |v_k| <= V,
//   |a_k+1 - a_k| <= J h,  |v_k+1 - v_k| <= A h,  |p_k+1 - p_k| <= V h,
//   v_k+1 = v_k + h (a_k + a_k+1) / 2 + e,                  |e| <= J h^2 / 4,
//   p_k+1 = p_k + h (v_k + v_k+1) / 2 - h^2 (a_k+1 - a_k) / 12 - G,  |G| <= J h^3 / 8,
//   |G| <= (h / 2) (e + 2 A h + h (a_k + a_k+1)),  |G| <= (h / 2) (-e + 2 A h - h (a_k + a_k+1)).
// d vanishes at both ends and its slope is within J of the chord's, so |d| is under a tent
// of area J h^2 / 4; |G| <= (h / 2) * integral |d|; and integral |d| = +-e + 2 * (the part of d
// of the other sign), which a(t) in [-A, A] bounds by the chord's distance from -+A. The
// last two make a hold at the acceleration limit exact.
//
// --braking draws only starts braking towards a target between their two stops (issue 27's
// case, where the generator once took up to 28% longer than the minimum).
#include <glpk.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "common/random.h"
#include "firmware/core/motion/jerk_profile.h"
#include "tests/support/motion_fixtures.h"

namespace tactus::motion {
namespace {

struct Options {
  long cases = 200;
  unsigned long seed = 1;
  int intervals = 400;
  double max_gap = 0.005;
  bool check = false;
  bool braking = false;
};

enum class Verdict { kFeasible, kInfeasible, kUndecided };

constexpr int kLpTimeLimitMs = 20000;

// Whether the relaxation admits a trajectory of `duration` from `start` to rest at `target`.
Verdict Relaxation(const State& start, double target, const Limits& l, double duration,
                   int intervals) {
  const int k_max = intervals;
  const double h = duration / k_max;
  glp_prob* lp = glp_create_prob();
  // Columns (1-based): p_k, v_k, a_k for k = 0..K, then e_k, G_k for k = 0..K-1.
  const int nodes = k_max + 1;
  auto p = [&](int k) { return 1 + k; };
  auto v = [&](int k) { return 1 + nodes + k; };
  auto a = [&](int k) { return 1 + 2 * nodes + k; };
  auto e = [&](int k) { return 1 + 3 * nodes + k; };
  auto g = [&](int k) { return 1 + 3 * nodes + k_max + k; };
  glp_add_cols(lp, 3 * nodes + 2 * k_max);
  for (int k = 0; k < nodes; ++k) {
    glp_set_col_bnds(lp, p(k), GLP_FR, 0.0, 0.0);
    glp_set_col_bnds(lp, v(k), GLP_DB, -l.velocity, l.velocity);
    glp_set_col_bnds(lp, a(k), GLP_DB, -l.acceleration, l.acceleration);
  }
  glp_set_col_bnds(lp, p(0), GLP_FX, 0.0, 0.0);
  glp_set_col_bnds(lp, v(0), GLP_FX, start.velocity, start.velocity);
  glp_set_col_bnds(lp, a(0), GLP_FX, start.acceleration, start.acceleration);
  const double distance = target - start.position;
  glp_set_col_bnds(lp, p(k_max), GLP_FX, distance, distance);
  glp_set_col_bnds(lp, v(k_max), GLP_FX, 0.0, 0.0);
  glp_set_col_bnds(lp, a(k_max), GLP_FX, 0.0, 0.0);
  const double e_max = l.jerk * h * h / 4.0, g_max = l.jerk * h * h * h / 8.0;
  for (int k = 0; k < k_max; ++k) {
    glp_set_col_bnds(lp, e(k), GLP_DB, -e_max, e_max);
    glp_set_col_bnds(lp, g(k), GLP_DB, -g_max, g_max);
  }
  // Rows: nine per interval.
  constexpr int kRows = 9;
  glp_add_rows(lp, kRows * k_max);
  std::vector<int> ia{0}, ja{0};
  std::vector<double> ar{0.0};
  auto put = [&](int row, int col, double value) {
    ia.push_back(row);
    ja.push_back(col);
    ar.push_back(value);
  };
  const double ah2 = l.acceleration * h * h;
  for (int k = 0; k < k_max; ++k) {
    const int r = 1 + kRows * k;
    glp_set_row_bnds(lp, r, GLP_FX, 0.0, 0.0);  // velocity: the chord's area plus e
    put(r, v(k + 1), 1.0);
    put(r, v(k), -1.0);
    put(r, a(k), -h / 2.0);
    put(r, a(k + 1), -h / 2.0);
    put(r, e(k), -1.0);
    glp_set_row_bnds(lp, r + 1, GLP_FX, 0.0, 0.0);  // position: trapezoid, chord term, G
    put(r + 1, p(k + 1), 1.0);
    put(r + 1, p(k), -1.0);
    put(r + 1, v(k), -h / 2.0);
    put(r + 1, v(k + 1), -h / 2.0);
    put(r + 1, a(k + 1), h * h / 12.0);
    put(r + 1, a(k), -h * h / 12.0);
    put(r + 1, g(k), 1.0);
    glp_set_row_bnds(lp, r + 2, GLP_DB, -l.jerk * h, l.jerk * h);  // jerk
    put(r + 2, a(k + 1), 1.0);
    put(r + 2, a(k), -1.0);
    glp_set_row_bnds(lp, r + 3, GLP_DB, -l.acceleration * h, l.acceleration * h);
    put(r + 3, v(k + 1), 1.0);
    put(r + 3, v(k), -1.0);
    glp_set_row_bnds(lp, r + 4, GLP_DB, -l.velocity * h, l.velocity * h);
    put(r + 4, p(k + 1), 1.0);
    put(r + 4, p(k), -1.0);
    // |G| <= (h / 2) (+-e + 2 A h +- h (a_k + a_k+1)): the bounds on the area of |d|.
    for (int side = 0; side < 4; ++side) {
      const double sg = side % 2 == 0 ? 1.0 : -1.0;  // which sign of G
      const double se = side < 2 ? -1.0 : 1.0;       // (i) or (ii)
      const int row = r + 5 + side;
      glp_set_row_bnds(lp, row, GLP_UP, 0.0, ah2);
      put(row, g(k), sg);
      put(row, e(k), se * h / 2.0);
      put(row, a(k), se * h * h / 2.0);
      put(row, a(k + 1), se * h * h / 2.0);
    }
  }
  glp_load_matrix(lp, static_cast<int>(ia.size()) - 1, ia.data(), ja.data(), ar.data());
  glp_scale_prob(lp, GLP_SF_AUTO);
  // The dual simplex is fast here but has been seen to call a feasible problem infeasible;
  // a false "infeasible" would overstate optimality, so only a primal simplex's verdict
  // of infeasibility counts (a primal that fails to decide counts as feasible: the
  // conservative side, and counted).
  glp_smcp parm;
  glp_init_smcp(&parm);
  parm.msg_lev = GLP_MSG_OFF;
  parm.presolve = GLP_ON;
  parm.meth = GLP_DUALP;
  // A simplex that has not decided in this long (seen once on a braking start, GLPK cycling
  // on a badly scaled program) gives up: the verdict is then undecided, the conservative side.
  parm.tm_lim = kLpTimeLimitMs;
  Verdict verdict = Verdict::kFeasible;
  if (glp_simplex(lp, &parm) != 0 || glp_get_status(lp) != GLP_OPT) {
    parm.meth = GLP_PRIMAL;
    const int ret = glp_simplex(lp, &parm);
    if (ret == GLP_ENOPFS || (ret == 0 && glp_get_status(lp) == GLP_NOFEAS)) {
      verdict = Verdict::kInfeasible;
    } else if (ret != 0 || glp_get_status(lp) != GLP_OPT) {
      verdict = Verdict::kUndecided;
    }
  }
  glp_delete_prob(lp);
  return verdict;
}

bool Parse(int argc, char** argv, Options& o) {
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const bool has_value = i + 1 < argc;
    if (arg == "--cases" && has_value) {
      o.cases = std::strtol(argv[++i], nullptr, 10);
    } else if (arg == "--seed" && has_value) {
      o.seed = std::strtoul(argv[++i], nullptr, 10);
    } else if (arg == "--intervals" && has_value) {
      o.intervals = static_cast<int>(std::strtol(argv[++i], nullptr, 10));
    } else if (arg == "--max-gap" && has_value) {
      o.max_gap = std::strtod(argv[++i], nullptr);
    } else if (arg == "--braking") {
      o.braking = true;
    } else if (arg == "--check") {
      o.check = true;
    } else {
      std::fprintf(stderr,
                   "usage: motion_minimality [--cases N] [--seed S] [--intervals K] "
                   "[--max-gap G] [--braking] [--check]\n");
      return false;
    }
  }
  if (o.cases < 1 || o.intervals < 10 || !(o.max_gap > 0.0)) {
    std::fprintf(stderr, "motion_minimality: --cases >= 1, --intervals >= 10, --max-gap > 0\n");
    return false;
  }
  return true;
}

int Run(const Options& o) {
  glp_term_out(GLP_OFF);
  Random r(o.seed);
  long over = 0, inconsistent = 0, done = 0, undecided = 0;
  // Undecided counts as feasible (the side that can only widen the gap).
  auto feasible = [&](const State& s0, double tgt, const Limits& lim, double duration) {
    const Verdict v = Relaxation(s0, tgt, lim, duration, o.intervals);
    if (v == Verdict::kUndecided) ++undecided;
    return v != Verdict::kInfeasible;
  };
  std::vector<double> gaps;
  for (long i = 0; i < o.cases; ++i) {
    const Limits l = testing::RandomLimits(r);
    State start = testing::RandomFeasibleState(r, l);
    double target = start.position + r.Uniform(-1.0, 1.0) * 20.0 * l.velocity;
    if (o.braking && !testing::RandomBrakingCase(r, l, start, target)) continue;
    const double t = Profile::ToPosition(start, target, l).value().duration();
    if (!(t > 0.0)) continue;
    ++done;
    if (!feasible(start, target, l, t * (1.0 + 1e-9))) {
      ++inconsistent;
      std::printf(
          "case %ld: the generator's duration %.9g s is not admitted (inconsistent): limits "
          "%.17g %.17g %.17g, start %.17g %.17g %.17g, target %.17g\n",
          i, t, l.velocity, l.acceleration, l.jerk, start.position, start.velocity,
          start.acceleration, target);
      continue;
    }
    // Bisection on the duration: lo infeasible, hi feasible.
    double lo = t * (1.0 - 2.0 * o.max_gap), hi = t;
    const long undecided_before = undecided;
    if (feasible(start, target, l, lo)) {
      ++over;
      gaps.push_back(2.0 * o.max_gap);
      std::printf(
          "case %ld: a %.1f%% shorter duration is admitted%s: T %.9g s, limits %.17g %.17g "
          "%.17g, start %.17g %.17g %.17g, target %.17g\n",
          i, 200.0 * o.max_gap,
          undecided > undecided_before ? " (the LP was undecided, taken as feasible)" : "", t,
          l.velocity, l.acceleration, l.jerk, start.position, start.velocity, start.acceleration,
          target);
      continue;
    }
    for (int step = 0; step < 6; ++step) {
      const double mid = 0.5 * (lo + hi);
      (feasible(start, target, l, mid) ? hi : lo) = mid;
    }
    const double gap = 1.0 - lo / t;  // lo: the longest duration shown impossible
    gaps.push_back(gap);
    if (gap > o.max_gap) {
      ++over;
      std::printf("case %ld: certified gap %.3g above %.3g%s\n", i, gap, o.max_gap,
                  undecided > undecided_before ? " (with undecided LPs, taken as feasible)" : "");
    }
    if ((i + 1) % 10 == 0)
      std::fprintf(stderr, "motion_minimality: %ld/%ld cases\n", i + 1, o.cases);
  }
  std::sort(gaps.begin(), gaps.end());
  const auto at = [&](double q) {
    return gaps.empty()
               ? 0.0
               : gaps[std::min(gaps.size() - 1,
                               static_cast<std::size_t>(q * static_cast<double>(gaps.size())))];
  };
  double mean = 0.0;
  for (double g : gaps) mean += g;
  if (!gaps.empty()) mean /= static_cast<double>(gaps.size());
  std::printf(
      "motion_minimality: seed %lu, %ld cases from %s starts, K = %d intervals: no duration "
      "shorter than (1 - gap) T is feasible; gap mean %.2e, median %.2e, p99 %.2e, max %.2e; "
      "%ld above %.3g, %ld inconsistent; %ld LPs undecided (taken as feasible)\n",
      o.seed, done, o.braking ? "braking" : "moving", o.intervals, mean, at(0.5), at(0.99),
      gaps.empty() ? 0.0 : gaps.back(), over, o.max_gap, inconsistent, undecided);
  if (o.check && (over > 0 || inconsistent > 0)) return 1;
  return 0;
}

}  // namespace
}  // namespace tactus::motion

int main(int argc, char** argv) {
  tactus::motion::Options o;
  if (!tactus::motion::Parse(argc, argv, o)) return 2;
  return tactus::motion::Run(o);
}
