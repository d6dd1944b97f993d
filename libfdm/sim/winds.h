#pragma once
// The winds stage of evaluate() (JSBSim's FGWinds::Run): steady wind, the user's gust, the
// 1-cosine gust and turbulence summed into atmosphere/total-wind-*-fps, and the turbulence
// rotation atmosphere/[pqr]-turb-rad_sec that auxiliary() takes off the aero rates.
//
// Inputs as JSBSim loads them: altitude and attitude of this evaluation; airspeed and the
// wind-to-body matrix (alpha, beta) of the previous one (JSBSim's FGAuxiliary runs after winds).
// Only Discrete::kAdvance moves the gust clock and the turbulence filters, by dt (0 while
// integration is suspended, as in JSBSim's RunIC); kHold and kSteady keep gust and turbulence
// as they are, so trim and Jacobians see still air in the current gust.
//
// Random numbers: JSBSim draws turbulence from a Mersenne Twister (the executive's, or its own
// once atmosphere/randomseed is written). Ours is a Philox stream in WindsState keyed from that
// same seed, so sequences are reproducible from the seed and statistically equal to JSBSim's,
// but not bit-identical to them.
#include "libfdm/model/properties.h"
#include "libfdm/sim/model.h"
#include "libfdm/sim/stage.h"
#include "libfdm/sim/state.h"

namespace sortie {

// JSBSim's defaults for the winds properties (turbulence type Milspec at severity 0, the
// 2/4/2 s unit cosine gust in the local frame, turbulence gain 1, rate 10 Hz, rhythmicity 0.1).
void set_winds_defaults(PropertyRegistry& props, const CoreSlots& k);

void run_winds(const Model& m, const Frames& f, State& s, Discrete mode);

// JSBSim's FGWinds::InitModel at a reset: the gust stops, filters and gust/turbulence winds
// go to zero, psiw to 0. Settings, the steady wind and the random stream carry on.
void reset_winds(const Model& m, State& s);

}  // namespace sortie
