#include "trim/problem.h"

#include <cmath>
#include <stdexcept>

#include "libfdm/sim/dynamics.h"

namespace sortie::trim::detail {

namespace {

struct Shorthand {
  const char* name;
  const char* property;
  double scale;  // a typical size, for weighting
};
constexpr Shorthand kShorthands[] = {
    {"udot", "accelerations/udot-ft_sec2", 1.0},  {"vdot", "accelerations/vdot-ft_sec2", 1.0},
    {"wdot", "accelerations/wdot-ft_sec2", 1.0},  {"pdot", "accelerations/pdot-rad_sec2", 0.1},
    {"qdot", "accelerations/qdot-rad_sec2", 0.1}, {"rdot", "accelerations/rdot-rad_sec2", 0.1},
};

PropId find_property(const Model& m, const std::string& name, bool writable) {
  auto id = m.props.find(name);
  if (!id || !m.props.info(*id).defined)
    throw std::invalid_argument("trim: unknown property \"" + name + "\"");
  if (writable && !(m.props.info(*id).flags & kWrite))
    throw std::invalid_argument("trim: property \"" + name +
                                "\" is read-only and cannot be a free variable");
  return *id;
}

int op_index(const std::string& name) {
  for (int i = 0; i < 5; ++i)
    if (name == kOpVariables[i]) return i;
  return -1;
}

double* op_field(OperatingPoint& op, int i) {
  double* f[5] = {&op.alpha, &op.beta, &op.phi, &op.theta, &op.h_sl_ft};
  return f[i];
}

}  // namespace

Problem::Problem(const Model& m, const State& base, const TrimSpec& spec)
    : m_(m), work_(base), op_(operating_point_of(m, base)) {
  if (spec.vt_fps) op_.vt_fps = *spec.vt_fps;
  if (spec.h_sl_ft) op_.h_sl_ft = *spec.h_sl_ft;
  if (spec.psi) op_.psi = *spec.psi;
  if (spec.alpha) op_.alpha = *spec.alpha;
  if (spec.beta) op_.beta = *spec.beta;
  if (spec.phi) op_.phi = *spec.phi;
  if (spec.theta) op_.theta = *spec.theta;
  op_.phidot = spec.phidot;
  op_.thetadot = spec.thetadot;
  op_.psidot = spec.psidot;
  auto add_var = [&](const Variable& v) {
    VarSlot s;
    s.name = v.name;
    s.op = op_index(v.name);
    if (s.op < 0) s.prop = find_property(m, v.name, true);
    for (const auto& a : v.also) s.also.push_back(find_property(m, a, true));
    if (!(v.upper > v.lower))
      throw std::invalid_argument("trim: variable \"" + v.name + "\" needs lower < upper");
    s.lo = v.lower;
    s.hi = v.upper;
    const double current = s.op >= 0 ? *op_field(op_, s.op) : base.v[s.prop];
    s.initial = std::clamp(v.initial.value_or(current), s.lo, s.hi);
    for (const auto& other : vars_)
      if (other.name == s.name)
        throw std::invalid_argument("trim: variable \"" + v.name + "\" given twice");
    vars_.push_back(s);
  };
  auto add_target = [&](const Target& t, double scale) {
    TargetSlot s;
    s.name = t.name;
    std::string prop = t.name;
    for (const auto& sh : kShorthands)
      if (t.name == sh.name) {
        prop = sh.property;
        scale = sh.scale;
      }
    s.prop = find_property(m, prop, false);
    s.value = t.value;
    s.tolerance = t.tolerance;
    s.scale = scale > 0.0 ? scale : 1.0;
    targets_.push_back(s);
  };
  for (const auto& v : spec.variables) add_var(v);
  for (const auto& x : spec.states) add_var({x.value, x.lower, x.upper, {}, {}});
  for (const auto& t : spec.targets) add_target(t, std::max(t.tolerance * 1e4, 1e-3));
  for (const auto& x : spec.states) add_target({x.rate, 0.0, 1e-6}, 1.0);
  if (vars_.empty()) throw std::invalid_argument("trim: no free variables");
  if (targets_.empty()) throw std::invalid_argument("trim: no targets");
}

std::vector<double> Problem::initial_scaled() const {
  std::vector<double> x(vars_.size());
  for (std::size_t i = 0; i < vars_.size(); ++i)
    x[i] = (vars_[i].initial - vars_[i].lo) / (vars_[i].hi - vars_[i].lo);
  return x;
}

void Problem::set(const double* xs) {
  for (std::size_t i = 0; i < vars_.size(); ++i) {
    const double x = unscale(i, std::clamp(xs[i], 0.0, 1.0));
    if (vars_[i].op >= 0)
      *op_field(op_, vars_[i].op) = x;
    else
      work_.v[vars_[i].prop] = x;
    for (PropId a : vars_[i].also) work_.v[a] = x;
  }
  apply_operating_point(m_, op_, work_);
}

bool Problem::residuals(const double* xs, double* r) {
  set(xs);
  // alpha-dot and beta-dot come from the body accelerations the evaluation before left behind;
  // in a steady state they are zero. Without this the residuals depend on the point evaluated
  // before (qdot moved by 1.5 rad/s^2 between two evaluations of one c172x point), which breaks
  // the finite-difference Jacobians.
  work_.v[m_.s.udot] = work_.v[m_.s.vdot] = work_.v[m_.s.wdot] = 0.0;
  evaluate(m_, work_, Discrete::kSteady);  // engines, filters, actuators settled
  ++evaluations_;
  bool finite = true;
  for (std::size_t i = 0; i < targets_.size(); ++i) {
    const auto& t = targets_[i];
    r[i] = (work_.v[t.prop] - t.value) / t.scale;
    finite = finite && std::isfinite(r[i]);
  }
  if (!finite) non_finite_ = true;
  return finite;
}

double Problem::cost(const double* xs) {
  std::vector<double> r(targets_.size());
  if (!residuals(xs, r.data())) return 1e30;
  double c = 0.0;
  for (double x : r) c += x * x;
  return c;
}

bool Problem::within_tolerance(const double* r) const {
  for (std::size_t i = 0; i < targets_.size(); ++i)
    if (!(std::abs(r[i]) * targets_[i].scale <= targets_[i].tolerance)) return false;
  return true;
}

bool Problem::jacobian(const double* xs, double h, std::vector<double>& J) {
  const std::size_t n = vars_.size(), m = targets_.size();
  J.assign(m * n, 0.0);
  std::vector<double> x(xs, xs + n), rp(m), rm(m);
  for (std::size_t j = 0; j < n; ++j) {
    // Stay inside the bounds: one-sided at a bound.
    const double up = std::min(x[j] + h, 1.0), dn = std::max(x[j] - h, 0.0);
    const double xj = x[j];
    x[j] = up;
    if (!residuals(x.data(), rp.data())) return false;
    x[j] = dn;
    if (!residuals(x.data(), rm.data())) return false;
    x[j] = xj;
    for (std::size_t i = 0; i < m; ++i) J[i * n + j] = (rp[i] - rm[i]) / (up - dn);
  }
  return true;
}

}  // namespace sortie::trim::detail
