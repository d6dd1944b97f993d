// Switch (nested tests, defaults, signed property values), kinematic, deadband, gains,
// aerosurface_scale, clipping (incl. cyclic), delays, channel execute=/execrate=, the FGFCS
// linked properties, reset/State copies and load errors with file:line.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "tests/unit/fcs_harness.h"

namespace sortie {
namespace {

TEST(FcsSwitch, NestedTestsDefaultAndSignedValues) {
  FcsHarness h(R"(<property>a</property><property>b</property><property>v</property>
    <channel name="c"><switch name="s">
      <default value="-v"/>
      <test logic="AND" value="1">
        a == 1
        <test logic="OR">
          b lt 0
          b GE 10
        </test>
      </test>
      <test value="v"> a gt 5 </test>
    </switch></channel>)");
  h["v"] = 3.0;
  h.step();
  EXPECT_EQ(h["fcs/s"], -3.0);  // no test passes: the default, with its sign
  h["a"] = 1;
  h["b"] = 5;
  h.step();
  EXPECT_EQ(h["fcs/s"], -3.0);  // inner OR fails
  h["b"] = 12;
  h.step();
  EXPECT_EQ(h["fcs/s"], 1.0);
  h["a"] = 6;
  h.step();
  EXPECT_EQ(h["fcs/s"], 3.0);
}

TEST(FcsSwitch, NoDefaultGivesZeroAndDelayShiftsFrames) {
  FcsHarness h(R"(<property>a</property><channel name="c">
    <switch name="s"><default value="7"/><test value="a"> a gt 0 </test><delay type="frames">3</delay>
    </switch></channel>)");
  // The buffer starts at the numeric default (FGSwitch) except its last slot.
  const double in[] = {1, 2, 3, 4, 5};
  const double out[] = {7, 0, 1, 2, 3};
  for (int k = 0; k < 5; ++k) {
    h["a"] = in[k];
    h.step();
    EXPECT_EQ(h["fcs/s"], out[k]) << k;
  }
  // Without type= a delay is in seconds: 0.05 s / 0.01 s gives a 5-frame buffer, which (as in
  // JSBSim) delays the signal by 4 frames.
  FcsHarness t(R"(<property>a</property><channel name="c">
    <switch name="s"><test value="a"> a gt 0 </test><delay>0.05</delay></switch></channel>)");
  for (int k = 1; k <= 8; ++k) {
    t["a"] = k;
    t.step();
    EXPECT_EQ(t["fcs/s"], k >= 5 ? k - 4 : 0.0) << k;
  }
}

TEST(FcsKinematic, TraversesDetentsAtTheirRatesAndJumpsWhenTrimming) {
  FcsHarness h(R"(<property>cmd</property><channel name="c"><kinematic name="k">
    <input>cmd</input><traverse>
      <setting><position>0</position><time>0</time></setting>
      <setting><position>10</position><time>2</time></setting>
      <setting><position>30</position><time>1</time></setting>
    </traverse><output>out/pos</output></kinematic></channel>)",
               0.1);
  h["cmd"] = 1.0;  // scaled to the last detent: 30
  for (int k = 1; k <= 20; ++k) {
    h.step();
    EXPECT_NEAR(h["out/pos"], 0.5 * k, 1e-9) << k;  // 10 deg in 2 s
  }
  h.step();
  EXPECT_NEAR(h["out/pos"], 12.0, 1e-9);  // 20 deg/s in the second segment
  h["cmd"] = 0.0;
  h.step(Discrete::kSteady);
  EXPECT_EQ(h["out/pos"], 0.0);
  h["cmd"] = 0.5;
  h.step(Discrete::kHold);
  EXPECT_EQ(h["out/pos"], 0.0);  // hold: no movement
}

TEST(FcsGain, PureScheduledAerosurfaceAndDeadband) {
  FcsHarness h(R"(<property>in</property><property>q</property><property>g</property>
    <channel name="c">
      <pure_gain name="p"><input>-in</input><gain>g</gain></pure_gain>
      <scheduled_gain name="s"><input>in</input>
        <table><independentVar>q</independentVar><tableData>
 0 1
 10 3
 </tableData></table>
        <gain>2</gain></scheduled_gain>
      <aerosurface_scale name="a"><input>in</input><domain><min>-1</min><max>1</max></domain>
        <range><min>-20</min><max>10</max></range></aerosurface_scale>
      <aerosurface_scale name="n"><input>in</input><zero_centered>false</zero_centered>
        <range><min>-20</min><max>10</max></range></aerosurface_scale>
      <deadband name="d"><input>in</input><width>0.2</width><gain>2</gain></deadband>
      <summer name="sum"><input>in</input><input>-0.25</input><input>fcs/p</input>
        <bias>1</bias></summer>
    </channel>)");
  h["g"] = 3;
  h["q"] = 5;
  h["in"] = 0.5;
  h.step();
  EXPECT_DOUBLE_EQ(h["fcs/p"], -1.5);
  EXPECT_DOUBLE_EQ(h["fcs/s"], 2 * 2 * 0.5);
  EXPECT_DOUBLE_EQ(h["fcs/a"], 5.0);
  EXPECT_DOUBLE_EQ(h["fcs/n"], -20 + 0.75 * 30);
  EXPECT_DOUBLE_EQ(h["fcs/d"], 0.8);
  EXPECT_DOUBLE_EQ(h["fcs/sum"], 0.5 - 0.25 - 1.5 + 1);
  h["in"] = -0.5;
  h.step();
  EXPECT_DOUBLE_EQ(h["fcs/a"], -10.0);
  EXPECT_DOUBLE_EQ(h["fcs/d"], -0.8);
  h["in"] = 0.05;
  h.step();
  EXPECT_EQ(h["fcs/d"], 0.0);
}

TEST(FcsClip, PlainCyclicAndPropertyLimits) {
  FcsHarness h(R"(<property>in</property><property>lim</property><channel name="c">
    <summer name="cyc"><input>in</input><clipto type="cyclic"><min>0</min><max>360</max></clipto></summer>
    <summer name="cl"><input>in</input><clipto><min>-lim</min><max>lim</max></clipto></summer>
    </channel>)");
  h["lim"] = 100;
  for (double x : {370.0, -10.0, 720.0, 45.0}) {
    h["in"] = x;
    h.step();
    EXPECT_NEAR(h["fcs/cyc"], std::fmod(std::fmod(x, 360) + 360, 360), 1e-12) << x;
    EXPECT_EQ(h["fcs/cl"], std::clamp(x, -100.0, 100.0)) << x;
  }
}

TEST(FcsChannel, ExecuteSwitchAndExecrate) {
  FcsHarness h(R"(<property>on</property><property>in</property>
    <channel name="a" execute="on"><summer name="gated"><input>in</input></summer></channel>
    <channel name="b" execrate="4"><pid name="i"><input>in</input><ki type="rect">1</ki></pid>
    </channel>)",
               0.01);
  h["in"] = 1;
  int runs = 0;
  double last = 0;
  for (int k = 0; k < 12; ++k) {
    h.step();
    if (h["fcs/i"] != last) ++runs, last = h["fcs/i"];
  }
  EXPECT_EQ(h["fcs/gated"], 0.0);            // channel off
  EXPECT_EQ(runs, 3);                        // every 4th frame
  EXPECT_NEAR(h["fcs/i"], 3 * 0.04, 1e-15);  // each run integrates over the channel's dt
  h["on"] = 1;
  h.step();
  EXPECT_EQ(h["fcs/gated"], 1.0);
}

TEST(FcsProperties, LinkedSurfaceFormsAndEngineControls) {
  FcsHarness h(R"(<property>in</property><channel name="c">
    <summer name="e"><input>in</input><output>fcs/elevator-pos-rad</output></summer>
    <summer name="r"><input>in</input><output>fcs/rudder-pos-deg</output></summer>
    </channel>)");
  h["in"] = -0.1;
  h.step();
  EXPECT_DOUBLE_EQ(h["fcs/elevator-pos-deg"], -0.1 * 180 / std::numbers::pi);
  EXPECT_DOUBLE_EQ(h["fcs/mag-elevator-pos-rad"], 0.1);
  EXPECT_DOUBLE_EQ(h["fcs/rudder-pos-rad"], -0.1 * std::numbers::pi / 180);
  EXPECT_EQ(h.m->props.info(*h.m->props.find("fcs/mag-rudder-pos-rad")).flags, kRead);
  EXPECT_EQ(h["gear/gear-pos-norm"], 1.0);  // FGFCS starts gear down
  Model m;
  m.s = define_core_properties(m.props);
  define_fcs_properties(m);
  EXPECT_EQ(add_engine_controls(m), 0);
  EXPECT_EQ(add_engine_controls(m), 1);
  EXPECT_TRUE(m.props.find("fcs/throttle-cmd-norm[1]"));
  EXPECT_TRUE(m.props.find("fcs/feather-pos-norm"));
}

TEST(FcsState, CopyingStateResetsExactlyAndResetClearsPastStates) {
  FcsHarness h(R"(<property>in</property><channel name="c">
    <lag_filter name="l"><input>in</input><c1>3</c1></lag_filter>
    <pid name="p"><input>in</input><ki>1</ki></pid>
    <actuator name="a"><input>in</input><rate_limit>1</rate_limit></actuator>
    </channel>)");
  h["in"] = 1;
  for (int k = 0; k < 5; ++k) h.step();
  const State saved = h.s;
  std::vector<double> first;
  for (int k = 0; k < 20; ++k) h.step(), first.push_back(h["fcs/l"] + h["fcs/p"] + h["fcs/a"]);
  h.s = saved;
  for (int k = 0; k < 20; ++k) {
    h.step();
    EXPECT_EQ(h["fcs/l"] + h["fcs/p"] + h["fcs/a"], first[k]) << k;
  }
  reset_systems(*h.m, h.s);
  h.step();
  EXPECT_EQ(h["fcs/l"], 0.0);                  // filter re-initialises
  EXPECT_NEAR(h["fcs/p"], 0.01 * 1.5, 1e-15);  // ab2 from a cleared history
  EXPECT_NEAR(h["fcs/a"], 0.01, 1e-15);        // actuator restarts from 0 rate-limited
}

TEST(FcsLoad, BadInputNamesFileLineAndReason) {
  auto err = [](const std::string& body) { return fcs_load_error(body); };
  std::string e = err("<channel name=\"c\">\n<frobnicator name=\"x\"/></channel>");
  EXPECT_NE(e.find("t.xml:3"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown flight-control component <frobnicator>"), std::string::npos) << e;
  e =
      err("<channel name=\"c\"><kinematic name=\"k\"><input>fcs/aileron-cmd-norm</input>"
          "</kinematic></channel>");
  EXPECT_NE(e.find("<traverse>"), std::string::npos) << e;
  e = err("<channel name=\"c\"><pure_gain name=\"g\"><input>no/such</input></pure_gain></channel>");
  EXPECT_NE(e.find("no/such"), std::string::npos) << e;
  EXPECT_NE(e.find("t.xml:2"), std::string::npos) << e;
  e =
      err("<channel name=\"c\"><scheduled_gain name=\"g\"><input>fcs/aileron-cmd-norm</input>"
          "</scheduled_gain></channel>");
  EXPECT_NE(e.find("<table>"), std::string::npos) << e;
  e = err("<channel name=\"c\"><summer/></channel>");
  EXPECT_NE(e.find("name="), std::string::npos) << e;
  e = err("<channel name=\"c\" execute=\"no/switch\"></channel>");
  EXPECT_NE(e.find("no/switch"), std::string::npos) << e;
}

}  // namespace
}  // namespace sortie
