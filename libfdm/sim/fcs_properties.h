#pragma once
// The properties JSBSim's FGFCS ties itself (surface commands and positions in rad/deg/norm,
// brakes, gear, per-engine throttle/mixture/advance/feather), with JSBSim's read/write flags.
#include "libfdm/sim/model.h"

namespace sortie {

// Define FGFCS's own properties (every model has them, with or without a flight control).
void define_fcs_properties(Model& m);

// FGFCS::AddThrottle: one engine's fcs/throttle-cmd-norm[n], -pos-norm[n], mixture-, advance-,
// feather- cmd/pos. Call once per engine in engine order; returns the engine index n.
int add_engine_controls(Model& m);

// The write target for property `id`, with JSBSim's linked forms (writing a surface position
// in rad also sets its deg form and magnitude, and the other way round).
FcsTarget fcs_target(const PropertyRegistry& props, PropId id);

}  // namespace sortie
