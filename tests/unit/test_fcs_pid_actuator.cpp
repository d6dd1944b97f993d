// PID, integrator and actuator against closed forms: a PID on a ramp (trapezoidal integration
// of a ramp is exact), each integration rule's sum, the trigger, initial-integrator-value, and
// the actuator's rate limits, hysteresis, deadband, bias, lag and failure modes.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/unit/fcs_harness.h"

namespace sortie {
namespace {

std::string pid(const std::string& inner) {
  return "<property>in</property><property>trig</property><channel name=\"c\">"
         "<pid name=\"p\"><input>in</input>" +
         inner + "</pid></channel>";
}

TEST(FcsPid, RampGivesPolynomialWithTrapezoidalIntegral) {
  const double dt = 0.01, kp = 2.0, ki = 0.5, kd = 0.1;
  FcsHarness h(pid("<kp>2</kp><ki type=\"trap\">0.5</ki><kd>0.1</kd>"), dt);
  for (int k = 0; k <= 500; ++k) {
    const double t = k * dt;
    h["in"] = t;
    h.step();
    const double d = k == 0 ? 0.0 : kd;  // (u - u_prev)/dt = 1 after the first frame
    EXPECT_NEAR(h["fcs/p"], kp * t + ki * t * t / 2 + d, 1e-11) << k;
  }
}

TEST(FcsPid, IntegrationRulesOnARamp) {
  // u_k = k: rect sums u_k, ab2 1.5 u_k - 0.5 u_{k-1}, ab3 (23 u_k - 16 u_{k-1} + 5 u_{k-2})/12.
  for (const char* type : {"rect", "ab2", "ab3"}) {
    FcsHarness h(pid(std::string("<ki type=\"") + type + "\">1</ki>"), 0.1);
    double sum = 0.0;
    for (int k = 0; k < 20; ++k) {
      h["in"] = k;
      h.step();
      const double u0 = k, u1 = k >= 1 ? k - 1 : 0, u2 = k >= 2 ? k - 2 : 0;
      if (std::string(type) == "rect") sum += u0;
      if (std::string(type) == "ab2") sum += 1.5 * u0 - 0.5 * u1;
      if (std::string(type) == "ab3") sum += (23 * u0 - 16 * u1 + 5 * u2) / 12;
      EXPECT_NEAR(h["fcs/p"], 0.1 * sum, 1e-12) << type << " " << k;
    }
  }
}

TEST(FcsPid, TriggerHoldsAndNegativeTriggerResets) {
  FcsHarness h(pid("<ki type=\"rect\">1</ki><trigger>trig</trigger>"), 0.5);
  h["in"] = 1.0;
  h.step();
  h.step();
  EXPECT_DOUBLE_EQ(h["fcs/p"], 1.0);
  h["trig"] = 1.0;
  h.step();
  EXPECT_DOUBLE_EQ(h["fcs/p"], 1.0);  // wind-up protection: no integration
  h["trig"] = -1.0;
  h.step();
  EXPECT_DOUBLE_EQ(h["fcs/p"], 0.0);
}

TEST(FcsPid, InitialIntegratorValueAndIntegrator) {
  FcsHarness h(pid("<ki type=\"rect\">1</ki>") +
                   "<channel name=\"i\"><integrator name=\"i\"><input>in</input><c1>2</c1>"
                   "</integrator></channel>",
               0.1);
  h["fcs/p/initial-integrator-value"] = 5.0;
  h["in"] = 1.0;
  h.step();
  EXPECT_DOUBLE_EQ(h["fcs/p"], 5.1);
  h.step();
  EXPECT_DOUBLE_EQ(h["fcs/p"], 5.2);  // the write was taken once
  // <integrator> is a trapezoidal pid with ki = c1: 2 * 0.1 * (0.5 + 1).
  EXPECT_NEAR(h["fcs/i"], 2 * 0.1 * (0.5 * (1 + 0) + 1), 1e-15);
  EXPECT_EQ(h.m->props.info(*h.m->props.find("fcs/p/initial-integrator-value")).flags, kWrite);
}

std::string actuator(const std::string& inner) {
  return "<property>in</property><channel name=\"c\"><actuator name=\"a\"><input>in</input>" +
         inner + "</actuator></channel>";
}

TEST(FcsActuator, SymmetricAndAsymmetricRateLimits) {
  const double dt = 0.01;
  FcsHarness h(actuator("<rate_limit sense=\"incr\">2</rate_limit>"
                        "<rate_limit sense=\"decr\">5</rate_limit>"),
               dt);
  h.step();  // the first run passes the input through (JSBSim's `initialized`)
  h["in"] = 1.0;
  for (int k = 1; k <= 60; ++k) {
    h.step();
    EXPECT_NEAR(h["fcs/a"], std::min(1.0, 2.0 * dt * k), 1e-12) << k;
  }
  h["in"] = 0.0;
  for (int k = 1; k <= 30; ++k) {
    h.step();
    EXPECT_NEAR(h["fcs/a"], std::max(0.0, 1.0 - 5.0 * dt * k), 1e-12) << k;
  }
  FcsHarness s(actuator("<rate_limit>1</rate_limit>"), 0.1);
  s.step();
  s["in"] = -1.0;
  s.step();
  EXPECT_NEAR(s["fcs/a"], -0.1, 1e-15);
}

TEST(FcsActuator, HysteresisDeadbandAndBias) {
  FcsHarness h(actuator("<hysteresis_width>0.2</hysteresis_width>"));
  h.step();
  const double in[] = {0.5, 0.45, 0.25, 0.3, -0.2};
  const double out[] = {0.4, 0.4, 0.35, 0.35, -0.1};
  for (int k = 0; k < 5; ++k) {
    h["in"] = in[k];
    h.step();
    EXPECT_NEAR(h["fcs/a"], out[k], 1e-15) << k;
  }
  FcsHarness d(actuator("<deadband_width>0.2</deadband_width><bias>0.05</bias>"));
  for (double x : {0.05, 0.5, -0.5}) {
    d["in"] = x;
    d.step();
    const double db = std::fabs(x) <= 0.1 ? 0.0 : x - std::copysign(0.1, x);
    EXPECT_NEAR(d["fcs/a"], db + 0.05, 1e-15) << x;
  }
}

TEST(FcsActuator, LagMatchesFirstOrderRecursion) {
  const double dt = 0.01, a = 10.0;
  FcsHarness h(actuator("<lag>10</lag>"), dt);
  h.step();
  h["in"] = 1.0;
  const double ca = dt * a / (2 + dt * a), cb = (2 - dt * a) / (2 + dt * a);
  double y = 0.0, u_prev = 0.0;
  for (int k = 0; k < 50; ++k) {
    h.step();
    y = ca * (1.0 + u_prev) + cb * y;
    u_prev = 1.0;
    EXPECT_NEAR(h["fcs/a"], y, 1e-14);
  }
  EXPECT_NEAR(y, 1.0 - std::exp(-a * 0.495), 0.01);
}

TEST(FcsActuator, FailuresAndSaturation) {
  FcsHarness h(actuator("<clipto><min>-0.5</min><max>0.5</max></clipto>"));
  h["in"] = 0.3;
  h.step();
  EXPECT_DOUBLE_EQ(h["fcs/a"], 0.3);
  EXPECT_EQ(h["fcs/a/saturated"], 0.0);
  h["in"] = 0.9;
  h.step();
  EXPECT_DOUBLE_EQ(h["fcs/a"], 0.5);
  EXPECT_EQ(h["fcs/a/saturated"], 1.0);
  h["fcs/a/malfunction/fail_stuck"] = 1.0;
  h["in"] = -0.2;
  h.step();
  EXPECT_DOUBLE_EQ(h["fcs/a"], 0.5);  // stuck at the last (unclipped) output, clipped
  h["fcs/a/malfunction/fail_stuck"] = 0.0;
  h["fcs/a/malfunction/fail_hardover"] = 1.0;
  h.step();
  EXPECT_DOUBLE_EQ(h["fcs/a"], -0.5);  // hard over towards the input's sign
  h["fcs/a/malfunction/fail_hardover"] = 0.0;
  h["fcs/a/malfunction/fail_zero"] = 1.0;
  h.step();
  EXPECT_DOUBLE_EQ(h["fcs/a"], 0.0);
  EXPECT_EQ(h.m->props.info(*h.m->props.find("fcs/a/saturated")).flags, kRead);
}

TEST(FcsActuator, SteadyPassesThroughThenRateLimitsFromThere) {
  FcsHarness h(actuator("<rate_limit>1</rate_limit><lag>5</lag>"), 0.1);
  h.step();
  h["in"] = 0.8;
  h.step(Discrete::kSteady);
  EXPECT_DOUBLE_EQ(h["fcs/a"], 0.8);
  h.step();
  EXPECT_NEAR(h["fcs/a"], 0.8, 1e-15);
}

}  // namespace
}  // namespace sortie
