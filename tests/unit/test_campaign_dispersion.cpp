// Model-file dispersion attributes (libfdm/model/dispersion.h): recorded at load with nominal, D
// and unit converted like the number; the consumer reads a hidden slot that holds the nominal, so
// that `sortie run` flies the nominal and a campaign disperses by writing the slot.
#include <gtest/gtest.h>

#include "campaign/spec.h"
#include "campaign/worker.h"
#include "libfdm/model/dispersion.h"
#include "libfdm/sim/simulation.h"
#include "tests/support/reference.h"

namespace sortie {
namespace {

std::filesystem::path data() { return test::source_dir() / "tests" / "data" / "campaign"; }

Simulation load_ball() {
  RunOptions o;
  o.root = data();
  o.script = "scripts/ball.xml";
  o.outputs = false;
  return Simulation::load(o);
}

TEST(ModelDispersion, RecordedWithUnitsConverted) {
  const Simulation sim = load_ball();
  const auto& d = sim.model().props.dispersibles();
  ASSERT_EQ(d.size(), 3u);  // ixx, emptywt, the drag coefficient <value>
  EXPECT_EQ(d[0].element, "mass_balance/ixx");
  EXPECT_EQ(d[0].origin.line, 14);
  EXPECT_DOUBLE_EQ(d[0].nominal, 3.6);
  EXPECT_DOUBLE_EQ(d[0].dispersion, 0.4);
  EXPECT_EQ(d[1].type, "uniform");
  // 1 slug and D = 0.05 slug in lbs (JSBSim's table: 1 slug = 32.174049 lbs).
  EXPECT_NEAR(d[1].nominal, 32.174049, 1e-6);
  EXPECT_NEAR(d[1].dispersion, 0.05 * 32.174049, 1e-7);
  EXPECT_EQ(d[2].element, "function/value");
  // The slots hold the nominal: an unmodified run flies the nominal model.
  for (const auto& x : d) EXPECT_EQ(sim.state().v[x.slot], x.nominal);
}

TEST(ModelDispersion, WritingTheSlotChangesTheModel) {
  Simulation sim = load_ball();
  const auto& d = sim.model().props.dispersibles();
  const auto snap = sim.snapshot();
  const PropId ixx = *sim.model().props.find("inertia/ixx-slugs_ft2");
  const PropId w = *sim.model().props.find("inertia/weight-lbs");
  sim.run_ic();
  EXPECT_DOUBLE_EQ(sim.state().v[ixx], 3.6);
  sim.restore(snap);
  sim.set_property(d[0].slot, 5.0);
  sim.set_property(d[1].slot, 40.0);
  sim.run_ic();
  EXPECT_DOUBLE_EQ(sim.state().v[ixx], 5.0);
  EXPECT_DOUBLE_EQ(sim.state().v[w], 40.0);
}

TEST(ModelDispersion, UnknownTypeFailsAtItsLine) {
  const Element el =
      parse_xml_string("<r>\n<ixx dispersion=\"1\" type=\"gauss\">3</ixx></r>", "m.xml");
  PropertyRegistry props;
  try {
    dispersed_slot(props, el.children[0], "x", 3.0, "");
    FAIL() << "no error";
  } catch (const LoadError& e) {
    EXPECT_EQ(e.where().line, 2);
    EXPECT_NE(std::string(e.what()).find("unknown dispersion type"), std::string::npos);
  }
}

TEST(ModelDispersion, CampaignDrawsJsbsimDistributions) {
  // gaussian: D is one sigma around the nominal; uniform: nominal +- D.
  const auto spec = campaign::parse_campaign_file(data() / "ball.xml");
  const campaign::Worker w(spec);
  const auto& p = w.parameters();
  ASSERT_GE(p.size(), 5u);
  EXPECT_EQ(p[0].dist.kind, campaign::DistKind::kNormal);
  EXPECT_DOUBLE_EQ(p[0].dist.sigma, 0.4);
  EXPECT_EQ(p[1].dist.kind, campaign::DistKind::kUniform);
  EXPECT_NEAR(p[1].dist.hi - p[1].dist.lo, 2 * 0.05 * 32.174049, 1e-7);
  EXPECT_EQ(p[3].target, campaign::Parameter::Target::kIcElement);  // altitudeMSL in launch.xml
  EXPECT_DOUBLE_EQ(p[3].nominal, 3000.0);
}

}  // namespace
}  // namespace sortie
