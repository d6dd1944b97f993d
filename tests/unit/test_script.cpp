// JSBSim scripts: event firing frames, set actions against closed forms, notify text, reset.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "libfdm/sim/script.h"
#include "tests/support/reference.h"

namespace sortie {
namespace {

// Values written by the script are computed from doubles with one or two operations, so they
// agree with the closed forms to a few ulps; 1e-12 leaves room for that and nothing else.
constexpr double kTol = 1e-12;

struct Harness {
  PropertyRegistry props;
  FunctionCompiler fc{props, {}, {}};
  Element root;
  ScriptSpec spec;
  ScriptState st;
  std::vector<double> v;
  RngStream rng;
  PropId time = kNoProp;
  std::vector<std::string> printed;
  ScriptHooks hooks;
  double t = 0.0;  // [s]

  // `extra` names the properties the "aircraft" defines.
  Harness(const std::string& xml, const std::vector<std::string>& extra = {}) {
    time = props.define("simulation/sim-time-sec");
    props.define("simulation/terminate");
    for (const auto& n : extra) props.define(n);
    root = parse_xml_string(xml, "script.xml");
    spec = parse_script(root, fc);
    props.finalize();
    v = props.initial_values();
    apply_local_properties(spec, v.data(), {});
    st = initial_script_state(spec);
    t = spec.start_time;
    hooks.print = [this](const std::string& s) { printed.push_back(s); };
  }
  double& at(const std::string& name) { return v[static_cast<size_t>(*props.find(name))]; }
  // One JSBSim frame: time advances first, then the script runs.
  bool frame() {
    t += spec.dt;
    v[static_cast<size_t>(time)] = t;
    return run_script(spec, st, t, spec.dt, v.data(), rng, hooks);
  }
};

std::string script(const std::string& run_attrs, const std::string& body) {
  return "<runscript name=\"test\"><use aircraft=\"ball\" initialize=\"reset00\"/>"
         "<run " +
         run_attrs + ">" + body + "</run></runscript>";
}

TEST(Script, ParsesHeader) {
  Harness h(
      "<runscript name=\"hdr\"><description>d</description>"
      "<use aircraft=\"c172x\" initialize=\"reset01\"/>"
      "<output type=\"CSV\" file=\"a.csv\"/><output type=\"CSV\" file=\"b.csv\"/>"
      "<run start=\"2\" end=\"40\" dt=\"0.0083333\"/></runscript>");
  EXPECT_EQ(h.spec.name, "hdr");
  EXPECT_EQ(h.spec.description, "d");
  EXPECT_EQ(h.spec.aircraft, "c172x");
  EXPECT_EQ(h.spec.initialize, "reset01");
  EXPECT_EQ(h.spec.start_time, 2.0);
  EXPECT_EQ(h.spec.end_time, 40.0);
  EXPECT_EQ(h.spec.dt, 0.0083333);
  ASSERT_EQ(h.spec.outputs.size(), 2u);
  EXPECT_EQ(*h.spec.outputs[1]->attr("file"), "b.csv");
}

// c172_cruise_8K: dt 0.0083333, "sim-time-sec ge 0.01" fires on the second frame and JSBSim
// prints "Start engine (Event 1) executed at time: 0.0166666" (outputs/c172_cruise_8K).
TEST(Script, FiresInJSBSimsFrameAndPrintsLikeIt) {
  Harness h(script("start=\"0\" end=\"1\" dt=\"0.0083333\"",
                   "<event name=\"Set\"><condition>simulation/sim-time-sec ge 0.0</condition>"
                   "<set name=\"a\" value=\"1\"/></event>"
                   "<event name=\"Start engine\"><condition>simulation/sim-time-sec ge 0.01"
                   "</condition><set name=\"b\" value=\"3\"/><notify/></event>"),
            {"a", "b"});
  h.frame();
  EXPECT_EQ(h.at("a"), 1.0);
  EXPECT_EQ(h.at("b"), 0.0);
  EXPECT_TRUE(h.printed.empty());
  h.frame();
  EXPECT_EQ(h.at("b"), 3.0);
  ASSERT_EQ(h.printed.size(), 1u);
  EXPECT_EQ(h.printed[0], "\nStart engine (Event 1) executed at time: 0.0166666\n\n");
  h.frame();
  EXPECT_EQ(h.printed.size(), 1u);  // a one-shot event notifies once
}

TEST(Script, RampIsLinearOverTc) {
  Harness h(script("end=\"2\" dt=\"0.01\"",
                   "<property value=\"0.2\">fcs/throttle-cmd-norm</property>"
                   "<event><condition>simulation/sim-time-sec ge 0.5</condition>"
                   "<set name=\"fcs/throttle-cmd-norm\" value=\"0.7\" action=\"FG_RAMP\" "
                   "tc=\"0.25\"/></event>"));
  double t0 = -1.0;
  for (int k = 0; k < 150; ++k) {
    h.frame();
    if (t0 < 0.0 && h.t >= 0.5) t0 = h.t;
    double expect = 0.2;
    if (t0 >= 0.0) expect = h.t - t0 <= 0.25 ? 0.2 + (h.t - t0) / 0.25 * 0.5 : 0.7;
    ASSERT_NEAR(h.at("fcs/throttle-cmd-norm"), expect, kTol) << "t=" << h.t;
  }
  // Finished ramps stop writing: an outside write sticks.
  h.at("fcs/throttle-cmd-norm") = 0.1;
  h.frame();
  EXPECT_EQ(h.at("fcs/throttle-cmd-norm"), 0.1);
}

TEST(Script, ExpApproachesTargetAndKeepsWriting) {
  Harness h(script("end=\"20\" dt=\"0.05\"",
                   "<property value=\"10\">ap/altitude_setpoint</property>"
                   "<event><condition>simulation/sim-time-sec ge 1</condition>"
                   "<set name=\"ap/altitude_setpoint\" value=\"100\" action=\"FG_EXP\" "
                   "tc=\"2\"/></event>"));
  double t0 = -1.0;
  for (int k = 0; k < 200; ++k) {
    h.frame();
    if (t0 < 0.0 && h.t >= 1.0) t0 = h.t;
    double expect = t0 < 0.0 ? 10.0 : 10.0 + 90.0 * (1.0 - std::exp(-(h.t - t0) / 2.0));
    // Values near 100: 1e-11 is kTol scaled by the magnitude.
    ASSERT_NEAR(h.at("ap/altitude_setpoint"), expect, 1e-11) << "t=" << h.t;
  }
  // JSBSim never ends an exponential set of a one-shot event: it overwrites outside writes.
  h.at("ap/altitude_setpoint") = 0.0;
  h.frame();
  EXPECT_NEAR(h.at("ap/altitude_setpoint"), 10.0 + 90.0 * (1.0 - std::exp(-(h.t - t0) / 2.0)),
              1e-11);
}

TEST(Script, DeltaAndBoolTypes) {
  Harness h(script("end=\"5\" dt=\"0.25\"",
                   "<property value=\"5\">x</property><property value=\"0\">flag</property>"
                   "<property value=\"0\">arm</property>"
                   "<event persistent=\"true\"><condition>arm == 1</condition>"
                   "<set name=\"x\" value=\"3\" type=\"FG_DELTA\"/>"
                   "<set name=\"flag\" value=\"1\" type=\"FG_BOOL\"/></event>"));
  h.frame();
  EXPECT_EQ(h.at("x"), 5.0);
  h.at("arm") = 1;
  h.frame();
  EXPECT_EQ(h.at("x"), 8.0);
  EXPECT_EQ(h.at("flag"), 1.0);
  h.frame();  // still true: no re-trigger
  EXPECT_EQ(h.at("x"), 8.0);
  h.at("arm") = 0;
  h.frame();
  h.at("arm") = 1;
  h.frame();  // rising edge again: delta from the current value
  EXPECT_EQ(h.at("x"), 11.0);
}

TEST(Script, PersistentNotifiesOnEachRisingEdgeOneShotOnce) {
  Harness h(script("end=\"5\" dt=\"0.25\"",
                   "<property value=\"0\">sw</property><property value=\"0\">n1</property>"
                   "<property value=\"0\">n2</property>"
                   "<event name=\"P\" persistent=\"true\"><condition>sw gt 0.5</condition>"
                   "<set name=\"n1\" value=\"1\" type=\"FG_DELTA\"/><notify/></event>"
                   "<event name=\"O\"><condition>sw gt 0.5</condition>"
                   "<set name=\"n2\" value=\"1\" type=\"FG_DELTA\"/></event>"));
  const double pattern[] = {0, 1, 1, 0, 1, 0, 0, 1};
  for (double s : pattern) {
    h.at("sw") = s;
    h.frame();
  }
  EXPECT_EQ(h.at("n1"), 3.0);
  EXPECT_EQ(h.at("n2"), 1.0);
  EXPECT_EQ(h.printed.size(), 3u);
}

// A continuous event with a function value re-evaluates it every frame while true.
TEST(Script, ContinuousFunctionSetFollowsItsInput) {
  Harness h(script("end=\"5\" dt=\"0.25\"",
                   "<property value=\"0\">in</property><property value=\"0\">out</property>"
                   "<property value=\"1\">gate</property>"
                   "<event continuous=\"true\"><condition>gate == 1</condition>"
                   "<set name=\"out\"><function><product><p>in</p><v>2</v></product>"
                   "</function></set></event>"));
  for (int k = 1; k <= 4; ++k) {
    h.at("in") = k;
    h.frame();
    EXPECT_EQ(h.at("out"), 2.0 * k);
  }
  h.at("gate") = 0;
  h.at("in") = 10;
  h.frame();
  EXPECT_EQ(h.at("out"), 8.0);
}

// A one-shot function set is evaluated once, when the event triggers.
TEST(Script, OneShotFunctionSetEvaluatedAtTrigger) {
  Harness h(script("end=\"5\" dt=\"0.25\"",
                   "<property value=\"4\">in</property><property value=\"0\">out</property>"
                   "<event><condition>simulation/sim-time-sec ge 0.5</condition>"
                   "<set name=\"out\"><function><sum><p>in</p><v>1</v></sum>"
                   "</function></set></event>"));
  h.frame();
  h.frame();
  EXPECT_EQ(h.at("out"), 5.0);
  h.at("in") = 100;
  h.frame();
  EXPECT_EQ(h.at("out"), 5.0);
}

// dt = 0.25 s is exact in binary, so the trigger (1.0) plus the delay (0.5) is hit exactly and
// JSBSim's "time >= trigger + delay" runs the action at 1.5, not a frame later.
TEST(Script, DelayRunsActionAtTriggerPlusDelay) {
  Harness h(script("end=\"5\" dt=\"0.25\"",
                   "<property value=\"0\">y</property>"
                   "<event name=\"D\"><condition>simulation/sim-time-sec ge 1</condition>"
                   "<delay>0.5</delay><set name=\"y\" value=\"7\"/><notify/></event>"));
  while (h.t < 1.25) h.frame();
  EXPECT_EQ(h.t, 1.25);
  EXPECT_EQ(h.at("y"), 0.0);
  EXPECT_TRUE(h.printed.empty());
  h.frame();
  EXPECT_EQ(h.t, 1.5);
  EXPECT_EQ(h.at("y"), 7.0);
  ASSERT_EQ(h.printed.size(), 1u);
  EXPECT_EQ(h.printed[0], "\nD (Event 0) executed at time: 1.5\n\n");
}

TEST(Script, NotifyTextWithDescriptionAndCaptions) {
  Harness h(script("end=\"5\" dt=\"0.25\"",
                   "<property value=\"168.7491234\">velocities/u-aero-fps</property>"
                   "<property value=\"0.000227784\">v2</property>"
                   "<event name=\"Trim\"><condition>simulation/sim-time-sec gt 0.3</condition>"
                   "<notify><description>  after trim </description>"
                   "<property> velocities/u-aero-fps </property>"
                   "<property caption=\"V\">v2</property></notify></event>"));
  h.frame();
  h.frame();
  ASSERT_EQ(h.printed.size(), 1u);
  EXPECT_EQ(h.printed[0],
            "\nTrim (Event 0) executed at time: 0.5\n    after trim\n"
            "    velocities/u-aero-fps = 168.749\n    V = 0.000227784\n\n");
}

TEST(Script, ConditionsWithAndOr) {
  Harness h(script("end=\"5\" dt=\"0.25\"",
                   "<property value=\"0\">a</property><property value=\"0\">b</property>"
                   "<property value=\"0\">and_out</property><property value=\"0\">or_out</property>"
                   "<event continuous=\"true\"><condition logic=\"AND\">a == 1\n b == 1"
                   "</condition><set name=\"and_out\" value=\"1\" type=\"FG_DELTA\"/></event>"
                   "<event continuous=\"true\"><condition logic=\"OR\">a == 1\n b == 1"
                   "</condition><set name=\"or_out\" value=\"1\" type=\"FG_DELTA\"/></event>"));
  const double as[] = {0, 1, 0, 1}, bs[] = {0, 0, 1, 1};
  const double and_expect[] = {0, 0, 0, 1}, or_expect[] = {0, 1, 1, 1};
  for (int k = 0; k < 4; ++k) {
    h.at("a") = as[k];
    h.at("b") = bs[k];
    h.frame();
    // A continuous step set re-writes its captured target while true; it adds once per arming.
    EXPECT_EQ(h.at("and_out"), and_expect[k]) << k;
    EXPECT_EQ(h.at("or_out"), or_expect[k]) << k;
  }
}

// end=1, dt=0.1: the frame whose time is within 0.99 dt past the end still runs (events see
// t ~ 1.0), the next one (t ~ 1.1 > 1.099) ends the script without running events.
TEST(Script, EndsAtJSBSimsEndThreshold) {
  Harness h(script("end=\"1\" dt=\"0.1\"",
                   "<property value=\"0\">frames</property>"
                   "<event continuous=\"true\"><condition>simulation/sim-time-sec ge 0</condition>"
                   "<set name=\"frames\"><function><sum><p>frames</p><v>1</v></sum></function>"
                   "</set></event>"));
  int n = 0;
  while (!h.frame()) ++n;
  EXPECT_EQ(n, 10);
  EXPECT_NEAR(h.t, 1.1, 1e-9);
  EXPECT_EQ(h.at("frames"), 10.0);
  EXPECT_DOUBLE_EQ(script_end_threshold(h.spec, 0.1), 1.099);
}

TEST(Script, TerminateEndsInTheSameFrame) {
  Harness h(script("end=\"100\" dt=\"0.02\"",
                   "<property value=\"0\">contact/unit/WOW</property>"
                   "<event name=\"Boom!\"><condition>contact/unit/WOW == 1</condition>"
                   "<set name=\"simulation/terminate\" value=\"1\"/><notify/></event>"));
  EXPECT_FALSE(h.frame());
  h.at("contact/unit/WOW") = 1;
  EXPECT_TRUE(h.frame());
  EXPECT_EQ(h.printed.size(), 1u);
}

// c172_cruise_8K's "Reset" event: the simulation/reset write resets the script inside the set
// loop; the later delta set of the persistent run_id still applies (JSBSim then prints
// "simulation/run_id = 1"), non-persistent locals return to their declared values and the
// events fire again in the next run.
TEST(Script, ResetInsideASetRestartsEvents) {
  Harness h(script("end=\"10\" dt=\"0.25\"",
                   "<property value=\"0\" persistent=\"true\">simulation/run_id</property>"
                   "<property value=\"5\">scratch</property>"
                   "<property value=\"0\">starts</property>"
                   "<event name=\"S\"><condition>simulation/sim-time-sec ge 0.25</condition>"
                   "<set name=\"starts\" value=\"1\" type=\"FG_DELTA\"/>"
                   "<set name=\"scratch\" value=\"9\"/></event>"
                   "<event name=\"Reset\"><condition logic=\"AND\">simulation/sim-time-sec ge 1"
                   "\nsimulation/run_id lt 2</condition>"
                   "<set name=\"simulation/reset\" value=\"1\"/>"
                   "<set name=\"simulation/run_id\" type=\"FG_DELTA\" value=\"1\"/>"
                   "<notify><property>simulation/run_id</property></notify></event>"),
            {"simulation/reset"});
  PropId reset_id = *h.props.find("simulation/reset");
  double* v = h.v.data();
  h.hooks.write = [&](PropId id, double value) {
    v[id] = value;
    if (id == reset_id) h.t = reset_script(h.spec, h.st, v, {});
  };
  for (int k = 0; k < 4; ++k) h.frame();  // t = 1.0: reset fires
  EXPECT_EQ(h.t, 0.0);
  EXPECT_EQ(h.at("simulation/run_id"), 1.0);
  EXPECT_EQ(h.at("scratch"), 5.0);
  EXPECT_EQ(h.at("starts"), 0.0);
  ASSERT_EQ(h.printed.size(), 1u);
  EXPECT_EQ(h.printed[0], "\nReset (Event 1) executed at time: 1\n    simulation/run_id = 1\n\n");
  h.frame();  // t = 0.25 of the second run: "S" fires again
  EXPECT_EQ(h.at("starts"), 1.0);
  EXPECT_EQ(h.at("scratch"), 9.0);
  for (int k = 0; k < 8; ++k) h.frame();  // second reset at 1.0, then run_id = 2 stops it
  EXPECT_EQ(h.at("simulation/run_id"), 2.0);
  EXPECT_EQ(h.printed.size(), 2u);
  EXPECT_EQ(h.at("starts"), 1.0);
}

TEST(Script, LocalPropertiesDefineAndOverride) {
  PropertyRegistry props;
  FunctionCompiler fc{props, {}, {}};
  PropId existing = props.define("simulation/integrator/position/rotational", kReadWrite, 0.0);
  auto root = parse_xml_string(
      script("end=\"1\" dt=\"0.02\"",
             "<property value=\"3\">simulation/integrator/position/rotational</property>"
             "<property>my/new</property><property value=\"2\" persistent=\"true\">my/keep"
             "</property>"),
      "s.xml");
  auto spec = parse_script(root, fc);
  ASSERT_EQ(spec.locals.size(), 3u);
  EXPECT_EQ(spec.locals[0].id, existing);
  EXPECT_EQ(props.info(existing).initial, 3.0);
  EXPECT_EQ(props.info(*props.find("my/new")).initial, 0.0);
  EXPECT_TRUE(props.info(*props.find("my/keep")).persistent);
  EXPECT_TRUE(spec.locals[2].persistent);
}

int error_line(const std::string& xml) {
  PropertyRegistry props;
  props.define("simulation/sim-time-sec");
  props.define("simulation/terminate");
  FunctionCompiler fc{props, {}, {}};
  auto root = parse_xml_string(xml, "bad.xml");
  try {
    parse_script(root, fc);
    props.finalize();
  } catch (const LoadError& e) {
    EXPECT_EQ(e.where().file, "bad.xml");
    return e.where().line;
  }
  ADD_FAILURE() << "no LoadError for:\n" << xml;
  return 0;
}

TEST(Script, LoadErrorsNameTheLine) {
  const std::string head =
      "<runscript><use aircraft=\"a\" initialize=\"b\"/>\n<run end=\"1\" "
      "dt=\"0.1\">\n<property>p</property>\n<event>\n"
      "<condition>simulation/sim-time-sec ge 0</condition>\n";
  const std::string tail = "\n</event></run></runscript>";
  EXPECT_EQ(error_line(head + "<set name=\"p\" value=\"1\" action=\"FG_JUMP\"/>" + tail), 6);
  EXPECT_EQ(error_line(head + "<set name=\"p\" value=\"1\" type=\"FG_PERCENT\"/>" + tail), 6);
  EXPECT_EQ(error_line(head + "<set value=\"1\"/>" + tail), 6);
  EXPECT_EQ(error_line(head + "<set name=\"p\"/>" + tail), 6);
  EXPECT_EQ(error_line(head + "<set name=\"nobody/defines\" value=\"1\"/>" + tail), 6);
  EXPECT_EQ(error_line(head + "<set name=\"p\" value=\"1\" action=\"FG_RAMP\" tc=\"0\"/>" + tail),
            6);
  EXPECT_EQ(error_line(head + "<set name=\"p\" value=\"1\" action=\"FG_EXP\" tc=\"x\"/>" + tail),
            6);
  EXPECT_EQ(error_line(head + "<notify><property>nobody/else</property></notify>" + tail), 6);
  EXPECT_EQ(error_line("<runscript><use aircraft=\"a\"/>\n<run end=\"1\" dt=\"0.1\">\n"
                       "<event name=\"x\"><set name=\"p\" value=\"1\"/></event></run></runscript>"),
            3);
  EXPECT_EQ(error_line("<runscript><use aircraft=\"a\"/>\n<run dt=\"0.1\"/></runscript>"), 2);
}

// Templates of the script's <output file=..> directives, which JSBSim loads before the events
// (737_cruise's notify applies "convert-lbs-To-N" from unitconversions.xml).
std::vector<Element> load_output_templates(const Element& root, const std::filesystem::path& dir,
                                           FunctionCompiler& fc) {
  std::vector<Element> files;
  for (const auto* out : root.children_named("output"))
    if (const auto* file = out->attr("file")) files.push_back(parse_xml_file(dir / *file));
  for (const auto& f : files)
    for (const auto* fn : f.children_named("function"))
      if (fn->attr_or("type", "") == "template") fc.templates[fn->attr_or("name", "")] = fn;
  return files;
}

// Every script shipped in the reference tree parses (names are checked later, by finalize).
TEST(Script, ReferenceScriptsParse) {
  auto dir = test::reference_dir() / "jsbsim";
  std::vector<std::filesystem::path> files;
  for (const auto* sub :
       {"scripts", "check_cases/orbit/scripts", "check_cases/NASA_EOM_2015/scripts"})
    if (std::filesystem::exists(dir / sub))
      for (const auto& f : std::filesystem::directory_iterator(dir / sub))
        if (f.path().extension() == ".xml") files.push_back(f.path());
  ASSERT_GE(files.size(), 8u);
  int scripts = 0;
  for (const auto& f : files) {
    auto root = parse_xml_file(f);
    if (root.name != "runscript") continue;  // unitconversions.xml, ...
    PropertyRegistry props;
    FunctionCompiler fc{props, {}, {}};
    auto outputs = load_output_templates(root, f.parent_path(), fc);
    auto spec = parse_script(root, fc);
    EXPECT_FALSE(spec.aircraft.empty()) << f;
    ++scripts;
    if (f.filename() == "c172_cruise_8K.xml") {
      EXPECT_EQ(spec.events.size(), 6u);
      EXPECT_EQ(spec.events[4].set_count, 9u);
      EXPECT_TRUE(spec.locals[0].persistent);
      EXPECT_EQ(spec.sets[2].action, SetAction::kRamp);
      EXPECT_EQ(spec.sets[2].tc, 0.05);
    }
  }
  EXPECT_GE(scripts, 8);
}

std::vector<std::string> console_event_lines(const std::filesystem::path& log) {
  std::ifstream in(log);
  EXPECT_TRUE(in.good()) << log;
  std::vector<std::string> out;
  for (std::string line; std::getline(in, line);)
    if (line.find(" executed at time: ") != std::string::npos) out.push_back(line);
  return out;
}

// Runs a reference script with sim time as the only thing that moves (no aircraft: every other
// property stays where the script puts it) and collects the notify headers. A simulation/reset
// write restarts the script as JSBSim's ResetToInitialConditions does.
std::vector<std::string> time_only_event_lines(const std::filesystem::path& file) {
  PropertyRegistry props;
  PropId time = props.define("simulation/sim-time-sec");
  PropId reset = props.define("simulation/reset");
  props.define("simulation/terminate");
  FunctionCompiler fc{props, {}, {}};
  auto root = parse_xml_file(file);
  auto outputs = load_output_templates(root, file.parent_path(), fc);
  auto spec = parse_script(root, fc);
  auto v = props.initial_values();
  apply_local_properties(spec, v.data(), {});
  auto st = initial_script_state(spec);
  RngStream rng;
  double t = spec.start_time;
  std::vector<std::string> lines;
  ScriptHooks hooks;
  hooks.write = [&](PropId id, double value) {
    v[id] = value;
    if (id == reset) v[time] = t = reset_script(spec, st, v.data(), {});
  };
  hooks.print = [&](const std::string& text) {
    lines.push_back(text.substr(1, text.find('\n', 1) - 1));
  };
  for (long k = 0; k < 10'000'000; ++k) {
    t += spec.dt;
    v[time] = t;
    if (run_script(spec, st, t, spec.dt, v.data(), rng, hooks)) break;
  }
  return lines;
}

// Which events fire, in which frame, and when the script ends, against JSBSim's own console:
// 737_cruise (a delayed trim, a persistent event re-armed by a delta set, the end time) and
// c172_cruise_8K (two in-script resets with a persistent run counter).
TEST(Script, EventTimesMatchJSBSimConsole) {
  auto dir = test::reference_dir() / "jsbsim";
  for (const std::string name : {"737_cruise", "c172_cruise_8K"}) {
    auto expect = console_event_lines(dir / "outputs" / name / "console.log");
    auto got = time_only_event_lines(dir / "scripts" / (name + ".xml"));
    EXPECT_GE(expect.size(), 14u) << name;  // 23 and 14 lines
    EXPECT_EQ(got, expect) << name;
  }
}

}  // namespace
}  // namespace sortie
