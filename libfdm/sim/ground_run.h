#pragma once
// Ground reactions outside evaluate(): what JSBSim's FGGroundReactions::InitModel does on a
// reset (run_ground itself is declared in stages.h).
#include "libfdm/sim/model.h"
#include "libfdm/sim/state.h"

namespace sortie {

// Every unit back to its initial state (FGLGear::ResetToIC): not touching, no steering, no
// friction carried over, retractable units down; fcs/steer-cmd-norm back to 0. The latch that
// makes gear/gear-pos-norm drive the units survives, as in JSBSim.
void reset_ground(const Model& m, State& s);

}  // namespace sortie
