// Parity with the JSBSim executable on JSBSim's own equations-of-motion decks: the NESC
// Atmos_02 tumbling brick (check_cases/NASA_EOM_2015, as shipped and with AB4 at 1 kHz) and the
// 3-hour ball orbit (scripts/ball.xml). `sortie run` must write the same header, the same
// records and every column within a fraction of that column's range in JSBSim's output.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "tests/support/csv.h"
#include "tests/support/reference.h"

namespace sortie::test {
namespace {

namespace fs = std::filesystem;

// Single-quoted for /bin/sh (built by appending: GCC 12 -O3 warns falsely on "'" + s + "'").
std::string quoted(const fs::path& p) {
  std::string q(1, '\'');
  q.append(p.string()).push_back('\'');
  return q;
}

// "exit 3", or "exit 139 = signal 11" for a crash.
std::string exit_text(int code) {
  std::string t = "exit " + std::to_string(code);
  if (code >= 128) t += " = signal " + std::to_string(code - 128);
  return t;
}

std::string tail(const std::string& s, std::size_t n = 3000) {
  return s.size() <= n ? s : "..." + s.substr(s.size() - n);
}

struct Deck {
  std::string name;
  // (link name in the run root, target) pairs: the run root mirrors a JSBSim root.
  std::vector<std::pair<std::string, fs::path>> links;
  std::string args;           // sortie run arguments besides --root
  std::string output;         // file the run writes (JSBSim: relative to --root)
  fs::path expected;          // JSBSim's output
  double range_fraction = 0;  // tolerance as a fraction of the column's range in `expected`
};

fs::path jsbsim_ref() { return reference_dir() / "jsbsim"; }

Deck eom_deck(const std::string& name, const std::string& script, const std::string& output,
              const std::string& expected) {
  const fs::path eom = jsbsim_ref() / "check_cases" / "NASA_EOM_2015";
  // 1e-6 of each column's range: the house parity tolerance for JSBSim output.
  return {name,
          {{"aircraft", eom / "aircraft"}, {"scripts", eom / "scripts"}},
          "--script=" + script,
          output,
          jsbsim_ref() / "outputs" / "Atmos_02" / expected,
          1e-6};
}

Deck eom_shipped() {
  return eom_deck("Atmos_02_shipped", "scripts/Atmos_02.xml", "Atmos_02_JSBSim.csv",
                  "Atmos_02_JSBSim_default_dt0.01.csv");
}

// outputs/Atmos_02/Atmos_02_ab4.xml is a script for the NASA_EOM_2015 root (it uses aircraft
// brick, reset_Atmos_02) that sets all four integrators to AB4 and dt to 0.001 s.
Deck eom_ab4() {
  const fs::path script = jsbsim_ref() / "outputs" / "Atmos_02" / "Atmos_02_ab4.xml";
  return eom_deck("Atmos_02_ab4", quoted(script), "Atmos_02_JSBSim_AB4_1kHz.csv",
                  "Atmos_02_JSBSim_AB4_1kHz.csv");
}

Deck ball() {
  const fs::path j = jsbsim_ref();
  Deck d{"ball",
         {},
         "--script=scripts/ball.xml --logdirectivefile=data_output/reference_1hz.xml",
         "reference.csv",
         j / "outputs" / "ball" / "reference.csv",
         // 1e-4 of the range: a 3-hour orbit at dt 0.01 s amplifies round-off differences.
         1e-4};
  for (const char* dir : {"aircraft", "engine", "systems", "scripts", "data_output"})
    d.links.emplace_back(dir, j / dir);
  return d;
}

struct DeckRun {
  CommandResult result;
  fs::path root;
  std::string command;
};

// Runs a deck from a fresh temp dir that mirrors the JSBSim root through symlinks and is also
// the working directory, so JSBSim-style relative output names (relative to --root) and
// cwd-relative ones both land in the temp dir; ../shared/reference is never written.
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

// Tolerance for one column. A column that is constant in JSBSim's output, or only round-off
// noise on a physically zero quantity (the ball's latitude 1e-14 deg, v 1e-11 ft/s, p 1e-20
// rad/s, n-pilot-z 0; the brick's ECEF z 0), has no meaningful range: it gets an absolute floor
// about 1000x above that noise, by unit. Any other column only 1e-12 of its own magnitude.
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
                        double fraction) {
  double max_abs = 0.0;
  for (double v : expected)
    if (std::isfinite(v)) max_abs = std::max(max_abs, std::abs(v));
  const double floor = std::max(noise_floor(name), 1e-12 * max_abs);
  return std::max(fraction * column_range(expected), floor);
}

// Angles in degrees that span a full turn wrap at +-180 or 0/360: compare them modulo 360.
bool wraps(const std::string& name, const std::vector<double>& expected) {
  const bool degrees = name.find("-deg") != std::string::npos ||
                       name.find("_deg_") != std::string::npos || name.ends_with("_deg");
  return degrees && name.find("_deg_s") == std::string::npos && column_range(expected) > 180.0;
}

double column_deviation(const std::vector<double>& a, const std::vector<double>& e, bool wrap,
                        std::size_t& where) {
  double worst = 0.0;
  for (std::size_t i = 0; i < std::min(a.size(), e.size()); ++i) {
    double d = wrapped_difference(a[i], e[i], wrap ? 360.0 : 0.0);
    if (std::isnan(d))
      d = std::isnan(a[i]) && std::isnan(e[i]) ? 0.0 : std::numeric_limits<double>::infinity();
    if (d > worst) {
      worst = d;
      where = i;
    }
  }
  return worst;
}

void compare_outputs(const Deck& d, const Table& out, const Table& ref) {
  EXPECT_EQ(out.header_line, ref.header_line) << d.name << ": header differs from " << ref.source;
  ASSERT_EQ(out.rows(), ref.rows()) << d.name << ": record count differs from " << ref.source;
  ASSERT_EQ(out.names.size(), ref.names.size()) << d.name;
  ASSERT_FALSE(ref.names.empty());
  const auto& t_out = out.columns[0];
  const auto& t_ref = ref.columns[0];
  for (std::size_t i = 0; i < ref.rows(); ++i)
    ASSERT_NEAR(t_out[i], t_ref[i], 1e-12 * std::max(1.0, t_ref[i]))
        << d.name << ": Time of record " << i << " differs";
  for (std::size_t c = 1; c < ref.names.size(); ++c) {
    const std::string& name = ref.names[c];
    const double tol = column_tolerance(name, ref.columns[c], d.range_fraction);
    std::size_t i = 0;
    const double dev =
        column_deviation(out.columns[c], ref.columns[c], wraps(name, ref.columns[c]), i);
    std::ostringstream os;
    os.precision(17);
    os << d.name << " " << name << ": |error| " << dev << " > " << tol << " (" << d.range_fraction
       << " of JSBSim's range " << column_range(ref.columns[c]) << ") at t = " << t_ref[i]
       << " s: sortie " << out.columns[c][i] << ", JSBSim " << ref.columns[c][i];
    EXPECT_LE(dev, tol) << os.str();
  }
}

void check_parity(const Deck& d) {
  ASSERT_TRUE(fs::exists(d.expected)) << d.name << ": JSBSim output missing: " << d.expected;
  const DeckRun run = run_deck(d);
  ASSERT_FALSE(run.root.empty());
  ASSERT_EQ(run.result.exit_code, 0)
      << d.name << ": `" << run.command << "` failed (" << exit_text(run.result.exit_code) << "):\n"
      << tail(run.result.output);
  const fs::path out_file = run.root / d.output;
  ASSERT_TRUE(fs::exists(out_file)) << d.name << ": no output " << out_file << "\n"
                                    << tail(run.result.output);
  compare_outputs(d, read_csv(out_file), read_csv(d.expected));
  if (!::testing::Test::HasFailure()) fs::remove_all(run.root);
}

TEST(JsbsimParityEom, Atmos02AsShipped) { check_parity(eom_shipped()); }

TEST(JsbsimParityEom, Atmos02Ab4At1kHz) { check_parity(eom_ab4()); }

TEST(JsbsimParityEom, BallOrbitThreeHours) { check_parity(ball()); }

// The JSBSim executable dies with SIGFPE at t = 0 on this deck (zero airspeed divides by zero
// with FP traps on; outputs/Atmos_02/README.md). Sortie must run it to the end with finite output.
TEST(JsbsimParityEom, SurvivesZeroAirspeed) {
  const Deck d = eom_shipped();
  const DeckRun run = run_deck(d);
  ASSERT_FALSE(run.root.empty());
  ASSERT_LT(run.result.exit_code, 128)
      << d.name << ": killed by signal " << run.result.exit_code - 128 << "\n"
      << tail(run.result.output);
  ASSERT_EQ(run.result.exit_code, 0) << d.name << ": `" << run.command << "`:\n"
                                     << tail(run.result.output);
  const fs::path out_file = run.root / d.output;
  ASSERT_TRUE(fs::exists(out_file)) << d.name << ": no output " << out_file;
  const Table out = read_csv(out_file);
  EXPECT_EQ(out.rows(), 301u) << d.name << ": 0..30 s at 10 Hz";
  for (std::size_t c = 0; c < out.names.size(); ++c)
    for (std::size_t i = 0; i < out.rows(); ++i)
      ASSERT_TRUE(std::isfinite(out.columns[c][i]))
          << d.name << " " << out.names[c] << " is " << out.columns[c][i] << " at record " << i;
  if (!HasFailure()) fs::remove_all(run.root);
}

}  // namespace
}  // namespace sortie::test
