// Turbulence of the winds stage: the Dryden filters (JSBSim's Milspec and Tustin forms) over a
// long sample against MIL-F-8785C's spectra and the exact statistics of their discretisations,
// the scale lengths and intensities, turbulence off, seed semantics and State copies.
//
// Tolerances come from sample statistics: for N samples of a process with autocorrelation rho,
// the standard error of the sample variance is sigma^2 sqrt(2/N sum_j rho_j^2) and that of the
// sample autocorrelation at lag k is Bartlett's formula; the checks allow 5 standard errors
// (plus, where a continuous-time value is the reference, the discretisation's own bias).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <numbers>
#include <vector>

#include "libfdm/model/turbulence.h"
#include "libfdm/sim/frames.h"
#include "libfdm/sim/slots.h"
#include "libfdm/sim/winds.h"

namespace sortie {
namespace {

constexpr double kPi = std::numbers::pi;

using Rho = std::function<double(double lag_samples)>;  // autocorrelation, even in lag

// Standard errors from the theoretical autocorrelation (sums cut where rho is negligible).
double se_variance(const Rho& rho, double n, int horizon) {
  double s = 1.0;
  for (int j = 1; j < horizon; ++j) s += 2.0 * rho(j) * rho(j);
  return std::sqrt(2.0 * s / n);  // relative to sigma^2
}

double se_autocorrelation(const Rho& rho, int k, double n, int horizon) {
  double s = 0.0;
  const double rk = rho(k);
  for (int j = -horizon; j <= horizon; ++j) {
    const double rj = rho(std::abs(j)), rjk = rho(std::abs(j - k)), rpk = rho(std::abs(j + k));
    s += rj * rj + rpk * rjk - 4.0 * rk * rj * rjk + 2.0 * rj * rj * rk * rk;
  }
  return std::sqrt(s / n);
}

// Running variance and lag-k autocovariance of one channel (ring buffer, no big arrays).
struct Moments {
  int lag;
  std::vector<double> ring;
  long n = 0;
  double sum = 0.0, sum2 = 0.0, sum_lag = 0.0;
  explicit Moments(int k) : lag(k), ring(static_cast<std::size_t>(k), 0.0) {}
  void add(double x) {
    const std::size_t i = static_cast<std::size_t>(n % lag);
    if (n >= lag) sum_lag += x * ring[i];
    ring[i] = x;
    sum += x;
    sum2 += x * x;
    ++n;
  }
  double mean() const { return sum / n; }
  double variance() const { return sum2 / n - mean() * mean(); }
  double rho() const { return (sum_lag / (n - lag) - mean() * mean()) / variance(); }
};

// Flight condition of the statistics tests: above 2000 ft, where L_u = L_w = 1750 ft and
// sigma_u = sigma_w come from the exceedance table, so all three channels share one scale.
constexpr double kH = 5000.0, kV = 500.0, kSpan = 30.0;
constexpr int kSeverity = 4;
constexpr double kL = 1750.0, kTau = kL / kV;  // [ft], [s]
constexpr double kDt = kTau / 200.0;           // 200 samples per correlation time
constexpr int kLag = 200;                      // one scale length of travel
constexpr long kN = 3'000'000;

struct Sample {
  Moments u{kLag}, v{kLag}, w{kLag}, p{kLag / 20};
  DrydenScales sc;
};

Sample run_filter(TurbType type, std::uint64_t seed) {
  Sample s;
  s.sc = dryden_scales(kH, kSeverity, 0.0);
  DrydenFilter f;
  RngStream rng{stream_key(seed, 0, "dryden test"), 0};
  for (long i = 0; i < kN; ++i) {
    DrydenNoise nu{rng.normal(), rng.normal(), rng.normal(), rng.normal()};
    dryden_step(type, s.sc, kV, kSpan, kDt, nu, f);
    s.u.add(f.u1);
    s.v.add(f.v1);
    s.w.add(f.w1);
    s.p.add(f.p1);
  }
  return s;
}

// Roll-rate scale and intensity of the model JSBSim uses (Yeager eqs. 8 and 10).
double tau_p() { return std::sqrt(kL * kSpan) / 2.6 / kV; }
double sigma_p(double sigma_w) { return 1.9 / std::sqrt(kL * kSpan) * sigma_w; }

void expect_variance(const Moments& m, double expected, const Rho& rho, double bias,
                     const char* what) {
  const double tol = 5.0 * se_variance(rho, kN, 40 * kLag) + bias;
  std::printf("  %s variance / expected = %.6f (tolerance %.4f)\n", what, m.variance() / expected,
              tol);
  EXPECT_NEAR(m.variance() / expected, 1.0, tol) << what;
}

void expect_rho(const Moments& m, const Rho& rho, double bias, const char* what) {
  const double tol = 5.0 * se_autocorrelation(rho, m.lag, kN, 40 * kLag) + bias;
  std::printf("  %s rho(%d) = %.4f, expected %.4f (tolerance %.4f)\n", what, m.lag, m.rho(),
              rho(m.lag), tol);
  EXPECT_NEAR(m.rho(), rho(m.lag), tol) << what << " at lag " << m.lag;
}

TEST(WindsTurbulence, ScalesAndIntensitiesFollowMilF8785C) {
  // Low altitude (Figs. 10, 11): at 500 ft with W20 = 30 ft/s.
  const double base = 0.177 + 0.000823 * 500.0;
  DrydenScales lo = dryden_scales(500.0, 3, 30.0);
  EXPECT_DOUBLE_EQ(lo.L_w, 500.0);
  EXPECT_NEAR(lo.L_u, 500.0 / std::pow(base, 1.2), 1e-9);
  EXPECT_DOUBLE_EQ(lo.sigma_w, 3.0);
  EXPECT_NEAR(lo.sigma_u, 3.0 / std::pow(base, 0.4), 1e-12);
  EXPECT_DOUBLE_EQ(dryden_scales(2.0, 3, 30.0).L_w, 10.0);  // clipped at 10 ft
  // High altitude (Fig. 7 row 6, severe): table values and linear in altitude between them.
  DrydenScales hi = dryden_scales(10000.0, 6, 30.0);
  EXPECT_DOUBLE_EQ(hi.L_u, 1750.0);
  EXPECT_NEAR(hi.sigma_u, 23.6 + (10000.0 - 7500.0) / 7500.0 * (22.1 - 23.6), 1e-12);
  EXPECT_DOUBLE_EQ(exceedance_sigma(7, 100000.0), 7.2);
  EXPECT_DOUBLE_EQ(exceedance_sigma(1, 9000.0), 0.0);
  // Between 1000 and 2000 ft: blended, 1375 ft halfway.
  DrydenScales mid = dryden_scales(1500.0, 4, 20.0);
  EXPECT_DOUBLE_EQ(mid.L_u, 1375.0);
  const double table = 8.6 + (1500.0 - 500.0) / 1250.0 * (9.6 - 8.6);
  EXPECT_NEAR(mid.sigma_w, 2.0 + 0.5 * (table - 2.0), 1e-12);
}

// Milspec (MIL-STD-1797A first-order forms): each channel is the AR(1) process
// x_k = a x_{k-1} + g nu_k, whose exact variance is g^2/(1-a^2) and autocorrelation a^k.
// Against MIL-F-8785C: u has the Dryden u spectrum's variance and scale L_u (rho = e^-1 one
// scale length away); v and w decorrelate over L/2, the integral scale of the Dryden v and w
// spectra, so rho = e^-2 at one scale length.
TEST(WindsTurbulence, MilspecFilterStatisticsMatchTheirSpectra) {
  const Sample s = run_filter(TurbType::kMilspec, 11);
  const double sig2 = s.sc.sigma_u * s.sc.sigma_u;
  ASSERT_GT(sig2, 1.0);
  const double r = kDt / kTau;
  const double a_u = 1.0 - r, a_vw = 1.0 - 2.0 * r;
  const Rho rho_u = [&](double k) { return std::pow(a_u, k); };
  const Rho rho_vw = [&](double k) { return std::pow(a_vw, k); };
  expect_variance(s.u, sig2 * 2.0 * r / (1.0 - a_u * a_u), rho_u, 0.0, "u");
  expect_variance(s.v, sig2 * 4.0 * r / (1.0 - a_vw * a_vw), rho_vw, 0.0, "v");
  expect_variance(s.w, sig2 * 4.0 * r / (1.0 - a_vw * a_vw), rho_vw, 0.0, "w");
  expect_rho(s.u, rho_u, 0.0, "u");
  expect_rho(s.v, rho_vw, 0.0, "v");
  expect_rho(s.w, rho_vw, 0.0, "w");
  const double rp = kDt / tau_p(), a_p = 1.0 - rp, sp2 = std::pow(sigma_p(s.sc.sigma_w), 2);
  const Rho rho_p = [&](double k) { return std::pow(a_p, k); };
  expect_variance(s.p, sp2 * 2.0 * rp / (1.0 - a_p * a_p), rho_p, 0.0, "p");
  expect_rho(s.p, rho_p, 0.0, "p");
  // The continuous spectra, within the Euler discretisation's O(dt/tau) bias.
  EXPECT_NEAR(s.u.variance() / sig2, 1.0, 5.0 * se_variance(rho_u, kN, 40 * kLag) + r);
  EXPECT_NEAR(s.w.variance() / sig2, 1.0, 5.0 * se_variance(rho_vw, kN, 40 * kLag) + 2.0 * r);
  const double L_u = -kLag * kV * kDt / std::log(s.u.rho());  // correlation length [ft]
  const double L_w = -kLag * kV * kDt / std::log(s.w.rho());
  const double tol_L = 5.0 * se_autocorrelation(rho_u, kLag, kN, 40 * kLag) / std::exp(-1.0);
  std::printf("  correlation lengths: u %.1f ft (L_u %.1f), w %.1f ft (L_w/2 %.1f)\n", L_u, kL, L_w,
              0.5 * kL);
  EXPECT_NEAR(L_u / kL, 1.0, tol_L + r);
  EXPECT_NEAR(L_w / (0.5 * kL), 1.0, 2.0 * tol_L + 2.0 * r);
}

// Tustin (Yeager's bilinear forms): v and w have the full second-order Dryden spectrum of
// MIL-F-8785C, variance sigma^2 and rho(xi) = (1 - xi/2L) e^(-xi/L); u the first-order one.
// At 200 samples per correlation time the bilinear forms are within ~dt/tau of the continuous
// variance (measured 0.9 dt/tau at dt/tau = 1/30), allowed as 2 dt/tau.
TEST(WindsTurbulence, TustinFilterStatisticsMatchTheDrydenSpectra) {
  const Sample s = run_filter(TurbType::kTustin, 12);
  const double sig2 = s.sc.sigma_u * s.sc.sigma_u;
  const double r = kDt / kTau;
  const Rho rho_u = [&](double k) { return std::exp(-k * r); };
  const Rho rho_vw = [&](double k) { return (1.0 - 0.5 * k * r) * std::exp(-k * r); };
  expect_variance(s.u, sig2, rho_u, 2.0 * r, "u");
  expect_variance(s.v, sig2, rho_vw, 2.0 * r, "v");
  expect_variance(s.w, sig2, rho_vw, 2.0 * r, "w");
  expect_rho(s.u, rho_u, 2.0 * r, "u");
  expect_rho(s.v, rho_vw, 2.0 * r, "v");
  expect_rho(s.w, rho_vw, 2.0 * r, "w");
  // p (and u) are ARMA(1,1): x_k = a x_{k-1} + g (nu_k + nu_{k-1}), a = (c-1)/(c+1) with
  // c = cot(dt/2tau); exactly, variance = 2 g^2/(1-a) = sigma^2 (2 tau/dt)/(1+c) and
  // rho_k = a^(k-1) (1+a)/2. p's dt/tau is 0.1, too coarse for the continuous value.
  const double tp = tau_p(), c = 1.0 / std::tan(0.5 * kDt / tp), a = (c - 1.0) / (c + 1.0);
  const Rho rho_p = [&](double k) { return k == 0 ? 1.0 : std::pow(a, k - 1) * 0.5 * (1 + a); };
  const double sp2 = std::pow(sigma_p(s.sc.sigma_w), 2);
  expect_variance(s.p, sp2 * 2.0 * tp / kDt / (1.0 + c), rho_p, 0.0, "p");
  expect_rho(s.p, rho_p, 0.0, "p");
}

// Pitch and yaw turbulence rates: q = (s/V)/(1 + 4b s/(pi V)) w and r = (s/V)/(1 + 3b s/(pi V)) v
// (MIL-F-8785C). For a driving spectrum S(omega) their variance is the integral of
// |H|^2 S; with the first-order w of Milspec (variance sigma^2, time constant tau/2) it is
// sigma^2 / (V^2 tau_q (tau_q + tau/2)) in closed form. Slow flight and a long span keep
// dt/tau_q small: the explicit Euler rate filter is biased by O(dt/tau_q), allowed as 2 dt/tau_q.
TEST(WindsTurbulence, MilspecRotationalRatesMatchTheirSpectra) {
  const double V = 100.0, b = 100.0, tau = kL / V;
  const double tau_q = 4.0 * b / (kPi * V), tau_r = 3.0 * b / (kPi * V);
  const double dt = tau_r / 100.0;
  const DrydenScales sc = dryden_scales(kH, kSeverity, 0.0);
  const long n = 2'000'000;
  DrydenFilter f;
  RngStream rng{stream_key(3, 0, "dryden rates"), 0};
  double q2 = 0.0, r2 = 0.0;
  for (long i = 0; i < n; ++i) {
    DrydenNoise nu{rng.normal(), rng.normal(), rng.normal(), rng.normal()};
    dryden_step(TurbType::kMilspec, sc, V, b, dt, nu, f);
    q2 += f.q1 * f.q1;
    r2 += f.r1 * f.r1;
  }
  const double sig2 = sc.sigma_w * sc.sigma_w;
  const double q_expect = sig2 / (V * V * tau_q * (tau_q + 0.5 * tau));
  const double r_expect = sig2 / (V * V * tau_r * (tau_r + 0.5 * tau));
  // q and r are high-passed: their correlation time is about tau_q (tau_r); rho ~ e^(-|k|/m).
  const double mq = tau_q / dt, mr = tau_r / dt;
  const double se_q = se_variance([&](double k) { return std::exp(-k / mq); }, n, 40 * 134);
  const double se_r = se_variance([&](double k) { return std::exp(-k / mr); }, n, 40 * 100);
  std::printf("  q variance / closed form %.4f (tolerance %.4f), r %.4f (%.4f)\n",
              q2 / n / q_expect, 5.0 * se_q + 2.0 * dt / tau_q, r2 / n / r_expect,
              5.0 * se_r + 2.0 * dt / tau_r);
  EXPECT_NEAR(q2 / n / q_expect, 1.0, 5.0 * se_q + 2.0 * dt / tau_q);
  EXPECT_NEAR(r2 / n / r_expect, 1.0, 5.0 * se_r + 2.0 * dt / tau_r);
}

// The whole stage: a model with core properties only, flying straight at 500 ft/s.
struct Bench {
  Model m;
  State s;
  Frames f;
  Bench() {
    m.s = define_core_properties(m.props);
    s.v = m.props.initial_values();
    s.dt = 1.0 / 120.0;
    f.Tl2b = quat_to_matrix(euler_to_quat(0.1, 0.05, 1.0));
    f.Tb2l = f.Tl2b.transpose();
    const CoreSlots& k = m.s;
    s.v[k.vt] = 500.0;
    s.v[k.h_sl] = 3000.0;
    s.v[k.bw] = 35.0;
    s.v[k.turb_type] = 3.0;
    s.v[k.milspec_severity] = 4.0;
    s.v[k.milspec_w20] = 25.0;
  }
  double& operator[](PropId id) { return s.v[static_cast<std::size_t>(id)]; }
  std::vector<double> record(int frames) {
    const CoreSlots& k = m.s;
    std::vector<double> out;
    for (int i = 0; i < frames; ++i) {
      run_winds(m, f, s, Discrete::kAdvance);
      for (PropId id :
           {k.total_wind_north, k.total_wind_east, k.total_wind_down, k.p_turb, k.q_turb, k.r_turb})
        out.push_back(s.v[static_cast<std::size_t>(id)]);
    }
    return out;
  }
};

TEST(WindsTurbulence, StageIsReproducibleFromTheSeedAndACopiedStateReplaysIt) {
  Bench a;
  const std::vector<double> first = a.record(300);
  EXPECT_NE(first[6 * 299], 0.0);
  Bench b;
  EXPECT_EQ(b.record(300), first);  // same seed, same sequence
  // A copy of the State mid-run continues exactly as the original does.
  const State saved = a.s;
  const std::vector<double> cont = a.record(200);
  a.s = saved;
  EXPECT_EQ(a.record(200), cont);
  // Another simulation/randomseed gives another sequence; atmosphere/randomseed overrides it.
  Bench c;
  c[c.m.s.sim_randomseed] = 5.0;
  const std::vector<double> seeded = c.record(300);
  EXPECT_NE(seeded, first);
  EXPECT_EQ(c[c.m.s.atm_randomseed], 5.0);  // reads back the seed in effect
  Bench d;
  d[d.m.s.atm_randomseed] = 5.0;
  d[d.m.s.sim_randomseed] = 9.0;  // no longer used by the winds
  EXPECT_EQ(d.record(300), seeded);
}

TEST(WindsTurbulence, HoldKeepsTurbulenceAndTheStreamStill) {
  Bench a;
  a.record(50);
  const State before = a.s;
  for (Discrete mode : {Discrete::kHold, Discrete::kSteady}) run_winds(a.m, a.f, a.s, mode);
  EXPECT_EQ(a.s.v, before.v);
  EXPECT_EQ(a.s.winds.rng.counter, before.winds.rng.counter);
}

TEST(WindsTurbulence, TurbulenceOffOrWithoutAirspeedGivesZero) {
  for (double type : {0.0, 3.0, 4.0}) {
    Bench a;
    a[a.m.s.turb_type] = type;
    if (type != 0.0) a[a.m.s.vt] = 0.0;  // no airspeed: JSBSim's Dryden forms switch off
    for (double x : a.record(100)) ASSERT_EQ(x, 0.0) << "turb-type " << type;
  }
  Bench a;
  a[a.m.s.milspec_severity] = 0.0;
  for (double x : a.record(100)) ASSERT_EQ(x, 0.0);
}

TEST(WindsTurbulence, RotationalTurbulenceIsInBodyAxes) {
  // JSBSim builds p, q, r in the wind-azimuth frame and rotates them with Tl2b: the body
  // vector's length is that of the local one, and with a level attitude it is the local one.
  Bench a;
  a.f.Tl2b.setIdentity();
  a.f.Tb2l.setIdentity();
  a.record(100);
  const DrydenFilter& d = a.s.winds.dryden;
  const CoreSlots& k = a.m.s;
  EXPECT_DOUBLE_EQ(a[k.p_turb], d.p1);  // psiw = 0: no azimuth rotation either
  EXPECT_DOUBLE_EQ(a[k.q_turb], d.q1);
  EXPECT_DOUBLE_EQ(a[k.r_turb], d.r1);
  EXPECT_DOUBLE_EQ(a[k.total_wind_north], d.u1);
  EXPECT_DOUBLE_EQ(a[k.total_wind_east], d.v1);
  EXPECT_DOUBLE_EQ(a[k.total_wind_down], d.w1);
}

}  // namespace
}  // namespace sortie

namespace sortie {
namespace {

// Culp's model with rhythmicity 1 has no spikes: a vertical sine of 40 ft/s * gain at
// turb-rate Hz (above three spans of height), and JSBSim's 1 ft/s "yaw" east component.
TEST(WindsTurbulence, CulpWithoutSpikesIsItsSineAndClampsItsInputs) {
  Model m;
  m.s = define_core_properties(m.props);
  State s;
  s.v = m.props.initial_values();
  s.dt = 0.01;
  Frames f;
  f.Tl2b.setIdentity();
  f.Tb2l.setIdentity();
  const CoreSlots& k = m.s;
  auto& v = s.v;
  v[k.turb_type] = 2.0;
  v[k.turb_gain] = 1.5;  // clamped to 1
  v[k.turb_rate] = 2.0;
  v[k.turb_rhythmicity] = 1.0;
  v[k.h_agl] = 1000.0;
  v[k.bw] = 35.0;
  for (int i = 0; i < 300; ++i) {
    const double t = i * 0.01;
    v[k.sim_time] = t;
    run_winds(m, f, s, Discrete::kAdvance);
    ASSERT_NEAR(v[k.total_wind_down], 40.0 * std::sin(t * 2.0 * 6.283185307), 1e-12);
    ASSERT_NEAR(v[k.total_wind_north], 0.0, 1e-15);
    ASSERT_NEAR(v[k.total_wind_east], 1.0, 1e-15);
  }
  EXPECT_EQ(v[k.turb_gain], 1.0);
}

}  // namespace
}  // namespace sortie
