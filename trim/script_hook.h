#pragma once
// JSBSim's simulation/do_simple_trim (and an initialization file's <trim>) on a Simulation, as
// FGTrim does it: from a copy of the initial conditions (body rates zeroed; engines, FCS and
// time as they are), with JSBSim's own one-axis-at-a-time method where it is reproduced
// (trim/jsbsim_classic.h) and the NLopt trim of the same mode where that fails. The trimmed
// state then replaces the simulation's. Used as Simulation::on_trim by `sortie run` and by
// every campaign run.
#include <string>

#include "libfdm/sim/simulation.h"

namespace sortie::trim {

// mode: JSBSim's trim mode (0 longitudinal, 1 full, 2 ground, 3 pullup, 4 custom, 5 turn).
// Returns an empty string on success, else the reason; the outcome and the trimmed variables
// go to sim.console when one is set. Never throws.
std::string trim_simulation(Simulation& sim, int mode, double target_nlf);

}  // namespace sortie::trim
