// JSBSim's FGTurbine: an engine phase machine (off, spin-up, start, run, stall, seize, trim)
// with N1/N2 spooling toward throttle-scheduled targets and thrust from the idle/mil/aug maps.
#include <algorithm>
#include <cmath>

#include "libfdm/sim/propulsion_parts.h"

namespace sortie {

namespace {

double seek(double var, double target, double accel, double decel, double dt) {
  if (var > target) {
    var -= dt * decel;
    if (var < target) var = target;
  } else if (var < target) {
    var += dt * accel;
    if (var > target) var = target;
  }
  return var;
}

// FGSpoolUp: idle-to-max spool rate, slower at low N2 and in thin air.
double spool(const TurbineModel& t, const EngineState& s, const EngineInputs& in, int which,
             PropId fn, const double* v) {
  if (fn != kNoProp) return v[fn];
  const double n = std::min(1.0, s.n2norm + 0.1);
  return t.spool_delay[which] / (1 + 3 * (1 - n) * (1 - n) * (1 - n) + (1 - in.density_ratio));
}

// FGSimplifiedTSFC or the <tsfc> function.
double tsfc(const TurbineModel& t, const EngineState& s, const EngineInputs& in) {
  if (t.tsfc_is_fn) return t.tsfc_fn.eval(in.v, *in.rng);
  return t.tsfc * std::sqrt(in.temperature / 389.7) * (0.84 + (1 - s.n2norm) * (1 - s.n2norm));
}

double off(const TurbineModel& t, EngineState& s, const EngineInputs& in) {
  const double dt = in.dt;
  s.running = false;
  s.fuel_flow_pph = seek(s.fuel_flow_pph, 0, 1000.0, 10000.0, dt);
  if (!t.disable_windmill) {
    s.n1 = seek(s.n1, in.qbar / 10.0, s.n1 / 2.0 + 0.1, s.n1 / t.n1_spindown, dt);
    s.n2 = seek(s.n2, in.qbar / 15.0, s.n2 / 2.0 + 0.1, s.n2 / t.n2_spindown, dt);
  } else {
    s.n1 = seek(s.n1, 0, s.n1 / 2.0, s.n1 / t.n1_spindown, dt);
    s.n2 = seek(s.n2, 0, s.n2 / 2.0, s.n2 / t.n2_spindown, dt);
  }
  s.egt_c = seek(s.egt_c, in.tat_c, 11.7, 7.3, dt);
  s.oil_temp_k = seek(s.oil_temp_k, in.tat_c + 273.0, 0.2, 0.2, dt);
  s.oil_press_psi = s.n2 * 0.62;
  s.nozzle_pos = seek(s.nozzle_pos, 1.0, 0.8, 0.8, dt);
  s.epr = seek(s.epr, 1.0, 0.2, 0.2, dt);
  s.augmentation = false;
  return 0.0;
}

// The Injection function's thrust factor; 1 for an injected engine that has none (JSBSim would
// dereference a null lookup there).
double injection_factor(const TurbineModel& t, const double* v) {
  return t.injection_fn == kNoProp ? 1.0 : v[t.injection_fn];
}

double atsfc(const TurbineModel& t, const EngineInputs& in) {
  return t.atsfc_is_fn ? t.atsfc_fn.eval(in.v, *in.rng) : t.atsfc;
}

double run(const TurbineModel& t, EngineState& s, const EngineInputs& in, const double* v) {
  const double dt = in.dt;
  const double idle = t.mil_thrust * v[t.idle_thrust];
  const double mil = (t.mil_thrust - idle) * v[t.mil_thrust_fn];
  s.running = true;
  s.starter = false;
  s.n1_factor = s.max_n1 - t.idle_n1;
  s.n2_factor = s.max_n2 - t.idle_n2;
  if (t.injected == 1 && s.injection && s.inj_water_norm > 0) {
    s.n1_factor += s.inj_n1_inc;
    s.n2_factor += s.inj_n2_inc;
  }
  s.n2 = seek(s.n2, t.idle_n2 + s.throttle * s.n2_factor, spool(t, s, in, 2, t.n2_spool_up, v),
              spool(t, s, in, 3, t.n2_spool_down, v), dt);
  s.n1 = seek(s.n1, t.idle_n1 + s.throttle * s.n1_factor, spool(t, s, in, 0, t.n1_spool_up, v),
              spool(t, s, in, 1, t.n1_spool_down, v), dt);
  s.n2norm = (s.n2 - t.idle_n2) / s.n2_factor;
  double thrust = idle + mil * s.n2norm * s.n2norm;
  s.egt_c = in.tat_c + 363.1 + s.throttle * 357.1;
  s.oil_press_psi = s.n2 * 0.62;
  s.oil_temp_k = seek(s.oil_temp_k, 366.0, 1.2, 0.1, dt);
  if (!s.augmentation) {
    s.corrected_tsfc = tsfc(t, s, in);
    s.fuel_flow_pph = seek(s.fuel_flow_pph, thrust * s.corrected_tsfc, 1000.0, 10000.0, dt);
    if (s.fuel_flow_pph < t.idle_ff) s.fuel_flow_pph = t.idle_ff;
    s.nozzle_pos = seek(s.nozzle_pos, 1.0 - s.n2norm, 0.8, 0.8, dt);
    thrust = thrust * (1.0 - s.bleed);
    s.epr = 1.0 + thrust / t.mil_thrust;
  }
  if (t.aug_method == 1) s.augmentation = s.throttle > 0.99 && s.n2 > 97.0;
  if (t.augmented == 1 && s.augmentation && t.aug_method < 2) {
    thrust = v[t.aug_thrust] * t.max_thrust;
    s.fuel_flow_pph = seek(s.fuel_flow_pph, thrust * atsfc(t, in), 5000.0, 10000.0, dt);
    s.nozzle_pos = seek(s.nozzle_pos, 1.0, 0.8, 0.8, dt);
  }
  if (t.aug_method == 2) {
    if (s.augment_cmd > 0.0) {
      s.augmentation = true;
      const double tdiff = t.max_thrust * v[t.aug_thrust] - thrust;
      thrust += tdiff * std::min(s.augment_cmd, 1.0);
      s.fuel_flow_pph = seek(s.fuel_flow_pph, thrust * atsfc(t, in), 5000.0, 10000.0, dt);
      s.nozzle_pos = seek(s.nozzle_pos, 1.0, 0.8, 0.8, dt);
    } else {
      s.augmentation = false;
    }
  }
  if (t.injected == 1 && s.injection && s.inj_water_norm > 0.0) {
    s.inj_timer += dt;
    if (s.inj_timer < t.injection_time) {
      thrust = thrust * injection_factor(t, v);
      s.inj_water_norm = 1.0 - s.inj_timer / t.injection_time;
    } else {
      s.injection = false;
      s.inj_water_norm = 0.0;
    }
  }
  if (s.cutoff || s.starved) s.phase = TurbinePhase::kOff;
  return thrust;
}

double spin_up(const TurbineModel& t, EngineState& s, const EngineInputs& in) {
  const double dt = in.dt;
  s.running = false;
  s.fuel_flow_pph = 0.0;
  s.n2 = seek(s.n2, t.ignition_n2, t.n2_spinup, s.n2 / 2.0, dt);
  s.n1 = seek(s.n1, t.ignition_n1, t.n1_spinup, s.n1 / 2.0, dt);
  s.egt_c = seek(s.egt_c, in.tat_c, 11.7, 7.3, dt);
  s.oil_press_psi = s.n2 * 0.62;
  s.oil_temp_k = seek(s.oil_temp_k, in.tat_c + 273.0, 0.2, 0.2, dt);
  s.epr = 1.0;
  s.nozzle_pos = 1.0;
  if (!s.starter) s.phase = TurbinePhase::kOff;
  return 0.0;
}

double start(const TurbineModel& t, EngineState& s, const EngineInputs& in) {
  const double dt = in.dt;
  if (s.n2 > 15.0 && !s.starved) {  // 15% N2 needed for a start
    s.cranking = true;
    if (s.n2 < t.idle_n2) {
      s.n2 = seek(s.n2, t.idle_n2, t.n2_start_rate, s.n2 / 2.0, dt);
      s.n1 = seek(s.n1, t.idle_n1, t.n1_start_rate, s.n1 / 2.0, dt);
      s.egt_c = seek(s.egt_c, in.tat_c + 363.1, 21.3, 7.3, dt);
      s.fuel_flow_pph = t.idle_ff * s.n2 / t.idle_n2;
      s.oil_press_psi = s.n2 * 0.62;
      if (!s.starter && in.qbar < 30.0) s.phase = TurbinePhase::kOff;  // aborted start
    } else {
      s.phase = TurbinePhase::kRun;
      s.running = true;
      s.starter = false;
      s.cranking = false;
    }
  } else {
    s.phase = TurbinePhase::kOff;
    s.starter = false;
  }
  return 0.0;
}

double stall(const TurbineModel& t, EngineState& s, const EngineInputs& in) {
  s.egt_c = in.tat_c + 903.14;
  s.fuel_flow_pph = t.idle_ff;
  s.n1 = seek(s.n1, in.qbar / 10.0, 0, s.n1 / 10.0, in.dt);
  s.n2 = seek(s.n2, in.qbar / 15.0, 0, s.n2 / 10.0, in.dt);
  if (s.throttle < 0.01) {
    s.phase = TurbinePhase::kRun;  // throttle to idle clears the stall
    s.stalled = false;
  }
  return 0.0;
}

double seize(const TurbineModel& t, EngineState& s, const EngineInputs& in) {
  s.n2 = 0.0;
  s.n1 = seek(s.n1, in.qbar / 20.0, 0, s.n1 / 15.0, in.dt);
  s.fuel_flow_pph = s.cutoff ? 0.0 : t.idle_ff;
  s.oil_press_psi = 0.0;
  s.oil_temp_k = seek(s.oil_temp_k, in.tat_c + 273.0, 0, 0.2, in.dt);
  s.running = false;
  return 0.0;
}

// FGTurbine::Trim: the thrust the engine settles to at this throttle.
double trim(const TurbineModel& t, EngineState& s, const double* v) {
  const double idle = t.mil_thrust * v[t.idle_thrust];
  const double mil = (t.mil_thrust - idle) * v[t.mil_thrust_fn];
  const double n2 = t.idle_n2 + s.throttle * s.n2_factor;
  const double n2norm = (n2 - t.idle_n2) / s.n2_factor;
  double thrust = (idle + mil * n2norm * n2norm) * (1.0 - s.bleed);
  if (t.aug_method == 1) s.augmentation = s.throttle > 0.99 && n2 > 97.0;
  if (t.augmented == 1 && s.augmentation && t.aug_method < 2)
    thrust = t.max_thrust * v[t.aug_thrust];
  if (t.aug_method == 2 && s.augment_cmd > 0.0) {
    const double tdiff = t.max_thrust * v[t.aug_thrust] - thrust;
    thrust += tdiff * std::min(s.augment_cmd, 1.0);
  }
  if (t.injected == 1 && s.injection) thrust = thrust * injection_factor(t, v);
  return thrust;
}

void select_phase(const TurbineModel& t, EngineState& s, const EngineInputs& in) {
  if (s.phase == TurbinePhase::kTrim && in.dt > 0) {
    if (s.running && !s.starved) {
      s.phase = TurbinePhase::kRun;
      s.n1_factor = s.max_n1 - t.idle_n1;
      s.n2_factor = s.max_n2 - t.idle_n2;
      s.n2 = t.idle_n2 + s.throttle * s.n2_factor;
      s.n1 = t.idle_n1 + s.throttle * s.n1_factor;
      s.oil_temp_k = 366.0;
      s.cutoff = false;
    } else {
      s.phase = TurbinePhase::kOff;
      s.cutoff = true;
      s.egt_c = in.tat_c;
    }
  }
  if (!s.running && s.cutoff && s.starter && s.phase == TurbinePhase::kOff)
    s.phase = TurbinePhase::kSpinUp;
  if ((s.starter || in.qbar > 30.0) && !s.running && !s.cutoff && s.n2 > 15.0)
    s.phase = TurbinePhase::kStart;
  if (s.cutoff && s.phase != TurbinePhase::kSpinUp) s.phase = TurbinePhase::kOff;
  if (in.dt == 0 && in.suspended) s.phase = TurbinePhase::kTrim;
  if (s.starved) s.phase = TurbinePhase::kOff;
  if (s.stalled) s.phase = TurbinePhase::kStall;
  if (s.seized) s.phase = TurbinePhase::kSeize;
}

}  // namespace

void turbine_calculate(const EngineModel& e, EngineState& s, const EngineInputs& in, double* v) {
  const TurbineModel& t = e.turbine;
  s.throttle = in.throttle;
  if (s.throttle > 1.0) {
    s.augment_cmd = s.throttle - 1.0;
    s.throttle -= s.augment_cmd;
  } else {
    s.augment_cmd = 0.0;
  }
  select_phase(t, s, in);
  double thrust = 0.0;
  switch (s.phase) {
    case TurbinePhase::kOff:
      thrust = off(t, s, in);
      break;
    case TurbinePhase::kRun:
      thrust = run(t, s, in, v);
      break;
    case TurbinePhase::kSpinUp:
      thrust = spin_up(t, s, in);
      break;
    case TurbinePhase::kStart:
      thrust = start(t, s, in);
      break;
    case TurbinePhase::kStall:
      thrust = stall(t, s, in);
      break;
    case TurbinePhase::kSeize:
      thrust = seize(t, s, in);
      break;
    case TurbinePhase::kTrim:
      thrust = trim(t, s, v);
      break;
  }
  thruster_calculate(e.thruster, s.thruster, in, thrust);
}

double turbine_fuel_need(const EngineModel& /*e*/, EngineState& s, const EngineInputs& in) {
  s.fuel_flow_rate = s.fuel_flow_pph / 3600.0;
  s.fuel_expended = s.fuel_flow_rate * in.dt;
  if (!s.starved) s.fuel_used += s.fuel_expended;
  return s.fuel_expended;
}

void turbine_reset(const EngineModel& e, EngineState& s, const EngineInputs& in, double* v) {
  const TurbineModel& t = e.turbine;
  s.n1 = s.n2 = 0.0;
  s.inj_n1_inc = t.inj_n1_inc0;
  s.inj_n2_inc = t.inj_n2_inc0;
  s.n2norm = 0.0;
  s.corrected_tsfc = tsfc(t, s, in);
  s.augment_cmd = 0.0;
  s.inj_water_norm = t.inj_water_norm0;
  s.inj_timer = 0.0;
  s.inlet_pos = s.nozzle_pos = 1.0;
  s.stalled = s.seized = s.augmentation = s.injection = false;
  s.cutoff = true;
  s.phase = TurbinePhase::kOff;
  s.egt_c = in.tat_c;
  s.oil_temp_k = in.tat_c + 273.0;
  s.bleed = t.bleed;
  s.max_n1 = t.max_n1;
  s.max_n2 = t.max_n2;
  s.n1_factor = t.max_n1 - t.idle_n1;
  s.n2_factor = t.max_n2 - t.idle_n2;
  s.epr = 1.0;
  (void)v;
}

void turbine_init_running(const EngineModel& e, EngineState& s, EngineInputs& in, double* v) {
  const TurbineModel& t = e.turbine;
  s.cutoff = false;
  s.running = true;
  s.n1_factor = s.max_n1 - t.idle_n1;
  s.n2_factor = s.max_n2 - t.idle_n2;
  s.n2 = t.idle_n2 + s.throttle * s.n2_factor;
  s.n1 = t.idle_n1 + s.throttle * s.n1_factor;
  turbine_calculate(e, s, in, v);
  s.phase = TurbinePhase::kRun;
}

void turbine_publish(const EngineModel& e, const EngineState& s, double* v) {
  const TurbineModel& t = e.turbine;
  v[t.n1] = s.n1;
  v[t.n2] = s.n2;
  v[t.injection_cmd] = s.injection ? 1.0 : 0.0;
  v[t.seized] = s.seized ? 1.0 : 0.0;
  v[t.stalled] = s.stalled ? 1.0 : 0.0;
  v[t.bleed_factor] = s.bleed;
  v[t.max_n1_p] = s.max_n1;
  v[t.max_n2_p] = s.max_n2;
  v[t.inj_timer] = s.inj_timer;
  v[t.inj_water] = s.inj_water_norm;
  v[t.inj_n1] = s.inj_n1_inc;
  v[t.inj_n2] = s.inj_n2_inc;
  v[t.tsfc_p] = s.corrected_tsfc;
  v[t.atsfc_p] = t.atsfc_is_fn ? 0.0 : t.atsfc;
}

void turbine_pull(const EngineModel& e, EngineState& s, const double* v) {
  const TurbineModel& t = e.turbine;
  s.n1 = v[t.n1];
  s.n2 = v[t.n2];
  s.injection = v[t.injection_cmd] != 0.0;
  s.seized = v[t.seized] != 0.0;
  s.stalled = v[t.stalled] != 0.0;
  s.bleed = v[t.bleed_factor];
  s.max_n1 = v[t.max_n1_p];
  s.max_n2 = v[t.max_n2_p];
  s.inj_timer = v[t.inj_timer];
  s.inj_water_norm = v[t.inj_water];
  s.inj_n1_inc = v[t.inj_n1];
  s.inj_n2_inc = v[t.inj_n2];
}

}  // namespace sortie
