// JSBSim's trim modes expressed as trim specifications.
#include <cmath>
#include <stdexcept>

#include "trim/trim.h"

namespace sortie::trim {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

bool defined(const Model& m, const std::string& name) {
  auto id = m.props.find(name);
  return id && m.props.info(*id).defined;
}

// One variable for fcs/throttle-cmd-norm, its [n] siblings following it: JSBSim's trim moves
// every engine's throttle together, and separate throttles leave udot underdetermined.
Variable throttle_variable(const Model& m) {
  Variable v{"fcs/throttle-cmd-norm", 0.0, 1.0, {}, {}};
  if (!defined(m, v.name))
    throw std::invalid_argument("trim: the model defines no fcs/throttle-cmd-norm");
  for (int i = 1; i < 16; ++i) {
    const std::string name = "fcs/throttle-cmd-norm[" + std::to_string(i) + "]";
    if (defined(m, name)) v.also.push_back(name);
  }
  return v;
}

void add_longitudinal(const Model& m, const State& base, TrimSpec& s, const char* pitch) {
  s.variables.push_back(throttle_variable(m));
  s.variables.push_back({pitch, -1.0, 1.0, {}, {}});
  s.variables.push_back({"alpha", -10.0 * kDeg, 30.0 * kDeg, {}, {}});
  s.variables.push_back({"theta", -80.0 * kDeg, 80.0 * kDeg, {}, {}});
  s.targets.push_back({"udot", 0.0, 1e-5});
  s.targets.push_back({"wdot", 0.0, 1e-5});
  s.targets.push_back({"qdot", 0.0, 1e-6});
  s.targets.push_back({"flight-path/gamma-rad", base.v[m.s.gamma], 1e-8});
}

void add_lateral(TrimSpec& s) {
  s.variables.push_back({"fcs/aileron-cmd-norm", -1.0, 1.0, {}, {}});
  s.variables.push_back({"fcs/rudder-cmd-norm", -1.0, 1.0, {}, {}});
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
  s.variables.push_back({"altitude", h - 20.0, h + 20.0, {}, {}});
  s.variables.push_back({"theta", -20.0 * kDeg, 20.0 * kDeg, {}, {}});
  s.variables.push_back({"phi", -20.0 * kDeg, 20.0 * kDeg, {}, {}});
  s.targets.push_back({"wdot", 0.0, 1e-5});
  s.targets.push_back({"qdot", 0.0, 1e-6});
  s.targets.push_back({"pdot", 0.0, 1e-6});
}

double gravity(const Model& m, const State& base) {
  return base.v[m.s.gravity] > 0.0 ? base.v[m.s.gravity] : 32.174;
}

}  // namespace

TrimSpec preset(const Model& m, const State& base, const std::string& mode, double target_nlf) {
  TrimSpec s;
  const double g = gravity(m, base);
  const double vt = base.v[m.s.vt];
  const char* elevator = "fcs/elevator-cmd-norm";
  if (mode == "longitudinal") {
    add_longitudinal(m, base, s, elevator);
    s.phi = 0.0;
  } else if (mode == "full") {
    add_longitudinal(m, base, s, elevator);
    add_lateral(s);
    s.variables.push_back({"phi", -80.0 * kDeg, 80.0 * kDeg, {}, {}});
  } else if (mode == "pullup") {
    add_longitudinal(m, base, s, elevator);
    s.phi = 0.0;
    s.thetadot = vt > 0.0 ? g * (target_nlf - 1.0) / vt : 0.0;
  } else if (mode == "turn") {
    if (!(target_nlf >= 1.0)) throw std::invalid_argument("trim: turn needs targetNlf >= 1");
    add_longitudinal(m, base, s, elevator);
    add_lateral(s);
    s.variables.push_back({"beta", -20.0 * kDeg, 20.0 * kDeg, {}, {}});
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

TrimSpec jsbsim_preset(const Model& m, const State& base, int mode, double target_nlf) {
  TrimSpec s;
  const double g = gravity(m, base);
  const double vt = base.v[m.s.vt];
  const double phi = base.v[m.s.phi];
  // JSBSim trims fcs/pitch-trim-cmd-norm, which not every FCS reads: the elevator command here.
  const char* pitch = "fcs/elevator-cmd-norm";
  switch (mode) {
    case 0:  // longitudinal: wdot/alpha, udot/throttle, qdot/pitch trim; the IC's bank kept
      add_longitudinal(m, base, s, pitch);
      s.phi = phi;
      break;
    case 1:  // full (and custom): plus vdot/phi (IC phi +-30 deg), pdot/aileron, rdot/rudder
    case 4:
      add_longitudinal(m, base, s, pitch);
      add_lateral(s);
      s.variables.push_back({"phi", phi - 30.0 * kDeg, phi + 30.0 * kDeg, {}, {}});
      break;
    case 3:  // pullup: FGTrim::setupPullup's pitch rate for the target load factor
      add_longitudinal(m, base, s, pitch);
      s.phi = phi;
      s.thetadot = vt > 0.0 ? g * (target_nlf - std::cos(base.v[m.s.gamma])) / vt : 0.0;
      break;
    case 5:  // turn: vdot/beta (+-30 deg), the IC's bank, FGTrim::updateRates' turn rate
      add_longitudinal(m, base, s, pitch);
      add_lateral(s);
      s.variables.push_back({"beta", -30.0 * kDeg, 30.0 * kDeg, {}, {}});
      s.phi = phi;
      if (std::abs(phi) > 0.001 && std::abs(phi) < 1.56 && vt > 0.0)
        s.psidot = g * std::tan(phi) / vt;
      break;
    case 2:  // ground: resting on the gear
      add_ground(m, base, s);
      break;
    default:
      throw std::invalid_argument("trim: unknown JSBSim trim mode " + std::to_string(mode));
  }
  return s;
}

}  // namespace sortie::trim
