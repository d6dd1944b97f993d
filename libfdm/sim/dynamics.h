#pragma once
// The one derivative function: from the integrated state s.x, compute every derived quantity
// (published into s.v) and the state derivative s.xdot. Used by the integrators, and later by
// trim and linearization; nothing here steps time.
#include "libfdm/sim/model.h"
#include "libfdm/sim/state.h"

namespace sortie {

// Stage order, written once (as JSBSim runs its models after propagation):
// kinematics -> gravity -> atmosphere -> winds -> FCS -> mass -> auxiliary -> aero ->
// external reactions -> totals -> accelerations.
void evaluate(const Model& m, State& s);

// The kinematic part alone (position, attitude and velocity properties from s.x).
void publish_kinematics(const Model& m, State& s);

}  // namespace sortie
