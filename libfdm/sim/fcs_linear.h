#pragma once
// The FCS components' continuous-time form, for linearization (lin::linearize). JSBSim runs its
// filters, actuators, sensors and integrators as difference equations at the channel's dt; a
// linear model wants the differential equations they discretise, so that A carries their
// dynamics and B does not depend on dt. With SystemsState::linear set, a kHold evaluation runs
// each stateful component from its continuous states SystemsState::cx and writes their time
// derivatives to SystemsState::cxdot; nothing else in the State changes.
//
// The continuous states (docs/linearize.md, "Flight control system"):
//  - lag_filter, washout, lead_lag, second_order_filter: the transfer function in observable
//    canonical form, n = its order (1, 1, 1 when c3 != 0, 2 when c4 != 0 / 1 when c5 != 0):
//    y = z1 + d u, z1' = -a1 z1 + z2 + b1 u, z2' = -a0 z1 + b0 u (order 2),
//    z1' = -a0 z1 + b0 u (order 1). For a lag z1 is the output; for a washout z1 = y - u.
//    A numerator of higher order than the denominator (a derivative) is dropped.
//  - pid / integrator: the integral, I' = ki u (0 while the trigger is non-zero; I held at 0
//    while it is negative). Without <pvdot> the derivative term (of the input) is dropped.
//  - actuator with <lag>: the lag's output, L' = lag (u - L); sensor with <lag>: the same.
// Small-signal rules in this mode: rate limits pass (an actuator at rest does not reach them),
// kinematic components pass their (clamped) input, delays pass their input (the delay is
// dropped), channels run regardless of their execrate, sensors add no noise and do not
// quantize; deadband, hysteresis (its memory held), clipping, bias and drift are evaluated as the
// static functions they are about the point, so a saturated or in-band component is a constant.
#include <cstdint>
#include <string>
#include <vector>

#include "libfdm/sim/fcs_run.h"

namespace sortie {

// Continuous states a component carries (0 for the stateless kinds and the linear actuator).
std::uint32_t fcs_continuous_size(const FcsComponent& c);

// The component's continuous-time run (kHold with SystemsState::linear; `f.x` a scratch copy).
void run_component_linear(const FcsComponent& c, FcsFrame& f);

// The continuous states that correspond to the component's discrete memory `x` (its last
// input and output), or to its steady state for the current input when it has not run yet.
void fcs_continuous_from_discrete(const FcsComponent& c, const double* v, const double* x,
                                  double* cx);

struct FcsContinuousState {
  std::string name;  // the component's property, ":x2" for a filter's second, ":integral"
  std::string unit;  // from its outputs' names (-rad, -deg, -ft, ...), "" when none says
  std::uint32_t component = 0;  // index into SystemsModel::components
  std::uint32_t index = 0;      // into SystemsState::cx
};

// The continuous states of the components whose channels run at `s` (execute property on).
std::vector<FcsContinuousState> fcs_continuous_states(const Model& m, const State& s);

// SystemsState::cx of `s` from its discrete memories, and the linear mode set.
void fcs_enter_linear(const Model& m, State& s);

}  // namespace sortie
