// DAVE-ML reader: MathML operators, tables, ordering and checkData against closed forms, and the
// three load errors of issue 7 (unknown MathML element, table size, undefined variable) with
// file and line.
#include <gtest/gtest.h>

#include <cmath>

#include "libfdm/model/daveml.h"

namespace sortie {
namespace {

std::string doc(const std::string& body) {
  return "<?xml version=\"1.0\"?>\n<DAVEfunc xmlns=\"http://daveml.org/2010/DAVEML\">\n"
         "<fileHeader name=\"t\"/>\n" +
         body + "</DAVEfunc>\n";
}

std::string var(const std::string& id, const std::string& extra = "", double init = 0.0) {
  return "<variableDef name=\"" + id + "\" varID=\"" + id + "\" units=\"nd\" initialValue=\"" +
         std::to_string(init) + "\">" + extra + "</variableDef>\n";
}

std::string calc(const std::string& id, const std::string& math) {
  return var(id, "<calculation><math xmlns=\"http://www.w3.org/1998/Math/MathML\">" + math +
                     "</math></calculation>");
}

struct Compiled {
  PropertyRegistry props;
  DmlModel m;
  double eval(const std::string& id, std::vector<std::pair<std::string, double>> in = {}) const {
    std::vector<double> v = props.initial_values();
    for (auto& [k, x] : in) v[m.find(k)->slot] = x;
    RngStream rng;
    for (const auto& f : m.program) v[f.output] = f.expr.eval(v.data(), rng);
    return v[m.find(id)->slot];
  }
};

std::unique_ptr<Compiled> compile(const std::string& body) {
  auto c = std::make_unique<Compiled>();
  const Element root = parse_xml_string(doc(body), "t.dml");
  c->m = compile_daveml(root, c->props, "d");
  c->props.finalize();
  return c;
}

TEST(Daveml, MathOperatorsMatchClosedForm) {
  const std::string x = var("x", "<isInput/>", 0.3), y = var("y", "<isInput/>", 2.0);
  auto ap = [](const std::string& op, const std::string& args) {
    return "<apply><" + op + "/>" + args + "</apply>";
  };
  const std::string X = "<ci>x</ci>", Y = "<ci>y</ci>";
  auto c = compile(
      x + y + calc("a", ap("plus", X + Y + "<cn>1</cn>")) + calc("b", ap("minus", X + Y)) +
      calc("n", ap("minus", X)) + calc("t", ap("times", X + Y)) + calc("q", ap("divide", X + Y)) +
      calc("p", ap("power", Y + X)) + calc("s", ap("sin", X)) + calc("ac", ap("arccos", X)) +
      calc("at", ap("arctan", X)) + calc("e", ap("exp", X)) + calc("l", ap("ln", Y)) +
      calc("lg", ap("log", Y)) + calc("mx", ap("max", X + Y)) + calc("mn", ap("min", X + Y)) +
      calc("ab", ap("abs", ap("minus", X))) +
      calc("a2",
           "<apply><csymbol "
           "definitionURL=\"http://daveml.org/function_spaces.html#atan2\">atan2</csymbol>" +
               X + Y + "</apply>") +
      calc("en", "<cn type=\"e-notation\">1.5 <sep/> 3</cn>") +
      calc("ra", "<cn type=\"rational\"> 1 <sep/> 4 </cn>") +
      calc("pw", "<piecewise><piece><cn>1</cn>" + ap("gt", X + Y) + "</piece><piece><cn>2</cn>" +
                     ap("and", ap("lt", X + Y) + ap("geq", Y + X)) +
                     "</piece><otherwise><cn>3</cn></otherwise></piecewise>"));
  const double xv = 0.3, yv = 2.0;
  EXPECT_DOUBLE_EQ(c->eval("a"), xv + yv + 1);
  EXPECT_DOUBLE_EQ(c->eval("b"), xv - yv);
  EXPECT_DOUBLE_EQ(c->eval("n"), -xv);
  EXPECT_DOUBLE_EQ(c->eval("t"), xv * yv);
  EXPECT_DOUBLE_EQ(c->eval("q"), xv / yv);
  EXPECT_DOUBLE_EQ(c->eval("p"), std::pow(yv, xv));
  EXPECT_DOUBLE_EQ(c->eval("s"), std::sin(xv));
  EXPECT_DOUBLE_EQ(c->eval("ac"), std::acos(xv));
  EXPECT_DOUBLE_EQ(c->eval("at"), std::atan(xv));
  EXPECT_DOUBLE_EQ(c->eval("e"), std::exp(xv));
  EXPECT_DOUBLE_EQ(c->eval("l"), std::log(yv));
  EXPECT_DOUBLE_EQ(c->eval("lg"), std::log10(yv));
  EXPECT_DOUBLE_EQ(c->eval("mx"), yv);
  EXPECT_DOUBLE_EQ(c->eval("mn"), xv);
  EXPECT_DOUBLE_EQ(c->eval("ab"), xv);
  EXPECT_DOUBLE_EQ(c->eval("a2"), std::atan2(xv, yv));
  EXPECT_DOUBLE_EQ(c->eval("pw"), 2.0);
  EXPECT_DOUBLE_EQ(c->eval("en"), 1.5e3);
  EXPECT_DOUBLE_EQ(c->eval("ra"), 0.25);
  EXPECT_DOUBLE_EQ(c->eval("pw", {{"x", 3.0}}), 1.0);
}

const std::string kTable2d =
    "<breakpointDef bpID=\"A\"><bpVals>0, 10</bpVals></breakpointDef>\n"
    "<breakpointDef bpID=\"B\"><bpVals>0 1 2</bpVals></breakpointDef>\n";

std::string fn2d(const std::string& refs, const std::string& data) {
  return var("x", "<isInput/>") + var("y", "<isInput/>") + var("z") + "<function name=\"f\">" +
         refs +
         "<dependentVarRef varID=\"z\"/><functionDefn><griddedTableDef><breakpointRefs>"
         "<bpRef bpID=\"A\"/><bpRef bpID=\"B\"/></breakpointRefs><dataTable>" +
         data + "</dataTable></griddedTableDef></functionDefn></function>\n";
}

TEST(Daveml, GriddedTableInterpolatesAndExtrapolatesPerAxis) {
  // z = x + 100 y on the grid (bilinear reproduces it exactly inside).
  auto c = compile(kTable2d + fn2d("<independentVarRef varID=\"x\" extrapolate=\"both\"/>"
                                   "<independentVarRef varID=\"y\" interpolate=\"floor\"/>",
                                   "0,100,200, 10,110,210"));
  EXPECT_DOUBLE_EQ(c->eval("z", {{"x", 2.5}, {"y", 1.0}}), 102.5);
  EXPECT_DOUBLE_EQ(c->eval("z", {{"x", 2.5}, {"y", 1.7}}), 102.5);  // floor on y
  EXPECT_DOUBLE_EQ(c->eval("z", {{"x", 15.0}, {"y", 0.0}}), 15.0);  // linear extrapolation on x
  EXPECT_DOUBLE_EQ(c->eval("z", {{"x", 5.0}, {"y", 9.0}}), 205.0);  // y held at its end
}

TEST(Daveml, ThreeDimensionalTableIsTrilinear) {
  // f = x + 10 y + 100 w + x y w on a 2 x 3 x 2 grid: multilinear interpolation is exact.
  std::string data;
  for (double x : {0.0, 1.0})
    for (double y : {0.0, 1.0, 3.0})
      for (double w : {-1.0, 1.0}) data += std::to_string(x + 10 * y + 100 * w + x * y * w) + " ";
  auto c = compile(
      "<breakpointDef bpID=\"X\"><bpVals>0 1</bpVals></breakpointDef>\n"
      "<breakpointDef bpID=\"Y\"><bpVals>0 1 3</bpVals></breakpointDef>\n"
      "<breakpointDef bpID=\"W\"><bpVals>-1 1</bpVals></breakpointDef>\n" +
      var("x", "<isInput/>") + var("y", "<isInput/>") + var("w", "<isInput/>") + var("f") +
      var("g") +
      "<griddedTableDef gtID=\"T\"><breakpointRefs><bpRef bpID=\"X\"/><bpRef bpID=\"Y\"/>"
      "<bpRef bpID=\"W\"/></breakpointRefs><dataTable>" +
      data +
      "</dataTable></griddedTableDef>\n"
      "<function><independentVarRef varID=\"x\"/><independentVarRef varID=\"y\"/>"
      "<independentVarRef varID=\"w\"/><dependentVarRef varID=\"f\"/>"
      "<functionDefn><griddedTableRef gtID=\"T\"/></functionDefn></function>\n"
      "<function><independentVarRef varID=\"x\" interpolate=\"discrete\"/>"
      "<independentVarRef varID=\"y\" interpolate=\"ceiling\"/><independentVarRef varID=\"w\"/>"
      "<dependentVarRef varID=\"g\"/><functionDefn><griddedTableRef gtID=\"T\"/></functionDefn>"
      "</function>\n");
  const double x = 0.3, y = 2.2, w = 0.4;
  EXPECT_NEAR(c->eval("f", {{"x", x}, {"y", y}, {"w", w}}), x + 10 * y + 100 * w + x * y * w, 1e-9);
  // discrete x -> 0 (nearest), ceiling y -> 3: f(0, 3, w) = 30 + 100 w
  EXPECT_NEAR(c->eval("g", {{"x", x}, {"y", y}, {"w", w}}), 30 + 100 * w, 1e-9);
}

TEST(Daveml, UngriddedTableIsExactAtItsPoints) {
  auto c =
      compile(var("x", "<isInput/>") + var("y", "<isInput/>") + var("z") +
              "<function><independentVarRef varID=\"x\"/><independentVarRef varID=\"y\"/>"
              "<dependentVarRef varID=\"z\"/><functionDefn><ungriddedTableDef>"
              "<dataPoint>0 0 1</dataPoint><dataPoint>1 0 2</dataPoint><dataPoint>0 1 3</dataPoint>"
              "</ungriddedTableDef></functionDefn></function>");
  EXPECT_DOUBLE_EQ(c->eval("z", {{"x", 1.0}, {"y", 0.0}}), 2.0);
  EXPECT_DOUBLE_EQ(c->eval("z", {{"x", 0.0}, {"y", 1.0}}), 3.0);
  const double mid = c->eval("z", {{"x", 0.5}, {"y", 0.5}});
  EXPECT_GT(mid, 1.0);
  EXPECT_LT(mid, 3.0);
}

TEST(Daveml, DefinitionsRunInDependencyOrder) {
  auto c = compile(calc("b", "<apply><times/><ci>a</ci><cn>2</cn></apply>") +
                   calc("a", "<apply><plus/><ci>x</ci><cn>1</cn></apply>") +
                   var("x", "<isInput/>", 4.0));
  EXPECT_DOUBLE_EQ(c->eval("b"), 10.0);
}

TEST(Daveml, MinMaxValueLimitAVariable) {
  auto c =
      compile(var("x", "<isInput/>") +
              "<variableDef varID=\"y\" minValue=\"-1\" maxValue=\"2\"><calculation><math>"
              "<apply><times/><ci>x</ci><cn>10</cn></apply></math></calculation></variableDef>\n");
  EXPECT_DOUBLE_EQ(c->eval("y", {{"x", 0.1}}), 1.0);
  EXPECT_DOUBLE_EQ(c->eval("y", {{"x", 1.0}}), 2.0);
  EXPECT_DOUBLE_EQ(c->eval("y", {{"x", -1.0}}), -1.0);
}

TEST(Daveml, CheckDataPassesAndFails) {
  const std::string model =
      var("x", "<isInput/>") + calc("y", "<apply><times/><ci>x</ci><cn>3</cn></apply>");
  auto shot = [](double want) {
    return "<checkData><staticShot name=\"s\"><checkInputs><signal><signalName>x</signalName>"
           "<signalUnits>nd</signalUnits><signalValue>2</signalValue></signal></checkInputs>"
           "<checkOutputs><signal><signalName>y</signalName><signalUnits>nd</signalUnits>"
           "<signalValue>" +
           std::to_string(want) +
           "</signalValue><tol>1e-9</tol></signal>"
           "</checkOutputs></staticShot></checkData>";
  };
  auto good = compile(model + shot(6.0));
  EXPECT_TRUE(run_check_data(good->m, good->props).ok());
  auto bad = compile(model + shot(6.1));
  const auto r = run_check_data(bad->m, bad->props);
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.failed_shots, 1u);
}

void expect_error(const std::string& body, int line, const std::string& reason) {
  try {
    compile(body);
    ADD_FAILURE() << "no error for " << reason;
  } catch (const LoadError& e) {
    EXPECT_EQ(e.where().file, "t.dml");
    EXPECT_EQ(e.where().line, line) << e.what();
    EXPECT_NE(std::string(e.what()).find(reason), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("t.dml:" + std::to_string(line) + ":"), std::string::npos);
  }
}

TEST(Daveml, BadInputNamesFileLineAndReason) {
  // Line 4 is the first body line (doc() puts 3 lines before it).
  expect_error(var("x") +
                   "<variableDef varID=\"y\"><calculation><math>\n<apply><sinh/><ci>x</ci></apply>"
                   "</math></calculation></variableDef>\n",
               6, "unknown MathML element <sinh>");
  expect_error(kTable2d + fn2d("<independentVarRef varID=\"x\"/><independentVarRef varID=\"y\"/>",
                               "0,100,200, 10,110"),
               9, "holds 5 values but its breakpoints need 2 x 3 = 6");
  expect_error(var("x") +
                   "<variableDef varID=\"y\"><calculation><math>\n<ci>nope</ci>"
                   "</math></calculation></variableDef>\n",
               6, "reference to undefined variable \"nope\"");
  expect_error(calc("a", "<ci>b</ci>") + calc("b", "<ci>a</ci>"), 4, "cyclic");
}

}  // namespace
}  // namespace sortie
