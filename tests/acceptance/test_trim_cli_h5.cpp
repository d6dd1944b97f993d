// HDF5 outputs of `sortie trim --sweep` and `sortie linearize --h5` on the bundled Stevens &
// Lewis F-16, read back with the HDF5 C API and compared with the CSV / JSON the same commands
// print: equal to the CSV's 12 significant digits, bit-equal to the JSON's %.17g doubles. The
// sweep's 100 ft/s point cannot be trimmed (alpha and the elevator at their bounds) and must be
// marked failed with its reason.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "campaign/hdf5_util.h"
#include "tests/support/reference.h"

namespace {

using namespace sortie::test;
namespace h5 = sortie::campaign::h5;

std::string base_cmd(const char* sub) {
  return sortie_exe().string() + " " + sub + " --root=" + source_dir().string() +
         " --aircraft=f16-stevens-lewis --spec=aircraft/f16-stevens-lewis/trim-level.xml";
}

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

struct Csv {
  std::vector<std::string> names;
  std::vector<std::vector<double>> rows;
  std::vector<std::string> reasons;
};

// The sweep CSV: numeric fields, then the quoted reason last.
Csv read_sweep_csv(const std::string& text) {
  Csv c;
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);
  std::istringstream h(line);
  for (std::string f; std::getline(h, f, ',');) c.names.push_back(f);
  while (std::getline(in, line)) {
    const auto q = line.find(",\"");
    std::istringstream fields(line.substr(0, q));
    std::vector<double> row;
    for (std::string f; std::getline(fields, f, ',');)
      row.push_back(std::strtod(f.c_str(), nullptr));
    c.rows.push_back(row);
    c.reasons.push_back(line.substr(q + 2, line.size() - q - 3));
  }
  return c;
}

std::vector<double> read_doubles(hid_t f, const std::string& name) {
  const auto d = h5::dims(f, name.c_str());
  std::size_t n = 1;
  for (auto x : d) n *= x;
  std::vector<double> v(n);
  h5::read_array(f, name.c_str(), H5T_NATIVE_DOUBLE, v.data());
  return v;
}

// 12 significant digits, as the CSV prints.
void expect_printed(double h5value, double csv, const std::string& what) {
  EXPECT_LE(std::abs(h5value - csv), 1e-11 * std::abs(h5value)) << what;
}

TEST(TrimSweepH5, MatchesCsvAndMarksFailedPoint) {
  const auto dir = make_temp_dir("trim_sweep_h5");
  const std::string cmd = base_cmd("trim") + " --sweep=vt=100:500:200 --sweep-output=";
  const auto rc = run_command(cmd + (dir / "s.csv").string(), source_dir());
  const auto rh = run_command(cmd + (dir / "s.h5").string(), source_dir());
  EXPECT_EQ(rc.exit_code, 1) << rc.output;  // one point fails
  EXPECT_EQ(rh.exit_code, 1) << rh.output;
  const Csv csv = read_sweep_csv(slurp(dir / "s.csv"));
  ASSERT_EQ(csv.rows.size(), 3u);

  h5::Handle f(H5Fopen((dir / "s.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  ASSERT_GE(f.get(), 0);
  EXPECT_FALSE(h5::read_attr_string(f, "sortie_version").empty());
  EXPECT_NE(h5::read_attr_string(f, "command_line").find("--sweep=vt=100:500:200"),
            std::string::npos);
  EXPECT_EQ(h5::read_strings(f, "parameter_names"), std::vector<std::string>{"vt"});
  std::vector<std::uint8_t> ok(3);
  h5::read_array(f, "converged", H5T_NATIVE_UINT8, ok.data());
  EXPECT_EQ(ok, (std::vector<std::uint8_t>{0, 1, 1}));
  const auto reason = h5::read_strings(f, "reason");
  ASSERT_EQ(reason.size(), 3u);
  EXPECT_NE(reason[0].find("alpha=upper"), std::string::npos) << reason[0];
  EXPECT_EQ(reason[0], csv.reasons[0]);
  EXPECT_TRUE(reason[1].empty() && reason[2].empty());

  int compared = 0;
  const auto vars = h5::read_strings(f, "variable_names");
  const auto res = h5::read_strings(f, "residual_names");
  EXPECT_EQ(vars.size(), 7u);
  for (std::size_t c = 0; c < csv.names.size(); ++c) {
    const std::string& n = csv.names[c];
    std::string path;
    if (n == "vt") path = "parameters/vt";
    if (std::find(vars.begin(), vars.end(), n) != vars.end()) path = "variables/" + n;
    if (n.rfind("residual:", 0) == 0) path = "residuals/" + n.substr(9);
    if (path.empty()) continue;
    const auto col = read_doubles(f, path);
    ASSERT_EQ(col.size(), 3u) << path;
    for (std::size_t r = 0; r < 3; ++r) expect_printed(col[r], csv.rows[r][c], path);
    ++compared;
  }
  EXPECT_EQ(compared, static_cast<int>(1 + vars.size() + res.size()));
  EXPECT_EQ(h5::read_attr_string(h5::object(f, "parameters/vt"), "units"), "ft/s");
  EXPECT_EQ(h5::read_attr_string(h5::object(f, "variables/alpha"), "units"), "rad");
  EXPECT_EQ(h5::read_attr_string(h5::object(f, "residuals/udot"), "units"), "ft/s^2");
}

// The numbers of a JSON array following `key` (nested arrays flattened, null -> NaN).
std::vector<double> json_numbers(const std::string& json, const std::string& key,
                                 std::size_t from = 0) {
  auto p = json.find("\"" + key + "\": [", from);
  EXPECT_NE(p, std::string::npos) << key;
  std::vector<double> out;
  if (p == std::string::npos) return out;
  p = json.find('[', p);
  int depth = 0;
  for (; p < json.size(); ++p) {
    const char ch = json[p];
    if (ch == '[') ++depth;
    if (ch == ']' && --depth == 0) break;
    if (ch == 'n') out.push_back(NAN), p += 3;
    if (ch == '-' || (ch >= '0' && ch <= '9')) {
      char* end = nullptr;
      out.push_back(std::strtod(json.c_str() + p, &end));
      p = static_cast<std::size_t>(end - json.c_str()) - 1;
    }
  }
  return out;
}

// Every `"key": number` in the modes list, in order.
std::vector<double> json_mode_field(const std::string& json, const std::string& key) {
  std::vector<double> out;
  for (auto p = json.find("\"modes\"");
       (p = json.find("\"" + key + "\": ", p)) != std::string::npos;) {
    p += key.size() + 4;
    out.push_back(json.compare(p, 4, "null") == 0 ? NAN : std::strtod(json.c_str() + p, nullptr));
  }
  return out;
}

void expect_same(const std::vector<double>& a, const std::vector<double>& b, const char* what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!(std::isnan(a[i]) && std::isnan(b[i]))) {
      EXPECT_EQ(a[i], b[i]) << what << "[" << i << "]";
    }
}

TEST(LinearizeH5, MatchesJson) {
  const auto dir = make_temp_dir("linearize_h5");
  const auto r = run_command(base_cmd("linearize") + " --json --h5=" + (dir / "f16.h5").string(),
                             source_dir());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string& j = r.output;
  h5::Handle f(H5Fopen((dir / "f16.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  ASSERT_GE(f.get(), 0);
  const auto states = h5::read_strings(f, "states");
  ASSERT_EQ(states.size(), 12u);
  EXPECT_EQ(states[0], "Vt");
  EXPECT_EQ(h5::read_strings(f, "state_units")[0], "ft/s");
  EXPECT_EQ(h5::dims(f, "A"), (std::vector<hsize_t>{12, 12}));
  EXPECT_EQ(h5::dims(f, "B"), (std::vector<hsize_t>{12, 4}));
  for (const char* m : {"A", "B", "C", "D", "x0", "u0"})
    expect_same(read_doubles(f, m), json_numbers(j, m), m);
  expect_same(read_doubles(f, "modes/real"), json_mode_field(j, "real"), "real");
  expect_same(read_doubles(f, "modes/imag"), json_mode_field(j, "imag"), "imag");
  expect_same(read_doubles(f, "modes/damping"), json_mode_field(j, "damping"), "damping");
  expect_same(read_doubles(f, "modes/natural_frequency"), json_mode_field(j, "natural_frequency"),
              "natural_frequency");
  expect_same(read_doubles(f, "modes/period"), json_mode_field(j, "period"), "period");
  const auto names = h5::read_strings(f, "modes/name");
  EXPECT_GE(names.size(), 6u);  // 12 states: complex pairs once, real roots each
  EXPECT_EQ(names.size(), json_mode_field(j, "real").size());
  EXPECT_NE(std::find(names.begin(), names.end(), "short period"), names.end());
  EXPECT_NE(h5::read_attr_string(f, "command_line").find("--h5="), std::string::npos);
}

}  // namespace
