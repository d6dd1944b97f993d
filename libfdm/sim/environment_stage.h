#pragma once
// The environment stages of evaluate(): atmosphere (US 1976 with JSBSim's bias, graded
// delta-T and sea-level pressure inputs), reading and writing its properties (winds: winds.h).
#include <vector>

#include "libfdm/sim/model.h"
#include "libfdm/sim/state.h"

namespace sortie {

void run_atmosphere(const Model& m, State& s);
// JSBSim's FGStandardAtmosphere::InitModel on a reset: temperature bias, graded delta-T and
// sea-level pressure back to the standard day.
void reset_atmosphere(const Model& m, State& s);
// Calibrated/equivalent airspeeds, total pressure and temperature from Mach and qbar.
void publish_airspeeds(double mach, double p_psf, double t_r, double qbar, const CoreSlots& k,
                       std::vector<double>& v);
// Reference gravity JSBSim normalises load factors with [ft/s^2].
double standard_gravity_fps2(const Planet& p);

}  // namespace sortie
