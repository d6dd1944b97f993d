// JSBSim's linearization (FGLinearization with FGStateSpace) on libfdm: see linearize.h.
#include <cmath>
#include <stdexcept>

#include "libfdm/sim/dynamics.h"
#include "libfdm/sim/propulsion_run.h"
#include "libfdm/sim/simulation.h"
#include "linearize/linearize.h"

namespace sortie::lin {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kStep = 1e-4;  // FGStateSpace::linearize's h

constexpr const char* kNames[] = {"Vt", "Alpha", "Theta", "Q",        "Beta",      "Phi",
                                  "P",  "Psi",   "R",     "Latitude", "Longitude", "Alt"};
constexpr const char* kUnits[] = {"ft/s",  "rad", "rad",   "rad/s", "rad", "rad",
                                  "rad/s", "rad", "rad/s", "rad",   "rad", "ft"};
constexpr const char* kInputs[] = {"fcs/throttle-cmd-norm", "fcs/aileron-cmd-norm",
                                   "fcs/elevator-cmd-norm", "fcs/rudder-cmd-norm"};

class Scheme {
 public:
  Scheme(const Model& m, const State& point, const InitialConditions& ic, const IcEnvironment& env)
      : m_(m), work_(point), ic_(ic), env_(env) {
    for (const char* n : kInputs) {
      auto id = m.props.find(n);
      if (!id) throw std::invalid_argument(std::string("linearize: the model has no ") + n);
      inputs_.push_back(*id);
    }
    for (std::size_t i = 1; i < m.propulsion.engines.size(); ++i)
      if (auto id = m.props.find("fcs/throttle-cmd-norm[" + std::to_string(i) + "]"))
        throttles_.push_back(*id);
  }

  // FGStateSpace's Component::get of state i on the evaluated state.
  double get_x(int i) const {
    const auto& v = work_.v;
    const CoreSlots& k = m_.s;
    const PropId ids[] = {k.vt, k.alpha, k.theta, k.q,          k.beta,   k.phi,
                          k.p,  k.psi,   k.r,     k.lat_gc_rad, k.lon_rad};
    if (i < 11) return v[ids[i]];
    return v[k.radius] - sea_level_radius_gc(v[k.lat_gc_rad]);  // JSBSim's altitude ASL
  }
  const State& state() const { return work_; }
  double get_u(int i) const { return work_.v[inputs_[static_cast<std::size_t>(i)]]; }
  double deriv(int i) const { return detail::flight_rates(m_, work_)[static_cast<std::size_t>(i)]; }

  // Component::set: the IC setters JSBSim's components call.
  void set_x(int i, double val) {
    InitialConditions& c = ic_;
    switch (i) {
      case 0:
        c.set_vt_fps(val);
        break;
      case 1: {
        const double beta_deg = c.beta_rad * 180.0 / kPi;  // JSBSim passes degrees as radians
        const double psi = c.psi_rad(), theta = c.theta_rad();
        c.set_alpha_rad(val);
        c.set_beta_rad(beta_deg);
        c.set_euler_rad(2, psi);
        c.set_euler_rad(1, theta);
        break;
      }
      case 2:
        c.set_gamma_rad(val - c.alpha_rad);
        break;
      case 4: {
        const double psi = c.psi_rad();
        c.set_beta_rad(val);
        c.set_euler_rad(2, psi);
        break;
      }
      case 5:
        c.set_euler_rad(0, val);
        break;
      case 7:
        c.set_euler_rad(2, val);
        break;
      case 3:
        c.pqr_rad_s[1] = val;
        break;
      case 6:
        c.pqr_rad_s[0] = val;
        break;
      case 8:
        c.pqr_rad_s[2] = val;
        break;
      case 9:
        c.set_lat_gc_rad(env_, val);
        break;
      case 10:
        c.set_lon_rad(env_, val);
        break;
      case 11:
        c.set_h_sl_ft(env_, val);
        break;
    }
  }
  void set_u(int i, double val) {
    work_.v[inputs_[static_cast<std::size_t>(i)]] = val;
    if (i == 0)
      for (PropId t : throttles_) work_.v[t] = val;
  }

  // FGStateSpace::run: initialize from the IC, engines running, then trim-mode frames with the
  // engines settled until the sum of the states stops changing.
  void run() {
    apply_initial_conditions(m_, ic_, work_);
    evaluate(m_, work_, Discrete::kSteady);  // FGFDMExec::Initialize runs once
    for (std::size_t n = 0; n < m_.propulsion.engines.size(); ++n)
      propulsion_init_running(m_, work_, static_cast<int>(n));
    double cost = state_sum();
    for (int i = 0; i < 1000; ++i) {
      evaluate(m_, work_, Discrete::kSteady);
      const double now = state_sum();
      if (std::abs(now - cost) < 2.220446049250313e-16) break;
      cost = now;
    }
  }
  void set_all_x(const std::vector<double>& x) {
    for (int i = 0; i < 12; ++i) set_x(i, x[static_cast<std::size_t>(i)]);
    run();
  }
  void set_all_u(const std::vector<double>& u) {
    for (int i = 0; i < 4; ++i) set_u(i, u[static_cast<std::size_t>(i)]);
    run();
  }

  // numericalJacobian with computeYDerivative: d(state-rate iY)/d(variable iX).
  Eigen::MatrixXd jacobian(bool inputs, const std::vector<double>& x0) {
    const int nx = inputs ? 4 : 12;
    Eigen::MatrixXd J(12, nx);
    auto set_all = [&] { inputs ? set_all_u(x0) : set_all_x(x0); };
    auto perturbed = [&](int ix, double dh, int iy) {
      set_all();
      const double cur = inputs ? get_u(ix) : get_x(ix);
      inputs ? set_u(ix, cur + dh) : set_x(ix, cur + dh);
      run();
      return deriv(iy);
    };
    for (int iy = 0; iy < 12; ++iy)
      for (int ix = 0; ix < nx; ++ix) {
        const double f1 = perturbed(ix, kStep, iy), f2 = perturbed(ix, 2 * kStep, iy);
        const double fn1 = perturbed(ix, -kStep, iy), fn2 = perturbed(ix, -2 * kStep, iy);
        double d1 = f1 - fn1, d2 = f2 - fn2;
        if (!inputs && std::string(kUnits[ix]) == "rad") {
          while (d1 > kPi) d1 -= 2 * kPi;
          if (d1 < -kPi) d1 += 2 * kPi;
          if (d2 > kPi) d2 -= 2 * kPi;
          if (d2 < -kPi) d2 += 2 * kPi;
        }
        J(iy, ix) = (8 * d1 - d2) / (12 * kStep);
        set_all();
      }
    return J;
  }

 private:
  double state_sum() const {
    double s = 0.0;
    for (int i = 0; i < 12; ++i) s += get_x(i);
    return s;
  }
  double sea_level_radius_gc(double lat_gc) const {
    const double a = m_.planet.semimajor_ft, b = m_.planet.semiminor_ft;
    const double c = std::cos(lat_gc), s = std::sin(lat_gc);
    return a * b / std::sqrt(b * b * c * c + a * a * s * s);
  }

  const Model& m_;
  State work_;
  InitialConditions ic_;
  const IcEnvironment& env_;
  std::vector<PropId> inputs_, throttles_;
};

}  // namespace

StateSpace jsbsim_linearize(const Model& m, const State& point, const InitialConditions& ic,
                            const IcEnvironment& env, State* after) {
  Scheme s(m, point, ic, env);
  std::vector<double> x0(12), u0(4);
  for (int i = 0; i < 12; ++i) x0[static_cast<std::size_t>(i)] = s.get_x(i);
  for (int i = 0; i < 4; ++i) u0[static_cast<std::size_t>(i)] = s.get_u(i);
  StateSpace ss;
  ss.name = m.name;
  for (int i = 0; i < 12; ++i) {
    ss.states.push_back(kNames[i]);
    ss.state_units.push_back(kUnits[i]);
  }
  for (const char* n : kInputs) {
    ss.inputs.push_back(n);
    ss.input_units.push_back("norm");
  }
  ss.outputs = ss.states;
  ss.output_units = ss.state_units;
  ss.x0 = Eigen::Map<Eigen::VectorXd>(x0.data(), 12);
  ss.u0 = Eigen::Map<Eigen::VectorXd>(u0.data(), 4);
  ss.y0 = ss.x0;
  ss.A = s.jacobian(false, x0);
  ss.B = s.jacobian(true, u0);
  ss.C = Eigen::MatrixXd::Identity(12, 12);
  ss.D = Eigen::MatrixXd::Zero(12, 4);
  if (after) *after = s.state();
  return ss;
}

}  // namespace sortie::lin
