// Propulsion state set-up, reset, property commands and publication.
#include <cmath>

#include "libfdm/model/atmosphere.h"
#include "libfdm/sim/propulsion_parts.h"
#include "libfdm/sim/propulsion_run.h"
#include "libfdm/sim/stage.h"

namespace sortie {

namespace {

bool applies(const State& s, const PropulsionModel& p, std::size_t i) {
  const double active = s.v[p.active_engine];
  return active < 0 || active >= static_cast<double>(p.engines.size()) ||
         static_cast<std::size_t>(active) == i;
}

// FGTurboProp has no ResetToIC of its own: FGEngine's leaves its N1, phase, temperatures and
// settings as they were.
void keep_turboprop(const EngineState& keep, EngineState& es) {
  es.phase = keep.phase;
  es.n1 = keep.n1;
  es.cutoff = keep.cutoff;
  es.reversed = keep.reversed;
  es.itt_c = keep.itt_c;
  es.eng_temp_c = keep.eng_temp_c;
  es.oil_temp_k = keep.oil_temp_k;
  es.oil_press_psi = keep.oil_press_psi;
  es.combustion_eff = keep.combustion_eff;
  es.ielu_intervent = keep.ielu_intervent;
  es.old_throttle = keep.old_throttle;
  es.start_time = keep.start_time;
  es.throttle = keep.throttle;
  es.hp = keep.hp;
}

// Settings that JSBSim's ResetToIC leaves alone, read from their properties.
void keep_settings(const EngineModel& e, const double* v, EngineState& es) {
  if (e.type == EngineType::kPiston) {
    const PistonModel& p = e.piston;
    es.friction_hp = v[p.friction_hp];
    es.isfc = v[p.bsfc];
    es.starter_gain = v[p.starter_norm];
    es.vol_eff = v[p.vol_eff];
    es.z_airbox = v[p.airbox];
    es.ram_air_factor = v[p.ram_air];
    es.cooling_factor = v[p.cooling];
    es.boost_speed = static_cast<int>(v[p.boost_speed]);
  } else if (e.type == EngineType::kTurbine) {
    const TurbineModel& t = e.turbine;
    es.bleed = v[t.bleed_factor];
    es.max_n1 = v[t.max_n1_p];
    es.max_n2 = v[t.max_n2_p];
  }
}

// FGEngine::ResetToIC and the engine type's ResetToIC; `keep` carries what JSBSim's reset
// leaves alone (settings, magnetos, blade pitch, orientation).
void reset_engine(const EngineModel& e, EngineState& es, const EngineInputs& in, double* v,
                  bool first) {
  const EngineState keep = es;
  es = EngineState{};
  thruster_reset(e.thruster, es.thruster);
  // JSBSim's FGPiston calls ResetToIC from its constructor, while FGPropulsion's inputs still
  // hold the atmosphere FGFDMExec::Allocate initialised: the standard day at sea level, not the
  // IC altitude. The manifold pressure starts there and lags (1 s) towards its target; without
  // it c1723's spin-up thrust is 6e-5 low (against JSBSim's fbx-prop-lbs, 0.3 to 2 s).
  EngineInputs piston_in = in;
  if (first) {
    piston_in.pressure = atmo::kStdSlPressurePsf;
    piston_in.temperature = atmo::kStdSlTemperatureR;
  }
  if (e.type == EngineType::kPiston)
    piston_reset(e, es, piston_in);
  else if (e.type == EngineType::kRocket)
    rocket_reset(e, es);
  else if (e.type == EngineType::kTurboprop)
    turboprop_reset(e, es, in);
  else if (e.type == EngineType::kTurbine)
    turbine_reset(e, es, in, v);
  // The engine's settings are properties (JSBSim ties them to the engine's members): a value
  // written before the first evaluation (`--property`, a script's <property>) or before a
  // reset is the one the engine runs with.
  keep_settings(e, v, es);
  if (first) return;
  if (e.type == EngineType::kTurboprop) keep_turboprop(keep, es);
  es.magnetos = keep.magnetos;
  if (e.type == EngineType::kTurbine) es.inj_n1_inc = es.inj_n2_inc = es.inj_water_norm = 0.0;
  es.thruster.pitch = keep.thruster.pitch;
  es.thruster.sense = keep.thruster.sense;
  es.thruster.constant_speed = keep.thruster.constant_speed;
  es.thruster.pitch_angle = keep.thruster.pitch_angle;
  es.thruster.yaw_angle = keep.thruster.yaw_angle;
}

void publish_engine(const EngineModel& e, EngineState& es, double* v) {
  v[e.set_running] = es.running ? 1.0 : 0.0;
  v[e.thrust] = es.thruster.thrust;
  v[e.ff_pps] = es.fuel_flow_rate;
  v[e.ff_gph] = es.fuel_flow_rate * 3600 / e.fuel_density;
  v[e.fuel_used] = es.fuel_used;
  thruster_publish(e.thruster, es.thruster, v);
  if (e.type == EngineType::kPiston)
    piston_publish(e, es, v);
  else if (e.type == EngineType::kRocket)
    rocket_publish(e, es, v);
  else if (e.type == EngineType::kTurboprop)
    turboprop_publish(e, es, v);
  else if (e.type == EngineType::kTurbine)
    turbine_publish(e, es, v);
  else
    electric_publish(e, es, v);
}

void publish_tanks(const Model& m, State& s) {
  const auto& tanks = m.propulsion.tanks;
  for (std::size_t i = 0; i < tanks.size(); ++i) {
    const TankModel& t = tanks[i];
    TankState& ts = s.propulsion.tanks[i];
    s.v[t.contents] = ts.pub_contents = ts.contents;
    s.v[t.pct_full] = ts.pct_full;
    s.v[t.ixx] = ts.ixx;
    s.v[t.iyy] = ts.iyy;
    s.v[t.izz] = ts.izz;
    s.v[t.priority] = ts.priority;
  }
}

void gather_for_commands(const Model& m, State& s) {
  gather_propulsion_inputs(m, s, s.integration_suspended ? 0.0 : s.dt, s.integration_suspended,
                           false);
}

}  // namespace

void ensure_propulsion_state(const Model& m, State& s) {
  const PropulsionModel& p = m.propulsion;
  PropulsionState& ps = s.propulsion;
  if (ps.initialised && ps.tanks.size() == p.tanks.size() && ps.engines.size() == p.engines.size())
    return;
  ps.tanks.clear();
  for (const auto& t : p.tanks) {
    ps.tanks.push_back(initial_tank_state(t));
    tank_inertias(t, ps.tanks.back(), s.v.data(), s.rng);
  }
  ps.engines.assign(p.engines.size(), EngineState{});
  ps.scratch = ps.engines;
  ps.inputs.assign(p.engines.size(), EngineInputs{});
  ps.initialised = true;
  gather_for_commands(m, s);
  for (std::size_t i = 0; i < p.engines.size(); ++i) {
    reset_engine(p.engines[i], ps.engines[i], ps.inputs[i], s.v.data(), true);
    publish_engine(p.engines[i], ps.engines[i], s.v.data());
  }
  if (p.starter_cmd != kNoProp) ps.pub_starter = s.v[p.starter_cmd];
  if (p.cutoff_cmd != kNoProp) ps.pub_cutoff = s.v[p.cutoff_cmd];
}

void reset_propulsion(const Model& m, State& s) {
  const PropulsionModel& p = m.propulsion;
  if (p.engines.empty() && p.tanks.empty()) return;
  ensure_propulsion_state(m, s);
  PropulsionState& ps = s.propulsion;
  auto& v = s.v;
  for (std::size_t i = 0; i < p.tanks.size(); ++i) {
    const TankModel& t = p.tanks[i];
    ps.tanks[i] = initial_tank_state(t);
    v[t.x] = t.xyz_in[0];
    v[t.y] = t.xyz_in[1];
    v[t.z] = t.xyz_in[2];
    v[t.unusable] = t.unusable_gal;
    v[t.external_flow] = 0.0;
    tank_inertias(t, ps.tanks[i], v.data(), s.rng);
  }
  publish_tanks(m, s);
  gather_for_commands(m, s);
  for (std::size_t i = 0; i < p.engines.size(); ++i) {
    reset_engine(p.engines[i], ps.engines[i], ps.inputs[i], v.data(), false);
    publish_engine(p.engines[i], ps.engines[i], v.data());
  }
  if (!p.engines.empty()) {
    v[p.refuel] = v[p.fuel_dump] = 0.0;
    v[p.total_fuel] = v[p.total_oxidizer] = 0.0;
  }
}

bool propulsion_init_running(const Model& m, State& s, int n) {
  const PropulsionModel& p = m.propulsion;
  if (n >= static_cast<int>(p.engines.size())) return false;
  ensure_propulsion_state(m, s);
  PropulsionState& ps = s.propulsion;
  for (std::size_t i = 0; i < p.engines.size(); ++i) {
    if (n >= 0 && static_cast<int>(i) != n) continue;
    const EngineModel& e = p.engines[i];
    EngineInputs& in = ps.inputs[i];
    in.throttle = 1.0;
    in.mixture = 1.0;
    s.v[e.mixture_pos] = s.v[e.mixture_cmd] = 1.0;
    if (e.type == EngineType::kPiston)
      piston_init_running(e, ps.engines[i], in);
    else if (e.type == EngineType::kTurbine)
      turbine_init_running(e, ps.engines[i], in, s.v.data());
    else if (e.type == EngineType::kTurboprop)
      turboprop_init_running(e, ps.engines[i], in);
  }
  Eigen::Vector3d F, M;
  propulsion_steady_state(m, s, F, M);
  publish_propulsion(m, s, F, M);
  return true;
}

void apply_propulsion_commands(const Model& m, State& s) {
  const PropulsionModel& p = m.propulsion;
  PropulsionState& ps = s.propulsion;
  auto& v = s.v;
  for (std::size_t i = 0; i < p.engines.size(); ++i) {
    const EngineModel& e = p.engines[i];
    EngineState& es = ps.engines[i];
    es.running = v[e.set_running] != 0.0;
    thruster_pull(e.thruster, es.thruster, v.data());
    if (e.type == EngineType::kPiston)
      piston_pull(e, es, v.data());
    else if (e.type == EngineType::kRocket)
      rocket_pull(e, es, v.data());
    else if (e.type == EngineType::kTurboprop)
      turboprop_pull(e, es, v.data());
    else if (e.type == EngineType::kTurbine)
      turbine_pull(e, es, v.data());
  }
  if (p.engines.empty()) return;
  ps.fuel_freeze = v[p.fuel_freeze] != 0.0;
  if (p.magneto_cmd != kNoProp && !std::isnan(v[p.magneto_cmd])) {
    for (std::size_t i = 0; i < p.engines.size(); ++i)
      if (p.engines[i].type == EngineType::kPiston && applies(s, p, i))
        ps.engines[i].magnetos = static_cast<int>(v[p.magneto_cmd]);
    v[p.magneto_cmd] = std::nan("");
  }
  if (p.starter_cmd != kNoProp && v[p.starter_cmd] != ps.pub_starter)
    for (std::size_t i = 0; i < p.engines.size(); ++i)
      if (applies(s, p, i)) ps.engines[i].starter = v[p.starter_cmd] != 0.0;
  if (p.cutoff_cmd != kNoProp && v[p.cutoff_cmd] != ps.pub_cutoff)
    for (std::size_t i = 0; i < p.engines.size(); ++i)
      if ((p.engines[i].type == EngineType::kTurbine ||
           p.engines[i].type == EngineType::kTurboprop) &&
          applies(s, p, i))
        ps.engines[i].cutoff = v[p.cutoff_cmd] != 0.0;
  if (!std::isnan(v[p.set_running])) {
    const int n = static_cast<int>(v[p.set_running]);
    v[p.set_running] = std::nan("");
    propulsion_init_running(m, s, n);
    gather_for_commands(m, s);
  }
}

void publish_propulsion(const Model& m, State& s, const Eigen::Vector3d& F,
                        const Eigen::Vector3d& M) {
  const PropulsionModel& p = m.propulsion;
  PropulsionState& ps = s.propulsion;
  auto& v = s.v;
  publish_tanks(m, s);
  if (p.engines.empty()) return;
  bool starter = true, cutoff = true, all_turbo = true;
  const double active = v[p.active_engine];
  for (std::size_t i = 0; i < p.engines.size(); ++i) {
    const EngineModel& e = p.engines[i];
    EngineState& es = ps.engines[i];
    publish_engine(e, es, v.data());
    if (active < 0 || static_cast<std::size_t>(active) == i) {
      starter = starter && es.starter;
      if (e.type != EngineType::kTurbine && e.type != EngineType::kTurboprop) all_turbo = false;
      cutoff = cutoff && es.cutoff;
    }
  }
  if (p.starter_cmd != kNoProp) v[p.starter_cmd] = ps.pub_starter = starter ? 1.0 : 0.0;
  if (p.cutoff_cmd != kNoProp)
    v[p.cutoff_cmd] = ps.pub_cutoff = all_turbo ? (cutoff ? 1.0 : 0.0) : -1.0;
  set3(v, p.fbx, p.fby, p.fbz, F);
  set3(v, p.l, p.m, p.n, M);
}

}  // namespace sortie
