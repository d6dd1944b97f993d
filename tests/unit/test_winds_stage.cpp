// The winds stage inside whole runs (JSBSim's ball from the reference tree): the air-relative
// velocity and rates the aero sees are the body's less the total wind and the turbulence
// rotation, and a run's turbulence is a pure function of its seed.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "libfdm/sim/simulation.h"
#include "tests/support/reference.h"

namespace sortie {
namespace {

Simulation ball(std::vector<std::pair<std::string, double>> props) {
  RunOptions o;
  o.root = test::reference_dir() / "jsbsim";
  o.aircraft = "ball";
  o.initfile = "reset01";
  o.outputs = false;
  o.end_time = 2.0;
  o.properties = {{"atmosphere/turbulence/milspec/severity", 6.0},
                  {"atmosphere/turbulence/milspec/windspeed_at_20ft_AGL-fps", 40.0},
                  {"atmosphere/turb-type", 4.0}};
  for (auto& p : props) o.properties.push_back(p);
  return Simulation::load(o);
}

// Velocities/angles of every frame of a 2 s run.
std::vector<double> trace(Simulation& sim) {
  const CoreSlots& k = sim.model().s;
  std::vector<double> out;
  sim.run_ic();
  while (sim.step())
    for (PropId id : {k.u_aero, k.v_aero, k.w_aero, k.p_aero, k.q_aero, k.r_aero, k.qbar})
      out.push_back(sim.state().v[static_cast<std::size_t>(id)]);
  return out;
}

TEST(WindsStage, AeroSeesBodyMotionLessTotalWindAndTurbulenceRates) {
  Simulation sim = ball({});
  const CoreSlots& k = sim.model().s;
  auto& v = sim.state().v;
  auto at = [&](PropId id) { return v[static_cast<std::size_t>(id)]; };
  sim.run_ic();
  v[static_cast<std::size_t>(k.wind_north)] = 20.0;  // after the IC, which sets the wind
  double max_p_turb = 0.0, max_turb = 0.0;
  for (int i = 0; i < 240 && sim.step(); ++i) {
    // Rates: FGAuxiliary's vAeroPQR = vPQR - TurbPQR, exactly.
    ASSERT_EQ(at(k.p_aero), at(k.p) - at(k.p_turb));
    ASSERT_EQ(at(k.q_aero), at(k.q) - at(k.q_turb));
    ASSERT_EQ(at(k.r_aero), at(k.r) - at(k.r_turb));
    // Velocity: |v_ned - total wind| is the airspeed, whatever the attitude (a rotation).
    const Eigen::Vector3d air(at(k.v_north) - at(k.total_wind_north),
                              at(k.v_east) - at(k.total_wind_east),
                              at(k.v_down) - at(k.total_wind_down));
    ASSERT_NEAR(air.norm(), at(k.vt), 1e-9 * at(k.vt));
    // The total is steady + turbulence (no gusts here).
    ASSERT_DOUBLE_EQ(at(k.total_wind_north), 20.0 + at(k.turb_north));
    max_p_turb = std::max(max_p_turb, std::abs(at(k.p_turb)));
    max_turb = std::max(max_turb, std::abs(at(k.turb_down)));
  }
  EXPECT_GT(max_p_turb, 0.0);  // the turbulence really was on
  EXPECT_GT(max_turb, 1.0);    // [ft/s], severe turbulence at 10,000 ft (sigma ~ 23 ft/s)
}

TEST(WindsStage, RunsRepeatFromTheirSeedAndDifferAcrossSeeds) {
  Simulation a = ball({}), b = ball({});
  const std::vector<double> ta = trace(a);
  ASSERT_FALSE(ta.empty());
  EXPECT_EQ(trace(b), ta);
  Simulation c = ball({{"simulation/randomseed", 17.0}});
  Simulation d = ball({{"atmosphere/randomseed", 17.0}});
  const std::vector<double> tc = trace(c);
  EXPECT_NE(tc, ta);
  EXPECT_EQ(trace(d), tc);  // the same seed by either property: the same turbulence
}

// Campaign runs key their turbulence with the run's seed (State::stream_run) beside the seed
// property: two runs with the same simulation/randomseed draw different turbulence, the same
// run twice (or restored from a snapshot) the same, and a plain run keys with 0.
TEST(WindsStage, CampaignRunsDrawTheirOwnTurbulence) {
  Simulation a = ball({});
  const std::vector<double> plain = trace(a);
  Simulation b = ball({});
  const Simulation::Snapshot snap = b.snapshot();
  b.state().stream_run = 0x1234'5678'9abcULL;
  const std::vector<double> run1 = trace(b);
  EXPECT_NE(run1, plain);
  b.restore(snap);
  b.state().stream_run = 0x1234'5678'9abcULL;
  EXPECT_EQ(trace(b), run1);  // the same run again: bit for bit
  b.restore(snap);
  b.state().stream_run = 0x1234'5678'9abdULL;
  EXPECT_NE(trace(b), run1);  // another run
  b.restore(snap);
  EXPECT_EQ(trace(b), plain);  // outside a campaign: JSBSim's seed semantics alone
}

}  // namespace
}  // namespace sortie
