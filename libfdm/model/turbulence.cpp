#include "libfdm/model/turbulence.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace sortie {

namespace {

constexpr double kPi = std::numbers::pi;

// MIL-F-8785C Fig. 7 (p. 49), as JSBSim tabulates it: sigma [ft/s] by severity row (1..7) and
// altitude column [ft].
constexpr std::array<double, 12> kExceedanceAltitudes = {500.0,   1750.0,  3750.0,  7500.0,
                                                         15000.0, 25000.0, 35000.0, 45000.0,
                                                         55000.0, 65000.0, 75000.0, 80000.0};
constexpr std::array<std::array<double, 12>, 7> kExceedanceSigma = {{
    {3.2, 2.2, 1.5, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0},
    {4.2, 3.6, 3.3, 1.6, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0},
    {6.6, 6.9, 7.4, 6.7, 4.6, 2.7, 0.4, 0.0, 0.0, 0.0, 0.0, 0.0},
    {8.6, 9.6, 10.6, 10.1, 8.0, 6.6, 5.0, 4.2, 2.7, 0.0, 0.0, 0.0},
    {11.8, 13.0, 16.0, 15.1, 11.6, 9.7, 8.1, 8.2, 7.9, 4.9, 3.2, 2.1},
    {15.6, 17.6, 23.0, 23.6, 22.1, 20.0, 16.0, 15.1, 12.1, 7.9, 6.2, 5.1},
    {18.7, 21.5, 28.4, 30.2, 30.7, 31.0, 25.2, 23.1, 17.5, 10.7, 8.4, 7.2},
}};

constexpr double sqr(double x) { return x * x; }

// First-order Dryden channel, bilinear (Tustin) with the pole pre-warped: Yeager eqs. 18, 21.
double tustin_first_order(double x1, double nu, double nu1, double sigma, double tau, double dt) {
  const double c_tau = 1.0 / std::tan(0.5 * dt / tau);  // C*tau, C = 1/(tau tan(dt/2tau))
  return (c_tau - 1.0) / (c_tau + 1.0) * x1 +
         sigma * std::sqrt(2.0 * tau / dt) / (1.0 + c_tau) * (nu + nu1);
}

// Second-order Dryden channel (v or w) with break frequency omega = V/L [rad/s], bilinear with
// the constant c of the u channel as JSBSim uses it: Yeager eq. 20.
double tustin_second_order(double x1, double x2, double nu, double nu1, double nu2, double sigma,
                           double omega, double c, double dt) {
  const double d = sqr(omega + c);
  const double r3 = std::sqrt(3.0);
  const double drive = (c + omega / r3) * nu + 2.0 / r3 * omega * nu1 + (omega / r3 - c) * nu2;
  return -2.0 * (sqr(omega) - sqr(c)) / d * x1 - sqr(omega - c) / d * x2 +
         sigma * std::sqrt(3.0 * omega / dt) / d * drive;
}

// Rotational channel driven by the change of a gust over the span: Yeager eqs. 23, 25, with
// k = (4 or 3) * b / pi.
double tustin_rate(double x1, double g, double g1, double k, double tau, double V, double dt) {
  const double c = 1.0 / (tau * std::tan(0.5 * dt / tau));
  const double kc = k * c / V;
  return -(1.0 - kc) / (1.0 + kc) * x1 + c / V / (1.0 + kc) * (g - g1);
}

}  // namespace

double cosine_gust_factor(double startup, double steady, double end, double t) {
  if (t >= 0.0 && t <= startup) return 0.5 * (1.0 - std::cos(kPi * t / startup));
  if (t > startup && t <= startup + steady) return 1.0;
  if (t > startup + steady && t <= startup + steady + end)
    return 0.5 * (1.0 - std::cos(kPi * (1.0 - (t - startup - steady) / end)));
  return 0.0;
}

double exceedance_sigma(int severity, double h_ft) {
  const auto& row = kExceedanceSigma[static_cast<std::size_t>(std::clamp(severity, 1, 7) - 1)];
  const auto& alt = kExceedanceAltitudes;
  if (h_ft <= alt.front()) return row.front();
  if (h_ft >= alt.back()) return row.back();
  std::size_t c = 1;
  while (alt[c] < h_ft) ++c;
  const double f = (h_ft - alt[c - 1]) / (alt[c] - alt[c - 1]);
  return row[c - 1] + f * (row[c] - row[c - 1]);
}

DrydenScales dryden_scales(double h_ft, int severity, double wind20_fps) {
  const double h = std::max(h_ft, 10.0);
  const double sigma_low = 0.1 * wind20_fps;  // MIL-F-8785C 3.7.3.1: sigma_w = 0.1 W20
  DrydenScales s;
  if (h <= 1000.0) {
    const double base = 0.177 + 0.000823 * h;
    s.L_u = h / std::pow(base, 1.2);  // Fig. 10
    s.L_w = h;
    s.sigma_w = sigma_low;
    s.sigma_u = sigma_low / std::pow(base, 0.4);  // Fig. 11
  } else if (h <= 2000.0) {
    const double f = (h - 1000.0) / 1000.0;
    s.L_u = s.L_w = 1000.0 + f * 750.0;
    s.sigma_u = s.sigma_w = sigma_low + f * (exceedance_sigma(severity, h) - sigma_low);
  } else {
    s.L_u = s.L_w = 1750.0;  // 3.7.2.1
    s.sigma_u = s.sigma_w = exceedance_sigma(severity, h);
  }
  return s;
}

void dryden_step(TurbType type, const DrydenScales& sc, double V, double b, double dt,
                 const DrydenNoise& nu, DrydenFilter& f) {
  if (b == 0.0) b = 30.0;                                           // JSBSim's stand-in span
  const double sigma_p = 1.9 / std::sqrt(sc.L_w * b) * sc.sigma_w;  // Yeager eq. 8
  const double L_p = std::sqrt(sc.L_w * b) / 2.6;                   // eq. 10
  const double tau_u = sc.L_u / V, tau_w = sc.L_w / V, tau_p = L_p / V;
  const double tau_q = 4.0 * b / kPi / V, tau_r = 3.0 * b / kPi / V;
  double u, v, w, p, q, r;
  if (type == TurbType::kTustin) {
    const double c = 1.0 / (tau_u * std::tan(0.5 * dt / tau_u));
    u = tustin_first_order(f.u1, nu.u, f.nu_u1, sc.sigma_u, tau_u, dt);
    v = tustin_second_order(f.v1, f.v2, nu.v, f.nu_v1, f.nu_v2, sc.sigma_u, V / sc.L_u, c, dt);
    w = tustin_second_order(f.w1, f.w2, nu.w, f.nu_w1, f.nu_w2, sc.sigma_w, V / sc.L_w, c, dt);
    p = tustin_first_order(f.p1, nu.p, f.nu_p1, sigma_p, tau_p, dt);
    q = tustin_rate(f.q1, w, f.w1, 4.0 * b / kPi, tau_q, V, dt);
    r = tustin_rate(f.r1, v, f.v1, 3.0 * b / kPi, tau_r, V, dt);
  } else {
    // MIL-STD-1797A first-order forms (Yeager eqs. 30-35): v and w decorrelate at twice the
    // rate of u, which gives them the integral scale L/2 of MIL-F-8785C's v and w spectra.
    u = (1.0 - dt / tau_u) * f.u1 + sc.sigma_u * std::sqrt(2.0 * dt / tau_u) * nu.u;
    v = (1.0 - 2.0 * dt / tau_u) * f.v1 + sc.sigma_u * std::sqrt(4.0 * dt / tau_u) * nu.v;
    w = (1.0 - 2.0 * dt / tau_w) * f.w1 + sc.sigma_w * std::sqrt(4.0 * dt / tau_w) * nu.w;
    p = (1.0 - dt / tau_p) * f.p1 + sigma_p * std::sqrt(2.0 * dt / tau_p) * nu.p;
    q = (1.0 - dt / tau_q) * f.q1 + kPi / 4.0 / b * (w - f.w1);
    r = (1.0 - dt / tau_r) * f.r1 + kPi / 3.0 / b * (v - f.v1);
  }
  f.u1 = u;
  f.v2 = f.v1;
  f.v1 = v;
  f.w2 = f.w1;
  f.w1 = w;
  f.p1 = p;
  f.q1 = q;
  f.r1 = r;
  f.nu_u1 = nu.u;
  f.nu_v2 = f.nu_v1;
  f.nu_v1 = nu.v;
  f.nu_w2 = f.nu_w1;
  f.nu_w1 = nu.w;
  f.nu_p1 = nu.p;
}

std::optional<CulpOutput> culp_step(CulpInputs& in, CulpState& st, RngStream& rng) {
  if (in.gain == 0.0) return std::nullopt;
  in.gain = std::clamp(in.gain, 0.0, 1.0);
  in.rate_hz = std::clamp(in.rate_hz, 0.0, 30.0);
  in.rhythmicity = std::clamp(in.rhythmicity, 0.0, 1.0);
  const double sine = std::sin(in.time * in.rate_hz * 6.283185307);  // JSBSim's 2*pi
  if (st.target_time == 0.0) {
    st.strength = rng.uniform();
    st.target_time = in.time + 0.71 + 0.5 * st.strength;
  }
  if (in.time > st.target_time) {
    st.spike = 1.0;
    st.target_time = 0.0;
  }
  constexpr double kMaxVertical = 40.0;  // [ft/s] at gain 1
  const double delta = st.strength * kMaxVertical * in.gain * (1.0 - in.rhythmicity) * st.spike;
  CulpOutput o;
  o.down = sine * kMaxVertical * in.gain * in.rhythmicity + delta;
  if (in.h_agl_ft / in.span_ft < 3.0) o.down *= in.h_agl_ft / in.span_ft * 0.3333;
  // JSBSim's "yaw component": note that cos(0) leaves 1 ft/s east between spikes.
  o.north = std::sin(3.0 * delta);
  o.east = std::cos(3.0 * delta);
  o.p = 0.04 * delta;  // a clockwise vortex rolls left
  st.spike *= 0.9;
  return o;
}

}  // namespace sortie
