// <pointmass> <form shape=...>: the shape's own inertia (JSBSim's
// FGMassBalance::PointMass::CalculateShapeInertia) adds to the parallel-axis term, and follows
// the point mass's weight when a script sets it. Decks are written inline here.
#include <gtest/gtest.h>

#include <string>

#include "libfdm/parse/error.h"
#include "libfdm/sim/simulation.h"
#include "tests/support/reference.h"

namespace sortie {
namespace {

constexpr double kSlugToLb = 32.174049;  // JSBSim's slugtolb

// A point mass of `w` lbs at the empty CG (no parallel-axis term) with the given <form>.
std::filesystem::path deck(const std::string& tag, const std::string& form, double w = 100.0) {
  const auto root = test::make_temp_dir("pm_" + tag);
  test::write_file(root / "aircraft" / "pm" / "pm.xml",
                   "<fdm_config name=\"pm\">\n"
                   "<metrics><wingarea unit=\"FT2\">1</wingarea><wingspan unit=\"FT\">1</wingspan>"
                   "<chord unit=\"FT\">1</chord></metrics>\n"
                   "<mass_balance><ixx unit=\"SLUG*FT2\">10</ixx><iyy unit=\"SLUG*FT2\">20</iyy>"
                   "<izz unit=\"SLUG*FT2\">30</izz><emptywt unit=\"LBS\">1000</emptywt>"
                   "<location name=\"CG\" unit=\"IN\"><x>0</x><y>0</y><z>0</z></location>\n"
                   "<pointmass name=\"p\">" +
                       form + "<weight unit=\"LBS\">" + std::to_string(w) +
                       "</weight><location unit=\"IN\"><x>0</x><y>0</y><z>0</z></location>"
                       "</pointmass>\n"
                       "</mass_balance>\n"
                       "</fdm_config>\n");
  test::write_file(root / "aircraft" / "pm" / "ic.xml",
                   "<initialize name=\"ic\"><altitude unit=\"FT\">5000</altitude>"
                   "<ubody unit=\"FT/SEC\">100</ubody></initialize>\n");
  return root;
}

struct Moments {
  double ixx, iyy, izz;
};

Moments moments(const std::filesystem::path& root, std::optional<double> weight = {}) {
  RunOptions o;
  o.root = root;
  o.aircraft = "pm";
  o.initfile = "ic";
  o.outputs = false;
  Simulation sim = Simulation::load(o);
  const auto& p = sim.model().props;
  if (weight) sim.set_property(*p.find("inertia/pointmass-weight-lbs"), *weight);
  sim.run_ic();
  const auto& v = sim.state().v;
  return {v[*p.find("inertia/ixx-slugs_ft2")], v[*p.find("inertia/iyy-slugs_ft2")],
          v[*p.find("inertia/izz-slugs_ft2")]};
}

// Closed forms for 100 lbs (m = 100 / 32.174049 slug), r = 2 ft, l = 6 ft; the empty inertia
// (10, 20, 30) adds unchanged since the point sits at the empty CG. Tolerance: rounding only.
TEST(LoadPointMass, TubeInertia) {
  const double m = 100.0 / kSlugToLb, r = 2.0, l = 6.0;
  const Moments j = moments(deck("tube",
                                 "<form shape=\"tube\"><radius unit=\"FT\">2</radius>"
                                 "<length unit=\"IN\">72</length></form>"));
  EXPECT_NEAR(j.ixx, 10.0 + m * r * r, 1e-9);
  EXPECT_NEAR(j.iyy, 20.0 + m * (6 * r * r + l * l) / 12.0, 1e-9);
  EXPECT_NEAR(j.izz, 30.0 + m * (6 * r * r + l * l) / 12.0, 1e-9);
}

TEST(LoadPointMass, CylinderSphereBall) {
  const double m = 100.0 / kSlugToLb, r = 2.0, l = 6.0;
  const Moments c = moments(deck("cyl",
                                 "<form shape=\"cylinder\"><radius unit=\"FT\">2</radius>"
                                 "<length unit=\"FT\">6</length></form>"));
  EXPECT_NEAR(c.ixx, 10.0 + m * r * r / 2.0, 1e-9);
  EXPECT_NEAR(c.iyy, 20.0 + m * (3 * r * r + l * l) / 12.0, 1e-9);
  const Moments s =
      moments(deck("sph", "<form shape=\"sphere\"><radius unit=\"M\">0.6096</radius></form>"));
  const double rs = 0.6096 * 3.2808399;  // JSBSim's M->FT factor, not the exact 1/0.3048
  EXPECT_NEAR(s.ixx, 10.0 + 2.0 * m * rs * rs / 3.0, 1e-9);
  EXPECT_NEAR(s.izz, 30.0 + 2.0 * m * rs * rs / 3.0, 1e-9);
  const Moments b =
      moments(deck("ball", "<form shape=\"ball\"><radius unit=\"FT\">2</radius></form>"));
  EXPECT_NEAR(b.iyy, 20.0 + 2.0 * m * r * r / 5.0, 1e-9);
}

// JSBSim recomputes the shape inertia when the weight is set (SetPointMassWeight).
TEST(LoadPointMass, ShapeInertiaFollowsWeight) {
  const Moments j =
      moments(deck("w", "<form shape=\"ball\"><radius unit=\"FT\">2</radius></form>"), 250.0);
  EXPECT_NEAR(j.ixx, 10.0 + 2.0 * (250.0 / kSlugToLb) * 4.0 / 5.0, 1e-9);
}

TEST(LoadPointMass, UnknownShapeFailsAtItsLine) {
  try {
    moments(deck("bad", "<form shape=\"cone\"><radius unit=\"FT\">2</radius></form>"));
    FAIL() << "no error";
  } catch (const LoadError& e) {
    EXPECT_EQ(e.where().line, 4);  // the <form> line
    EXPECT_NE(std::string(e.what()).find("cone"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace sortie
