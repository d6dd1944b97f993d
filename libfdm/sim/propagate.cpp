#include "libfdm/sim/propagate.h"

#include <cmath>

#include "libfdm/sim/cvode.h"
#include "libfdm/sim/dynamics.h"

namespace sortie {

namespace {

template <class Vec>
bool step_multistep(Vec& x, const std::array<Vec, 5>& d, double dt, Integrator type) {
  switch (type) {
    case Integrator::kNone:
      return true;
    case Integrator::kRectEuler:
      x += dt * d[0];
      return true;
    case Integrator::kTrapezoidal:
      x += 0.5 * dt * (d[0] + d[1]);
      return true;
    case Integrator::kAB2:
      x += dt * (1.5 * d[0] - 0.5 * d[1]);
      return true;
    case Integrator::kAB3:
      x += (1 / 12.0) * dt * (23.0 * d[0] - 16.0 * d[1] + 5.0 * d[2]);
      return true;
    case Integrator::kAB4:
      x += (1 / 24.0) * dt * (55.0 * d[0] - 59.0 * d[1] + 37.0 * d[2] - 9.0 * d[3]);
      return true;
    case Integrator::kAB5:
      x += dt * ((1901. / 720.) * d[0] - (1387. / 360.) * d[1] + (109. / 30.) * d[2] -
                 (637. / 360.) * d[3] + (251. / 720.) * d[4]);
      return true;
    default:
      return false;
  }
}

// Quaternion exponential exp(0.5*dt*w) as a scalar-first quaternion (Buss' methods).
Eigen::Vector4d quat_exp(const Eigen::Vector3d& half_angle) {
  const double a = half_angle.norm();
  if (a < 1e-12) return {1.0, half_angle[0], half_angle[1], half_angle[2]};
  const double s = std::sin(a) / a;
  return {std::cos(a), s * half_angle[0], s * half_angle[1], s * half_angle[2]};
}

Eigen::Vector4d quat_mul(const Eigen::Vector4d& a, const Eigen::Vector4d& b) {
  return {a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3],
          a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
          a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1],
          a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0]};
}

Integrator integrator_of(const State& s, PropId slot) {
  return static_cast<Integrator>(static_cast<int>(s.v[static_cast<std::size_t>(slot)]));
}

void push_history(State& s) {
  auto& p = s.history.past;
  for (std::size_t i = p.size() - 1; i > 0; --i) p[i] = p[i - 1];
  p[0] = s.xdot;
}

template <class Member>
auto gather(const State& s, Member member) {
  using V = std::remove_cvref_t<decltype(s.xdot.*member)>;
  std::array<V, 5> out;
  for (std::size_t i = 0; i < 5; ++i) out[i] = s.history.past[i].*member;
  return out;
}

bool integrate_rotation(const Model& m, State& s, double dt) {
  const Integrator type = integrator_of(s, m.s.integ_pos_rot);
  if (type == Integrator::kBuss1) {
    s.x.q_i2b = quat_mul(s.x.q_i2b, quat_exp(0.5 * dt * s.x.w_bi));
    return true;
  }
  if (type == Integrator::kBuss2) {
    const Eigen::Vector3d wi = s.x.w_bi, wd = s.xdot.w_dot;
    const Eigen::Vector3d om = wi + 0.5 * dt * wd + dt * dt / 12. * wd.cross(wi);
    s.x.q_i2b = quat_mul(s.x.q_i2b, quat_exp(0.5 * dt * om));
    return true;
  }
  if (!step_multistep(s.x.q_i2b, gather(s, &EomDerivative::q_dot), dt, type)) return false;
  s.x.q_i2b.normalize();
  return true;
}

// Classical fourth-order Runge-Kutta over the whole EOM state.
void integrate_rk4(const Model& m, State& s) {
  const double dt = s.dt;
  const EomState x0 = s.x;
  auto add = [&](const EomDerivative& d, double h) {
    EomState x = x0;
    x.q_i2b += h * d.q_dot;
    x.w_bi += h * d.w_dot;
    x.r_eci += h * d.r_dot;
    x.v_eci += h * d.v_dot;
    x.epa = x0.epa + h * m.planet.rotation_rad_s;
    return x;
  };
  const EomDerivative k1 = s.xdot;
  s.x = add(k1, 0.5 * dt);
  evaluate(m, s, Discrete::kHold);
  const EomDerivative k2 = s.xdot;
  s.x = add(k2, 0.5 * dt);
  evaluate(m, s, Discrete::kHold);
  const EomDerivative k3 = s.xdot;
  s.x = add(k3, dt);
  evaluate(m, s, Discrete::kHold);
  const EomDerivative k4 = s.xdot;
  EomDerivative sum;
  sum.q_dot = (k1.q_dot + 2.0 * k2.q_dot + 2.0 * k3.q_dot + k4.q_dot) / 6.0;
  sum.w_dot = (k1.w_dot + 2.0 * k2.w_dot + 2.0 * k3.w_dot + k4.w_dot) / 6.0;
  sum.r_dot = (k1.r_dot + 2.0 * k2.r_dot + 2.0 * k3.r_dot + k4.r_dot) / 6.0;
  sum.v_dot = (k1.v_dot + 2.0 * k2.v_dot + 2.0 * k3.v_dot + k4.v_dot) / 6.0;
  s.x = add(sum, dt);
  s.x.q_i2b.normalize();
  s.xdot = k1;
}

}  // namespace

void initialize_history(State& s) { s.history.past.fill(s.xdot); }
void initialize_history(State& s, const EomDerivative& past) { s.history.past.fill(past); }

bool integrate(const Model& m, State& s, std::string& error) {
  const double dt = s.integration_suspended ? 0.0 : s.dt;
  if (dt == 0.0) return true;
  if (integrator_of(s, m.s.integ_rate_rot) == Integrator::kCvode) {
    if (!integrate_cvode(m, s, error)) return false;
    push_history(s);
    return true;
  }
  if (integrator_of(s, m.s.integ_rate_rot) == Integrator::kRK4) {
    integrate_rk4(m, s);
    push_history(s);
    return true;
  }
  push_history(s);
  bool ok = integrate_rotation(m, s, dt);
  ok = ok && step_multistep(s.x.w_bi, gather(s, &EomDerivative::w_dot), dt,
                            integrator_of(s, m.s.integ_rate_rot));
  ok = ok && step_multistep(s.x.r_eci, gather(s, &EomDerivative::r_dot), dt,
                            integrator_of(s, m.s.integ_pos_trans));
  ok = ok && step_multistep(s.x.v_eci, gather(s, &EomDerivative::v_dot), dt,
                            integrator_of(s, m.s.integ_rate_trans));
  s.x.epa += m.planet.rotation_rad_s * dt;
  if (!ok) error = "unknown integrator selected in simulation/integrator/*";
  return ok;
}

}  // namespace sortie
