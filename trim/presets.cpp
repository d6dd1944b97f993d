// JSBSim's trim modes expressed as trim specifications.
#include <cmath>
#include <stdexcept>

#include "trim/trim.h"

namespace sortie::trim {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

// fcs/throttle-cmd-norm and its [n] siblings that the model defines.
std::vector<std::string> throttles(const Model& m) {
  std::vector<std::string> out;
  if (auto id = m.props.find("fcs/throttle-cmd-norm"); id && m.props.info(*id).defined)
    out.push_back("fcs/throttle-cmd-norm");
  for (int i = 1; i < 16; ++i) {
    const std::string name = "fcs/throttle-cmd-norm[" + std::to_string(i) + "]";
    if (auto id = m.props.find(name); id && m.props.info(*id).defined) out.push_back(name);
  }
  return out;
}

void add_longitudinal(const Model& m, const State& base, TrimSpec& s) {
  const auto thr = throttles(m);
  if (thr.empty()) throw std::invalid_argument("trim: the model defines no fcs/throttle-cmd-norm");
  for (const auto& t : thr) s.variables.push_back({t, 0.0, 1.0, {}});
  s.variables.push_back({"fcs/elevator-cmd-norm", -1.0, 1.0, {}});
  s.variables.push_back({"alpha", -10.0 * kDeg, 30.0 * kDeg, {}});
  s.variables.push_back({"theta", -80.0 * kDeg, 80.0 * kDeg, {}});
  s.targets.push_back({"udot", 0.0, 1e-5});
  s.targets.push_back({"wdot", 0.0, 1e-5});
  s.targets.push_back({"qdot", 0.0, 1e-6});
  s.targets.push_back({"flight-path/gamma-rad", base.v[m.s.gamma], 1e-8});
}

void add_lateral(TrimSpec& s, bool free_phi, bool free_beta) {
  s.variables.push_back({"fcs/aileron-cmd-norm", -1.0, 1.0, {}});
  s.variables.push_back({"fcs/rudder-cmd-norm", -1.0, 1.0, {}});
  if (free_phi) s.variables.push_back({"phi", -80.0 * kDeg, 80.0 * kDeg, {}});
  if (free_beta) s.variables.push_back({"beta", -20.0 * kDeg, 20.0 * kDeg, {}});
  s.targets.push_back({"vdot", 0.0, 1e-5});
  s.targets.push_back({"pdot", 0.0, 1e-6});
  s.targets.push_back({"rdot", 0.0, 1e-6});
}

// JSBSim's tGround: the aircraft resting on its gear, found by its height, pitch and roll
// (FGTrim pairs wdot/altitude, qdot/theta, pdot/phi); the ground friction holds the rest.
void add_ground(const Model& m, const State& base, TrimSpec& s) {
  if (m.ground.contacts.empty())
    throw std::invalid_argument("trim: the ground trim needs ground contacts");
  const double h = base.v[m.s.h_sl];
  s.variables.push_back({"altitude", h - 20.0, h + 20.0, {}});
  s.variables.push_back({"theta", -20.0 * kDeg, 20.0 * kDeg, {}});
  s.variables.push_back({"phi", -20.0 * kDeg, 20.0 * kDeg, {}});
  s.targets.push_back({"wdot", 0.0, 1e-5});
  s.targets.push_back({"qdot", 0.0, 1e-6});
  s.targets.push_back({"pdot", 0.0, 1e-6});
}

}  // namespace

TrimSpec preset(const Model& m, const State& base, const std::string& mode, double target_nlf) {
  TrimSpec s;
  const double g = base.v[m.s.gravity] > 0.0 ? base.v[m.s.gravity] : 32.174;
  const double vt = base.v[m.s.vt];
  if (mode == "longitudinal") {
    add_longitudinal(m, base, s);
    s.phi = 0.0;
  } else if (mode == "full") {
    add_longitudinal(m, base, s);
    add_lateral(s, true, false);
  } else if (mode == "pullup") {
    add_longitudinal(m, base, s);
    s.phi = 0.0;
    s.thetadot = vt > 0.0 ? g * (target_nlf - 1.0) / vt : 0.0;
  } else if (mode == "turn") {
    if (!(target_nlf >= 1.0)) throw std::invalid_argument("trim: turn needs targetNlf >= 1");
    add_longitudinal(m, base, s);
    add_lateral(s, false, true);
    s.phi = std::acos(1.0 / target_nlf);
    s.psidot = vt > 0.0 ? g * std::tan(*s.phi) / vt : 0.0;
  } else if (mode == "ground") {
    add_ground(m, base, s);
  } else {
    throw std::invalid_argument("trim: unknown mode \"" + mode +
                                "\" (longitudinal, full, pullup, turn, ground)");
  }
  return s;
}

}  // namespace sortie::trim
