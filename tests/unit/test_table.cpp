#include <gtest/gtest.h>

#include <filesystem>
#include <functional>

#include "libfdm/model/function.h"
#include "libfdm/model/table.h"
#include "tests/support/reference.h"

namespace sortie {
namespace {

// Table values here are small exact binary fractions, so interpolation is exact to ~1 ulp.
constexpr double kTol = 1e-12;

struct Fixture {
  PropertyRegistry props;
  FunctionCompiler fc{props, {}, {}};
  PropId a = props.define("a");
  PropId b = props.define("b");
  PropId c = props.define("c");
  std::vector<double> v = std::vector<double>(3, 0.0);
  RngStream rng;
  Expr compile(const std::string& xml) {
    Element el = parse_xml_string(xml, "table.xml");
    return compile_table(el, fc);
  }
  double at(const Expr& e, double x, double y = 0, double z = 0) {
    v = {x, y, z};
    return e.eval(v.data(), rng);
  }
};

const char* k1d = R"(<table>
  <independentVar>a</independentVar>
  <tableData>
    0 0
    1 10
    3 30
  </tableData>
</table>)";

TEST(Table, OneDimensionalInterpolatesAndClamps) {
  Fixture f;
  Expr t = f.compile(k1d);
  EXPECT_FALSE(t.is_constant());
  EXPECT_NEAR(f.at(t, -1), 0, kTol);
  EXPECT_NEAR(f.at(t, 0.5), 5, kTol);
  EXPECT_NEAR(f.at(t, 2), 20, kTol);
  EXPECT_NEAR(f.at(t, 3), 30, kTol);
  EXPECT_NEAR(f.at(t, 5), 30, kTol);
}

const char* k2d = R"(<table>
  <independentVar lookup="row">a</independentVar>
  <independentVar lookup="column">b</independentVar>
  <tableData>
        0   10
    0   1   2
    1   3   4
  </tableData>
</table>)";

TEST(Table, TwoDimensionalBilinearAndClamped) {
  Fixture f;
  Expr t = f.compile(k2d);
  EXPECT_NEAR(f.at(t, 0.5, 5), 2.5, kTol);
  // rows: 0.25*3+0.75*1 = 1.5 and 0.25*4+0.75*2 = 2.5; columns: 1.5 + 0.25*(2.5-1.5).
  EXPECT_NEAR(f.at(t, 0.25, 2.5), 1.75, kTol);
  EXPECT_NEAR(f.at(t, -1, 20), 2, kTol);
  EXPECT_NEAR(f.at(t, 2, -5), 3, kTol);
}

TEST(Table, ColumnLookupMayComeFirstAndReadAnyProperty) {
  Fixture f;
  Expr t = f.compile(R"(<table>
    <independentVar lookup="column">a</independentVar>
    <independentVar lookup="row">c</independentVar>
    <tableData>
          0   10
      0   1   2
      1   3   4
    </tableData></table>)");
  EXPECT_NEAR(f.at(t, 5, 0, 1), 3.5, kTol);  // column a=5, row c=1
}

TEST(Table, ThreeDimensionalBetweenAndBeyondBreakpoints) {
  Fixture f;
  Expr t = f.compile(R"(<table>
    <independentVar lookup="row">a</independentVar>
    <independentVar lookup="column">b</independentVar>
    <independentVar lookup="table">c</independentVar>
    <tableData breakPoint="0">
          0   10
      0   1   2
      1   3   4
    </tableData>
    <tableData breakPoint="10">
          0   10
      0   11  12
      1   13  14
    </tableData></table>)");
  EXPECT_NEAR(f.at(t, 0.5, 5, 5), 7.5, kTol);  // 2.5 and 12.5 averaged
  EXPECT_NEAR(f.at(t, 0, 0, 2.5), 3.5, kTol);  // 1 + 0.25*10
  EXPECT_NEAR(f.at(t, 1, 10, -3), 4, kTol);    // first sub-table
  EXPECT_NEAR(f.at(t, 1, 10, 30), 14, kTol);   // last sub-table
}

TEST(Table, SingleColumnTwoDimensionalActsOnRows) {
  Fixture f;
  Expr t = f.compile(R"(<table>
    <independentVar lookup="row">a</independentVar>
    <independentVar lookup="column">b</independentVar>
    <tableData>
          5
      0   2
      2   4
    </tableData></table>)");
  EXPECT_NEAR(f.at(t, 1, 99), 3, kTol);
}

TEST(Table, NegatedIndependentVar) {
  Fixture f;
  Expr t = f.compile(R"(<table><independentVar>-a</independentVar>
    <tableData> 0 0
                1 10 </tableData></table>)");
  EXPECT_NEAR(f.at(t, -0.5), 5, kTol);
}

TEST(Table, InternalTablesInferDimension) {
  Element one = parse_xml_string(
      "<table type=\"internal\"><tableData>0 1\n 2 5</tableData></table>", "int.xml");
  Table t1 = compile_internal_table(one);
  EXPECT_EQ(t1.dim, 1);
  EXPECT_NEAR(t1.lookup(1.0), 3.0, kTol);
  Element two = parse_xml_string(
      "<table type=\"internal\"><tableData>  0 1\n0 1 2\n1 3 4</tableData></table>", "int.xml");
  Table t2 = compile_internal_table(two);
  EXPECT_EQ(t2.dim, 2);
  EXPECT_NEAR(t2.lookup(0.5, 0.5), 2.5, kTol);
}

void expect_error(const std::string& xml, int line, const std::string& reason) {
  Fixture f;
  try {
    f.compile(xml);
    FAIL() << "no error for " << xml;
  } catch (const LoadError& e) {
    std::string what = e.what();
    EXPECT_NE(what.find("table.xml"), std::string::npos) << what;
    EXPECT_EQ(e.where().line, line) << what;
    EXPECT_NE(what.find(reason), std::string::npos) << what;
  }
}

TEST(Table, Errors) {
  expect_error(
      "<table><independentVar>a</independentVar><tableData>\n0 0\n2 1\n1 3\n"
      "</tableData></table>",
      4, "row breakpoints must be strictly increasing");
  expect_error(
      "<table><independentVar>a</independentVar>\n"
      "<independentVar lookup=\"column\">b</independentVar><tableData>\n"
      "   0 5 5\n 0 1 2 3\n</tableData></table>",
      3, "column breakpoints must be strictly increasing");
  expect_error(
      "<table><independentVar>a</independentVar><tableData>\n0 0\n1 1 7\n"
      "</tableData></table>",
      3, "table row has 3 numbers, expected 2");
  expect_error(
      "<table><independentVar>a</independentVar><tableData>\n0 0\n1 x1\n"
      "</tableData></table>",
      3, "non-numeric table data \"x1\"");
  expect_error(
      "<table>\n<independentVar lookup=\"row\">a</independentVar>\n"
      "<independentVar lookup=\"table\">b</independentVar>\n"
      "<tableData breakPoint=\"1\"> 0\n0 1</tableData></table>",
      1, "lacks the lookup=\"column\" axis");
  expect_error("<table><independentVar lookup=\"diagonal\">a</independentVar></table>", 1,
               "is not row, column or table");
  expect_error(
      "<table>\n<independentVar lookup=\"row\">a</independentVar>\n"
      "<independentVar lookup=\"column\">b</independentVar>\n"
      "<independentVar lookup=\"table\">c</independentVar>\n"
      "<tableData breakPoint=\"1\"> 0\n0 1</tableData>\n"
      "<tableData breakPoint=\"1\"> 0\n0 1</tableData></table>",
      7, "breakPoint breakpoints must be strictly increasing");
}

// Every <table> in JSBSim's shipped aircraft, engines and systems must compile (the row-length
// check is stricter than JSBSim's total-count check, so this guards against rejecting real data).
TEST(Table, AllReferenceTablesCompile) {
  namespace fs = std::filesystem;
  fs::path root = sortie::test::reference_dir() / "jsbsim";
  ASSERT_TRUE(fs::exists(root)) << root;
  int tables = 0;
  std::function<void(const Element&, FunctionCompiler&)> walk = [&](const Element& el,
                                                                    FunctionCompiler& fc) {
    if (el.name == "table") {
      if (el.attr_or("type", "") == "internal")
        compile_internal_table(el);
      else
        compile_table(el, fc);
      ++tables;
      return;
    }
    for (const auto& c : el.children) walk(c, fc);
  };
  for (const auto& entry : fs::recursive_directory_iterator(root)) {
    if (entry.path().extension() != ".xml") continue;
    if (entry.path().string().find("/outputs/") != std::string::npos) continue;
    PropertyRegistry props;
    FunctionCompiler fc{props, "0", {}};
    Element doc = parse_xml_file(entry.path());
    try {
      walk(doc, fc);
    } catch (const LoadError& e) {
      ADD_FAILURE() << e.what();
    }
  }
  EXPECT_GT(tables, 100);
}

}  // namespace
}  // namespace sortie
