#pragma once
// The one derivative function: from the integrated state s.x, compute every derived quantity
// (published into s.v) and the state derivative s.xdot. Used by the integrators, and later by
// trim and linearization; nothing here steps time.
#include "libfdm/sim/model.h"
#include "libfdm/sim/stage.h"
#include "libfdm/sim/state.h"

namespace sortie {

// Stage order, written once (as JSBSim runs its models after propagation):
// kinematics -> gravity -> atmosphere -> winds -> systems (FCS) -> mass -> auxiliary ->
// propulsion -> aero -> ground -> external reactions -> totals -> accelerations.
// `mode` says how stateful components treat their state (stage.h): one frame advances them;
// extra evaluations within a frame (RK4 substeps, Jacobians) hold them; trim settles them.
void evaluate(const Model& m, State& s, Discrete mode = Discrete::kAdvance);

// JSBSim's FGMassBalance::NudgeBodyLocation: while a gear touches the ground (or the vehicle is
// held down) the integrated point follows the CG as fuel burns, so that the structure stays where
// it is. Once per frame, after the integration and before the frame's evaluation.
void follow_cg_on_ground(const Model& m, State& s);

// The kinematic part alone (position, attitude and velocity properties from s.x).
void publish_kinematics(const Model& m, State& s);

}  // namespace sortie
