#pragma once
// Quantities JSBSim derives from the state without feeding them back: the osculating orbital
// elements (FGPropagate::ComputeOrbitalParameters) and the distance from the start point
// (FGAuxiliary's distance-from-start and from-start-neu properties).
#include "libfdm/sim/model.h"
#include "libfdm/sim/stage.h"
#include "libfdm/sim/state.h"

namespace sortie {

void publish_orbital_elements(const Model& m, State& s);
void publish_distance_from_start(const Model& m, const Frames& f, State& s);

}  // namespace sortie
