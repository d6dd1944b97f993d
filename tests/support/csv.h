#pragma once
// Numeric tables for tests: CSV files with a header line (JSBSim output, NESC check-case data)
// and header-less whitespace tables (the analytic solutions), read into named columns of
// doubles; interpolation at a time; column-by-column comparison reporting the worst point.
#include <cstddef>
#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace sortie::test {

struct Table {
  std::string source;              // file name (or a label) for messages
  std::string header_line;         // the first line as read, without its '\n' (a '\r' is kept)
  std::vector<std::string> names;  // column names, in file order (may repeat)
  std::vector<std::vector<double>> columns;  // columns[c][row]; empty cells are NaN

  std::size_t rows() const { return columns.empty() ? 0 : columns.front().size(); }
  // Index of the first column with this exact name.
  std::optional<std::size_t> find(std::string_view name) const;
  bool has(std::string_view name) const { return find(name).has_value(); }
  // The first column with this name; throws std::out_of_range naming the table and its columns.
  const std::vector<double>& column(std::string_view name) const;
};

// Parses CSV text whose first line names the columns. Fields are trimmed; a field that is not
// a number throws std::runtime_error with source:line; short rows are padded with NaN.
Table parse_csv(std::string_view text, const std::string& source = "<text>");
Table read_csv(const std::filesystem::path& file);  // throws std::runtime_error if unreadable
// Header-less table of whitespace-separated numbers; `names` gives the columns.
Table read_whitespace_table(const std::filesystem::path& file,
                            const std::vector<std::string>& names);

// Linear interpolation of column `name` at `t` along the (increasing) column `time_name`.
// Returns nullopt when t lies outside the time range by more than `slack`.
std::optional<double> interpolate(const Table& table, std::string_view time_name,
                                  std::string_view name, double t, double slack = 1e-9);

// Worst disagreement found by a comparison.
struct Deviation {
  std::string column;
  double max_abs = 0.0;  // largest |actual - expected| (relative if asked), +inf on NaN mismatch
  double time = std::numeric_limits<double>::quiet_NaN();  // where it occurred
  std::size_t row = 0;                                     // row of `actual`
  double actual = 0.0;
  double expected = 0.0;
  std::size_t compared = 0;  // number of points compared
};

struct CompareOptions {
  std::string actual_time = "Time";  // time column of the table under test
  std::string expected_time = "time";
  double wrap_period = 0.0;  // > 0: compare modulo this (e.g. 360 for angles in degrees)
  bool relative = false;     // divide by |expected| (floored at `relative_floor`)
  double relative_floor = 1e-300;
  double t_min = -std::numeric_limits<double>::infinity();  // compare only t in [t_min, t_max]
  double t_max = std::numeric_limits<double>::infinity();
};

// |a - b|, or the shortest distance on a circle of circumference `period` when period > 0.
double wrapped_difference(double a, double b, double period);

// Compares actual[actual_col] with expected[expected_col] interpolated at each actual time.
// Throws std::out_of_range if a column is missing.
Deviation compare_by_time(const Table& actual, std::string_view actual_col, const Table& expected,
                          std::string_view expected_col, const CompareOptions& opt = {});

// Row-by-row comparison of every column of `expected` with the same-named column of `actual`
// (same row count expected; rows beyond the shorter table are not compared). A column missing
// from `actual` yields max_abs = +inf and compared = 0.
std::vector<Deviation> compare_rowwise(const Table& actual, const Table& expected);

// max - min of a column, ignoring NaN (0 for an empty column).
double column_range(const std::vector<double>& values);

}  // namespace sortie::test
