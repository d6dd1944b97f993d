// The bundled abort capsule (aircraft/abort_capsule) flies its study script
// (campaigns/scripts/abort_capsule.xml) from release to impact, and the script's monthly
// reference atmosphere reaches the atmosphere model.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "tests/support/csv.h"
#include "tests/support/reference.h"

namespace {

namespace fs = std::filesystem;
using namespace sortie::test;

constexpr const char* kDirective = R"(<?xml version="1.0"?>
<output name="capsule.csv" type="CSV" rate="10">
  <property> position/h-sl-ft </property>
  <property> velocities/vt-fps </property>
  <property> velocities/h-dot-fps </property>
  <property> atmosphere/delta-T </property>
  <property> atmosphere/rho-slugs_ft3 </property>
  <property> accelerations/gravity-ft_sec2 </property>
</output>
)";

struct Flight {
  CommandResult result;
  Table csv;
};

Flight fly() {
  const fs::path out = make_temp_dir("capsule");
  std::ofstream(out / "directive.xml") << kDirective;
  Flight f;
  f.result = run_command(sortie_exe().string() + " run --root=" + source_dir().string() +
                             " --script=campaigns/scripts/abort_capsule.xml --logdirectivefile=" +
                             (out / "directive.xml").string() + " --output-dir=" + out.string(),
                         out);
  if (f.result.exit_code == 0) f.csv = read_csv(out / "capsule.csv");
  return f;
}

const Flight& flight() {
  static const Flight f = fly();  // one 380 s flight (0.5 s wall) shared by the tests below
  return f;
}

const std::vector<double>& col(const std::string& p) {
  return flight().csv.column("/fdm/jsbsim/" + p);
}

}  // namespace

TEST(BundledCapsule, LoadsAndFliesFromReleaseToImpact) {
  const auto& r = flight().result;
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("terminated"), std::string::npos) << r.output;  // the impact event
  const auto& t = flight().csv.column("Time");
  const auto& h = col("position/h-sl-ft");
  EXPECT_GT(t.back(), 300.0);  // a descent under canopies, not a crash early in the run
  EXPECT_LT(h.back(), 10.0);   // last 10 Hz sample within 0.1 s of impact at about 31 ft/s
}

// On the mains near the surface the capsule is at its terminal speed: weight = drag,
// V = sqrt(2 m g / (rho (CdS_mains + CA S))) with CdS 11,000 ft^2, CA 0.85 at Mach 0.03 and
// S = 12.0 m^2 (aircraft/abort_capsule/abort_capsule.xml). The remaining deceleration as the
// air thickens is below 0.05%; 0.3% allows for it and the output sampling.
TEST(BundledCapsule, DescendsAtTheTerminalSpeedOfItsMains) {
  ASSERT_EQ(flight().result.exit_code, 0) << flight().result.output;
  const double mass_slug = 5560.0 / 14.59390294;
  const double cds = 11000.0 + 0.85 * 12.0 * 10.7639104;
  const double rho = col("atmosphere/rho-slugs_ft3").back();
  const double g = col("accelerations/gravity-ft_sec2").back();
  const double v_terminal = std::sqrt(2.0 * mass_slug * g / (rho * cds));
  EXPECT_NEAR(col("velocities/vt-fps").back(), v_terminal, 0.003 * v_terminal);
  EXPECT_NEAR(v_terminal, 31.1, 0.3);  // the 31 ft/s Apollo descent rate the mains are sized for
}

// The script writes the July column of its table to atmosphere/delta-T: at release from the
// altitude x month table (30,000 ft: 13 K = 23.4 R), and in each 2,500 ft band of the descent
// the table at mid-band, e.g. 17,500-20,000 ft: between 10,000 ft (23.4 R) and 20,000 ft
// (21.6 R) at 18,750 ft, 21.825 R; 2,500-5,000 ft at 3,750 ft: 23.4 R.
TEST(BundledCapsule, MonthlyAtmosphereFollowsTheTable) {
  ASSERT_EQ(flight().result.exit_code, 0) << flight().result.output;
  const auto& t = flight().csv.column("Time");
  const auto& h = col("position/h-sl-ft");
  const auto& hdot = col("velocities/h-dot-fps");
  const auto& dT = col("atmosphere/delta-T");
  int checked = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    const bool released = t[i] > 0.0 && t[i] < 1.0;
    const bool band_19k = hdot[i] < 0 && h[i] < 19900 && h[i] > 17600;
    const bool band_4k = hdot[i] < 0 && h[i] < 4900 && h[i] > 2600;
    if (!released && !band_19k && !band_4k) continue;
    EXPECT_NEAR(dT[i], band_19k ? 21.825 : 23.4, 1e-9) << "t=" << t[i] << " h=" << h[i];
    checked += band_19k || band_4k;
  }
  EXPECT_GT(checked, 20);
  // And the atmosphere used it: density at the last sample is the ideal gas at 23.4 R above
  // the standard temperature with the standard sea-level pressure (ISA lapse over < 10 ft;
  // 2e-5 covers the rounding of the constants, against the 4.5% that 23.4 R makes).
  const double T = 518.67 - 0.00356616 * h.back() + 23.4;
  const double p = 2116.22 * std::pow(1.0 - 6.87559e-6 * h.back(), 5.25588);
  EXPECT_NEAR(col("atmosphere/rho-slugs_ft3").back(), p / (1716.557 * T), 2e-5 * 0.00227);
}
