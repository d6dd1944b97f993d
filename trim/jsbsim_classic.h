#pragma once
// JSBSim's classic trim (FGTrim with its FGTrimAxis pairs) reproduced on libfdm's evaluation:
// one control per acceleration, each bracketed (checkLimits / findInterval) and solved by a
// relaxed regula falsi, axis after axis until all are within JSBSim's tolerances (1e-3 ft/s^2,
// 1e-4 rad/s^2). The controls act on a copy of the initial conditions through their JSBSim
// setters (alpha holds the airspeed direction, beta re-derives theta and psi), so the trimmed
// state, its residuals included, is the one JSBSim scripts continue from. `sortie trim` and the
// <trim> specification use the NLopt solver instead (trim.h).
#include <string>
#include <utility>
#include <vector>

#include "libfdm/sim/initial_conditions.h"
#include "libfdm/sim/model.h"
#include "libfdm/sim/state.h"

namespace sortie::trim {

struct ClassicResult {
  bool converged = false;
  std::string reason;                                     // empty when converged
  std::vector<std::pair<std::string, double>> controls;   // JSBSim's axis order
  std::vector<std::pair<std::string, double>> residuals;  // acceleration -> value reached
  int iterations = 0;                                     // top-level passes over the axes
  int evaluations = 0;                                    // derivative evaluations
  double seconds = 0.0;
  InitialConditions ic;  // the trimmed copy of the initial conditions
  State state;           // evaluated at the trimmed point (Discrete::kSteady)
};

// Supported JSBSim modes: 0 longitudinal, 1 full, 5 turn. `base` is the current state (engines,
// tanks, FCS, time); the position, attitude and motion come from `ic`. Throws
// std::invalid_argument for another mode or a model without the controls.
bool classic_supports(int jsbsim_mode);
ClassicResult classic_trim(const Model& m, const State& base, const InitialConditions& ic,
                           int jsbsim_mode);

}  // namespace sortie::trim
