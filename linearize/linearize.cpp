#include "linearize/linearize.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "libfdm/model/geodesy.h"
#include "libfdm/sim/dynamics.h"
#include "libfdm/sim/fcs_linear.h"
#include "libfdm/sim/frames.h"
#include "libfdm/sim/propulsion_run.h"

namespace sortie::lin {

namespace detail {

// Time derivatives of the flight states from an evaluated state.
std::array<double, 12> flight_rates(const Model& m, const State& s) {
  const auto& v = s.v;
  const CoreSlots& k = m.s;
  const double u = v[k.u_aero], vv = v[k.v_aero], w = v[k.w_aero];
  const double ud = v[k.udot], vd = v[k.vdot], wd = v[k.wdot];
  const double vt = std::sqrt(u * u + vv * vv + w * w), uw2 = u * u + w * w;
  const double vtdot = (u * ud + vv * vd + w * wd) / vt;
  const double adot = (u * wd - w * ud) / uw2;
  const double bdot = (vd * vt - vv * vtdot) / (vt * std::sqrt(uw2));
  const double radius = v[k.radius];
  return {vtdot,
          adot,
          v[k.thetadot],
          v[k.qdot],
          bdot,
          v[k.phidot],
          v[k.pdot],
          v[k.psidot],
          v[k.rdot],
          v[k.v_north] / radius,
          v[k.v_east] / (radius * std::cos(v[k.lat_gc_rad])),
          v[k.hdot]};
}

}  // namespace detail

namespace {

using detail::flight_rates;

using Eigen::Matrix3d;
using Eigen::Vector3d;

enum Flight { kVt, kAlpha, kTheta, kQ, kBeta, kPhi, kP, kPsi, kR, kLat, kLon, kAlt, kFlightCount };
constexpr const char* kFlightNames[] = {"Vt", "Alpha", "Theta", "Q",        "Beta",      "Phi",
                                        "P",  "Psi",   "R",     "Latitude", "Longitude", "Alt"};
constexpr const char* kFlightUnits[] = {"ft/s",  "rad", "rad",   "rad/s", "rad", "rad",
                                        "rad/s", "rad", "rad/s", "rad",   "rad", "ft"};

// The flight states of an evaluated state (geocentric latitude, as JSBSim's state space).
std::array<double, kFlightCount> flight_of(const Model& m, const State& s) {
  const auto& v = s.v;
  const CoreSlots& k = m.s;
  return {v[k.vt], v[k.alpha], v[k.theta], v[k.q],          v[k.beta],    v[k.phi],
          v[k.p],  v[k.psi],   v[k.r],     v[k.lat_gc_rad], v[k.lon_rad], v[k.h_sl]};
}

// Write the flight states into the EOM state (Earth-relative rates, wind kept).
void set_flight(const Model& m, const std::array<double, kFlightCount>& f, State& s) {
  const CoreSlots& k = m.s;
  const Vector3d omega(0.0, 0.0, m.planet.rotation_rad_s);
  const Matrix3d Ti2ec = eci_to_ecef(s.x.epa);
  // Alt is position/h-sl-ft, the height above the ellipsoid: the radius along the geocentric
  // direction that gives it (a few Newton steps, dh/dR ~ 1).
  double radius = (Ti2ec * s.x.r_eci).norm();
  Vector3d r = geocentric_to_ecef(f[kLat], f[kLon], radius);
  for (int it = 0; it < 4; ++it) {
    radius += f[kAlt] - ecef_to_geodetic(r, m.planet).h_ft;
    r = geocentric_to_ecef(f[kLat], f[kLon], radius);
  }
  s.x.r_eci = Ti2ec.transpose() * r;
  const Matrix3d Tec2l = ned_to_ecef(r, m.planet).transpose();
  const Matrix3d Tl2b = quat_to_matrix(euler_to_quat(f[kPhi], f[kTheta], f[kPsi]));
  const Matrix3d Ti2b = Tl2b * (Tec2l * Ti2ec);
  s.x.q_i2b = matrix_to_quat(Ti2b);
  const double ca = std::cos(f[kAlpha]), sa = std::sin(f[kAlpha]);
  const double cb = std::cos(f[kBeta]), sb = std::sin(f[kBeta]);
  const Vector3d wind(s.v[k.wind_north], s.v[k.wind_east], s.v[k.wind_down]);
  const Vector3d uvw = f[kVt] * Vector3d(ca * cb, sb, sa * cb) + Tl2b * wind;
  s.x.v_eci = Ti2b.transpose() * uvw + omega.cross(s.x.r_eci);
  s.x.w_bi = Vector3d(f[kP], f[kQ], f[kR]) + Ti2b * omega;
}

constexpr int kPropertyState = -1, kRpmState = -2, kFcsState = -3;

struct Layout {
  std::vector<int> flight;         // per state: flight index, kPropertyState or kRpmState
  std::vector<std::size_t> index;  // per state: into prop/rate, the engine number, or into cx
  std::vector<PropId> prop, rate;  // property states
  std::vector<PropId> inputs, outputs;
  std::vector<std::vector<PropId>> followers;  // per input: properties moved by the same step
  bool settle_spools = true;
};

PropId require(const Model& m, const std::string& name) {
  auto id = m.props.find(name);
  if (!id || !m.props.info(*id).defined)
    throw std::invalid_argument("linearize: unknown property \"" + name + "\"");
  return *id;
}

// A turbine's N1 and N2 seek their throttle-scheduled targets at a bounded rate (FGTurbine's
// Seek: a slew, not a lag), so after a small throttle step they arrive in |step| / rate, at once
// in the small-signal limit: the spool's linear model is its steady state. Each perturbed point
// has them settled (0.5 s engine steps, no fuel burnt, until N1 and N2 stop moving), as JSBSim's
// FGStateSpace settles its engines; held, they would leave the throttle column of B at zero.
void settle_spools(const Model& m, State& s) {
  PropulsionState& ps = s.propulsion;
  for (std::size_t i = 0; i < m.propulsion.engines.size() && i < ps.engines.size(); ++i) {
    const EngineModel& e = m.propulsion.engines[i];
    if (e.type != EngineType::kTurbine || i >= ps.inputs.size()) continue;
    EngineInputs in = ps.inputs[i];  // this evaluation's, with the perturbed throttle
    in.dt = 0.5;
    in.trim = true;
    in.suspended = false;
    EngineState& es = ps.engines[i];
    State scratch = s;  // pre- and post-functions write properties
    for (int k = 0; k < 100; ++k) {
      const double n1 = es.n1, n2 = es.n2;
      engine_calculate(e, es, in, scratch);
      if (es.n1 == n1 && es.n2 == n2) break;
    }
  }
}

// f(x, u) and y(x, u) at one perturbed point.
void eval_point(const Model& m, const State& base, const Layout& L, const Eigen::VectorXd& x,
                const Eigen::VectorXd& uu, Eigen::VectorXd& xd, Eigen::VectorXd& y) {
  State s = base;
  auto f = flight_of(m, base);
  for (std::size_t i = 0; i < L.flight.size(); ++i) {
    const double xi = x[static_cast<long>(i)];
    if (L.flight[i] >= 0)
      f[L.flight[i]] = xi;
    else if (L.flight[i] == kPropertyState)
      s.v[L.prop[L.index[i]]] = xi;
    else if (L.flight[i] == kFcsState)
      s.systems.cx[L.index[i]] = xi;
    else
      s.propulsion.engines[L.index[i]].thruster.rpm = xi;
  }
  for (std::size_t i = 0; i < L.inputs.size(); ++i) {
    const double u = uu[static_cast<long>(i)];
    for (PropId p : L.followers[i]) s.v[p] = base.v[p] + (u - base.v[L.inputs[i]]);
    s.v[L.inputs[i]] = u;
  }
  set_flight(m, f, s);
  evaluate(m, s, Discrete::kHold);
  if (L.settle_spools) settle_spools(m, s);
  evaluate(m, s, Discrete::kHold);  // alpha-dot and beta-dot read the previous pass
  const auto r = flight_rates(m, s);
  xd.resize(static_cast<long>(L.flight.size()));
  for (std::size_t i = 0; i < L.flight.size(); ++i)
    xd[static_cast<long>(i)] = L.flight[i] >= 0                ? r[L.flight[i]]
                               : L.flight[i] == kPropertyState ? s.v[L.rate[L.index[i]]]
                               : L.flight[i] == kFcsState      ? s.systems.cxdot[L.index[i]]
                                                          : propeller_rpm_rate(m, s, L.index[i]);
  if (L.outputs.empty()) {
    y = x;
  } else {
    y.resize(static_cast<long>(L.outputs.size()));
    for (std::size_t i = 0; i < L.outputs.size(); ++i) y[static_cast<long>(i)] = s.v[L.outputs[i]];
  }
}

// "Rpm0".."Rpm3": the engine number; -1 otherwise.
int rpm_engine(const std::string& n) {
  if (n.size() == 4 && n.compare(0, 3, "Rpm") == 0 && n[3] >= '0' && n[3] <= '3') return n[3] - '0';
  return -1;
}

// JSBSim's FGLinearization: when engine 0 drives a propeller, the RPM of engines 0..3 follow Q
// (or end the list) unless the selection names them already.
void add_rpm_states(const Model& m, std::vector<std::string>& states) {
  const auto& engines = m.propulsion.engines;
  if (engines.empty() || engines[0].thruster.type != ThrusterType::kPropeller) return;
  for (const auto& n : states)
    if (rpm_engine(n) >= 0) return;
  auto at = std::find(states.begin(), states.end(), "Q");
  at = at == states.end() ? states.end() : at + 1;
  std::vector<std::string> rpm;
  for (std::size_t i = 0; i < std::min<std::size_t>(engines.size(), 4); ++i)
    rpm.push_back("Rpm" + std::to_string(i));
  states.insert(at, rpm.begin(), rpm.end());
}

// JSBSim's FGStateSpace::ThrottleCmd moves every engine's throttle: with `n` the throttle
// command, engines 1.. follow it (fcs/throttle-cmd-norm[i]).
std::vector<PropId> throttle_followers(const Model& m, const std::string& n) {
  std::vector<PropId> out;
  if (n != "fcs/throttle-cmd-norm") return out;
  const PropId first = require(m, n);
  for (std::size_t i = 1; i < m.propulsion.engines.size(); ++i)
    if (auto id = m.props.find(n + "[" + std::to_string(i) + "]"); id && *id != first)
      out.push_back(*id);
  return out;
}

// States xi and inputs ui of ss (outputs: the same states when y = x, else all).
StateSpace pick(const StateSpace& ss, const std::vector<long>& xi, const std::vector<long>& ui) {
  const bool y_is_x = ss.outputs == ss.states;
  StateSpace out;
  out.name = ss.name;
  for (long i : xi)
    out.states.push_back(ss.states[static_cast<std::size_t>(i)]),
        out.state_units.push_back(ss.state_units[static_cast<std::size_t>(i)]);
  for (long i : ui)
    out.inputs.push_back(ss.inputs[static_cast<std::size_t>(i)]),
        out.input_units.push_back(ss.input_units[static_cast<std::size_t>(i)]);
  std::vector<long> yi;
  if (y_is_x) {
    yi = xi;
    out.outputs = out.states;
    out.output_units = out.state_units;
  } else {
    for (long i = 0; i < static_cast<long>(ss.outputs.size()); ++i) yi.push_back(i);
    out.outputs = ss.outputs;
    out.output_units = ss.output_units;
  }
  const long nx = static_cast<long>(xi.size()), nu = static_cast<long>(ui.size()),
             ny = static_cast<long>(yi.size());
  out.A.resize(nx, nx);
  out.B.resize(nx, nu);
  out.C.resize(ny, nx);
  out.D.resize(ny, nu);
  out.x0.resize(nx);
  out.u0.resize(nu);
  out.y0.resize(ny);
  for (long r = 0; r < nx; ++r) {
    out.x0[r] = ss.x0[xi[r]];
    for (long c = 0; c < nx; ++c) out.A(r, c) = ss.A(xi[r], xi[c]);
    for (long c = 0; c < nu; ++c) out.B(r, c) = ss.B(xi[r], ui[c]);
  }
  for (long c = 0; c < nu; ++c) out.u0[c] = ss.u0[ui[c]];
  for (long r = 0; r < ny; ++r) {
    out.y0[r] = ss.y0[yi[r]];
    for (long c = 0; c < nx; ++c) out.C(r, c) = ss.C(yi[r], xi[c]);
    for (long c = 0; c < nu; ++c) out.D(r, c) = ss.D(yi[r], ui[c]);
  }
  return out;
}

StateSpace subset_of(const StateSpace& ss, const std::vector<bool>& keep) {
  std::vector<long> xi, ui;
  for (std::size_t i = 0; i < keep.size(); ++i)
    if (keep[i]) xi.push_back(static_cast<long>(i));
  for (long i = 0; i < ss.B.cols(); ++i) ui.push_back(i);
  return pick(ss, xi, ui);
}

// The FCS states that act on a non-FCS state (or an explicit output), or that an input moves,
// directly or through other FCS states; the others leave A's flight part and every response
// to the inputs unchanged (exact zeros: a switched-off path is a constant).
StateSpace without_inert_fcs_states(const StateSpace& ss, const std::vector<int>& kind,
                                    bool explicit_outputs) {
  const long n = ss.A.rows();
  std::vector<bool> fcs(static_cast<std::size_t>(n)), driven(fcs.size()), drives(fcs.size());
  for (long i = 0; i < n; ++i)
    fcs[static_cast<std::size_t>(i)] = kind[static_cast<std::size_t>(i)] == kFcsState;
  for (long k = 0; k < n; ++k) {
    const auto ku = static_cast<std::size_t>(k);
    if (!fcs[ku]) continue;
    driven[ku] = ss.B.row(k).cwiseAbs().maxCoeff() > 0.0;
    for (long i = 0; i < n; ++i)
      if (!fcs[static_cast<std::size_t>(i)] && i != k && ss.A(i, k) != 0.0) drives[ku] = true;
    if (explicit_outputs && ss.C.col(k).cwiseAbs().maxCoeff() > 0.0) drives[ku] = true;
  }
  for (bool changed = true; changed;) {
    changed = false;
    for (long k = 0; k < n; ++k)
      for (long j = 0; j < n; ++j) {
        const auto ku = static_cast<std::size_t>(k), ju = static_cast<std::size_t>(j);
        if (!fcs[ku] || !fcs[ju] || j == k) continue;
        if (ss.A(k, j) != 0.0 && driven[ju] && !driven[ku]) driven[ku] = changed = true;
        if (ss.A(j, k) != 0.0 && drives[ju] && !drives[ku]) drives[ku] = changed = true;
      }
  }
  std::vector<bool> keep(fcs.size());
  for (std::size_t i = 0; i < keep.size(); ++i) keep[i] = !fcs[i] || driven[i] || drives[i];
  return subset_of(ss, keep);
}

}  // namespace

StateSpace linearize(const Model& m, const State& trimmed, const Selection& sel) {
  // With FCS states, every evaluation runs the components' continuous-time form from cx.
  State point = trimmed;
  if (sel.fcs_states) fcs_enter_linear(m, point);
  StateSpace ss;
  ss.name = m.name;
  Layout L;
  L.settle_spools = sel.settle_spools;
  std::vector<std::string> states = sel.states;
  if (sel.propeller_rpm) add_rpm_states(m, states);
  for (const auto& n : states) {
    int idx = -1;
    for (int i = 0; i < kFlightCount; ++i)
      if (n == kFlightNames[i]) idx = i;
    const int engine = rpm_engine(n);
    if (engine >= 0 && (static_cast<std::size_t>(engine) >= m.propulsion.engines.size() ||
                        m.propulsion.engines[engine].thruster.type != ThrusterType::kPropeller))
      throw std::invalid_argument("linearize: state \"" + n + "\" needs engine " +
                                  std::to_string(engine) + " with a propeller");
    if (idx < 0 && engine < 0)
      throw std::invalid_argument(
          "linearize: unknown state \"" + n +
          "\" (Vt Alpha Theta Q Beta Phi P Psi R Latitude Longitude Alt Rpm0..Rpm3)");
    L.flight.push_back(engine >= 0 ? kRpmState : idx);
    L.index.push_back(engine >= 0 ? static_cast<std::size_t>(engine) : 0);
    ss.states.push_back(n);
    ss.state_units.push_back(engine >= 0 ? "rpm" : kFlightUnits[idx]);
  }
  for (const auto& [value, rate] : sel.property_states) {
    L.flight.push_back(kPropertyState);
    L.index.push_back(L.prop.size());
    L.prop.push_back(require(m, value));
    L.rate.push_back(require(m, rate));
    ss.states.push_back(value);
    ss.state_units.push_back("");
  }
  if (sel.fcs_states)
    for (const FcsContinuousState& fs : fcs_continuous_states(m, point)) {
      L.flight.push_back(kFcsState);
      L.index.push_back(fs.index);
      ss.states.push_back(fs.name);
      ss.state_units.push_back(fs.unit);
    }
  for (const auto& n : sel.inputs) {
    L.inputs.push_back(require(m, n));
    L.followers.push_back(sel.throttle_all_engines ? throttle_followers(m, n)
                                                   : std::vector<PropId>{});
    ss.inputs.push_back(n);
    ss.input_units.push_back("");
  }
  for (const auto& n : sel.outputs) {
    L.outputs.push_back(require(m, n));
    ss.outputs.push_back(n);
    ss.output_units.push_back("");
  }
  if (sel.outputs.empty()) {
    ss.outputs = ss.states;
    ss.output_units = ss.state_units;
  }
  const long nx = static_cast<long>(ss.states.size()), nu = static_cast<long>(ss.inputs.size());
  // The operating point.
  const auto f0 = flight_of(m, point);
  ss.x0.resize(nx);
  for (long i = 0; i < nx; ++i) {
    const std::size_t iu = static_cast<std::size_t>(i);
    ss.x0[i] = L.flight[iu] >= 0                ? f0[L.flight[iu]]
               : L.flight[iu] == kPropertyState ? point.v[L.prop[L.index[iu]]]
               : L.flight[iu] == kFcsState      ? point.systems.cx[L.index[iu]]
                                           : point.propulsion.engines[L.index[iu]].thruster.rpm;
  }
  ss.u0.resize(nu);
  for (long i = 0; i < nu; ++i) ss.u0[i] = point.v[L.inputs[static_cast<std::size_t>(i)]];
  Eigen::VectorXd xd0, y0;
  eval_point(m, point, L, ss.x0, ss.u0, xd0, y0);
  ss.y0 = y0;
  const long ny = y0.size();
  ss.A.resize(nx, nx);
  ss.B.resize(nx, nu);
  ss.C.resize(ny, nx);
  ss.D.resize(ny, nu);
  // Central difference in one variable (column j of [x u]); Richardson combines h and h/2.
  auto column = [&](bool is_input, long j, Eigen::VectorXd& dxd, Eigen::VectorXd& dy) {
    const double v0 = is_input ? ss.u0[j] : ss.x0[j];
    const double floor =
        is_input ? 1.0 : (ss.state_units[static_cast<std::size_t>(j)] == "ft" ? 100.0 : 1.0);
    const double h = sel.relative_step * std::max(std::abs(v0), floor);
    auto diff = [&](double step, Eigen::VectorXd& a, Eigen::VectorXd& b) {
      Eigen::VectorXd x = ss.x0, u = ss.u0, xp, yp, xm, ym;
      (is_input ? u[j] : x[j]) = v0 + step;
      eval_point(m, point, L, x, u, xp, yp);
      (is_input ? u[j] : x[j]) = v0 - step;
      eval_point(m, point, L, x, u, xm, ym);
      a = (xp - xm) / (2.0 * step);
      b = (yp - ym) / (2.0 * step);
    };
    diff(h, dxd, dy);
    if (sel.richardson) {
      Eigen::VectorXd a2, b2;
      diff(0.5 * h, a2, b2);
      dxd = (4.0 * a2 - dxd) / 3.0;
      dy = (4.0 * b2 - dy) / 3.0;
    }
  };
  for (long j = 0; j < nx; ++j) {
    Eigen::VectorXd a, c;
    column(false, j, a, c);
    ss.A.col(j) = a;
    ss.C.col(j) = c;
  }
  for (long j = 0; j < nu; ++j) {
    Eigen::VectorXd b, d;
    column(true, j, b, d);
    ss.B.col(j) = b;
    ss.D.col(j) = d;
  }
  if (!sel.fcs_states || sel.fcs_all_states) return ss;
  return without_inert_fcs_states(ss, L.flight, !sel.outputs.empty());
}

StateSpace subset(const StateSpace& ss, const std::vector<std::string>& states,
                  const std::vector<std::string>& inputs) {
  std::vector<long> xi, ui;
  for (std::size_t i = 0; i < ss.states.size(); ++i)
    for (const auto& n : states)
      if (ss.states[i] == n) xi.push_back(static_cast<long>(i));
  for (std::size_t i = 0; i < ss.inputs.size(); ++i)
    for (const auto& n : inputs)
      if (ss.inputs[i] == n) ui.push_back(static_cast<long>(i));
  return pick(ss, xi, ui);
}

namespace {

// Whether model state k (FCS or property) couples to the named states or inputs: an element
// of its row or column of A, or of its row of B, above 1e-6 of the largest of them all (so that
// the round-off a wings-level trim leaves between the axes does not count).
bool couples(const StateSpace& ss, long k, const std::vector<std::string>& states,
             const std::vector<std::string>& inputs) {
  const double top = std::max({ss.A.row(k).cwiseAbs().maxCoeff(), ss.A.col(k).cwiseAbs().maxCoeff(),
                               ss.B.cols() ? ss.B.row(k).cwiseAbs().maxCoeff() : 0.0});
  const double floor = 1e-6 * top;
  for (long i = 0; i < ss.A.rows(); ++i)
    for (const auto& n : states)
      if (ss.states[static_cast<std::size_t>(i)] == n &&
          (std::abs(ss.A(i, k)) > floor || std::abs(ss.A(k, i)) > floor))
        return true;
  for (long j = 0; j < ss.B.cols(); ++j)
    for (const auto& n : inputs)
      if (ss.inputs[static_cast<std::size_t>(j)] == n && std::abs(ss.B(k, j)) > floor) return true;
  return false;
}

std::vector<std::string> lon_states() { return {"Vt", "Alpha", "Theta", "Q", "Alt"}; }
std::vector<std::string> lon_inputs() { return {"fcs/throttle-cmd-norm", "fcs/elevator-cmd-norm"}; }
std::vector<std::string> lat_states() { return {"Beta", "Phi", "P", "Psi", "R"}; }
std::vector<std::string> lat_inputs() { return {"fcs/aileron-cmd-norm", "fcs/rudder-cmd-norm"}; }

// `axis` and the model states (FCS, property: names with a '/') that couple to it or to its
// inputs, directly or through each other (a filter between a sensor and an actuator).
std::vector<std::string> with_model_states(const StateSpace& ss, std::vector<std::string> axis,
                                           const std::vector<std::string>& inputs) {
  for (bool grew = true; grew;) {
    grew = false;
    for (long k = 0; k < static_cast<long>(ss.states.size()); ++k) {
      const std::string& n = ss.states[static_cast<std::size_t>(k)];
      if (n.find('/') == std::string::npos ||
          std::find(axis.begin(), axis.end(), n) != axis.end() || !couples(ss, k, axis, inputs))
        continue;
      axis.push_back(n);
      grew = true;
    }
  }
  return axis;
}

}  // namespace

// Model states go with the axis they couple to; one that couples to neither stays in the
// longitudinal subset.
StateSpace longitudinal(const StateSpace& ss) {
  std::vector<std::string> x = with_model_states(ss, lon_states(), lon_inputs());
  const std::vector<std::string> lat = with_model_states(ss, lat_states(), lat_inputs());
  for (const auto& n : ss.states)
    if (n.find('/') != std::string::npos && std::find(x.begin(), x.end(), n) == x.end() &&
        std::find(lat.begin(), lat.end(), n) == lat.end())
      x.push_back(n);
  return subset(ss, x, lon_inputs());
}

StateSpace lateral(const StateSpace& ss) {
  return subset(ss, with_model_states(ss, lat_states(), lat_inputs()), lat_inputs());
}

}  // namespace sortie::lin
