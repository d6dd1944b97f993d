// The statistics of the report generator (reports/stats.py) against closed forms: the Wilson
// interval, Spearman's rank correlation with ties, the 95% ellipse, the DKW band, modes.
// Runs Debian's /usr/bin/python3 on the module, as `sortie report` does.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "tests/support/reference.h"

namespace {

using namespace sortie::test;

constexpr const char* kProbe = R"PY(
import sys
sys.path.insert(0, sys.argv[1])
import numpy as np, stats
out = {}
out["w0_lo"], out["w0_hi"] = stats.wilson(0, 10)[1:]
out["w5_lo"], out["w5_hi"] = stats.wilson(5, 5)[1:]
out["rho_cubic"] = stats.spearman(np.arange(10.0), np.arange(10.0) ** 3)[0]
out["rho_reversed"] = stats.spearman(np.arange(10.0), -np.exp(np.arange(10.0)))[0]
out["rho_ties"] = stats.spearman(np.array([1.0, 2, 2, 3]), np.array([1.0, 2, 3, 4]))[0]
out["rho_nan_n"] = stats.spearman(np.array([1.0, np.nan, 3, 4, 5]), np.array([2.0, 1, np.nan, 4, 5]))[1]
a, b = 6 ** 0.5, 1.5 ** 0.5
_, _, axes, angle = stats.ellipse(np.array([a, -a, 0, 0]), np.array([0, 0, b, -b]))
out["ell_major"], out["ell_minor"], out["ell_angle"] = axes[0], axes[1], abs(angle) % 180
out["dkw100"] = stats.dkw_epsilon(100)
out["wn"], out["zeta"], out["period"], out["thalf"] = stats.mode(complex(-1, 2))
for k, v in out.items():
    print(k, repr(float(v)))
)PY";

std::map<std::string, double> probe() {
  const auto dir = make_temp_dir("report_stats");
  std::ofstream(dir / "probe.py") << kProbe;
  auto r = run_command("/usr/bin/python3 probe.py " + (source_dir() / "reports").string(), dir);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  std::map<std::string, double> v;
  std::istringstream in(r.output);
  std::string key;
  for (double x; in >> key >> x;) v[key] = x;
  return v;
}

}  // namespace

TEST(ReportStats, MatchClosedForms) {
  auto v = probe();
  const double z2 = 1.959963984540054 * 1.959963984540054;
  // Wilson (1927): k = 0 gives [0, z^2 / (n + z^2)]; k = n gives [n / (n + z^2), 1].
  EXPECT_NEAR(v["w0_lo"], 0.0, 1e-12);
  EXPECT_NEAR(v["w0_hi"], z2 / (10 + z2), 1e-12);
  EXPECT_NEAR(v["w5_lo"], 5 / (5 + z2), 1e-12);
  EXPECT_NEAR(v["w5_hi"], 1.0, 1e-12);
  // Rank correlation is +1/-1 for any monotone relation; with x ties (1, 2, 2, 3) against
  // (1, 2, 3, 4) the average ranks give 3/sqrt(10); NaN pairs are dropped (3 of 5 remain).
  EXPECT_NEAR(v["rho_cubic"], 1.0, 1e-12);
  EXPECT_NEAR(v["rho_reversed"], -1.0, 1e-12);
  EXPECT_NEAR(v["rho_ties"], 3.0 / std::sqrt(10.0), 1e-12);
  EXPECT_EQ(v["rho_nan_n"], 3.0);
  // Four points (+-a, 0), (0, +-b) with a^2 = 6, b^2 = 1.5 have sample variances 4 and 1:
  // the 95% ellipse's semi-axes are sqrt(5.991 x 4) and sqrt(5.991), major along x.
  EXPECT_NEAR(v["ell_major"], std::sqrt(5.991464547107979 * 4), 1e-9);
  EXPECT_NEAR(v["ell_minor"], std::sqrt(5.991464547107979), 1e-9);
  EXPECT_NEAR(std::fmod(v["ell_angle"], 180.0), 0.0, 1e-6);
  // DKW: sqrt(ln(2 / 0.05) / (2 n)).
  EXPECT_NEAR(v["dkw100"], std::sqrt(std::log(40.0) / 200.0), 1e-12);
  // -1 +- 2j: wn = sqrt(5), zeta = 1/sqrt(5), period 2 pi / 2, time to half ln 2 / 1.
  EXPECT_NEAR(v["wn"], std::sqrt(5.0), 1e-12);
  EXPECT_NEAR(v["zeta"], 1 / std::sqrt(5.0), 1e-12);
  EXPECT_NEAR(v["period"], M_PI, 1e-12);
  EXPECT_NEAR(v["thalf"], std::log(2.0), 1e-12);
}
