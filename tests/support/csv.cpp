#include "tests/support/csv.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace sortie::test {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string_view trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(" \t\r");
  return s.substr(first, last - first + 1);
}

// Locale-independent number parsing; accepts a leading '+', "nan", "inf" in any case.
std::optional<double> parse_number(std::string_view s) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  double v = 0.0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size()) return std::nullopt;
  return v;
}

std::vector<std::string_view> split(std::string_view line, char sep) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  while (true) {
    const auto pos = line.find(sep, start);
    out.push_back(trim(line.substr(start, pos - start)));
    if (pos == std::string_view::npos) break;
    start = pos + 1;
  }
  return out;
}

std::vector<std::string_view> split_whitespace(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    std::size_t j = i;
    while (j < line.size() && !std::isspace(static_cast<unsigned char>(line[j]))) ++j;
    if (j > i) out.push_back(line.substr(i, j - i));
    i = j;
  }
  return out;
}

std::string slurp(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + file.string());
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Appends one data row; `fields` beyond the header throw, missing ones become NaN.
void append_row(Table& t, const std::vector<std::string_view>& fields, std::size_t line_no) {
  if (fields.size() > t.names.size())
    throw std::runtime_error(t.source + ":" + std::to_string(line_no) + ": " +
                             std::to_string(fields.size()) + " fields, header has " +
                             std::to_string(t.names.size()));
  for (std::size_t c = 0; c < t.names.size(); ++c) {
    double v = kNaN;
    if (c < fields.size() && !fields[c].empty()) {
      const auto parsed = parse_number(fields[c]);
      if (!parsed)
        throw std::runtime_error(t.source + ":" + std::to_string(line_no) + ": '" +
                                 std::string(fields[c]) + "' is not a number (column " +
                                 t.names[c] + ")");
      v = *parsed;
    }
    t.columns[c].push_back(v);
  }
}

template <typename Fn>
void for_each_line(std::string_view text, Fn&& fn) {
  std::size_t start = 0, line_no = 1;
  while (start < text.size()) {
    auto end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    fn(text.substr(start, end - start), line_no++);
    start = end + 1;
  }
}

}  // namespace

std::optional<std::size_t> Table::find(std::string_view name) const {
  for (std::size_t c = 0; c < names.size(); ++c)
    if (names[c] == name) return c;
  return std::nullopt;
}

const std::vector<double>& Table::column(std::string_view name) const {
  if (const auto c = find(name)) return columns[*c];
  std::string all;
  for (const auto& n : names) all += (all.empty() ? "" : ", ") + n;
  throw std::out_of_range(source + ": no column '" + std::string(name) + "' (columns: " + all +
                          ")");
}

Table parse_csv(std::string_view text, const std::string& source) {
  Table t;
  t.source = source;
  bool have_header = false;
  for_each_line(text, [&](std::string_view line, std::size_t line_no) {
    if (!have_header) {
      t.header_line = std::string(line);
      for (auto n : split(line, ',')) t.names.emplace_back(n);
      t.columns.resize(t.names.size());
      have_header = true;
      return;
    }
    if (trim(line).empty()) return;
    append_row(t, split(line, ','), line_no);
  });
  if (!have_header) throw std::runtime_error(source + ": empty file, no header line");
  return t;
}

Table read_csv(const std::filesystem::path& file) { return parse_csv(slurp(file), file.string()); }

Table read_whitespace_table(const std::filesystem::path& file,
                            const std::vector<std::string>& names) {
  Table t;
  t.source = file.string();
  t.names = names;
  t.columns.resize(names.size());
  const std::string text = slurp(file);
  for_each_line(text, [&](std::string_view line, std::size_t line_no) {
    const auto fields = split_whitespace(line);
    if (!fields.empty()) append_row(t, fields, line_no);
  });
  return t;
}

std::optional<double> interpolate(const Table& table, std::string_view time_name,
                                  std::string_view name, double t, double slack) {
  const auto& ts = table.column(time_name);
  const auto& ys = table.column(name);
  if (ts.empty() || t < ts.front() - slack || t > ts.back() + slack) return std::nullopt;
  if (t <= ts.front()) return ys.front();
  if (t >= ts.back()) return ys.back();
  const auto hi = static_cast<std::size_t>(std::upper_bound(ts.begin(), ts.end(), t) - ts.begin());
  const std::size_t lo = hi - 1;
  const double span = ts[hi] - ts[lo];
  if (span <= 0.0) return ys[lo];
  const double w = (t - ts[lo]) / span;
  // Exactly on a record: return it unchanged (no rounding from the blend).
  if (w == 0.0) return ys[lo];
  return ys[lo] + w * (ys[hi] - ys[lo]);
}

double wrapped_difference(double a, double b, double period) {
  const double d = std::abs(a - b);
  if (period <= 0.0 || !std::isfinite(d)) return d;
  const double m = std::fmod(d, period);
  return std::min(m, period - m);
}

namespace {

// Folds one point into the running worst deviation.
void accumulate(Deviation& dev, double actual, double expected, double t, std::size_t row,
                const CompareOptions& opt) {
  double d;
  if (std::isnan(actual) || std::isnan(expected)) {
    d = (std::isnan(actual) && std::isnan(expected)) ? 0.0
                                                     : std::numeric_limits<double>::infinity();
  } else {
    d = wrapped_difference(actual, expected, opt.wrap_period);
    if (opt.relative) d /= std::max(std::abs(expected), opt.relative_floor);
  }
  ++dev.compared;
  if (dev.compared == 1 || d > dev.max_abs) {
    dev.max_abs = d;
    dev.time = t;
    dev.row = row;
    dev.actual = actual;
    dev.expected = expected;
  }
}

}  // namespace

Deviation compare_by_time(const Table& actual, std::string_view actual_col, const Table& expected,
                          std::string_view expected_col, const CompareOptions& opt) {
  Deviation dev;
  dev.column = std::string(actual_col);
  const auto& ts = actual.column(opt.actual_time);
  const auto& ys = actual.column(actual_col);
  (void)expected.column(expected_col);  // fail early if missing
  for (std::size_t i = 0; i < ts.size(); ++i) {
    if (ts[i] < opt.t_min || ts[i] > opt.t_max) continue;
    const auto e = interpolate(expected, opt.expected_time, expected_col, ts[i], 1e-6);
    if (!e) continue;
    accumulate(dev, ys[i], *e, ts[i], i, opt);
  }
  return dev;
}

std::vector<Deviation> compare_rowwise(const Table& actual, const Table& expected) {
  std::vector<Deviation> out;
  const auto time_col = actual.find("Time");
  CompareOptions opt;
  for (std::size_t c = 0; c < expected.names.size(); ++c) {
    Deviation dev;
    dev.column = expected.names[c];
    const auto a = actual.find(expected.names[c]);
    if (!a) {
      dev.max_abs = std::numeric_limits<double>::infinity();
      out.push_back(dev);
      continue;
    }
    const std::size_t n = std::min(actual.rows(), expected.rows());
    for (std::size_t i = 0; i < n; ++i) {
      const double t = time_col ? actual.columns[*time_col][i] : static_cast<double>(i);
      accumulate(dev, actual.columns[*a][i], expected.columns[c][i], t, i, opt);
    }
    out.push_back(dev);
  }
  return out;
}

double column_range(const std::vector<double>& values) {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  for (double v : values) {
    if (std::isnan(v)) continue;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  return hi >= lo ? hi - lo : 0.0;
}

}  // namespace sortie::test
