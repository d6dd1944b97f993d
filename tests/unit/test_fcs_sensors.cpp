// Sensors against closed forms: quantization, bias, gain, drift, lag, failures, noise
// statistics (uniform and Gaussian, absolute and percent) and per-sensor seeds; the gyro and
// accelerometer on a rotating body; distributor cases; the linear actuator's counting.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/unit/fcs_harness.h"

namespace sortie {
namespace {

std::string sensor(const std::string& inner) {
  return "<property>in</property><channel name=\"c\"><sensor name=\"s\"><input>in</input>" + inner +
         "</sensor></channel>";
}

TEST(FcsSensor, QuantizationBiasGainAndDrift) {
  FcsHarness q(
      sensor("<quantization name=\"qs\"><bits>4</bits><min>0</min><max>1.6</max>"
             "</quantization>"));
  // 16 steps of 0.1 from 0: 0.37 -> 0.3 (count 3); clamped at the ends.
  for (auto [in, out] : {std::pair{0.37, 0.3}, {2.0, 1.6}, {-1.0, 0.0}, {0.1, 0.1}}) {
    q["in"] = in;
    q.step();
    EXPECT_NEAR(q["fcs/s"], out, 1e-12) << in;
    EXPECT_NEAR(q["fcs/qs"], std::round(out / 0.1), 1e-9) << in;
  }
  FcsHarness b(sensor("<gain>2</gain><bias>0.5</bias><drift_rate>0.1</drift_rate>"), 0.5);
  b["in"] = 1.0;
  for (int k = 1; k <= 4; ++k) {
    b.step();
    EXPECT_NEAR(b["fcs/s"], (1.0 + 0.05 * k) * 2 + 0.5, 1e-12) << k;  // drift before gain
  }
}

TEST(FcsSensor, LagAndFailures) {
  const double dt = 0.01, a = 4.0;
  FcsHarness h(sensor("<lag>4</lag>"), dt);
  h["in"] = 1.0;
  const double ca = dt * a / (2 + dt * a), cb = (2 - dt * a) / (2 + dt * a);
  double y = 0.0, u = 0.0;
  for (int k = 0; k < 100; ++k) {
    h.step();
    y = ca * (1.0 + u) + cb * y;
    u = 1.0;
    EXPECT_NEAR(h["fcs/s"], y, 1e-14);
  }
  EXPECT_NEAR(y, 1 - std::exp(-a * 0.995), 0.01);
  const double held = h["fcs/s"];
  h["fcs/s/malfunction/fail_stuck"] = 1;
  h["in"] = 5.0;
  h.step();
  EXPECT_EQ(h["fcs/s"], held);
  h["fcs/s/malfunction/fail_stuck"] = 0;
  h["fcs/s/malfunction/fail_high"] = 1;
  h.step();
  EXPECT_EQ(h["fcs/s"], HUGE_VAL);
}

struct Stats {
  double mean = 0, var = 0;
};
Stats noise_stats(const std::string& noise, double in, int n = 20000) {
  FcsHarness h(sensor(noise));
  h["in"] = in;
  double s = 0, s2 = 0;
  for (int k = 0; k < n; ++k) {
    h.step();
    s += h["fcs/s"];
    s2 += h["fcs/s"] * h["fcs/s"];
  }
  return {s / n, s2 / n - (s / n) * (s / n)};
}

TEST(FcsSensor, NoiseStatistics) {
  // Mean within 5 standard errors; variance within 5% (n = 20000: relative s.e. of a
  // variance estimate is about sqrt(2/n) = 1% for Gaussian, less for uniform).
  const int n = 20000;
  Stats u = noise_stats("<noise variation=\"ABSOLUTE\" distribution=\"UNIFORM\">0.5</noise>", 1);
  const double var_u = 0.25 / 3;  // uniform on [-0.5, 0.5]
  EXPECT_NEAR(u.mean, 1.0, 5 * std::sqrt(var_u / n));
  EXPECT_NEAR(u.var, var_u, 0.05 * var_u);
  Stats g = noise_stats("<noise variation=\"ABSOLUTE\" distribution=\"GAUSSIAN\">0.5</noise>", 1);
  EXPECT_NEAR(g.mean, 1.0, 5 * std::sqrt(0.25 / n));
  EXPECT_NEAR(g.var, 0.25, 0.05 * 0.25);
  Stats p = noise_stats("<noise variation=\"PERCENT\" distribution=\"GAUSSIAN\">0.1</noise>", 2);
  EXPECT_NEAR(p.mean, 2.0, 5 * std::sqrt(0.04 / n));
  EXPECT_NEAR(p.var, 0.04, 0.05 * 0.04);  // (2 * 0.1)^2
}

TEST(FcsSensor, OwnSeedsGiveReproducibleIndependentStreams) {
  const std::string body =
      "<property>in</property><channel name=\"c\">"
      "<sensor name=\"a\"><input>in</input><noise variation=\"ABSOLUTE\">1</noise></sensor>"
      "<sensor name=\"b\"><input>in</input><noise variation=\"ABSOLUTE\">1</noise></sensor>"
      "</channel>";
  FcsHarness h(body), g(body);
  h["fcs/a/randomseed"] = g["fcs/a/randomseed"] = 42;
  h.step();
  g.step();
  EXPECT_EQ(h["fcs/a"], g["fcs/a"]);
  EXPECT_NE(h["fcs/a"], h["fcs/b"]);
  g["fcs/a/randomseed"] = 43;
  g.step();
  h.step();
  EXPECT_NE(h["fcs/a"], g["fcs/a"]);
  EXPECT_EQ(h["fcs/b"], g["fcs/b"]);  // other sensors untouched
  const State saved = h.s;
  h.step();
  const double next = h["fcs/a"];
  h.s = saved;
  h.step();
  EXPECT_EQ(h["fcs/a"], next);  // the stream is part of State
}

// In a campaign each run keys the sensor streams with its own seed (State::stream_run) beside
// the sensor's randomseed: the same seed property, another run, another noise; the same run
// again, the same noise; stream_run 0 is a plain run.
TEST(FcsSensor, CampaignRunsDrawTheirOwnNoise) {
  const std::string body =
      "<property>in</property><channel name=\"c\">"
      "<sensor name=\"a\"><input>in</input><noise variation=\"ABSOLUTE\">1</noise></sensor>"
      "</channel>";
  FcsHarness plain(body), h(body);
  const State start = h.s;
  plain.step();
  h.s.stream_run = 77;
  h.step();
  const double run77 = h["fcs/a"];
  EXPECT_NE(run77, plain["fcs/a"]);
  h.s = start;
  h.s.stream_run = 77;
  h.step();
  EXPECT_EQ(h["fcs/a"], run77);
  h.s = start;
  h.s.stream_run = 78;
  h.step();
  EXPECT_NE(h["fcs/a"], run77);
  h.s = start;
  h.step();
  EXPECT_EQ(h["fcs/a"], plain["fcs/a"]);
}

TEST(FcsInertialSensors, GyroAndAccelerometerOnARotatingBody) {
  FcsHarness h(R"(<channel name="c">
    <gyro name="gq"><axis>Y</axis></gyro>
    <gyro name="gyaw"><axis>X</axis><orientation unit="DEG"><yaw>90</yaw></orientation></gyro>
    <accelerometer name="ax"><axis>X</axis><location unit="IN"><x>-120</x><y>0</y><z>0</z>
      </location></accelerometer>
    </channel>)");
  h.s.x.w_bi = Eigen::Vector3d(0.0, 2.0, 3.0);  // [rad/s]
  h.s.xdot.w_dot = Eigen::Vector3d::Zero();
  h["inertia/mass-slugs"] = 10.0;
  h["forces/fbx-total-lbs"] = 50.0;
  h.step();
  EXPECT_DOUBLE_EQ(h["fcs/gq"], 2.0);
  EXPECT_NEAR(h["fcs/gyaw"], 2.0, 1e-12);  // yawed 90 deg: the sensor's x is the body y
  // 10 ft ahead of the CG (structural x -120 in, CG at 0): F/m + w x (w x r) along x.
  const Eigen::Vector3d w(0, 2, 3), r(10, 0, 0);
  EXPECT_NEAR(h["fcs/ax"], 5.0 + w.cross(w.cross(r))[0], 1e-12);
}

TEST(FcsDistributor, ExclusiveStopsAtTheFirstPassingCase) {
  const std::string cases = R"(
      <case><test> sel == 1 </test><property value="1">out/a</property></case>
      <case><test> sel ge 1 </test><property value="src">out/b</property></case>
      <case><property value="-src">out/c</property></case>)";
  FcsHarness h(
      "<property>sel</property><property>src</property><channel name=\"c\">"
      "<distributor name=\"d\" type=\"exclusive\">" +
      cases +
      "</distributor>"
      "<distributor name=\"e\" type=\"inclusive\">" +
      std::string(cases)
          .replace(cases.find("out/a"), 5, "out/x")
          .replace(cases.find("out/b"), 5, "out/y") +
      "</distributor></channel>");
  h["sel"] = 1;
  h["src"] = 4;
  h.step();
  EXPECT_EQ(h["out/a"], 1.0);
  EXPECT_EQ(h["out/b"], 0.0);   // exclusive: case 1 already passed
  EXPECT_EQ(h["out/c"], -4.0);  // no test: always
  EXPECT_EQ(h["out/x"], 1.0);
  EXPECT_EQ(h["out/y"], 4.0);  // inclusive: every passing case
}

TEST(FcsLinearActuator, CountsTurnsOfAWrappingInput) {
  // A 0..360 heading that wraps becomes a continuous angle (module 360).
  FcsHarness h(R"(<property>hdg</property><channel name="c">
    <linear_actuator name="l"><input>hdg</input><module>360</module></linear_actuator>
    </channel>)");
  const double in[] = {350, 355, 359, 2, 10, 5, 358};
  const double out[] = {350, 355, 359, 362, 370, 365, 358};
  for (int k = 0; k < 7; ++k) {
    h["hdg"] = in[k];
    h.step();
    EXPECT_NEAR(h["fcs/l"], out[k], 1e-12) << k;
  }
}

}  // namespace
}  // namespace sortie
