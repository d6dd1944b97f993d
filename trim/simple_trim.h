#pragma once
// JSBSim's simulation/do_simple_trim (and the initialization file's <trim>) on a Simulation:
// the trim starts from the initial conditions, as FGTrim works on a copy of the executive's
// initial condition rather than on the current state, and on success the trimmed state
// replaces the simulation's (time and script go on). Used by `sortie run`'s hooks and tests.
#include <string>

#include "libfdm/sim/simulation.h"
#include "trim/trim.h"

namespace sortie::trim {

// JSBSim's mode numbers: 0 longitudinal, 1 full, 2 ground, 3 pullup, 4 custom (full here),
// 5 turn; nullptr for others.
const char* jsbsim_mode_name(int mode);

struct SimpleTrim {
  std::string mode;    // preset name
  std::string reason;  // empty on success
  TrimResult result;
};

// Trims `sim` in place (unchanged on failure). Never throws: a bad mode is a reason.
SimpleTrim simple_trim(Simulation& sim, int mode, double target_nlf);

}  // namespace sortie::trim
