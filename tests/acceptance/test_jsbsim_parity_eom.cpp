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

#include "tests/support/deck.h"

namespace sortie::test {
namespace {

namespace fs = std::filesystem;

fs::path jsbsim_ref() { return reference_dir() / "jsbsim"; }

Deck eom_deck(const std::string& name, const std::string& script, const std::string& output,
              const std::string& expected) {
  const fs::path eom = jsbsim_ref() / "check_cases" / "NASA_EOM_2015";
  // 1e-6 of each column's range: the house parity tolerance for JSBSim output.
  return {name,
          {{"aircraft", eom / "aircraft"}, {"scripts", eom / "scripts"}},
          "--script=" + script,
          {{output, jsbsim_ref() / "outputs" / "Atmos_02" / expected}}};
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
  return {"ball",
          jsbsim_root_links(),
          "--script=scripts/ball.xml --logdirectivefile=data_output/reference_1hz.xml",
          {{"reference.csv", j / "outputs" / "ball" / "reference.csv"}}};
}

// 1e-6 of each column's range for the brick: the house parity tolerance for JSBSim output;
// 1e-4 for the ball: a 3-hour orbit at dt 0.01 s amplifies round-off differences.
constexpr Tolerance kBrick{1e-6, 0.0, true};
constexpr Tolerance kBall{1e-4, 0.0, true};

TEST(JsbsimParityEom, Atmos02AsShipped) { check_parity(eom_shipped(), kBrick); }

TEST(JsbsimParityEom, Atmos02Ab4At1kHz) { check_parity(eom_ab4(), kBrick); }

TEST(JsbsimParityEom, BallOrbitThreeHours) { check_parity(ball(), kBall); }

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
  const fs::path out_file = run.root / d.outputs.front().first;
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
