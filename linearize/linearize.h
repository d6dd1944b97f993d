#pragma once
// Linearization about an operating point: central differences of the true state derivative
// (libfdm's evaluate; nothing steps time), steps relative to each variable, optional Richardson
// extrapolation. Attitude is carried as Euler angles, so the quaternion's redundant direction
// never enters. Defaults are JSBSim's state set (Vt Alpha Theta Q Beta Phi P Psi R Latitude
// Longitude Alt) and its four command inputs, with y = x, so results compare with JSBSim's.
#include <Eigen/Dense>
#include <array>
#include <complex>
#include <filesystem>
#include <string>
#include <vector>

#include "libfdm/sim/initial_conditions.h"
#include "libfdm/sim/model.h"
#include "libfdm/sim/state.h"

namespace sortie::lin {

namespace detail {
// Vt Alpha Theta Q Beta Phi P Psi R Latitude Longitude Alt rates of an evaluated state.
std::array<double, 12> flight_rates(const Model& m, const State& s);
}  // namespace detail

struct Selection {
  // Flight states by JSBSim name (Vt Alpha Theta Q Beta Phi P Psi R Latitude Longitude Alt).
  std::vector<std::string> states = {"Vt", "Alpha", "Theta", "Q",        "Beta",      "Phi",
                                     "P",  "Psi",   "R",     "Latitude", "Longitude", "Alt"};
  // JSBSim's propulsion states: when engine 0 drives a propeller, Rpm0..Rpm3 (propeller RPM of
  // engines 0..3) follow Q unless `states` names them ("Rpm0".."Rpm3" may be listed).
  bool propeller_rpm = true;
  // Turbine engines' N1/N2 at their steady state for each perturbed point (their spools slew
  // at a bounded rate, so their small-signal response is immediate); false holds them, and a
  // turbine's throttle then moves nothing.
  bool settle_spools = true;
  // The FCS components' dynamics as states (docs/linearize.md, "Flight control system"): every
  // lag, washout, lead-lag, second-order filter, integral (pid, integrator), lagged actuator and
  // lagged sensor of a channel that runs at the point, in their continuous-time form, after the
  // states above; each named by its component's property (":x2" for a second-order filter's
  // second state, ":integral" for a PID's). false: JSBSim's state set, the components run as one
  // frame of their difference equations from the point (so B depends on dt).
  bool fcs_states = true;
  // Of those, only the states that act on the flight (and property) states or the selected
  // outputs, or that the inputs drive (through other FCS states too): a component that neither
  // moves nor is moved by anything at the point (an autopilot's integrator with its loop
  // switched off) is left out. true: every one.
  bool fcs_all_states = false;
  // States the model carries as properties, with the property holding their rate.
  std::vector<std::pair<std::string, std::string>> property_states;
  std::vector<std::string> inputs = {"fcs/throttle-cmd-norm", "fcs/aileron-cmd-norm",
                                     "fcs/elevator-cmd-norm", "fcs/rudder-cmd-norm"};
  // The input fcs/throttle-cmd-norm moves every engine's throttle command by the same step
  // (fcs/throttle-cmd-norm[1..]), as JSBSim's throttle input does; false: engine 0 alone.
  bool throttle_all_engines = true;
  std::vector<std::string> outputs;  // properties; empty: y = x (C = I, D = 0)
  double relative_step = 1e-4;       // step = relative_step * max(|value|, floor)
  bool richardson = false;           // combine steps h and h/2 (4th order)
};

struct StateSpace {
  std::string name;  // the aircraft's
  std::vector<std::string> states, inputs, outputs;
  std::vector<std::string> state_units, input_units, output_units;
  Eigen::VectorXd x0, u0, y0;
  Eigen::MatrixXd A, B, C, D;
};

struct Mode {
  std::complex<double> eigenvalue;  // [1/s]
  double natural_frequency = 0.0;   // [rad/s]
  double damping = 0.0;             // [-]
  double period = 0.0;              // [s], 0 for a real root
  double time_to_half = 0.0;        // [s] (stable), or time to double (unstable)
  bool unstable = false;
  std::string name;  // short period, phugoid, dutch roll, roll subsidence, spiral, ...
};

// Throws std::invalid_argument for unknown state names or properties.
StateSpace linearize(const Model& m, const State& point, const Selection& sel);

// JSBSim's FGLinearization / FGStateSpace scheme, for simulation/do_linearization parity: the
// default 12 states and 4 command inputs written through the initial-condition setters into
// `ic` (JSBSim writes its own IC, not the trim's copy), each point initialized from it and
// evaluated with the engines settled, derivatives by its 4-point formula with an absolute step
// of 1e-4 in each state's unit. JSBSim's setters re-derive the attitude (Alpha restores theta
// and psi, Theta sets the flight-path angle theta - alpha, Beta keeps the heading), so the
// state JSBSim linearizes about is not exactly the trimmed one and its partials hold other
// things fixed than linearize() does. `point` supplies x0, u0 and everything else; `after`
// (optional) receives the state JSBSim leaves behind (x0 and u0 re-set through the setters).
StateSpace jsbsim_linearize(const Model& m, const State& point, const InitialConditions& ic,
                            const IcEnvironment& env, State* after = nullptr);
// The longitudinal (Vt Alpha Theta Q Alt) and lateral-directional (Beta Phi P Psi R) subsets,
// with their inputs (throttle, elevator / aileron, rudder); FCS and property states go with the
// axis whose states or inputs they couple to (both if both; longitudinal if neither).
StateSpace longitudinal(const StateSpace& ss);
StateSpace lateral(const StateSpace& ss);
StateSpace subset(const StateSpace& ss, const std::vector<std::string>& states,
                  const std::vector<std::string>& inputs);
// Eigenvalues of A with frequencies, damping and names (names from the state participation).
std::vector<Mode> modes(const StateSpace& ss);

std::string to_json(const StateSpace& ss, const std::vector<Mode>& modes);
void write_mat(const StateSpace& ss, const std::vector<Mode>& modes,
               const std::filesystem::path& file);
// HDF5: /A /B /C /D (row-major float64), names and units, x0 u0 y0, /modes; `attributes` are
// written on the root group (version, command line). Throws std::runtime_error when HDF5 fails.
void write_h5(const StateSpace& ss, const std::vector<Mode>& modes,
              const std::filesystem::path& file,
              const std::vector<std::pair<std::string, std::string>>& attributes = {});
// JSBSim's <aircraft>_lin.sce (Scicoslab syslin), in JSBSim's layout; `names` adds Scilab
// comment lines first naming each state, input and output with its unit (JSBSim's has none).
void write_sce(const StateSpace& ss, const std::filesystem::path& file, bool names = false);

}  // namespace sortie::lin
