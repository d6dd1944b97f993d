#include "libfdm/model/table.h"

#include <cmath>
#include <sstream>
#include <string>
#include <string_view>

namespace sortie {

namespace {

struct DataLine {
  std::vector<double> numbers;
  SourceLoc loc;
};

std::string fmt(double x) {
  std::ostringstream s;
  s.precision(17);
  s << x;
  return s.str();
}

std::vector<std::string_view> split_ws(std::string_view s) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && std::string_view(" \t\r").find(s[i]) != std::string_view::npos) ++i;
    std::size_t b = i;
    while (i < s.size() && std::string_view(" \t\r").find(s[i]) == std::string_view::npos) ++i;
    if (i > b) out.push_back(s.substr(b, i - b));
  }
  return out;
}

// Non-blank lines of the element's text, each with the file line it sits on.
std::vector<DataLine> data_lines(const Element& el) {
  std::vector<DataLine> out;
  std::string_view text = el.text;
  int line = el.loc.line;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    auto nl = text.find('\n', pos);
    auto piece = text.substr(pos, nl == std::string_view::npos ? text.size() - pos : nl - pos);
    auto tokens = split_ws(piece);
    if (!tokens.empty()) {
      DataLine dl{{}, {el.loc.file, line}};
      for (auto t : tokens) {
        double x;
        if (!parse_double(t, x))
          throw LoadError(dl.loc, "non-numeric table data \"" + std::string(t) + "\"");
        dl.numbers.push_back(x);
      }
      out.push_back(std::move(dl));
    }
    if (nl == std::string_view::npos) break;
    pos = nl + 1;
    ++line;
  }
  if (out.empty()) el.fail("<" + el.name + "> holds no data");
  return out;
}

void check_increasing(double prev, double next, const SourceLoc& loc, const char* what) {
  if (!(next > prev))
    throw LoadError(loc, std::string("table ") + what +
                             " breakpoints must be strictly increasing (" + fmt(next) + " after " +
                             fmt(prev) + ")");
}

void check_length(const DataLine& dl, std::size_t expected) {
  if (dl.numbers.size() != expected)
    throw LoadError(dl.loc, "table row has " + std::to_string(dl.numbers.size()) +
                                " numbers, expected " + std::to_string(expected));
}

Table parse_1d(const std::vector<DataLine>& lines) {
  Table t;
  t.dim = 1;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    check_length(lines[i], 2);
    if (i > 0) check_increasing(t.rows.back(), lines[i].numbers[0], lines[i].loc, "row");
    t.rows.push_back(lines[i].numbers[0]);
    t.values.push_back(lines[i].numbers[1]);
  }
  return t;
}

Table parse_2d(const std::vector<DataLine>& lines, const Element& el) {
  Table t;
  t.dim = 2;
  t.cols = lines[0].numbers;
  for (std::size_t c = 1; c < t.cols.size(); ++c)
    check_increasing(t.cols[c - 1], t.cols[c], lines[0].loc, "column");
  if (lines.size() < 2) el.fail("2-D table needs at least one row after the column breakpoints");
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const auto& n = lines[i].numbers;
    check_length(lines[i], t.cols.size() + 1);
    if (i > 1) check_increasing(t.rows.back(), n[0], lines[i].loc, "row");
    t.rows.push_back(n[0]);
    t.values.insert(t.values.end(), n.begin() + 1, n.end());
  }
  return t;
}

double constrain01(double x) { return x < 0.0 ? 0.0 : (x > 1.0 ? 1.0 : x); }

}  // namespace

Table parse_table_data(const Element& table_data, int dim) {
  auto lines = data_lines(table_data);
  return dim == 1 ? parse_1d(lines) : parse_2d(lines, table_data);
}

Table parse_table_body(const Element& table_el, int dim) {
  auto datas = table_el.children_named("tableData");
  if (datas.empty()) table_el.fail("<table> has no <tableData>");
  if (dim < 3) {
    if (datas.size() > 1) table_el.fail("several <tableData> need a lookup=\"table\" axis");
    return parse_table_data(*datas[0], dim);
  }
  Table t;
  t.dim = 3;
  for (const Element* d : datas) {
    double bp = d->attr_number("breakPoint");
    if (!t.breakpoints.empty()) check_increasing(t.breakpoints.back(), bp, d->loc, "breakPoint");
    t.breakpoints.push_back(bp);
    t.sub.push_back(parse_table_data(*d, 2));
  }
  return t;
}

Table compile_internal_table(const Element& table_el) {
  auto datas = table_el.children_named("tableData");
  if (datas.empty()) table_el.fail("<table> has no <tableData>");
  if (datas.size() > 1) return parse_table_body(table_el, 3);
  auto lines = data_lines(*datas[0]);
  bool two_d = lines.size() > 1 && lines[1].numbers.size() == lines[0].numbers.size() + 1;
  return two_d ? parse_2d(lines, *datas[0]) : parse_1d(lines);
}

double Table::lookup(double key) const {
  const std::size_t n = rows.size();
  const std::size_t stride = cols.empty() ? 1 : cols.size();
  if (key <= rows[0] || n == 1) return values[0];
  if (key >= rows[n - 1]) return values[(n - 1) * stride];
  std::size_t r = 1;
  while (rows[r] < key) ++r;
  double x0 = rows[r - 1];
  double factor = (key - x0) / (rows[r] - x0);
  double y0 = values[(r - 1) * stride];
  return factor * (values[r * stride] - y0) + y0;
}

double Table::lookup(double row, double col) const {
  const std::size_t nc = cols.size();
  if (nc <= 1) return lookup(row);
  std::size_t c = 1;
  while (cols[c] < col && c < nc - 1) ++c;
  double x0 = cols[c - 1];
  double cf = constrain01((col - x0) / (cols[c] - x0));
  if (rows.size() == 1) {
    double y0 = values[c - 1];
    return cf * (values[c] - y0) + y0;
  }
  std::size_t r = 1;
  while (rows[r] < row && r < rows.size() - 1) ++r;
  x0 = rows[r - 1];
  double rf = constrain01((row - x0) / (rows[r] - x0));
  const double* lo = &values[(r - 1) * nc];
  const double* hi = &values[r * nc];
  double col1 = rf * hi[c - 1] + (1.0 - rf) * lo[c - 1];
  double col2 = rf * hi[c] + (1.0 - rf) * lo[c];
  return cf * (col2 - col1) + col1;
}

double Table::lookup(double row, double col, double key) const {
  const std::size_t n = breakpoints.size();
  if (key <= breakpoints[0] || n == 1) return sub[0].lookup(row, col);
  if (key >= breakpoints[n - 1]) return sub[n - 1].lookup(row, col);
  std::size_t r = 1;
  while (breakpoints[r] < key) ++r;
  double x0 = breakpoints[r - 1];
  double factor = (key - x0) / (breakpoints[r] - x0);
  double y0 = sub[r - 1].lookup(row, col);
  return factor * (sub[r].lookup(row, col) - y0) + y0;
}

double Table::lookup_dim(const double* keys) const {
  switch (dim) {
    case 1:
      return lookup(keys[0]);
    case 2:
      return lookup(keys[0], keys[1]);
    default:
      return lookup(keys[0], keys[1], keys[2]);
  }
}

}  // namespace sortie
