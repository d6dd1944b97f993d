#pragma once
// Gusts and turbulence as JSBSim's FGWinds computes them, as pure functions of their inputs and
// a small state: the 1-cosine gust profile, MIL-F-8785C's Dryden scale lengths and intensities
// (with the probability-of-exceedance table for high altitude), the Dryden filters in the two
// discretisations JSBSim offers (MIL-STD-1797A first-order "Milspec", Yeager's Tustin form,
// NASA CR-1998-206937) and Culp's sine-and-spike model. Units: ft, ft/s, rad/s, s.
#include <optional>

#include "libfdm/model/random.h"

namespace sortie {

// JSBSim's FGWinds::tType, in the order of atmosphere/turb-type.
enum class TurbType { kNone = 0, kStandard = 1, kCulp = 2, kMilspec = 3, kTustin = 4 };

// Shape factor in [0, 1] of a gust that rises over `startup`, holds for `steady` and falls
// over `end` seconds, at `t` seconds after it started; 0 outside [0, startup+steady+end].
double cosine_gust_factor(double startup, double steady, double end, double t);

// MIL-F-8785C Fig. 7: turbulence intensity sigma [ft/s] above 2000 ft for a severity row
// (1..7; 3 light, 4 moderate, 6 severe) at altitude h [ft], linear in h, clamped at the ends.
double exceedance_sigma(int severity, double h_ft);

struct DrydenScales {
  double L_u = 0.0, L_w = 0.0;          // scale lengths [ft] (L_v = L_u)
  double sigma_u = 0.0, sigma_w = 0.0;  // intensities [ft/s] (sigma_v = sigma_u)
};

// Scales at altitude h [ft] (clipped at 10 ft): the low-altitude model below 1000 ft from the
// wind at 20 ft [ft/s], the exceedance table above 2000 ft, linear in between.
DrydenScales dryden_scales(double h_ft, int severity, double wind20_fps);

// The filters' memory: last outputs (xi) and the white-noise inputs (nu) they used.
struct DrydenFilter {
  double u1 = 0.0, v1 = 0.0, v2 = 0.0, w1 = 0.0, w2 = 0.0;  // [ft/s], k-1 and k-2
  double p1 = 0.0, q1 = 0.0, r1 = 0.0;                      // [rad/s], k-1
  double nu_u1 = 0.0, nu_v1 = 0.0, nu_v2 = 0.0, nu_w1 = 0.0, nu_w2 = 0.0, nu_p1 = 0.0;
};

// Unit white-noise samples of one step.
struct DrydenNoise {
  double u = 0.0, v = 0.0, w = 0.0, p = 0.0;
};

// One step of dt [s] at true airspeed V [ft/s] > 0 and wingspan b [ft] > 0 (type kMilspec or
// kTustin). Afterwards the new outputs are f.u1, f.v1, f.w1 (along-wind, cross-wind, down
// [ft/s]) and f.p1, f.q1, f.r1 [rad/s].
void dryden_step(TurbType type, const DrydenScales& sc, double V, double b, double dt,
                 const DrydenNoise& nu, DrydenFilter& f);

// Culp's model: a sine at turb-rate [Hz] plus random spikes.
struct CulpState {
  double spike = 0.0, target_time = 0.0, strength = 0.0;
};
struct CulpInputs {
  double time = 0.0;         // simulation time [s]
  double gain = 1.0;         // turb-gain, clamped to [0, 1]
  double rate_hz = 10.0;     // turb-rate, clamped to [0, 30]
  double rhythmicity = 0.1;  // clamped to [0, 1]
  double h_agl_ft = 0.0, span_ft = 0.0;
};
struct CulpOutput {
  double north = 0.0, east = 0.0, down = 0.0;  // [ft/s]
  double p = 0.0;                              // [rad/s]
};
// One Culp evaluation (JSBSim runs it once per frame); draws one uniform from `rng` when it
// schedules the next spike. Clamps gain, rate and rhythmicity in `in` (JSBSim clamps its
// properties). Gain 0 returns nullopt: JSBSim then leaves the outputs as they were.
std::optional<CulpOutput> culp_step(CulpInputs& in, CulpState& st, RngStream& rng);

}  // namespace sortie
