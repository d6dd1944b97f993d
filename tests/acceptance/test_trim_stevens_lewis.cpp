// The five trims of Stevens, Lewis & Johnson Table 3.6-3 (three CG positions in level flight at
// 502 ft/s and sea level, a 0.3 rad/s coordinated turn, a 0.3 rad/s pull-up) on the bundled
// aircraft/f16-stevens-lewis, against ../shared/reference/stevens-lewis-f16/
// archimedes_trim_cases_table_3.6-3.yaml. Tolerances are the issue's: alpha 1e-3 rad, throttle
// 1e-3, elevator 1e-2 deg; aileron 1e-2 deg and rudder 1e-1 deg as archimedes checks them.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <sstream>

#include "libfdm/sim/simulation.h"
#include "tests/support/reference.h"
#include "trim/trim.h"

namespace {

using namespace sortie;

using Case = std::map<std::string, double>;

// The cases file is a flat list of "- name:" blocks with "key: number  # comment" lines.
std::map<std::string, Case> read_cases(const std::filesystem::path& file) {
  std::ifstream in(file);
  EXPECT_TRUE(in.good()) << file;
  std::map<std::string, Case> out;
  std::string line, current;
  while (std::getline(in, line)) {
    if (auto h = line.find('#'); h != std::string::npos) line.erase(h);
    const auto colon = line.find(':');
    if (colon == std::string::npos) continue;
    std::string key = line.substr(0, colon), value = line.substr(colon + 1);
    key.erase(0, key.find_first_not_of(" -"));
    value.erase(0, value.find_first_not_of(' '));
    value.erase(value.find_last_not_of(" \r") + 1);
    if (key == "name") {
      current = value;
      continue;
    }
    std::istringstream vs(value);
    double x;
    if (!current.empty() && (vs >> x)) out[current][key] = x;
  }
  return out;
}

trim::TrimSpec f16_spec(const Case& c) {
  trim::TrimSpec s;
  s.vt_fps = c.at("vt");
  s.h_sl_ft = c.at("alt");
  s.psi = 0.0;
  s.variables = {{"fcs/throttle-cmd-norm", 0.0, 1.2, 0.5, {}},
                 {"fcs/elevator-cmd-norm", -1.0, 1.0, 0.0, {}},
                 {"fcs/aileron-cmd-norm", -1.0, 1.0, 0.0, {}},
                 {"fcs/rudder-cmd-norm", -1.0, 1.0, 0.0, {}},
                 {"alpha", -0.17, 0.78, 0.05, {}},
                 {"beta", -0.5, 0.5, 0.0, {}},
                 {"theta", -1.5, 1.5, 0.05, {}}};
  // The engine in steady state (propulsion/engine/steady = 1, the model's default): power =
  // TGEAR(throttle), the book's trim condition PDOT = 0.
  s.targets = {{"udot", 0.0, 1e-6},
               {"vdot", 0.0, 1e-6},
               {"wdot", 0.0, 1e-6},
               {"pdot", 0.0, 1e-7},
               {"qdot", 0.0, 1e-7},
               {"rdot", 0.0, 1e-7},
               {"flight-path/gamma-rad", c.at("gamma") * 3.14159265358979323846 / 180.0, 1e-9}};
  s.thetadot = c.at("pitch_rate");
  s.psidot = c.at("turn_rate");
  s.phidot = c.at("roll_rate");
  if (s.psidot != 0.0) {
    // Coordinated turn: bank free, no body side force (Ny = 0).
    s.variables.push_back({"phi", -1.55, 1.55, 1.0, {}});
    s.targets.push_back({"accelerations/Ny", 0.0, 1e-9});
  } else {
    s.phi = 0.0;
  }
  return s;
}

double value_of(const trim::TrimResult& r, const std::string& name) {
  for (const auto& [n, v] : r.variables)
    if (n == name) return v;
  ADD_FAILURE() << "no variable " << name;
  return 0.0;
}

TEST(TrimStevensLewis, Table363) {
  const auto cases = read_cases(test::reference_dir() / "stevens-lewis-f16" /
                                "archimedes_trim_cases_table_3.6-3.yaml");
  ASSERT_EQ(cases.size(), 5u);
  RunOptions o;
  o.root = test::source_dir();
  o.aircraft = "f16-stevens-lewis";
  o.outputs = false;
  Simulation sim = Simulation::load(o);
  sim.run_ic();
  for (const auto& [name, c] : cases) {
    SCOPED_TRACE(name);
    State base = sim.state();
    base.v[*sim.model().props.find("aero/xcg-norm")] = c.at("xcg");
    const trim::TrimResult r = trim::solve(sim.model(), base, f16_spec(c));
    ASSERT_TRUE(r.converged) << r.reason;
    EXPECT_NEAR(value_of(r, "alpha"), c.at("alpha"), 1e-3);
    EXPECT_NEAR(value_of(r, "fcs/throttle-cmd-norm"), c.at("throttle"), 1e-3);
    EXPECT_NEAR(value_of(r, "fcs/elevator-cmd-norm") * 25.0, c.at("elevator"), 1e-2);
    EXPECT_NEAR(value_of(r, "fcs/aileron-cmd-norm") * 21.5, c.at("aileron"), 1e-2);
    EXPECT_NEAR(value_of(r, "fcs/rudder-cmd-norm") * 30.0, c.at("rudder"), 1e-1);
    EXPECT_NEAR(value_of(r, "beta"), c.at("beta"), 1e-3);
    for (const auto& [t, res] : r.residuals) EXPECT_LT(std::abs(res), 1e-5) << t;
    EXPECT_LT(r.seconds, 2.0);
  }
}

}  // namespace
