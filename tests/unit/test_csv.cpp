#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "tests/support/csv.h"
#include "tests/support/reference.h"

namespace sortie::test {
namespace {

constexpr const char* kJsbsimLike =
    "Time,/fdm/jsbsim/position/h-sl-ft,/fdm/jsbsim/attitude/psi-deg\n"
    "0,30000,359.5\n"
    "0.1,29999.84,0.5\n"
    "0.2,29999.36,1.5\n";

TEST(Csv, ReadsHeaderAndColumns) {
  const Table t = parse_csv(kJsbsimLike, "inline");
  EXPECT_EQ(t.header_line, "Time,/fdm/jsbsim/position/h-sl-ft,/fdm/jsbsim/attitude/psi-deg");
  ASSERT_EQ(t.names.size(), 3u);
  EXPECT_EQ(t.rows(), 3u);
  EXPECT_DOUBLE_EQ(t.column("/fdm/jsbsim/position/h-sl-ft")[2], 29999.36);
  EXPECT_EQ(t.find("Time"), std::optional<std::size_t>(0));
  EXPECT_FALSE(t.has("nope"));
  EXPECT_THROW((void)t.column("nope"), std::out_of_range);
}

TEST(Csv, ParsesNasaStyleNumbersAndDuplicateNames) {
  // NESC files use 2.09556463255E7, -0.0, and SIM 05 repeats feVelocity_ft_s_Z at the end.
  const Table t = parse_csv(
      "time, a ,feVelocity_ft_s_Z,feVelocity_ft_s_Z\r\n0.0,2.09556463255E7,-0.0,7\r\n"
      "0.1,+1e-3,,8\r\n\r\n",
      "nasa");
  EXPECT_EQ(t.header_line, "time, a ,feVelocity_ft_s_Z,feVelocity_ft_s_Z\r");
  EXPECT_EQ(t.names[1], "a");
  EXPECT_EQ(t.rows(), 2u);
  EXPECT_DOUBLE_EQ(t.column("a")[0], 2.09556463255e7);
  EXPECT_DOUBLE_EQ(t.column("a")[1], 1e-3);
  EXPECT_EQ(*t.find("feVelocity_ft_s_Z"), 2u);  // the first of the two
  EXPECT_TRUE(std::isnan(t.column("feVelocity_ft_s_Z")[1]));
  EXPECT_TRUE(std::isnan(parse_csv("x\nnan\n").column("x")[0]));
  EXPECT_TRUE(std::isinf(parse_csv("x\n-inf\n").column("x")[0]));
}

TEST(Csv, ShortRowsArePaddedLongRowsAndTextThrow) {
  const Table t = parse_csv("a,b,c\n1,2\n");
  EXPECT_TRUE(std::isnan(t.column("c")[0]));
  EXPECT_THROW(parse_csv("a,b\n1,2,3\n"), std::runtime_error);
  try {
    parse_csv("a,b\n1,2\n3,x\n", "f.csv");
    FAIL() << "expected a throw";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("f.csv:3"), std::string::npos) << e.what();
  }
  EXPECT_THROW(parse_csv(""), std::runtime_error);
  EXPECT_THROW(read_csv("/nonexistent/file.csv"), std::runtime_error);
}

TEST(Csv, InterpolatesLinearlyAndRefusesOutsideTheRange) {
  const Table t = parse_csv("time,y\n0,0\n1,10\n2,30\n");
  EXPECT_DOUBLE_EQ(*interpolate(t, "time", "y", 0.25), 2.5);
  EXPECT_DOUBLE_EQ(*interpolate(t, "time", "y", 1.5), 20.0);
  EXPECT_DOUBLE_EQ(*interpolate(t, "time", "y", 1.0), 10.0);  // exactly on a record
  EXPECT_DOUBLE_EQ(*interpolate(t, "time", "y", 2.0), 30.0);
  EXPECT_FALSE(interpolate(t, "time", "y", 2.1).has_value());
  EXPECT_FALSE(interpolate(t, "time", "y", -0.1).has_value());
  EXPECT_DOUBLE_EQ(*interpolate(t, "time", "y", 2.0 + 1e-12), 30.0);  // within slack
}

TEST(Csv, WrappedDifferenceIsTheShortWayRound) {
  EXPECT_DOUBLE_EQ(wrapped_difference(359.5, 0.5, 360.0), 1.0);
  EXPECT_DOUBLE_EQ(wrapped_difference(-179.0, 179.0, 360.0), 2.0);
  EXPECT_DOUBLE_EQ(wrapped_difference(10.0, 10.0 + 720.0, 360.0), 0.0);
  EXPECT_DOUBLE_EQ(wrapped_difference(-179.0, 179.0, 0.0), 358.0);
}

TEST(Csv, CompareByTimeFindsTheWorstPoint) {
  const Table actual = parse_csv(kJsbsimLike, "actual");
  // Expected at 0.05 s spacing: interpolation gives the 0.1 s values exactly.
  const Table expected = parse_csv(
      "time,alt,yaw\n0,30000,-0.5\n0.05,29999.96,0\n0.1,29999.80,0.5\n0.15,29999.7,1\n"
      "0.2,29999.36,1.5\n",
      "expected");
  CompareOptions opt;
  const Deviation alt =
      compare_by_time(actual, "/fdm/jsbsim/position/h-sl-ft", expected, "alt", opt);
  EXPECT_EQ(alt.compared, 3u);
  EXPECT_NEAR(alt.max_abs, 0.04, 1e-9);
  EXPECT_DOUBLE_EQ(alt.time, 0.1);
  EXPECT_EQ(alt.row, 1u);
  EXPECT_DOUBLE_EQ(alt.actual, 29999.84);
  EXPECT_DOUBLE_EQ(alt.expected, 29999.80);

  opt.wrap_period = 360.0;
  EXPECT_NEAR(compare_by_time(actual, "/fdm/jsbsim/attitude/psi-deg", expected, "yaw", opt).max_abs,
              0.0, 1e-12);
  opt.wrap_period = 0.0;
  EXPECT_NEAR(compare_by_time(actual, "/fdm/jsbsim/attitude/psi-deg", expected, "yaw", opt).max_abs,
              360.0, 1e-12);

  CompareOptions rel;
  rel.relative = true;
  rel.t_min = 0.05;
  const Deviation r = compare_by_time(actual, "/fdm/jsbsim/position/h-sl-ft", expected, "alt", rel);
  EXPECT_EQ(r.compared, 2u);
  EXPECT_NEAR(r.max_abs, 0.04 / 29999.80, 1e-12);
}

TEST(Csv, CompareByTimeFlagsNaNAndSkipsTimesOutsideTheReference) {
  const Table actual = parse_csv("Time,y\n0,1\n1,nan\n5,3\n");
  const Table expected = parse_csv("time,y\n0,1\n2,1\n");
  const Deviation d = compare_by_time(actual, "y", expected, "y");
  EXPECT_EQ(d.compared, 2u);  // t = 5 lies outside the reference
  EXPECT_TRUE(std::isinf(d.max_abs));
  EXPECT_DOUBLE_EQ(d.time, 1.0);
}

TEST(Csv, CompareRowwiseReportsEveryColumn) {
  const Table a = parse_csv("Time,x,y\n0,1,2\n1,1.5,2\n");
  const Table b = parse_csv("Time,x,y,z\n0,1,2,0\n1,1.25,2,0\n");
  const auto devs = compare_rowwise(a, b);
  ASSERT_EQ(devs.size(), 4u);
  EXPECT_EQ(devs[1].column, "x");
  EXPECT_DOUBLE_EQ(devs[1].max_abs, 0.25);
  EXPECT_DOUBLE_EQ(devs[1].time, 1.0);
  EXPECT_DOUBLE_EQ(devs[2].max_abs, 0.0);
  EXPECT_TRUE(std::isinf(devs[3].max_abs));  // z missing from a
  EXPECT_EQ(devs[3].compared, 0u);
}

TEST(Csv, ColumnRangeIgnoresNaN) {
  EXPECT_DOUBLE_EQ(column_range({3.0, -1.0, std::nan(""), 2.0}), 4.0);
  EXPECT_DOUBLE_EQ(column_range({}), 0.0);
}

TEST(Csv, ReadsFilesAndWhitespaceTables) {
  const auto dir = make_temp_dir("csv");
  {
    std::ofstream(dir / "a.csv") << kJsbsimLike;
    std::ofstream(dir / "w.txt") << "0.000000 1.5e-01  2\n0.100000\t3 4\n\n";
  }
  const Table c = read_csv(dir / "a.csv");
  EXPECT_EQ(c.rows(), 3u);
  EXPECT_EQ(c.source, (dir / "a.csv").string());
  const Table w = read_whitespace_table(dir / "w.txt", {"t", "a", "b"});
  ASSERT_EQ(w.rows(), 2u);
  EXPECT_DOUBLE_EQ(w.column("a")[0], 0.15);
  EXPECT_DOUBLE_EQ(w.column("b")[1], 4.0);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace sortie::test
