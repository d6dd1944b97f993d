#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <sstream>

#include "libfdm/model/function.h"
#include "tests/support/reference.h"

namespace sortie {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kInf = std::numeric_limits<double>::infinity();
// Results below are one or two libm calls on exact inputs: a few ulp.
constexpr double kTol = 1e-12;

struct Fixture {
  PropertyRegistry props;
  FunctionCompiler fc{props, {}, {}};
  PropId a = props.define("a", kReadWrite, 2.0);
  PropId b = props.define("b", kReadWrite, -3.0);
  std::vector<double> v;
  RngStream rng{stream_key(1, 0, "test"), 0};
  Expr compile(const std::string& xml) {
    Element el = parse_xml_string(xml, "f.xml");
    return fc.compile(el);
  }
  double ev(const std::string& xml) {
    Expr e = compile("<function>" + xml + "</function>");
    v = props.initial_values();
    return e.eval(v.data(), rng);
  }
};

std::string args(std::initializer_list<double> xs) {
  std::string s;
  for (double x : xs) {
    std::ostringstream o;
    o.precision(17);
    o << x;
    s += "<v>" + o.str() + "</v>";
  }
  return s;
}
std::string op(const std::string& name, std::initializer_list<double> xs) {
  return "<" + name + ">" + args(xs) + "</" + name + ">";
}

TEST(Function, Arithmetic) {
  Fixture f;
  EXPECT_EQ(f.ev(op("product", {2, 3, 4})), 24);
  EXPECT_EQ(f.ev(op("sum", {2, 3, 4})), 9);
  EXPECT_EQ(f.ev(op("avg", {1, 2, 6})), 3);
  EXPECT_EQ(f.ev(op("difference", {10, 1, 2})), 7);
  EXPECT_EQ(f.ev(op("min", {3, -1, 2})), -1);
  EXPECT_EQ(f.ev(op("max", {3, -1, 2})), 3);
  EXPECT_EQ(f.ev(op("sum", {5})), 5);  // one argument passes through, as in JSBSim
  EXPECT_EQ(f.ev(op("quotient", {1, 4})), 0.25);
  EXPECT_EQ(f.ev(op("quotient", {-1, 0})), kInf);  // JSBSim: HUGE_VAL whatever the sign
  EXPECT_EQ(f.ev(op("pow", {2, 10})), 1024);
  EXPECT_EQ(f.ev(op("sqrt", {16})), 4);
  EXPECT_EQ(f.ev(op("sqrt", {-1})), -kInf);
  EXPECT_EQ(f.ev(op("abs", {-2.5})), 2.5);
  EXPECT_EQ(f.ev(op("sign", {0})), 1);
  EXPECT_EQ(f.ev(op("sign", {-0.1})), -1);
  EXPECT_EQ(f.ev(op("floor", {-2.5})), -3);
  EXPECT_EQ(f.ev(op("ceil", {-2.5})), -2);
  EXPECT_EQ(f.ev("<pi/>"), kPi);
}

TEST(Function, RemaindersAndRounding) {
  Fixture f;
  EXPECT_EQ(f.ev(op("fmod", {-7, 3})), -1);  // C fmod: sign of the dividend
  EXPECT_EQ(f.ev(op("fmod", {7, -3})), 1);
  EXPECT_EQ(f.ev(op("fmod", {5.5, 2})), 1.5);
  EXPECT_EQ(f.ev(op("fmod", {1, 0})), kInf);
  EXPECT_EQ(f.ev(op("mod", {7.9, 3})), 1);  // both truncated to int first
  EXPECT_EQ(f.ev(op("mod", {-7, 3})), -1);
  EXPECT_TRUE(std::isnan(f.ev(op("mod", {7, 0.5}))));  // int % 0 kills JSBSim
  EXPECT_EQ(f.ev(op("integer", {-2.7})), -2);
  EXPECT_NEAR(f.ev(op("fraction", {-2.75})), -0.75, kTol);
  EXPECT_EQ(f.ev(op("roundmultiple", {7.3, 0.5})), 7.5);
  EXPECT_EQ(f.ev(op("roundmultiple", {17, 5})), 15);
  EXPECT_EQ(f.ev(op("roundmultiple", {-2.5})), -3);  // round half away from zero
}

TEST(Function, TranscendentalAndAngles) {
  Fixture f;
  EXPECT_NEAR(f.ev(op("exp", {1})), std::exp(1.0), kTol);
  EXPECT_NEAR(f.ev(op("ln", {std::exp(2.0)})), 2, kTol);
  EXPECT_EQ(f.ev(op("ln", {0})), -kInf);
  EXPECT_NEAR(f.ev(op("log2", {8})), 3, kTol);
  EXPECT_EQ(f.ev(op("log2", {-1})), -kInf);
  EXPECT_NEAR(f.ev(op("log10", {1000})), 3, kTol);
  EXPECT_NEAR(f.ev(op("sin", {kPi / 6})), 0.5, kTol);
  EXPECT_NEAR(f.ev(op("cos", {kPi / 3})), 0.5, kTol);
  EXPECT_NEAR(f.ev(op("tan", {kPi / 4})), 1, kTol);
  EXPECT_NEAR(f.ev(op("asin", {0.5})), kPi / 6, kTol);
  EXPECT_NEAR(f.ev(op("acos", {0.5})), kPi / 3, kTol);
  EXPECT_NEAR(f.ev(op("atan", {1})), kPi / 4, kTol);
  EXPECT_NEAR(f.ev(op("atan2", {1, -1})), 3 * kPi / 4, kTol);
  EXPECT_NEAR(f.ev(op("toradians", {180})), kPi, kTol);
  EXPECT_NEAR(f.ev("<todegrees><pi/></todegrees>"), 180, kTol);
}

TEST(Function, LogicAndComparisons) {
  Fixture f;
  EXPECT_EQ(f.ev(op("and", {1, 1, 1})), 1);
  EXPECT_EQ(f.ev(op("and", {1, 0})), 0);
  EXPECT_EQ(f.ev(op("or", {0, 0})), 0);
  EXPECT_EQ(f.ev(op("or", {0, 1})), 1);
  EXPECT_EQ(f.ev(op("not", {0})), 1);
  EXPECT_EQ(f.ev(op("not", {1})), 0);
  EXPECT_TRUE(std::isnan(f.ev(op("and", {1, 2}))));  // not a logical value: JSBSim aborts
  EXPECT_EQ(f.ev(op("lt", {1, 2})), 1);
  EXPECT_EQ(f.ev(op("le", {2, 2})), 1);
  EXPECT_EQ(f.ev(op("gt", {1, 2})), 0);
  EXPECT_EQ(f.ev(op("ge", {2, 2})), 1);
  EXPECT_EQ(f.ev(op("eq", {2, 2})), 1);
  EXPECT_EQ(f.ev(op("nq", {2, 2})), 0);
  EXPECT_EQ(f.ev(op("ifthen", {1, 10, 20})), 10);
  EXPECT_EQ(f.ev(op("ifthen", {0, 10, 20})), 20);
  EXPECT_EQ(f.ev(op("switch", {1.4, 10, 20, 30})), 20);  // index rounded: (size_t)(x + 0.5)
  EXPECT_EQ(f.ev(op("switch", {1.5, 10, 20, 30})), 30);
  EXPECT_TRUE(std::isnan(f.ev(op("switch", {3, 10, 20, 30}))));
  EXPECT_TRUE(std::isnan(f.ev(op("switch", {-1, 10, 20}))));
}

TEST(Function, Interpolate1d) {
  Fixture f;
  auto i1 = [&](double x) { return f.ev(op("interpolate1d", {x, 0, 0, 1, 10, 2, 30})); };
  EXPECT_EQ(i1(1.5), 20);
  EXPECT_EQ(i1(0.25), 2.5);
  EXPECT_EQ(i1(1), 10);
  EXPECT_EQ(i1(-5), 0);
  EXPECT_EQ(i1(5), 30);
}

TEST(Function, Rotations) {
  Fixture f;
  // Zero Euler angles: the local frame is the intermediate frame, so each angle comes back.
  EXPECT_NEAR(f.ev(op("rotation_alpha_local", {10, 20, 30, 0, 0, 0})), 10, 1e-9);
  EXPECT_NEAR(f.ev(op("rotation_beta_local", {10, 20, 30, 0, 0, 0})), 20, 1e-9);
  EXPECT_NEAR(f.ev(op("rotation_gamma_local", {10, 20, 30, 0, 0, 0})), 30, 1e-9);
  // A component pitched nose-up by theta relative to the body sees alpha + theta.
  EXPECT_NEAR(f.ev(op("rotation_alpha_local", {10, 0, 0, 0, 4, 0})), 14, 1e-9);
  // Body to wind with alpha only: x_w = cos(a) x + sin(a) z, z_w = -sin(a) x + cos(a) z.
  double c = std::cos(30 * kPi / 180), s = std::sin(30 * kPi / 180);
  EXPECT_NEAR(f.ev(op("rotation_bf_to_wf", {1, 0, 0, 30, 0, 0, 1})), c, kTol);
  EXPECT_NEAR(f.ev(op("rotation_bf_to_wf", {1, 0, 0, 30, 0, 0, 3})), -s, kTol);
  EXPECT_NEAR(f.ev(op("rotation_wf_to_bf", {1, 0, 0, 30, 0, 0, 3})), s, kTol);
  EXPECT_TRUE(std::isnan(f.ev(op("rotation_wf_to_bf", {1, 0, 0, 30, 0, 0, 4}))));
}

TEST(Function, RandomDrawsFromTheGivenStream) {
  Fixture f;
  Expr g = f.compile("<random mean=\"5\" stddev=\"2\"/>");
  Expr u = f.compile("<urandom lower=\"2\" upper=\"4\"/>");
  Expr u0 = f.compile("<urandom/>");
  EXPECT_FALSE(g.is_constant());
  EXPECT_TRUE(g.uses_random());
  RngStream copy = f.rng;
  EXPECT_EQ(g.eval(nullptr, f.rng), copy.normal() * 2 + 5);
  EXPECT_EQ(u.eval(nullptr, f.rng), (2 * copy.uniform() - 1) * 1 + 3);
  for (int i = 0; i < 1000; ++i) {
    double x = u0.eval(nullptr, f.rng);
    ASSERT_GE(x, -1.0);
    ASSERT_LT(x, 1.0);
  }
  // A random subtree is never folded even when its parent has constant siblings.
  EXPECT_FALSE(f.compile("<sum><v>1</v><random/></sum>").is_constant());
}

TEST(Function, PropertiesSignAndLateBinding) {
  Fixture f;
  EXPECT_EQ(f.ev("<sum><p>a</p><property>-b</property></sum>"), 5);
  Expr late = f.compile("<function><p>fcs/later</p></function>");
  EXPECT_THROW(f.props.finalize(), LoadError);
  PropId later = f.props.define("fcs/later", kReadWrite, 7.0);
  f.props.finalize();
  auto v = f.props.initial_values();
  EXPECT_EQ(late.eval(v.data(), f.rng), 7.0);
  EXPECT_EQ(v[static_cast<size_t>(later)], 7.0);
}

TEST(Function, UndefinedPropertyReportsWhereItWasUsed) {
  Fixture f;
  f.compile("<function>\n<product>\n<p>nowhere/x</p><v>1</v></product></function>");
  try {
    f.props.finalize();
    FAIL();
  } catch (const LoadError& e) {
    EXPECT_EQ(e.where().file, "f.xml");
    EXPECT_EQ(e.where().line, 3);
    EXPECT_NE(std::string(e.what()).find("nowhere/x"), std::string::npos);
  }
}

TEST(Function, HashSubstitution) {
  Fixture f;
  f.fc.index_substitution = "1";
  PropId t1 = f.props.define("propulsion/engine[1]/thrust-lbs", kReadWrite, 900.0);
  Expr e = f.compile("<p>propulsion/engine[#]/thrust-lbs</p>");
  auto v = f.props.initial_values();
  EXPECT_EQ(e.eval(v.data(), f.rng), v[static_cast<size_t>(t1)]);
  Element el =
      parse_xml_string("<function name=\"propulsion/engine[#]/x\"><v>1</v></function>", "f.xml");
  Function fn = f.fc.compile_named(el);
  EXPECT_EQ(fn.name, "propulsion/engine[1]/x");
  Fixture g;
  EXPECT_THROW(g.compile("<p>propulsion/engine[#]/thrust-lbs</p>"), LoadError);
}

TEST(Function, TemplatesAndApply) {
  Fixture f;
  Element tmpl = parse_xml_string(
      "<function name=\"double-it\" type=\"template\"><product><property>#</property>"
      "<v>2</v></product></function>",
      "t.xml");
  f.fc.add_template(tmpl);
  Expr e = f.fc.apply_template("double-it", f.b, {"out.xml", 4});
  auto v = f.props.initial_values();
  EXPECT_EQ(e.eval(v.data(), f.rng), -6);
  EXPECT_EQ(f.ev("<sum><property apply=\"double-it\">a</property><v>1</v></sum>"), 5);
  try {
    f.fc.apply_template("nope", f.a, {"out.xml", 4});
    FAIL();
  } catch (const LoadError& e2) {
    EXPECT_EQ(e2.where().line, 4);
  }
}

TEST(Function, NamedFunctionsDefineTheirOutput) {
  Fixture f;
  f.props.define("aero/copy");
  Element el = parse_xml_string(
      "<function name=\"coefficient/CLa\" copyto=\"aero/copy\"><description>x</description>"
      "<product><p>a</p><v>3</v></product></function>",
      "f.xml");
  Function fn = f.fc.compile_named(el, "aero");
  EXPECT_EQ(fn.name, "aero/coefficient/CLa");
  ASSERT_EQ(f.props.find("aero/coefficient/CLa"), fn.output);
  EXPECT_EQ(f.props.info(fn.output).flags & kWrite, 0);
  EXPECT_EQ(f.props.find("aero/copy"), fn.copy_to);
  auto v = f.props.initial_values();
  EXPECT_EQ(fn.expr.eval(v.data(), f.rng), 6);
}

TEST(Function, ConstantFolding) {
  Fixture f;
  Expr c = f.compile("<function><product><v>2</v><sum><v>1</v><pi/></sum></product></function>");
  ASSERT_TRUE(c.is_constant());
  EXPECT_EQ(c.constant_value(), 2 * (1 + kPi));
  EXPECT_EQ(c.node_count(), 1u);
  Expr t = f.compile(
      "<table><independentVar>a</independentVar><tableData>0 0\n1 1</tableData>"
      "</table>");
  EXPECT_FALSE(t.is_constant());
  // The constant branch of a mixed expression folds to one node: product(a, 5) = 3 nodes.
  Expr m = f.compile("<product><p>a</p><sum><v>2</v><v>3</v></sum></product>");
  EXPECT_FALSE(m.is_constant());
  EXPECT_EQ(m.node_count(), 3u);
  EXPECT_TRUE(Expr().is_constant());
  EXPECT_EQ(Expr().constant_value(), 0.0);
}

void expect_error(const std::string& xml, int line, const std::string& reason) {
  Fixture f;
  try {
    f.compile(xml);
    FAIL() << "no error for " << xml;
  } catch (const LoadError& e) {
    std::string what = e.what();
    EXPECT_NE(what.find("f.xml"), std::string::npos) << what;
    EXPECT_EQ(e.where().line, line) << what;
    EXPECT_NE(what.find(reason), std::string::npos) << what;
  }
}

TEST(Function, Errors) {
  expect_error("<function>\n<sum><v>1</v>\n<cosh><v>1</v></cosh></sum></function>", 3,
               "unknown function operation <cosh>");
  expect_error("<function>\n<quotient><v>1</v><v>2</v><v>3</v></quotient></function>", 2,
               "<quotient> needs exactly 2 arguments, found 3");
  expect_error("<function>\n\n<sin><v>1</v><v>2</v></sin></function>", 3,
               "<sin> needs exactly 1 argument, found 2");
  expect_error("<function><and><v>1</v></and></function>", 1, "<and> needs at least 2");
  expect_error("<function><sum/></function>", 1, "<sum> needs at least 1 argument, found 0");
  expect_error("<function><ifthen><v>1</v><v>2</v></ifthen></function>", 1, "exactly 3");
  expect_error("<function><random><v>1</v></random></function>", 1, "exactly 0 arguments");
  expect_error("<function>" + op("interpolate1d", {1, 0, 0, 1, 1, 2}) + "</function>", 1,
               "odd number of arguments");
  expect_error("<function>" + op("rotation_bf_to_wf", {1, 0, 0, 30, 0, 0}) + "</function>", 1,
               "exactly 7 arguments");
  expect_error("<function><v>1</v><v>2</v></function>", 1, "<function> needs exactly 1");
  expect_error("<function>\n<v>one</v></function>", 2, "should hold a number");
  expect_error("<function><p>a/#/b</p></function>", 1, "illegal use of '#'");
}

// A typical aero coefficient: qbar * S * CL(alpha, mach). Hand value from the table corners.
TEST(Function, AeroCoefficientMicroCheck) {
  PropertyRegistry props;
  FunctionCompiler fc{props, {}, {}};
  PropId qbar = props.define("aero/qbar-psf", kReadWrite, 100.0);
  PropId alpha = props.define("aero/alpha-rad", kReadWrite, 0.05);
  PropId mach = props.define("velocities/mach", kReadWrite, 0.4);
  props.define("metrics/Sw-sqft", kReadWrite, 174.0);
  Element el = parse_xml_string(R"(<function name="aero/coefficient/CLalpha">
      <product>
        <property>aero/qbar-psf</property>
        <property>metrics/Sw-sqft</property>
        <table>
          <independentVar lookup="row">aero/alpha-rad</independentVar>
          <independentVar lookup="column">velocities/mach</independentVar>
          <tableData>
                   0.0   0.8
            -0.1  -0.4  -0.5
             0.1   0.4   0.5
          </tableData>
        </table>
      </product></function>)",
                                "aero.xml");
  Function fn = fc.compile_named(el);
  props.finalize();
  auto v = props.initial_values();
  RngStream rng;
  // CL(0.05, 0.4): rows give 0.2 (mach 0) and 0.25 (mach 0.8); halfway: 0.225.
  EXPECT_NEAR(fn.expr.eval(v.data(), rng), 100.0 * 174.0 * 0.225, 1e-9);
  double acc = 0;
  for (int i = 0; i < 100000; ++i) {
    v[static_cast<size_t>(alpha)] = -0.2 + 4e-6 * i;
    acc += fn.expr.eval(v.data(), rng);
  }
  EXPECT_TRUE(std::isfinite(acc));
  (void)qbar;
  (void)mach;
}

}  // namespace
}  // namespace sortie

namespace sortie {
namespace {

void collect(const Element& el, std::vector<const Element*>& fns, FunctionCompiler& fc) {
  if (el.name == "function") {
    if (el.attr_or("type", "") == "template")
      fc.add_template(el);
    else
      fns.push_back(&el);
    return;
  }
  for (const auto& c : el.children) collect(c, fns, fc);
}

// Every <function> in JSBSim's shipped aircraft, engines and systems compiles: no operation or
// argument count there that we reject.
TEST(Function, AllReferenceFunctionsCompile) {
  namespace fs = std::filesystem;
  fs::path root = sortie::test::reference_dir() / "jsbsim";
  ASSERT_TRUE(fs::exists(root)) << root;
  int count = 0;
  for (const auto& entry : fs::recursive_directory_iterator(root)) {
    if (entry.path().extension() != ".xml") continue;
    if (entry.path().string().find("/outputs/") != std::string::npos) continue;
    PropertyRegistry props;
    FunctionCompiler fc{props, "0", {}};
    Element doc = parse_xml_file(entry.path());
    std::vector<const Element*> fns;
    collect(doc, fns, fc);
    for (const Element* f : fns) {
      try {
        fc.compile(*f);
        ++count;
      } catch (const LoadError& e) {
        ADD_FAILURE() << e.what();
      }
    }
  }
  EXPECT_GT(count, 100);
}

// JSBSim's FGTable::bind: <table name="CDdHT"> inside a function is the read-only property
// CDdHT; the compiler hands back a function writing it (the model runs these after each
// evaluation). Linear in a between breakpoints 0 -> 1, 4 -> 9: a = 2 gives 5.
TEST(Function, NamedTableIsAReadOnlyProperty) {
  Fixture f;
  const Expr e = f.compile(
      "<function><product><v>2</v><table name=\"CDdHT\"><independentVar>a</independentVar>"
      "<tableData> 0 1 \n 4 9 </tableData></table></product></function>");
  const auto id = f.props.find("CDdHT");
  ASSERT_TRUE(id);
  EXPECT_EQ(f.props.info(*id).flags, kRead);
  ASSERT_EQ(f.fc.named_tables.size(), 1u);
  EXPECT_EQ(f.fc.named_tables[0].output, *id);
  f.v = f.props.initial_values();
  EXPECT_NEAR(e.eval(f.v.data(), f.rng), 10.0, kTol);
  EXPECT_NEAR(f.fc.named_tables[0].expr.eval(f.v.data(), f.rng), 5.0, kTol);
}

}  // namespace
}  // namespace sortie
