// Linear-model parity with JSBSim (issue 4): the 737 of 737_cruise_steady_turn_linearize,
// trimmed in its turn as do_simple_trim does, linearized as do_linearization does (JSBSim's
// 12 states and 4 command inputs), against JSBSim's outputs/<script>/737_lin.sce: eigenvalues
// within 2%, A and B element-wise within 2% wherever the element exceeds 1e-3 of its column's
// largest.
//
// Round-off is left out where JSBSim's own numbers are nothing else: nothing in the model
// depends on longitude (gravity and atmosphere are axisymmetric), so JSBSim's Longitude column
// (largest |element| 4e-10) and the zero eigenvalue it leaves (4e-12 1/s) are its 4-point
// quotient's round-off (8 eps |f| / 12h ~ 1e-10 with h = 1e-4); columns whose largest element
// is below 1e-8 and eigenvalues below 1e-9 1/s are compared in absolute terms instead.
//
// Our own linearize() (central differences of the true derivative about the trimmed state,
// attitude held while an angle of attack or sideslip is perturbed) answers a different question
// than JSBSim's scheme, whose FGInitialCondition setters re-derive theta and psi for each
// perturbation (a sideslip step keeps the flight path: Alt-dot/Beta 0 in JSBSim, -vt sin(phi)
// = -375 ft/s/rad with the attitude held) and which starts from a re-set attitude (theta
// 1.551 deg, the trim's is 1.823 deg). The second test shows both against JSBSim; measured
// (2026-12-16) the central-difference model differs beyond 2% only in A(1,5), A(1,6), A(12,6)
// (sideslip and bank steps: attitude held vs flight path held), A(6,4), A(6,9) (phi-dot from
// q and r at theta 1.823 vs 1.551 deg), A(12,1) (JSBSim's re-set point descends at 0.27 deg, so
// its Alt-dot moves with Vt) and A(1,10) (a latitude step at constant radial altitude in
// JSBSim, constant height above the ellipsoid here); B is within 2% (its throttle column since
// linearize() settles the turbine spools, B737ThrottleColumn); its eigenvalues are within 1.1%
// of JSBSim's except the spiral-like -2.83e-3 (2.4%).
#include <gtest/gtest.h>

#include <algorithm>
#include <complex>
#include <cstdio>
#include <fstream>
#include <regex>
#include <sstream>

#include "libfdm/sim/simulation.h"
#include "linearize/linearize.h"
#include "tests/support/reference.h"
#include "trim/jsbsim_classic.h"

namespace sortie::test {
namespace {

namespace fs = std::filesystem;

struct Sce {
  Eigen::MatrixXd A, B;
};

// The numbers after "syslin(": A (12 x 12), then B (12 x 4), row by row.
Sce read_sce(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  const auto at = text.find("syslin");
  EXPECT_NE(at, std::string::npos) << file;
  const std::string tail = text.substr(at == std::string::npos ? 0 : at);
  std::vector<double> v;
  const std::regex num(R"([-+]?\d\.\d+e[-+]\d+)");
  for (auto it = std::sregex_iterator(tail.begin(), tail.end(), num); it != std::sregex_iterator();
       ++it)
    v.push_back(std::stod(it->str()));
  Sce s{Eigen::MatrixXd::Zero(12, 12), Eigen::MatrixXd::Zero(12, 4)};
  if (v.size() < 192) {
    ADD_FAILURE() << file << ": " << v.size() << " numbers after syslin";
    return s;
  }
  for (int i = 0; i < 12; ++i) {
    for (int j = 0; j < 12; ++j) s.A(i, j) = v[static_cast<std::size_t>(12 * i + j)];
    for (int j = 0; j < 4; ++j) s.B(i, j) = v[static_cast<std::size_t>(144 + 4 * i + j)];
  }
  return s;
}

// The script's trimmed 737 (JSBSim's classic turn trim, as do_simple_trim = 5).
// JSBSim's state set: linearize() without the FCS states it carries by default (the 737's
// stateful FCS components would add rows JSBSim's 737_lin.sce does not have).
lin::Selection jsbsim_states() {
  lin::Selection sel;
  sel.fcs_states = false;
  return sel;
}

struct Trimmed {
  Simulation sim;
  State state;
};

Trimmed trimmed_737() {
  RunOptions o;
  o.root = reference_dir() / "jsbsim";
  o.script = "scripts/737_cruise_steady_turn_linearize.xml";
  o.outputs = false;
  Simulation sim = Simulation::load(o);
  sim.run_ic();
  while (sim.state().t < 0.05) sim.step();  // the first event starts the engines
  const trim::ClassicResult r =
      trim::classic_trim(sim.model(), sim.state(), sim.initial_conditions(), 5);
  EXPECT_TRUE(r.converged) << r.reason;
  return {std::move(sim), r.state};
}

struct Mismatch {
  int count = 0;
  double worst = 0.0;
  std::string where;
};

// Element-wise, relative to JSBSim, where |J(i,j)| > 1e-3 max_i |J(i,j)|; round-off columns
// (largest below 1e-8) absolutely within 1e-8.
Mismatch compare(const char* name, const Eigen::MatrixXd& jsb, const Eigen::MatrixXd& ours,
                 double tol) {
  Mismatch m;
  for (int j = 0; j < jsb.cols(); ++j) {
    const double col_max = jsb.col(j).cwiseAbs().maxCoeff();
    for (int i = 0; i < jsb.rows(); ++i) {
      double err = 0.0;
      if (col_max < 1e-8)
        err = std::abs(ours(i, j) - jsb(i, j)) > 1e-8 ? 1.0 : 0.0;
      else if (std::abs(jsb(i, j)) > 1e-3 * col_max)
        err = std::abs(ours(i, j) - jsb(i, j)) / std::abs(jsb(i, j));
      if (err > m.worst) m.worst = err;
      if (err > tol) {
        ++m.count;
        std::ostringstream os;
        os << " " << name << "(" << i + 1 << "," << j + 1 << ") JSBSim " << jsb(i, j) << " ours "
           << ours(i, j) << ";";
        m.where += os.str();
      }
    }
  }
  return m;
}

// Each JSBSim eigenvalue has one of ours within 2% (absolutely within 1e-9 1/s below that).
int eigen_mismatches(const Eigen::MatrixXd& jsb, const Eigen::MatrixXd& ours, double tol,
                     std::string& where) {
  const Eigen::VectorXcd ej = jsb.eigenvalues(), eo = ours.eigenvalues();
  int bad = 0;
  for (int i = 0; i < ej.size(); ++i) {
    double best = 1e300;
    for (int k = 0; k < eo.size(); ++k) best = std::min(best, std::abs(eo[k] - ej[i]));
    const bool ok = std::abs(ej[i]) < 1e-9 ? best < 1e-9 : best <= tol * std::abs(ej[i]);
    if (!ok) {
      ++bad;
      std::ostringstream os;
      os << " " << ej[i] << " (nearest off by " << best << ");";
      where += os.str();
    }
  }
  return bad;
}

const fs::path kJsbsimSce =
    reference_dir() / "jsbsim/outputs/737_cruise_steady_turn_linearize/737_lin.sce";

TEST(LinearizeJsbsimParity, B737SteadyTurnDoLinearization) {
  Trimmed t = trimmed_737();
  const Model& m = t.sim.model();
  const lin::StateSpace ss =
      lin::jsbsim_linearize(m, t.state, t.sim.initial_conditions(), t.sim.ic_environment());
  const Sce jsb = read_sce(kJsbsimSce);
  const Mismatch a = compare("A", jsb.A, ss.A, 0.02);
  const Mismatch b = compare("B", jsb.B, ss.B, 0.02);
  std::printf("do_linearization scheme: A worst %.2e, B worst %.2e (relative)\n", a.worst, b.worst);
  EXPECT_EQ(a.count, 0) << a.where;
  EXPECT_EQ(b.count, 0) << b.where;
  std::string where;
  EXPECT_EQ(eigen_mismatches(jsb.A, ss.A, 0.02, where), 0) << where;
}

// Both methods side by side. The central-difference model must keep JSBSim's oscillatory modes
// (short period, phugoid, Dutch roll) within 2%: those do not depend on which attitude angles a
// perturbation holds. Its element differences are printed, not asserted (see the top).
TEST(LinearizeJsbsimParity, B737SteadyTurnCentralDifferencesVsJsbsim) {
  Trimmed t = trimmed_737();
  const lin::StateSpace ours = lin::linearize(t.sim.model(), t.state, jsbsim_states());
  const Sce jsb = read_sce(kJsbsimSce);
  const Mismatch a = compare("A", jsb.A, ours.A, 0.02);
  const Mismatch b = compare("B", jsb.B, ours.B, 0.02);
  std::printf("linearize() vs JSBSim: %d A and %d B elements off by more than 2%%:%s%s\n", a.count,
              b.count, a.where.c_str(), b.where.c_str());
  const Eigen::VectorXcd ej = jsb.A.eigenvalues(), eo = ours.A.eigenvalues();
  int oscillatory = 0;
  for (int i = 0; i < ej.size(); ++i) {
    double best = 1e300;
    for (int k = 0; k < eo.size(); ++k) best = std::min(best, std::abs(eo[k] - ej[i]));
    std::printf("  JSBSim eigenvalue %+.6e %+.6ei: nearest of ours off by %.2e\n", ej[i].real(),
                ej[i].imag(), best);
    if (std::abs(ej[i].imag()) > 1e-6) {
      ++oscillatory;
      EXPECT_LE(best, 0.02 * std::abs(ej[i])) << "mode " << ej[i];
    }
  }
  EXPECT_EQ(oscillatory, 6);  // three complex pairs
}

// The throttle column of linearize()'s B (issue 4): JSBSim settles its engines at every
// perturbed point, and so does linearize() for turbines (Selection::settle_spools: N1/N2 slew
// at a bounded rate, so their small-signal response is immediate), with the throttle step
// applied to both engines as JSBSim's throttle input is. Every element JSBSim's column has
// above 1e-3 of its largest (Vt-dot alone, 10.39 ft/s^2) within 2%, and the pitch rows
// JSBSim prints (alpha-dot -5.07e-4 1/s, q-dot 9.42e-3 rad/s^2) of the same sign within 5%
// (the two schemes linearize about slightly different attitudes, see the top). Measured:
// Vt-dot 10.38736 (JSBSim 10.38732), alpha-dot -5.06697e-4 (-5.06701e-4), q-dot 9.233e-3 (2.0%).
// Holding the spools instead (settle_spools = false) leaves the column at zero.
TEST(LinearizeJsbsimParity, B737ThrottleColumn) {
  Trimmed t = trimmed_737();
  const Model& m = t.sim.model();
  const lin::StateSpace ours = lin::linearize(m, t.state, jsbsim_states());
  const Sce jsb = read_sce(kJsbsimSce);
  ASSERT_EQ(ours.inputs[0], "fcs/throttle-cmd-norm");
  const Eigen::VectorXd bj = jsb.B.col(0), bo = ours.B.col(0);
  for (int i = 0; i < 12; ++i)
    std::printf("  B(%2d,1) JSBSim %+.6e ours %+.6e\n", i + 1, bj[i], bo[i]);
  const Mismatch b = compare("B", bj, bo, 0.02);
  EXPECT_EQ(b.count, 0) << b.where;
  for (int i : {1, 3}) {  // alpha-dot, q-dot
    EXPECT_GT(bo[i] * bj[i], 0.0) << "row " << i + 1;
    EXPECT_NEAR(bo[i], bj[i], 0.05 * std::abs(bj[i])) << "row " << i + 1;
  }
  lin::Selection held = jsbsim_states();
  held.settle_spools = false;
  EXPECT_EQ(lin::linearize(m, t.state, held).B.col(0).cwiseAbs().maxCoeff(), 0.0);
}

}  // namespace
}  // namespace sortie::test
