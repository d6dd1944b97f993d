#pragma once
// Trim: find the free variables (controls, attitude, any writable property) that make the pure
// derivative evaluation (libfdm's evaluate) steady: zero body accelerations u/v/w-dot and
// p/q/r-dot, plus any property targets (flight-path angle, load factor, coordination, ...).
// Nothing steps time. NLopt does the search (SLSQP by default); NLopt stays out of this header.
//
// A failure is a result too: converged = false and `reason` names the target that could not be
// met and why (a variable pinned at a bound, the evaluation budget, a non-finite evaluation).
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "libfdm/sim/model.h"
#include "libfdm/sim/state.h"

namespace sortie::trim {

enum class Algorithm { kSlsqp, kCobyla, kBobyqa, kNelderMead, kAuglag };
const char* to_string(Algorithm a);
std::optional<Algorithm> parse_algorithm(const std::string& name);  // slsqp, cobyla, ...

// The aircraft's attitude and motion as the trim parameterises it. Angles [rad], rates
// [rad/s], speeds [ft/s], altitude [ft]; the position's latitude/longitude are kept.
struct OperatingPoint {
  double vt_fps = 0.0;
  double alpha = 0.0, beta = 0.0;
  double phi = 0.0, theta = 0.0, psi = 0.0;
  double phidot = 0.0, thetadot = 0.0, psidot = 0.0;  // Euler angle rates [rad/s]
  double h_sl_ft = 0.0;
};
// Read from an evaluated state (its wind is kept when the point is applied).
OperatingPoint operating_point_of(const Model& m, const State& s);
// Write the EOM state (position, attitude, velocity, rates) for this point into s.x.
void apply_operating_point(const Model& m, const OperatingPoint& op, State& s);

// Names the operating point exposes as variables (angles in radians, altitude: geodetic
// height above sea level [ft]).
inline constexpr const char* kOpVariables[] = {"alpha", "beta", "phi", "theta", "altitude"};

struct Variable {
  std::string name;  // "alpha", "beta", "phi", "theta" or a writable property
  double lower = -1.0, upper = 1.0;
  std::optional<double> initial;  // default: the base state's value
  std::vector<std::string> also;  // writable properties that take the same value (throttles)
};

struct Target {
  std::string name;  // a property; udot vdot wdot pdot qdot rdot are shorthands
  double value = 0.0;
  double tolerance = 1e-6;  // |value reached - value| allowed, in the property's unit
};

// A state the model carries as a property with its rate (e.g. an engine's power lag until an
// FCS integrator integrates it): the trim frees the value and holds the rate at zero.
struct ExtraState {
  std::string value, rate;
  double lower = 0.0, upper = 1.0;
};

struct TrimSpec {
  std::vector<Variable> variables;
  std::vector<Target> targets;
  std::vector<ExtraState> states;
  // Fixed conditions; unset ones keep the base state's value.
  std::optional<double> vt_fps, h_sl_ft, psi;
  std::optional<double> alpha, beta, phi, theta;      // when not free
  double phidot = 0.0, thetadot = 0.0, psidot = 0.0;  // [rad/s]
  Algorithm algorithm = Algorithm::kSlsqp;
  int max_evaluations = 3000;  // optimiser objective calls per start
  double max_seconds = 5.0;    // all starts together
  int starts = 6;              // multi-start when a start fails
  bool polish = true;          // Gauss-Newton steps after the optimiser
};

// JSBSim's trim modes on this specification (longitudinal, full, ground, pullup, turn).
// target_nlf: JSBSim's <targetNlf> for pullup and turn. ground: the aircraft at rest on its
// gear (altitude, theta and phi free; w/q/p-dot zero; friction holds u/v/r).
// All engines' throttles move together (one variable), as in JSBSim.
// Throws std::invalid_argument for an unknown mode or missing controls.
TrimSpec preset(const Model& m, const State& base, const std::string& mode,
                double target_nlf = 1.0);

// JSBSim's FGTrim set-up for simulation/do_simple_trim (0 longitudinal, 1 full, 3 pullup,
// 4 custom = full, 5 turn) from `base` holding the initial conditions (JSBSim trims its IC
// copy): the elevator command where JSBSim moves the pitch trim, the bank angle
// held at the IC's in longitudinal and turn modes (free within +-30 deg of it in full mode),
// and in a turn the IC's bank with psidot = g tan(phi) / vt and beta free.
TrimSpec jsbsim_preset(const Model& m, const State& base, int jsbsim_mode, double target_nlf);

struct TrimResult {
  bool converged = false;
  std::string reason;                                     // empty when converged
  std::vector<std::pair<std::string, double>> variables;  // name -> trimmed value
  std::vector<std::pair<std::string, double>> residuals;  // target -> reached - wanted
  std::vector<std::string> active_bounds;                 // "name=lower" / "name=upper"
  // On failure, the active bounds the residuals push against (moving past them would lower the
  // cost): the targets lie beyond the bounds, e.g. a speed past full thrust. Empty otherwise.
  std::vector<std::string> limiting_bounds;
  int iterations = 0;  // objective evaluations (all starts)
  int starts_used = 0;
  double seconds = 0.0;
  double cost = 0.0;  // sum of squared scaled residuals
  OperatingPoint point;
  State state;  // the trimmed state, evaluated
};

using Progress = std::function<void(int evaluation, double cost, const std::vector<double>& x)>;

// Trim from `base` (an evaluated state: a Simulation after run_ic()). Throws std::invalid_argument
// for a specification that names unknown or read-only properties; never throws while solving.
TrimResult solve(const Model& m, const State& base, const TrimSpec& spec,
                 const Progress& progress = {});

}  // namespace sortie::trim
