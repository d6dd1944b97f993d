// The search: NLopt from one or more starts, then Gauss-Newton polish on the weighted residuals.
#include <chrono>
#include <cmath>
#include <cstdint>
#include <nlopt.hpp>
#include <sstream>

#include "libfdm/sim/dynamics.h"
#include "trim/problem.h"

namespace sortie::trim {

using detail::Problem;
using Clock = std::chrono::steady_clock;

const char* to_string(Algorithm a) {
  switch (a) {
    case Algorithm::kSlsqp:
      return "slsqp";
    case Algorithm::kCobyla:
      return "cobyla";
    case Algorithm::kBobyqa:
      return "bobyqa";
    case Algorithm::kNelderMead:
      return "nelder-mead";
    case Algorithm::kAuglag:
      return "auglag";
  }
  return "?";
}

std::optional<Algorithm> parse_algorithm(const std::string& name) {
  for (Algorithm a : {Algorithm::kSlsqp, Algorithm::kCobyla, Algorithm::kBobyqa,
                      Algorithm::kNelderMead, Algorithm::kAuglag})
    if (name == to_string(a)) return a;
  if (name == "neldermead") return Algorithm::kNelderMead;
  return std::nullopt;
}

namespace {

constexpr double kFdStep = 1e-7;  // scaled units (fraction of each variable's range)

struct Search {
  Problem& p;
  const TrimSpec& spec;
  const Progress& progress;
  Clock::time_point deadline;
  std::vector<double> best_x;
  double best_cost = 1e300;
  bool best_within = false;
  bool out_of_time = false;
  int nlopt_calls = 0;
  int since_improvement = 0;  // NLopt calls since the best cost of this start last dropped
  double start_best = 1e300;

  // Objective for NLopt (gradient by central differences when asked).
  double objective(const std::vector<double>& x, std::vector<double>& grad) {
    if (Clock::now() > deadline) {
      out_of_time = true;
      throw nlopt::forced_stop();
    }
    std::vector<double> r(p.m());
    double c = 1e30;
    bool within = false;
    if (p.residuals(x.data(), r.data())) {
      c = 0.0;
      for (double v : r) c += v * v;
      within = p.within_tolerance(r.data());
    }
    ++nlopt_calls;
    if (progress) progress(p.evaluations(), c, x);
    if (c < best_cost) {
      best_cost = c;
      best_x = x;
      best_within = within;
    }
    // A start that stalls (SLSQP circling a kink of a table or a switch) gives way to the next.
    if (c < start_best * (1.0 - 1e-9)) {
      start_best = c;
      since_improvement = 0;
    } else if (++since_improvement > 200) {
      throw nlopt::forced_stop();
    }
    if (!grad.empty()) {
      std::vector<double> xx = x;
      for (std::size_t j = 0; j < x.size(); ++j) {
        const double up = std::min(x[j] + kFdStep, 1.0), dn = std::max(x[j] - kFdStep, 0.0);
        xx[j] = up;
        const double cp = p.cost(xx.data());
        xx[j] = dn;
        const double cm = p.cost(xx.data());
        xx[j] = x[j];
        grad[j] = (cp - cm) / (up - dn);
      }
    }
    if (within) throw nlopt::forced_stop();
    return c;
  }

  static double thunk(const std::vector<double>& x, std::vector<double>& g, void* self) {
    return static_cast<Search*>(self)->objective(x, g);
  }

  void run_nlopt(std::vector<double> x) {
    const std::size_t n = p.n();
    since_improvement = 0;
    start_best = 1e300;
    nlopt::algorithm alg = nlopt::LD_SLSQP;
    switch (spec.algorithm) {
      case Algorithm::kSlsqp:
        alg = nlopt::LD_SLSQP;
        break;
      case Algorithm::kCobyla:
        alg = nlopt::LN_COBYLA;
        break;
      case Algorithm::kBobyqa:
        alg = n >= 2 ? nlopt::LN_BOBYQA : nlopt::LN_COBYLA;
        break;
      case Algorithm::kNelderMead:
        alg = nlopt::LN_NELDERMEAD;
        break;
      case Algorithm::kAuglag:
        alg = nlopt::AUGLAG;
        break;
    }
    nlopt::opt opt(alg, static_cast<unsigned>(n));
    if (spec.algorithm == Algorithm::kAuglag) {
      nlopt::opt local(nlopt::LD_SLSQP, static_cast<unsigned>(n));
      local.set_ftol_abs(1e-16);
      local.set_xtol_rel(1e-10);
      opt.set_local_optimizer(local);
    }
    opt.set_lower_bounds(std::vector<double>(n, 0.0));
    opt.set_upper_bounds(std::vector<double>(n, 1.0));
    opt.set_min_objective(&Search::thunk, this);
    opt.set_ftol_abs(1e-18);
    opt.set_xtol_rel(1e-12);
    opt.set_maxeval(spec.max_evaluations);
    const double left = std::chrono::duration<double>(deadline - Clock::now()).count();
    opt.set_maxtime(std::max(left, 1e-3));
    if (alg != nlopt::LD_SLSQP && alg != nlopt::AUGLAG) opt.set_initial_step(0.05);
    double f = 0.0;
    try {
      opt.optimize(x, f);
    } catch (const nlopt::forced_stop&) {
    } catch (const std::exception&) {
      // roundoff-limited or invalid-argument stops: the best point so far is kept
    }
  }

  // Gauss-Newton on the weighted residuals, projected on the bounds, with step halving.
  void polish(std::vector<double> x) {
    const std::size_t n = p.n(), m = p.m();
    std::vector<double> r(m), J;
    if (!p.residuals(x.data(), r.data())) return;
    double c = 0.0;
    for (double v : r) c += v * v;
    for (int it = 0; it < 30 && Clock::now() < deadline; ++it) {
      if (p.within_tolerance(r.data()) && c < 1e-24) break;
      if (!p.jacobian(x.data(), 1e-6, J)) return;
      Eigen::MatrixXd A =
          Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
              J.data(), static_cast<long>(m), static_cast<long>(n));
      Eigen::VectorXd b = -Eigen::Map<Eigen::VectorXd>(r.data(), static_cast<long>(m));
      // Columns of variables pinned at a bound and pushed outward are dropped.
      Eigen::VectorXd dx = A.completeOrthogonalDecomposition().solve(b);
      for (std::size_t j = 0; j < n; ++j)
        if ((x[j] <= 0.0 && dx[j] < 0.0) || (x[j] >= 1.0 && dx[j] > 0.0)) {
          A.col(static_cast<long>(j)).setZero();
        }
      dx = A.completeOrthogonalDecomposition().solve(b);
      bool improved = false;
      for (double step = 1.0; step > 1e-3; step *= 0.5) {
        std::vector<double> xt(n), rt(m);
        for (std::size_t j = 0; j < n; ++j) xt[j] = std::clamp(x[j] + step * dx[j], 0.0, 1.0);
        if (!p.residuals(xt.data(), rt.data())) continue;
        double ct = 0.0;
        for (double v : rt) ct += v * v;
        if (ct < c) {
          x = xt;
          r = rt;
          c = ct;
          improved = true;
          break;
        }
      }
      if (!improved) break;
    }
    if (c <= best_cost || best_x.empty()) {
      best_cost = c;
      best_x = x;
      best_within = p.within_tolerance(r.data());
    }
  }
};

// Deterministic start points: the initial guess, then points drawn (splitmix64 on the start
// index) around it, spreading wider with each start.
std::vector<double> start_point(const std::vector<double>& x0, int k) {
  if (k == 0) return x0;
  std::vector<double> x(x0.size());
  std::uint64_t z = 0x9E3779B97F4A7C15ull * static_cast<std::uint64_t>(k + 1);
  const double spread = std::min(1.0, 0.15 * k);
  for (std::size_t i = 0; i < x.size(); ++i) {
    z += 0x9E3779B97F4A7C15ull;
    std::uint64_t y = z;
    y = (y ^ (y >> 30)) * 0xBF58476D1CE4E5B9ull;
    y = (y ^ (y >> 27)) * 0x94D049BB133111EBull;
    y ^= y >> 31;
    const double u = static_cast<double>(y >> 11) * 0x1.0p-53;
    x[i] = std::clamp(x0[i] + spread * (u - 0.5), 0.0, 1.0);
  }
  return x;
}

// The bounds that hold the best point back: variables at a bound whose cost gradient points out
// of the box (the residuals would fall past the bound), at a point where the other variables
// cannot lower the cost much (the Gauss-Newton step without those variables predicts less than
// half of the cost away; otherwise the search stalled and the bounds prove nothing). The
// gradient of the cost / 2 is J^T r, J one-sided at the bound over 1e-4 of each range. A bound
// counts when |J^T r| exceeds 1e-4 of the residual norm (about d residual / d variable over the
// whole range): measured at the best points of bench_trim, 6.8 for the 737's throttle past full
// thrust, 2.5e-3..3e-3 for the c172x's (the last bit of a piston throttle moves udot little;
// the c172x's free variables there: at most 1.2e-6).
std::vector<std::string> limiting_bounds(Problem& p, const std::vector<double>& x) {
  std::vector<std::string> out;
  const std::size_t n = p.n(), m = p.m();
  std::vector<double> r(m), J;
  if (!p.residuals(x.data(), r.data())) return out;
  double cost = 0.0;
  for (double v : r) cost += v * v;
  if (!(cost > 0.0) || !p.jacobian(x.data(), 1e-4, J)) return out;
  Eigen::MatrixXd A =
      Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
          J.data(), static_cast<long>(m), static_cast<long>(n));
  const Eigen::VectorXd rv = Eigen::Map<Eigen::VectorXd>(r.data(), static_cast<long>(m));
  const Eigen::VectorXd g = A.transpose() * rv;
  const double norm = std::sqrt(cost);
  for (std::size_t j = 0; j < n; ++j) {
    const bool lower = x[j] <= 1e-9, upper = x[j] >= 1.0 - 1e-9;
    const long k = static_cast<long>(j);
    if ((upper && g[k] < -1e-4 * norm) || (lower && g[k] > 1e-4 * norm)) {
      out.push_back(p.vars()[j].name + (upper ? "=upper" : "=lower"));
      A.col(k).setZero();
    }
  }
  if (out.empty()) return out;
  const Eigen::VectorXd dx = A.completeOrthogonalDecomposition().solve(-rv);
  if ((rv + A * dx).squaredNorm() < 0.5 * cost) out.clear();
  return out;
}

std::string describe_failure(Problem& p, const std::vector<double>& x, bool out_of_time,
                             int evaluations, const std::vector<std::string>& active,
                             const std::vector<std::string>& limiting) {
  std::vector<double> r(p.m());
  const bool finite = p.residuals(x.data(), r.data());
  std::ostringstream os;
  if (!finite) {
    os << "the evaluation is not finite at every point tried";
    return os.str();
  }
  std::size_t worst = 0;
  double worst_ratio = -1.0;
  for (std::size_t i = 0; i < p.m(); ++i) {
    const auto& t = p.targets()[i];
    const double ratio = std::abs(r[i]) * t.scale / t.tolerance;
    if (ratio > worst_ratio) {
      worst_ratio = ratio;
      worst = i;
    }
  }
  const auto& t = p.targets()[worst];
  os.precision(6);
  os << "could not meet target " << t.name << " = " << t.value << ": best reached "
     << p.state().v[t.prop] << " (residual " << r[worst] * t.scale << ", tolerance " << t.tolerance
     << ")";
  if (!active.empty()) {
    os << "; at their bounds:";
    for (const auto& a : active) os << " " << a;
  }
  if (!limiting.empty()) {
    os << "; out of reach within the bounds: the residuals fall past";
    for (const auto& a : limiting) os << " " << a;
  }
  if (out_of_time)
    os << "; time budget exhausted";
  else
    os << "; " << evaluations << " evaluations without reaching the tolerances";
  return os.str();
}

}  // namespace

TrimResult solve(const Model& m, const State& base, const TrimSpec& spec,
                 const Progress& progress) {
  const auto t0 = Clock::now();
  Problem p(m, base, spec);
  const auto budget =
      std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(spec.max_seconds));
  Search search{p, spec, progress, t0 + budget, {}, 1e300, false, false, 0};
  const std::vector<double> x0 = p.initial_scaled();
  TrimResult res;
  for (int k = 0; k < std::max(1, spec.starts); ++k) {
    res.starts_used = k + 1;
    const std::vector<double> xs = start_point(x0, k);
    // Warm starts often need only the Newton steps: try them first.
    if (spec.polish) {
      search.polish(xs);
      if (search.best_within) break;
    }
    search.run_nlopt(xs);
    if (spec.polish && !search.best_x.empty()) search.polish(search.best_x);
    if (search.best_within || search.out_of_time) break;
  }
  const std::vector<double>& x = search.best_x;
  std::vector<double> r(p.m());
  p.residuals(x.data(), r.data());
  res.converged = search.best_within;
  res.cost = search.best_cost;
  for (std::size_t i = 0; i < p.n(); ++i) {
    const auto& v = p.vars()[i];
    res.variables.emplace_back(v.name, p.unscale(i, std::clamp(x[i], 0.0, 1.0)));
    if (x[i] <= 1e-9) res.active_bounds.push_back(v.name + "=lower");
    if (x[i] >= 1.0 - 1e-9) res.active_bounds.push_back(v.name + "=upper");
  }
  for (std::size_t i = 0; i < p.m(); ++i)
    res.residuals.emplace_back(p.targets()[i].name, r[i] * p.targets()[i].scale);
  res.point = p.point();
  res.state = p.state();
  res.iterations = p.evaluations();
  if (!res.converged) {
    res.limiting_bounds = limiting_bounds(p, x);
    res.reason = describe_failure(p, x, search.out_of_time, p.evaluations(), res.active_bounds,
                                  res.limiting_bounds);
  }
  // Leave the result state evaluated at the best point.
  p.residuals(x.data(), r.data());
  res.state = p.state();
  res.iterations = p.evaluations();
  res.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  return res;
}

}  // namespace sortie::trim
