#include "tests/support/deck.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace sortie::test {

namespace fs = std::filesystem;

std::string quoted(const fs::path& p) {
  // Built by appending: GCC 12 -O3 warns falsely on "'" + s + "'".
  std::string q(1, '\'');
  q.append(p.string()).push_back('\'');
  return q;
}

std::string exit_text(int code) {
  std::string t = "exit " + std::to_string(code);
  if (code >= 128) t += " = signal " + std::to_string(code - 128);
  return t;
}

std::string tail(const std::string& s, std::size_t n) {
  return s.size() <= n ? s : "..." + s.substr(s.size() - n);
}

std::vector<std::pair<std::string, fs::path>> jsbsim_root_links() {
  const fs::path j = reference_dir() / "jsbsim";
  std::vector<std::pair<std::string, fs::path>> links;
  for (const char* dir : {"aircraft", "engine", "systems", "scripts", "data_output"})
    links.emplace_back(dir, j / dir);
  return links;
}

DeckRun run_deck(const Deck& d) {
  DeckRun run;
  const fs::path exe = sortie_exe();
  if (!fs::exists(exe)) {
    ADD_FAILURE() << d.name << ": sortie executable not found at " << exe;
    return run;
  }
  run.root = make_temp_dir("parity-" + d.name);
  for (const auto& [link, target] : d.links) {
    if (!fs::exists(target)) ADD_FAILURE() << d.name << ": reference missing: " << target;
    fs::create_directory_symlink(target, run.root / link);
  }
  run.command = quoted(exe) + " run " + d.args + " --root=" + quoted(run.root);
  run.result = run_command(run.command, run.root);
  return run;
}

namespace {

// A column that is constant in JSBSim's output, or only round-off noise on a physically zero
// quantity, has no meaningful range: it gets an absolute floor about 1000x above that noise.
double noise_floor(const std::string& name) {
  const auto has = [&](const char* s) { return name.find(s) != std::string::npos; };
  if (has("-deg") || name.ends_with("_deg")) return 1e-11;  // [deg], 4e-6 ft on the Earth
  if (has("rad_sec")) return 1e-12;                         // [rad/s]
  if (has("-fps")) return 1e-8;                             // [ft/s]
  if (has("ecef") || has("gePosition")) return 1e-5;        // [ft], 5e-13 of the Earth radius
  if (has("-norm")) return 1e-12;                           // [g]
  if (has("-lbs")) return 1e-9;                             // [lbf] or [lbf ft]
  return 0.0;
}

double column_tolerance(const std::string& name, const std::vector<double>& expected,
                        const Tolerance& tol) {
  double max_abs = 0.0;
  for (double v : expected)
    if (std::isfinite(v)) max_abs = std::max(max_abs, std::abs(v));
  double floor = std::max(tol.noise_floor ? noise_floor(name) : 0.0, 1e-12 * max_abs);
  const bool deg = name.find("-deg") != std::string::npos || name.ends_with("_deg");
  if (deg) floor = std::max(floor, tol.abs_floor_deg);
  if (name.find("rad_sec") != std::string::npos) floor = std::max(floor, tol.abs_floor_rad_s);
  return std::max(
      {tol.range_fraction * column_range(expected), tol.magnitude_fraction * max_abs, floor});
}

// Angles in degrees that span a full turn wrap at +-180 or 0/360: compare them modulo 360.
bool wraps(const std::string& name) {
  const bool degrees = name.find("-deg") != std::string::npos ||
                       name.find("_deg_") != std::string::npos || name.ends_with("_deg");
  return degrees && name.find("_deg_s") == std::string::npos &&
         name.find("deg_sec") == std::string::npos;
}

Table without_repeated_times(const Table& t) {
  Table r = t;
  if (t.rows() == 0) return r;
  const auto& time = t.columns[0];
  for (auto& c : r.columns) c.clear();
  for (std::size_t i = 0; i < t.rows(); ++i) {
    const bool repeated =
        (i > 0 && time[i] == time[i - 1]) || (i + 1 < t.rows() && time[i] == time[i + 1]);
    if (repeated) continue;
    for (std::size_t c = 0; c < t.columns.size(); ++c) r.columns[c].push_back(t.columns[c][i]);
  }
  return r;
}

}  // namespace

void compare_outputs(const std::string& label, const Table& out, const Table& ref_in,
                     const Tolerance& tol) {
  const Table ref = tol.drop_repeated_times ? without_repeated_times(ref_in) : ref_in;
  EXPECT_EQ(out.header_line, ref.header_line) << label << ": header differs from " << ref.source;
  ASSERT_EQ(out.rows(), ref.rows()) << label << ": record count differs from " << ref.source;
  ASSERT_EQ(out.names.size(), ref.names.size()) << label;
  ASSERT_FALSE(ref.names.empty());
  const auto& t_out = out.columns[0];
  const auto& t_ref = ref.columns[0];
  std::size_t last = 0;
  for (std::size_t i = 0; i < ref.rows(); ++i) {
    ASSERT_NEAR(t_out[i], t_ref[i], 1e-9 * std::max(1.0, std::abs(t_ref[i])))
        << label << ": Time of record " << i << " differs";
    if (t_ref[i] <= tol.t_max) last = i + 1;
  }
  for (std::size_t c = 1; c < ref.names.size(); ++c) {
    const std::string& name = ref.names[c];
    const std::vector<double> e(ref.columns[c].begin(), ref.columns[c].begin() + last);
    const double allowed = column_tolerance(name, e, tol);
    double worst = 0.0;
    std::size_t at = 0;
    for (std::size_t i = 0; i < last; ++i) {
      double d = wrapped_difference(out.columns[c][i], e[i], wraps(name) ? 360.0 : 0.0);
      if (std::isnan(d))
        d = std::isnan(out.columns[c][i]) && std::isnan(e[i])
                ? 0.0
                : std::numeric_limits<double>::infinity();
      if (d > worst) {
        worst = d;
        at = i;
      }
    }
    std::ostringstream os;
    os.precision(12);
    os << label << " " << name << ": |error| " << worst << " > " << allowed << " (range "
       << column_range(e) << ") at t = " << t_ref[at] << " s: sortie " << out.columns[c][at]
       << ", JSBSim " << e[at];
    EXPECT_LE(worst, allowed) << os.str();
  }
}

void check_parity(const Deck& d, const Tolerance& tol) {
  for (const auto& [file, expected] : d.outputs)
    ASSERT_TRUE(fs::exists(expected)) << d.name << ": JSBSim output missing: " << expected;
  const DeckRun run = run_deck(d);
  ASSERT_FALSE(run.root.empty());
  ASSERT_EQ(run.result.exit_code, 0)
      << d.name << ": `" << run.command << "` failed (" << exit_text(run.result.exit_code) << "):\n"
      << tail(run.result.output);
  for (const auto& [file, expected] : d.outputs) {
    const fs::path out_file = run.root / file;
    EXPECT_TRUE(fs::exists(out_file)) << d.name << ": no output " << out_file << "\n"
                                      << tail(run.result.output);
    if (fs::exists(out_file))
      compare_outputs(d.name + "/" + file, read_csv(out_file), read_csv(expected), tol);
  }
  if (!::testing::Test::HasFailure()) fs::remove_all(run.root);
}

}  // namespace sortie::test
