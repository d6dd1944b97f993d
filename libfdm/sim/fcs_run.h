#pragma once
// Running one FCS component (JSBSim's FGFCSComponent::Run and its subclasses). Shared by
// systems_run.cpp (the channel loop) and the unit tests.
#include <cmath>

#include "libfdm/sim/model.h"
#include "libfdm/sim/stage.h"
#include "libfdm/sim/state.h"

namespace sortie {

// What one component's run sees. In kHold, `x` points at a scratch copy of the component's
// state and `rng` at a copy of its stream, so nothing the run does is kept.
struct FcsFrame {
  double* v = nullptr;    // property values
  double* x = nullptr;    // the component's fixed state
  double* buf = nullptr;  // delay: buf[0] = index, buf[1..delay] = samples (kept in kHold)
  Discrete mode = Discrete::kAdvance;
  RngStream* rng = nullptr;
  const SystemsModel* sm = nullptr;
  const Model* m = nullptr;   // for the inertial sensors (slots, planet)
  const State* st = nullptr;  // body rates and their derivative (inertial sensors)
  // Linearization (kHold with SystemsState::linear): the component's continuous states and
  // their derivatives (fcs_linear.h).
  bool lin = false;
  const double* cx = nullptr;
  double* cxdot = nullptr;
  FcsMemos* memo = nullptr;  // trigonometry of the geometric kinds (none: computed)
  bool trim() const { return mode == Discrete::kSteady; }
  // Filters, PIDs and sensors at their steady state: trim, unless JSBSim's own trim runs them.
  bool steady() const { return trim() && !(st && st->systems.trim_steps); }
  bool hold() const { return mode == Discrete::kHold; }
  bool linear() const { return lin; }
};

// Doubles of fixed run state a component of this kind keeps (before its delay buffer).
std::uint32_t fcs_state_size(FcsKind kind);

void run_component(const FcsComponent& c, FcsFrame& f);

// Pieces every component uses, in JSBSim's order: Delay(), Clip(), SetOutput().
double fcs_delay(const FcsComponent& c, FcsFrame& f, double out);
// Inline (they run for every component every frame); the clipping itself is out of line.
double fcs_clip_range(const FcsComponent& c, const double* v, double out);
inline double fcs_clip(const FcsComponent& c, const double* v, double out) {
  return c.clip ? fcs_clip_range(c, v, out) : out;
}
inline void fcs_set_output(const FcsComponent& c, double* v, double out) {
  if (c.single_output != kNoProp) {
    v[c.single_output] = out;
    return;
  }
  for (const auto& t : c.outputs) {
    v[t.id] = out;
    if (t.twin != kNoProp) v[t.twin] = out * t.twin_scale;
    if (t.mag != kNoProp) v[t.mag] = std::fabs(out * t.mag_scale);
  }
}

// The stateful kinds (fcs_run_dynamic.cpp).
void run_filter(const FcsComponent& c, FcsFrame& f);
void run_pid(const FcsComponent& c, FcsFrame& f);
void run_actuator(const FcsComponent& c, FcsFrame& f);
void run_sensor(const FcsComponent& c, FcsFrame& f, double in);  // FGSensor with input `in`
double inertial_sensor_input(const FcsComponent& c, const FcsFrame& f);
void run_distributor(const FcsComponent& c, FcsFrame& f);
void run_linear_actuator(const FcsComponent& c, FcsFrame& f);
double angle_output(const FcsComponent& c, const double* v, FcsMemos* memo = nullptr);
double waypoint_output(const FcsComponent& c, const SystemsModel& sm, const double* v,
                       FcsMemos* memo = nullptr);

// Set up SystemsState (and each component's dt and delay length) for a run with frame time
// `s.dt`; called once after loading, before the first evaluation.
void init_systems(Model& m, State& s);
// JSBSim's FGFCS::InitModel on a reset: commands and surface positions to zero, every
// component's past states cleared, channels run on their next execution.
void reset_systems(const Model& m, State& s);

}  // namespace sortie
