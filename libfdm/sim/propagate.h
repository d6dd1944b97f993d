#pragma once
// Time integration of the EOM state. JSBSim's integrators (selected per state group by the
// simulation/integrator/* properties, JSBSim's enum values) use the derivative history in
// State; RK4 (value 10, our addition) re-evaluates the derivative function within the step.
#include <string>

#include "libfdm/sim/model.h"
#include "libfdm/sim/state.h"

namespace sortie {

enum class Integrator {
  kNone = 0,
  kRectEuler = 1,
  kTrapezoidal = 2,
  kAB2 = 3,
  kAB3 = 4,
  kAB4 = 5,
  kBuss1 = 6,
  kBuss2 = 7,
  kLocalLinearization = 8,
  kAB5 = 9,
  kRK4 = 10,
  kCvode = 11,
};

// Fill the multistep history with the current derivative, or with `past` (JSBSim's
// InitializeDerivatives).
void initialize_history(State& s);
void initialize_history(State& s, const EomDerivative& past);

// Advance s.x by s.dt using s.xdot and the history (does not re-evaluate the model, except for
// RK4). Returns false when a selected integrator is unknown.
bool integrate(const Model& m, State& s, std::string& error);

}  // namespace sortie
