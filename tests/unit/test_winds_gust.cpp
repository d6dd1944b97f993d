// Steady wind and 1-cosine gusts of the winds stage (JSBSim's FGWinds) against closed forms:
// the gust profile at several times, its frames, the speed/direction setters, the total wind.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "libfdm/model/turbulence.h"
#include "libfdm/sim/frames.h"
#include "libfdm/sim/slots.h"
#include "libfdm/sim/winds.h"

namespace sortie {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDt = 1.0 / 120.0;
constexpr double kTol = 1e-12;  // [ft/s] round-off of a few products of order 30 ft/s

// A model with only the core properties (the winds stage needs nothing else).
struct Bench {
  Model m;
  State s;
  Frames f;
  Bench() {
    m.s = define_core_properties(m.props);
    s.v = m.props.initial_values();
    s.dt = kDt;
    set_attitude(0.0, 0.0, 0.0);
  }
  void set_attitude(double phi, double theta, double psi) {
    f.Tl2b = quat_to_matrix(euler_to_quat(phi, theta, psi));
    f.Tb2l = f.Tl2b.transpose();
  }
  double& operator[](PropId id) { return s.v[static_cast<std::size_t>(id)]; }
  Eigen::Vector3d total() {
    const CoreSlots& k = m.s;
    return {s.v[k.total_wind_north], s.v[k.total_wind_east], s.v[k.total_wind_down]};
  }
  void advance() { run_winds(m, f, s, Discrete::kAdvance); }
};

// The 1-cosine shape written out independently: rise over a, hold for b, fall over c.
double closed_form(double a, double b, double c, double t) {
  if (t < 0.0) return 0.0;
  if (t <= a) return 0.5 - 0.5 * std::cos(kPi * t / a);
  if (t <= a + b) return 1.0;
  if (t <= a + b + c) return 0.5 + 0.5 * std::cos(kPi * (t - a - b) / c);
  return 0.0;
}

TEST(WindsGust, ProfileMatchesClosedForm) {
  for (double t : {0.0, 0.3, 1.25, 2.5, 4.999, 5.0, 5.5, 6.0, 6.01, 8.5, 10.9, 11.0, 11.2})
    EXPECT_NEAR(cosine_gust_factor(5.0, 1.0, 5.0, t), closed_form(5.0, 1.0, 5.0, t), 1e-15)
        << "t = " << t;
  EXPECT_DOUBLE_EQ(cosine_gust_factor(2.0, 4.0, 2.0, 1.0), 0.5);
  EXPECT_DOUBLE_EQ(cosine_gust_factor(2.0, 4.0, 2.0, -0.1), 0.0);
}

// c172_cruise_8K's gust, in the local frame: 30 ft/s southward, 5 s up, 1 s steady, 5 s down.
TEST(WindsGust, LocalGustFollowsProfileFrameByFrameAndEnds) {
  Bench b;
  const CoreSlots& k = b.m.s;
  b[k.wind_east] = 7.0;  // a steady wind the gust adds to
  b[k.gust_startup] = 5.0;
  b[k.gust_steady] = 1.0;
  b[k.gust_end] = 5.0;
  b[k.gust_magnitude] = 30.0;
  b[k.gust_frame] = 3.0;
  b[k.gust_x] = -2.0;  // normalised: only the direction counts
  b[k.turb_type] = 0.0;
  b[k.gust_start] = 1.0;
  const int frames = static_cast<int>(std::ceil(11.0 / kDt)) + 5;
  double t = 0.0;  // the gust clock sums dt frame by frame, as JSBSim's does
  for (int n = 0; n < frames; ++n, t += kDt) {
    b.advance();
    // JSBSim evaluates the profile at the elapsed time before adding this frame's dt, and
    // zeroes the gust in the frame whose dt takes the clock past the end.
    const double expect = t + kDt > 11.0 ? 0.0 : -30.0 * closed_form(5.0, 1.0, 5.0, t);
    const Eigen::Vector3d w = b.total();
    ASSERT_NEAR(w[0], expect, kTol) << "frame " << n;
    ASSERT_NEAR(w[1], 7.0, kTol);
    ASSERT_NEAR(w[2], 0.0, kTol);
  }
  EXPECT_EQ(b[k.gust_start], 0.0);  // the gust stopped itself
}

TEST(WindsGust, HoldAndSteadyModesDoNotMoveTheGustClock) {
  Bench b;
  const CoreSlots& k = b.m.s;
  b[k.turb_type] = 0.0;
  b[k.gust_magnitude] = 10.0;
  b[k.gust_z] = 1.0;  // downward, default 2/4/2 s profile in the local frame
  b[k.gust_start] = 1.0;
  double t = 0.0;  // the clock as the stage sums it
  for (int n = 0; n < 60; ++n, t += kDt) b.advance();
  const double at = 10.0 * closed_form(2.0, 4.0, 2.0, t - kDt);  // last evaluated one dt ago
  for (Discrete mode : {Discrete::kHold, Discrete::kSteady, Discrete::kHold}) {
    run_winds(b.m, b.f, b.s, mode);
    EXPECT_NEAR(b.total()[2], at, kTol);
  }
  b.advance();
  EXPECT_NEAR(b.total()[2], 10.0 * closed_form(2.0, 4.0, 2.0, t), kTol);
}

// Wind frame: the gust blows along -X of the wind axes, i.e. straight against the airflow of the
// previous evaluation (alpha, beta), resolved into NED once at the start of the gust.
TEST(WindsGust, WindFrameGustOpposesTheAirspeedVectorAndKeepsItsStartDirection) {
  Bench b;
  const CoreSlots& k = b.m.s;
  const double alpha = 0.1, beta = -0.05, phi = 0.3, theta = 0.2, psi = 2.0;
  b[k.alpha] = alpha;
  b[k.beta] = beta;
  b.set_attitude(phi, theta, psi);
  b[k.turb_type] = 0.0;
  b[k.gust_magnitude] = 12.0;
  b[k.gust_frame] = 2.0;
  b[k.gust_x] = -1.0;
  b[k.gust_startup] = 1.0;
  b[k.gust_steady] = 1.0;
  b[k.gust_start] = 1.0;
  const Eigen::Vector3d airflow_body(std::cos(alpha) * std::cos(beta), std::sin(beta),
                                     std::sin(alpha) * std::cos(beta));
  const Eigen::Vector3d dir_ned = -(b.f.Tb2l * airflow_body);
  double t = 0.0;
  for (int n = 0; n < 180; ++n, t += kDt) {
    if (n == 90) {  // manoeuvre mid-gust: the direction stays as it was at the start
      b.set_attitude(-0.4, 0.0, 0.5);
      b[k.alpha] = 0.3;
    }
    b.advance();
    const Eigen::Vector3d expect = 12.0 * closed_form(1.0, 1.0, 2.0, t) * dir_ned;
    ASSERT_LT((b.total() - expect).norm(), kTol) << "frame " << n;
  }
}

TEST(WindsGust, BodyFrameGustIsResolvedWithTheAttitude) {
  Bench b;
  const CoreSlots& k = b.m.s;
  b.set_attitude(0.0, 0.0, kPi / 2);  // heading east: body +Y points south
  b[k.turb_type] = 0.0;
  b[k.gust_magnitude] = 5.0;
  b[k.gust_frame] = 1.0;
  b[k.gust_y] = 1.0;
  b[k.gust_startup] = 0.0;  // factor 0 at t = 0 (0 <= t <= 0 branch), 1 after
  b[k.gust_start] = 1.0;
  b.advance();
  b.advance();
  EXPECT_NEAR(b.total()[0], -5.0, kTol);
  EXPECT_NEAR(b.total()[1], 0.0, kTol);
}

TEST(WindsSteady, SpeedAndDirectionSettersActOnTheNedWind) {
  Bench b;
  const CoreSlots& k = b.m.s;
  b.advance();
  b[k.wind_mag] = 20.0;  // from still air: northward, psiw 0
  b.advance();
  EXPECT_DOUBLE_EQ(b[k.wind_north], 20.0);
  EXPECT_DOUBLE_EQ(b[k.psiw], 0.0);
  b[k.psiw] = kPi / 2;  // now blowing towards east
  b.advance();
  EXPECT_NEAR(b[k.wind_north], 0.0, 1e-14);
  EXPECT_NEAR(b[k.wind_east], 20.0, 1e-14);
  EXPECT_NEAR(b[k.psiw], kPi / 2, 1e-15);
  b[k.wind_down] = 3.0;
  b[k.wind_mag] = 10.0;  // keeps psiw, zeroes the vertical
  b.advance();
  EXPECT_NEAR(b[k.wind_east], 10.0, 1e-14);
  EXPECT_EQ(b[k.wind_down], 0.0);
  b[k.wind_north] = -5.0;  // NED components: psiw follows, in [0, 2pi)
  b[k.wind_east] = -5.0;
  b[k.wind_down] = 1.0;
  b.advance();
  EXPECT_NEAR(b[k.psiw], 1.25 * kPi, 1e-15);
  EXPECT_NEAR(b[k.wind_mag], std::sqrt(51.0), 1e-14);
  const double dir = 200.0 * kPi / 180.0;  // both written in one frame
  b[k.psiw] = dir;
  b[k.wind_mag] = 15.0;
  b.advance();
  EXPECT_NEAR(b[k.wind_north], 15.0 * std::cos(dir), 1e-13);
  EXPECT_NEAR(b[k.wind_east], 15.0 * std::sin(dir), 1e-13);
  // JSBSim leaves psiw alone while the wind has no north component.
  b[k.wind_north] = 0.0;
  b[k.wind_east] = 4.0;
  b.advance();
  EXPECT_NEAR(b[k.psiw], dir, 1e-15);
}

TEST(WindsSteady, TotalWindSumsSteadyGustAndTurbulenceAndTurbulenceOffGivesZero) {
  Bench b;
  const CoreSlots& k = b.m.s;
  b[k.wind_north] = 1.0;
  b[k.gust_east] = 2.0;
  b[k.turb_type] = 1.0;  // "standard": the user's turbulence components as written
  b[k.turb_down] = 4.0;
  b.advance();
  EXPECT_EQ(b.total(), Eigen::Vector3d(1.0, 2.0, 4.0));
  b[k.turb_type] = 0.0;  // none: turbulence goes to zero
  b.advance();
  EXPECT_EQ(b.total(), Eigen::Vector3d(1.0, 2.0, 0.0));
  EXPECT_EQ(b[k.turb_down], 0.0);
  // Milspec with severity 0 (JSBSim's default) is off too, however strong the 20 ft wind.
  b[k.turb_type] = 3.0;
  b[k.milspec_w20] = 50.0;
  b[k.vt] = 300.0;
  for (int n = 0; n < 10; ++n) b.advance();
  EXPECT_EQ(b.total(), Eigen::Vector3d(1.0, 2.0, 0.0));
  EXPECT_EQ(b[k.p_turb], 0.0);
}

TEST(WindsSteady, ResetStopsTheGustAndClearsGustAndPsiw) {
  Bench b;
  const CoreSlots& k = b.m.s;
  b[k.turb_type] = 0.0;
  b[k.wind_north] = 3.0;
  b[k.wind_east] = 3.0;
  b[k.gust_north] = 1.0;
  b[k.gust_x] = 1.0;
  b[k.gust_start] = 1.0;
  for (int n = 0; n < 200; ++n) b.advance();
  reset_winds(b.m, b.s);
  b.advance();
  EXPECT_EQ(b[k.gust_start], 0.0);
  EXPECT_EQ(b.total(), Eigen::Vector3d(3.0, 3.0, 0.0));
  EXPECT_NEAR(b[k.psiw], kPi / 4, 1e-15);  // recomputed from the steady wind
}

}  // namespace
}  // namespace sortie
