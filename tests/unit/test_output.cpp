#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "libfdm/sim/output.h"
#include "tests/support/reference.h"

namespace sortie {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> read_lines(const fs::path& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in.good()) << "cannot read " << path;
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::string read_all(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> split(const std::string& line, char delim) {
  std::vector<std::string> out;
  std::stringstream s(line);
  for (std::string field; std::getline(s, field, delim);) out.push_back(field);
  if (!line.empty() && line.back() == delim) out.emplace_back();
  return out;
}

fs::path jsbsim_dir() { return test::reference_dir() / "jsbsim"; }

// The child <output> of a script, as the script loader would hand it over.
const Element& output_child(const Element& root) {
  const Element* out = root.child("output");
  EXPECT_NE(out, nullptr);
  return *out;
}

struct Fixture {
  PropertyRegistry props;
  FunctionCompiler fc{props, {}, {}};
  RngStream rng{stream_key(1, 0, "output"), 0};
  std::vector<double> v;

  OutputSpec parse(const Element& el, OutputParseOptions opt = {}) {
    OutputSpec spec = parse_output(el, fc, opt);
    v = props.initial_values();
    return spec;
  }
  void set(std::string_view name, double value) {
    v[static_cast<size_t>(*props.find(name))] = value;
  }
};

// The 28 properties of data_output/reference*.xml that the ball has (JSBSim drops the engine
// and throttle columns for it: "No property by the name ... has been defined").
std::vector<std::string> directive_properties(const Element& directive) {
  std::vector<std::string> names;
  for (const Element* p : directive.children_named("property")) names.push_back(p->trimmed_text());
  return names;
}

TEST(OutputFormat, MatchesJsbsimOstreamFormatting) {
  // Strings taken from outputs/ball/reference.csv: %.18g of the value they denote.
  EXPECT_EQ(format_output_number(-0.0, 18), "-0");
  EXPECT_EQ(format_output_number(std::strtod("4.9283928077823267e-05", nullptr), 18),
            "4.9283928077823267e-05");
  EXPECT_EQ(format_output_number(std::strtod("799999.977781422436", nullptr), 18),
            "799999.977781422436");
  EXPECT_EQ(format_output_number(20010.0, 18), "20010");
  // Time column (precision 10), from outputs/c172_cruise_8K/reference_0.csv.
  EXPECT_EQ(format_output_number(11 * 0.0083333, 10), "0.0916663");
}

class BallReference : public ::testing::Test {
 protected:
  void SetUp() override {
    directive_ = parse_xml_file(jsbsim_dir() / "data_output/reference_1hz.xml");
    for (const std::string& name : directive_properties(directive_)) {
      if (name == "forces/fbx-prop-lbs" || name == "fcs/throttle-pos-norm[0]") continue;
      ids_.push_back(f_.props.define(name));
    }
    spec_ = f_.parse(directive_, {UndefinedOutputProperty::kSkip, 0, nullptr});
    ref_ = read_lines(jsbsim_dir() / "outputs/ball/reference.csv");
    ASSERT_GT(ref_.size(), 2u);
  }
  // Load one reference row into the property array; returns its time.
  double load_row(const std::string& line) {
    const std::vector<std::string> f = split(line, ',');
    EXPECT_EQ(f.size(), ids_.size() + 1);
    for (size_t i = 0; i < ids_.size() && i + 1 < f.size(); ++i) {
      f_.v[static_cast<size_t>(ids_[i])] = std::strtod(f[i + 1].c_str(), nullptr);
    }
    return std::strtod(f[0].c_str(), nullptr);
  }
  Element directive_;
  Fixture f_;
  std::vector<PropId> ids_;
  OutputSpec spec_;
  std::vector<std::string> ref_;
};

TEST_F(BallReference, HeaderIsJsbsims) {
  OutputWriter w(spec_, test::make_temp_dir("out_hdr"), 0.01);
  EXPECT_EQ(w.header_line(), ref_[0]);
  ASSERT_EQ(spec_.warnings.size(), 2u);  // the two properties the ball lacks
  EXPECT_NE(spec_.warnings[0].find("reference_1hz.xml:"), std::string::npos);
  EXPECT_EQ(spec_.rate_hz, 1.0);
  EXPECT_EQ(spec_.delimiter, ",");
}

TEST_F(BallReference, EveryRowFormatsByteForByte) {
  OutputWriter w(spec_, test::make_temp_dir("out_rows"), 0.01);
  for (size_t i = 1; i < ref_.size(); ++i) {
    const double t = load_row(ref_[i]);
    ASSERT_EQ(w.row_line(t, f_.v.data(), f_.rng), ref_[i]) << "row " << i;
  }
}

// The whole file, driven as JSBSim's executive drives it: RunIC's pass at t = 0, then one pass
// per Run() after sim_time += dt, 1 Hz at dt = 0.01 (scripts/ball.xml).
TEST_F(BallReference, WholeFileFromFramesIsIdentical) {
  const fs::path dir = test::make_temp_dir("out_ball");
  const double dt = 0.01;
  OutputWriter w(spec_, dir, dt);
  EXPECT_EQ(w.frames_per_row(), 100u);
  ASSERT_TRUE(w.open());
  size_t next = 1;
  load_row(ref_[next]);
  if (w.frame(0.0, f_.v.data(), f_.rng) && ++next < ref_.size()) load_row(ref_[next]);
  for (double t = 0.0; t <= 10800.0;) {
    t += dt;
    if (w.frame(t, f_.v.data(), f_.rng) && ++next < ref_.size()) load_row(ref_[next]);
  }
  w.close();
  EXPECT_EQ(next, ref_.size());
  EXPECT_TRUE(read_all(dir / "reference.csv") ==
              read_all(jsbsim_dir() / "outputs/ball/reference.csv"));
}

// c172_cruise_8K: dt 0.0083333, 10 Hz, two in-script resets at t >= 25 (run_id < 2), end 40.
// File names and every Time value must be JSBSim's, including the 11-frame second row after a
// reset (the reset happens inside a Run(), whose remaining pass counts).
TEST(OutputReset, C172CruiseNamesAndTimesMatchJsbsim) {
  Fixture f;
  f.props.define("position/h-sl-ft");
  const Element el = parse_xml_string(
      "<output name=\"reference.csv\" type=\"CSV\" rate=\"10\">\n"
      "  <property>position/h-sl-ft</property>\n</output>\n",
      "c172.xml");
  const OutputSpec spec = f.parse(el);
  const fs::path dir = test::make_temp_dir("out_c172");
  const double dt = 0.0083333;
  OutputWriter w(spec, dir, dt);
  EXPECT_EQ(w.frames_per_row(), 12u);
  ASSERT_TRUE(w.open());
  w.frame(0.0, f.v.data(), f.rng);
  int run_id = 0;
  for (double t = 0.0; t <= 40.0;) {
    t += dt;
    if (t >= 25.0 && run_id < 2) {
      w.start_new_file();
      t = 0.0;
      ASSERT_TRUE(w.open());
      w.frame(0.0, f.v.data(), f.rng);  // RunIC's pass
      ++run_id;
    }
    w.frame(t, f.v.data(), f.rng);
  }
  w.close();
  for (const char* name : {"reference.csv", "reference_0.csv", "reference_1.csv"}) {
    const std::vector<std::string> ours = read_lines(dir / name);
    const std::vector<std::string> ref = read_lines(jsbsim_dir() / "outputs/c172_cruise_8K" / name);
    ASSERT_EQ(ours.size(), ref.size()) << name;
    for (size_t i = 1; i < ref.size(); ++i) {
      ASSERT_EQ(split(ours[i], ',')[0], split(ref[i], ',')[0]) << name << " row " << i;
    }
  }
}

TEST(OutputReset, SuffixGoesBeforeTheExtensionOfTheFileName) {
  Fixture f;
  const Element el = parse_xml_string("<output name=\"sub.dir/log\" type=\"CSV\"/>", "n.xml");
  const OutputSpec spec = f.parse(el);
  OutputWriter w(spec, "/tmp/x", 0.01);
  EXPECT_EQ(w.current_path(), fs::path("/tmp/x/sub.dir/log"));
  w.start_new_file();
  EXPECT_EQ(w.current_path(), fs::path("/tmp/x/sub.dir/log_0"));
  w.start_new_file();
  EXPECT_EQ(w.current_path(), fs::path("/tmp/x/sub.dir/log_1"));
}

TEST(OutputRate, FrameCountingAsJsbsim) {
  Fixture f;
  const Element el = parse_xml_string("<output name=\"r.csv\" type=\"CSV\" rate=\"10\"/>", "r.xml");
  const OutputSpec spec = f.parse(el);
  EXPECT_EQ(OutputWriter(spec, "/tmp", 1.0 / 120).frames_per_row(), 12u);
  EXPECT_EQ(OutputWriter(spec, "/tmp", 0.01).frames_per_row(), 10u);
  OutputWriter w(spec, "/tmp", 1.0 / 30);  // int(0.5 + 3) = 3 frames per row
  std::string pattern;
  for (int i = 0; i < 7; ++i) pattern += w.tick() ? 'T' : '.';
  EXPECT_EQ(pattern, "T..T..T");
  w.set_rate_hz(1000.0);  // 0.5 + 1/(1000/30) rounds to 0 frames: JSBSim never writes then
  EXPECT_EQ(w.frames_per_row(), 0u);
  pattern.clear();
  for (int i = 0; i < 5; ++i) pattern += w.tick() ? 'T' : '.';
  EXPECT_EQ(pattern, ".....");
  w.set_rate_hz(0.0);
  EXPECT_EQ(w.rate_hz(), 0.0);
  w.set_rate_hz(20.0);
  EXPECT_EQ(w.frames_per_row(), 2u);    // int(0.5 + 1.5)
  EXPECT_DOUBLE_EQ(w.rate_hz(), 15.0);  // the effective rate JSBSim reports: 1 / (2 * dt)
}

TEST(OutputRate, EnabledPropertyForceOutputAndRateProperty) {
  Fixture f;
  f.props.define("a");
  const Element el = parse_xml_string(
      "<output name=\"e.csv\" type=\"CSV\" rate=\"50\"><property>a</property></output>", "e.xml");
  const OutputSpec spec = f.parse(el);
  EXPECT_EQ(f.props.info(spec.enabled_prop).name, "simulation/output/enabled");
  EXPECT_EQ(f.v[static_cast<size_t>(spec.enabled_prop)], 1.0);
  EXPECT_EQ(f.v[static_cast<size_t>(spec.rate_prop)], 50.0);
  const fs::path dir = test::make_temp_dir("out_en");
  OutputWriter w(spec, dir, 0.01);  // 2 frames per row
  ASSERT_TRUE(w.open());
  EXPECT_TRUE(w.frame(0.0, f.v.data(), f.rng));
  f.set("simulation/output/enabled", 0.0);
  EXPECT_FALSE(w.frame(0.01, f.v.data(), f.rng));
  EXPECT_FALSE(w.frame(0.02, f.v.data(), f.rng));  // due, but disabled
  w.write_row(0.025, f.v.data(), f.rng);           // simulation/force-output
  f.set("simulation/output/enabled", 1.0);
  f.set("simulation/output/log_rate_hz", 100.0);  // every frame from now on
  EXPECT_TRUE(w.frame(0.03, f.v.data(), f.rng));
  EXPECT_TRUE(w.frame(0.04, f.v.data(), f.rng));
  w.close();
  const std::vector<std::string> lines = read_lines(dir / "e.csv");
  ASSERT_EQ(lines.size(), 5u);
  EXPECT_EQ(lines[0], "Time,/fdm/jsbsim/a");
  EXPECT_EQ(lines[2], "0.025,0");
  EXPECT_EQ(lines[4], "0.04,0");
}

TEST(OutputParse, Atmos02ScriptHeaderAndTemplates) {
  Fixture f;
  for (const char* name :
       {"position/ecef-x-ft", "position/ecef-y-ft", "position/ecef-z-ft", "position/h-sl-ft",
        "position/long-gc-deg", "position/lat-geod-deg", "attitude/psi-deg", "attitude/theta-deg",
        "attitude/phi-deg", "velocities/pi-rad_sec", "velocities/qi-rad_sec",
        "velocities/ri-rad_sec"}) {
    f.props.define(name);
  }
  const Element script =
      parse_xml_file(jsbsim_dir() / "check_cases/NASA_EOM_2015/scripts/Atmos_02.xml");
  const OutputSpec spec = f.parse(output_child(script));
  OutputWriter w(spec, "/tmp", 0.01);
  EXPECT_EQ(w.header_line(),
            read_lines(jsbsim_dir() / "outputs/Atmos_02/Atmos_02_JSBSim_default_dt0.01.csv")[0]);
  EXPECT_EQ(w.frames_per_row(), 10u);
  // convert-heading-deg-To-Yaw: fmod(psi + 180, 360) - 180, exact for these values.
  f.set("attitude/psi-deg", 190.0);
  const std::vector<std::string> row = split(w.row_line(0.1, f.v.data(), f.rng), ',');
  ASSERT_EQ(row.size(), 13u);
  EXPECT_EQ(row[0], "0.1");
  EXPECT_EQ(row[7], "-170");
}

// scripts/737_cruise.xml: <output ... file="unitconversions.xml"> takes its templates from that
// file; the theta-deg column is theta-rad * 57.29577951 (one product, so byte-exact).
TEST(OutputParse, FileAttributeMergesTemplatesAs737Cruise) {
  Fixture f;
  for (const char* name : {"propulsion/engine[0]/thrust-lbs", "propulsion/engine[1]/thrust-lbs",
                           "attitude/theta-rad"}) {
    f.props.define(name);
  }
  const Element script = parse_xml_file(jsbsim_dir() / "scripts/737_cruise.xml");
  const Element merged = merge_output_file(output_child(script), {jsbsim_dir() / "scripts"});
  const OutputSpec spec = f.parse(merged);
  OutputWriter w(spec, "/tmp", 0.008333);
  const std::vector<std::string> ref =
      read_lines(jsbsim_dir() / "outputs/737_cruise/737_cruise_output.csv");
  ASSERT_GT(ref.size(), 3u);
  EXPECT_EQ(w.header_line(), ref[0]);
  for (size_t i = 1; i < 4; ++i) {
    const std::vector<std::string> r = split(ref[i], ',');
    f.set("attitude/theta-rad", std::strtod(r[3].c_str(), nullptr));
    const std::vector<std::string> ours = split(w.row_line(0, f.v.data(), f.rng), ',');
    EXPECT_EQ(ours[3], r[3]);
    EXPECT_EQ(ours[4], r[4]) << "row " << i;
  }
}

TEST(OutputParse, GroupsTabularCaptionsAndFunctions) {
  Fixture f;
  for (const GroupColumn& c : group_columns(OutputGroup::kRates)) f.props.define(c.property);
  f.props.define("a");
  const Element el = parse_xml_string(
      "<output name=\"g.txt\" type=\"tabular\" rate=\"5\">\n"
      "  <simulation>ON</simulation> <rates> ON </rates> <position>OFF</position>\n"
      "  <property caption=\"my a\">a</property>\n"
      "  <function name=\"out/a-plus-1\"><sum><property>a</property><value>1</value></sum>"
      "</function>\n</output>",
      "g.xml");
  const OutputSpec spec = f.parse(el);
  EXPECT_EQ(spec.type, OutputType::kTabular);
  EXPECT_TRUE(spec.has(OutputGroup::kRates));
  EXPECT_FALSE(spec.has(OutputGroup::kPosition));
  OutputWriter w(spec, "/tmp", 0.01);
  EXPECT_EQ(w.header_line(),
            "Time\tP (deg/s)\tQ (deg/s)\tR (deg/s)\tP dot (deg/s^2)\tQ dot (deg/s^2)\t"
            "R dot (deg/s^2)\tP_{inertial} (deg/s)\tQ_{inertial} (deg/s)\tR_{inertial} (deg/s)\t"
            "my a\tout/a-plus-1");
  f.set("velocities/p-rad_sec", 1.0);
  f.set("a", 0.1);
  // 1 rad/s in degrees at JSBSim's precision 10; 0.1 + 1 at precision 18.
  EXPECT_EQ(w.row_line(2.5, f.v.data(), f.rng),
            "2.5\t57.29577951\t0\t0\t0\t0\t0\t0\t0\t0\t0.100000000000000006\t1.10000000000000009");
}

TEST(OutputParse, GroundReactionsEndWithTheGearTotals) {
  Fixture f;
  for (const char* name :
       {"forces/fbx-gear-lbs", "forces/fby-gear-lbs", "forces/fbz-gear-lbs", "moments/l-gear-lbsft",
        "moments/m-gear-lbsft", "moments/n-gear-lbsft"}) {
    f.props.define(name);
  }
  const Element el = parse_xml_string(
      "<output name=\"g.csv\" type=\"CSV\"><ground_reactions>ON</ground_reactions>"
      "<propulsion>ON</propulsion></output>",
      "gr.xml");
  VehicleOutputColumns none;  // no gear, no engine
  none.provided = true;
  const OutputSpec spec = f.parse(el, {UndefinedOutputProperty::kSkip, 0, &none});
  OutputWriter w(spec, "/tmp", 0.01);
  EXPECT_EQ(w.header_line(),
            "Time, Total Gear Force_X (lbs), Total Gear Force_Y (lbs), Total Gear Force_Z (lbs),"
            " Total Gear Moment_L (ft-lbs), Total Gear Moment_M (ft-lbs),"
            " Total Gear Moment_N (ft-lbs)");
  f.set("forces/fbz-gear-lbs", -1234.56789);  // precision 6 after no (or a BOGEY) gear
  EXPECT_EQ(w.row_line(0, f.v.data(), f.rng), "0,0,0,-1234.57,0,0,0");
  EXPECT_TRUE(spec.warnings.empty());
}

TEST(OutputParse, GroupPropertiesAreReferencedForTheModelToDefine) {
  Fixture f;
  const Element el = parse_xml_string(
      "<output name=\"m.csv\" type=\"CSV\">\n  <massprops>ON</massprops>\n</output>", "m.xml");
  f.parse(el);
  try {
    f.props.finalize();
    FAIL() << "finalize() accepted undefined massprops properties";
  } catch (const LoadError& e) {
    EXPECT_EQ(e.where().file, "m.xml");
    EXPECT_EQ(e.where().line, 2);
  }
}

TEST(OutputParse, SocketIsAcceptedAndIgnored) {
  Fixture f;
  const Element el = parse_xml_string(
      "<output name=\"localhost\" type=\"FLIGHTGEAR\" port=\"5500\" rate=\"60\"/>", "s.xml");
  const OutputSpec spec = f.parse(el);
  EXPECT_EQ(spec.type, OutputType::kIgnored);
  EXPECT_FALSE(spec.writes_file());
  ASSERT_EQ(spec.warnings.size(), 1u);
  EXPECT_EQ(spec.warnings[0].rfind("s.xml:1: ", 0), 0u);
}

void expect_load_error(const std::string& xml, int line, const std::string& fragment) {
  Fixture f;
  f.props.define("a");
  const Element el = parse_xml_string(xml, "bad.xml");
  try {
    f.parse(el);
    FAIL() << "no LoadError for " << xml;
  } catch (const LoadError& e) {
    EXPECT_EQ(e.where().file, "bad.xml");
    EXPECT_EQ(e.where().line, line) << e.what();
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(OutputParse, BadInputFailsWithFileAndLine) {
  expect_load_error("<output name=\"x.csv\" type=\"CSV\">\n\n  <rates>yes</rates>\n</output>", 3,
                    "ON or OFF");
  expect_load_error("<output type=\"CSV\">\n  <property>a</property>\n</output>", 1, "name=");
  expect_load_error("<output name=\"x\" type=\"XML\"/>", 1, "unknown output type");
  expect_load_error("<output name=\"x\"/>", 1, "type=");
  expect_load_error("<output name=\"x\" type=\"CSV\" rate=\"fast\"/>", 1, "rate");
  expect_load_error(
      "<output name=\"x\" type=\"CSV\">\n  <property apply=\"nope\">a</property>\n</output>", 2,
      "nope");
  expect_load_error("<output name=\"x\" type=\"CSV\">\n  <property> </property>\n</output>", 2,
                    "empty");
}

}  // namespace
}  // namespace sortie
