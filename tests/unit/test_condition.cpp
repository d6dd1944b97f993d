#include <gtest/gtest.h>

#include <cmath>

#include "libfdm/model/function.h"

namespace sortie {
namespace {

struct Fixture {
  PropertyRegistry props;
  PropId x = props.define("x", kReadWrite, 1.0);
  PropId y = props.define("y", kReadWrite, 2.0);
  std::vector<double> v = props.initial_values();
  bool test(const std::string& xml) {
    Element el = parse_xml_string(xml, "c.xml");
    Condition c = compile_condition(el, props);
    return c.eval(v.data());
  }
};

TEST(Condition, EverySpellingOfEveryOperator) {
  Fixture f;  // x = 1, y = 2
  for (const char* op : {"==", "eq", "EQ"})
    EXPECT_TRUE(f.test(std::string("<test>x ") + op + " 1</test>"));
  for (const char* op : {"!=", "ne", "NE"})
    EXPECT_TRUE(f.test(std::string("<test>x ") + op + " 2</test>"));
  for (const char* op : {"&lt;", "lt", "LT"})
    EXPECT_TRUE(f.test(std::string("<test>x ") + op + " y</test>"));
  for (const char* op : {"&lt;=", "le", "LE"})
    EXPECT_TRUE(f.test(std::string("<test>x ") + op + " 1</test>"));
  for (const char* op : {">", "gt", "GT"})
    EXPECT_FALSE(f.test(std::string("<test>x ") + op + " 1</test>"));
  for (const char* op : {">=", "ge", "GE"})
    EXPECT_TRUE(f.test(std::string("<test>y ") + op + " x</test>"));
}

// Every operator on every order of its operands, and a NaN operand (C++'s comparisons: all
// false but !=), so that the branch-free evaluation matches the comparisons themselves.
TEST(Condition, EveryOperatorOnLessEqualGreaterAndNaN) {
  Fixture f;
  const double nan = std::nan("");
  const char* ops[] = {"==", "!=", "lt", "le", "gt", "ge"};
  for (double x : {1.0, 2.0, 3.0, nan}) {
    f.v[f.x] = x;  // y = 2
    const bool expected[] = {x == 2.0, x != 2.0, x<2.0, x <= 2.0, x> 2.0, x >= 2.0};
    for (int k = 0; k < 6; ++k) {
      EXPECT_EQ(f.test(std::string("<test>x ") + ops[k] + " y</test>"), expected[k])
          << "x = " << x << " " << ops[k] << " 2";
      EXPECT_EQ(f.test(std::string("<test>x ") + ops[k] + " 2</test>"), expected[k])
          << "x = " << x << " " << ops[k] << " 2 (number)";
    }
  }
}

TEST(Condition, LogicDefaultsToAndAndNests) {
  Fixture f;
  EXPECT_FALSE(f.test("<test>\n x == 1\n y == 3\n</test>"));
  EXPECT_TRUE(f.test("<test logic=\"OR\">\n x == 1\n y == 3\n</test>"));
  EXPECT_FALSE(f.test("<test logic=\"OR\">\n x == 5\n y == 3\n</test>"));
  EXPECT_TRUE(
      f.test("<test logic=\"AND\"> x GE 0.5\n"
             "  <test logic=\"OR\"> y lt 0\n y gt 1.5 </test>\n</test>"));
  EXPECT_TRUE(f.test("<condition> x == 1 <condition logic=\"OR\">y == 2</condition></condition>"));
  EXPECT_TRUE(f.test("<test/>"));                // empty AND
  EXPECT_FALSE(f.test("<test logic=\"OR\"/>"));  // empty OR
  EXPECT_TRUE(Condition().eval(f.v.data()));
}

TEST(Condition, SignsAndNegativeNumbers) {
  Fixture f;
  EXPECT_TRUE(f.test("<test>-x == -1</test>"));
  EXPECT_TRUE(f.test("<test>x gt -y</test>"));
  EXPECT_TRUE(f.test("<test>x gt -1.5e0</test>"));
}

void expect_error(const std::string& xml, int line, const std::string& reason) {
  Fixture f;
  try {
    f.test(xml);
    FAIL() << "no error for " << xml;
  } catch (const LoadError& e) {
    std::string what = e.what();
    EXPECT_NE(what.find("c.xml"), std::string::npos) << what;
    EXPECT_EQ(e.where().line, line) << what;
    EXPECT_NE(what.find(reason), std::string::npos) << what;
  }
}

TEST(Condition, Errors) {
  expect_error("<test>\n x == 1\n y ==\n</test>", 3, "does not parse");
  expect_error("<test>\n x == 1 2\n</test>", 2, "does not parse");
  expect_error("<test>\n x =&lt; 1\n</test>", 2, "unknown comparison \"=<\"");
  expect_error("<test logic=\"XOR\">x == 1</test>", 1, "unknown logic=\"XOR\"");
  expect_error("<test>\n<condition>x == 1</condition></test>", 2, "unexpected <condition>");
}

TEST(Condition, UnknownPropertyIsLateBound) {
  Fixture f;
  f.test("<test>\n\n later/p == 1</test>");
  try {
    f.props.finalize();
    FAIL();
  } catch (const LoadError& e) {
    EXPECT_EQ(e.where().line, 3);
  }
}

}  // namespace
}  // namespace sortie
