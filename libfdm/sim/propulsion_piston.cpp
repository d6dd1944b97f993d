// JSBSim's FGPiston: manifold pressure from throttle impedance, air and fuel flow, power from
// fuel flow and mixture efficiency minus friction and pumping losses, starter and magnetos,
// exhaust, cylinder-head and oil temperatures.
#include <algorithm>
#include <cmath>
#include <limits>

#include "libfdm/sim/propulsion_parts.h"

namespace sortie {

namespace {

constexpr double kRAir = 287.3;                 // [J/kg/K]
constexpr double kCalorificValueFuel = 47.3e6;  // [J/kg]
constexpr double kCpAir = 1005.0, kCpFuel = 1700.0;

void do_engine_startup(const PistonModel& p, EngineState& s) {
  const bool spark = s.magnetos != 0;
  const bool fuel = s.fuel_flow_rate > 0.0;
  s.cranking = s.starter;
  if (s.running) {
    if (!spark || !fuel) s.running = false;
    if (s.rpm < p.idle_rpm * 0.8) s.running = false;
  } else if (spark && fuel && s.rpm > p.idle_rpm * 0.8) {
    s.running = true;  // allows an in-air start when windmilling
  }
}

void do_boost_control(const PistonModel& p, EngineState& s, double p_amb) {
  if (p.boost_manual) {
    s.boost_speed = std::clamp(s.boost_speed, 0, p.boost_speeds - 1);
    return;
  }
  if (s.boost_speed < p.boost_speeds - 1 &&
      p_amb < p.boost_switch_pressure[s.boost_speed] - p.boost_switch_hysteresis)
    s.boost_speed++;
  if (s.boost_speed > 0 &&
      p_amb > p.boost_switch_pressure[s.boost_speed - 1] + p.boost_switch_hysteresis)
    s.boost_speed--;
}

void do_map(const PistonModel& p, EngineState& s, const EngineInputs& in, double p_amb,
            double p_ram, double piston_speed) {
  const double thr = in.throttle;
  const double zt = (1 - thr) * (1 - thr) * p.z_throttle;
  const double ze = piston_speed > 0 ? p.peak_piston_speed_fps / piston_speed : 999999;
  const double map_coefficient = ze / (ze + s.z_airbox + zt);
  double d_map = s.tmap - p_ram * map_coefficient;
  if (p.mp_lag > in.dt && !in.steady) d_map *= in.dt / p.mp_lag;
  s.tmap -= d_map;
  s.pmep = (s.tmap - p_amb) * s.vol_eff;
  if (p.boosted) {
    const bool takeoff_pos = p.takeoff_boost && thr > 0.98;
    const int b = s.boost_speed;
    const double boost_factor = ((p.boost_mul[b] - 1) / p.rated_rpm[b]) * s.rpm + 1;
    s.map = s.tmap * boost_factor;
    if (!p.boost_override) s.map = std::min(s.map, takeoff_pos ? p.takeoff_map[b] : p.rated_map[b]);
  } else {
    s.map = s.tmap;
  }
  if (p.boost_loss_factor > 0.0) {
    const double gamma = 1.414, nstage = 1;
    s.boost_loss_hp = ((nstage * s.tmap * s.v_dot_air * gamma) / (gamma - 1)) *
                      (std::pow(s.map / s.tmap, (gamma - 1) / (nstage * gamma)) - 1) *
                      p.boost_loss_factor / 745.7;
  } else {
    s.boost_loss_hp = 0;
  }
  s.map_inhg = s.map / kInHgToPa;
}

void do_air_flow(const PistonModel& p, EngineState& s, double p_amb, double t_amb) {
  const double gamma = 1.3;
  double mratio = s.map < 1. ? p.compression_ratio : p_amb / s.map;
  if (mratio > p.compression_ratio) mratio = p.compression_ratio;
  const double ve =
      ((gamma - 1) / gamma) + (p.compression_ratio - mratio) / (gamma * (p.compression_ratio - 1));
  s.rho_air = p_amb / (kRAir * t_amb);
  const double swept_volume = (p.displacement_si * (s.rpm / 60)) / 2;
  s.v_dot_air = swept_volume * s.vol_eff * ve;
  s.m_dot_air = s.v_dot_air * (s.map / (kRAir * t_amb));
}

void do_fuel_flow(const EngineModel& e, EngineState& s, const EngineInputs& in, double p_amb) {
  const double thi_sea_level = 1.3 * in.mixture;
  s.equivalence_ratio = thi_sea_level * 101325.0 / p_amb;
  s.m_dot_fuel = (s.m_dot_air * s.equivalence_ratio) / 14.7;
  s.fuel_flow_rate = s.m_dot_fuel * 2.2046;  // [lbs/s]
  if (s.starved) {
    s.equivalence_ratio = 0.0;
    s.fuel_flow_rate = 0.0;
    s.m_dot_fuel = 0.0;
  }
  s.fuel_flow_pph = s.fuel_flow_rate * 3600;
  s.fuel_flow_gph = s.fuel_flow_pph / e.fuel_density;
}

void do_engine_power(const PistonModel& p, EngineState& s, double piston_speed) {
  s.ihp = -s.friction_hp;
  s.fmep = 0;
  if (s.running) {
    const double me = p.mixture.lookup(s.m_dot_fuel / s.m_dot_air);
    s.fmep = -p.fmep_dynamic * piston_speed * kFtToM - p.fmep_static;
    double power = 1;
    if (s.magnetos != 3) power *= p.spark_fail_drop;
    s.ihp = (s.fuel_flow_pph / s.isfc) * me * power - s.friction_hp;
  } else if (s.cranking) {
    const double rpm = s.rpm < 1.0 ? 1.0 : s.rpm;
    const double k_torque = s.rpm < p.starter_rpm ? 1.0 - s.rpm / p.starter_rpm : 0.0;
    const double torque = p.starter_torque * k_torque * s.starter_gain;
    s.ihp = torque * rpm / 5252;
  }
  // (1/2) * 60 * 745.7: two revolutions per cycle, minutes, watts per hp.
  const double pumping_hp = ((s.pmep + s.fmep) * p.displacement_si * s.rpm) / (p.cycles * 22371);
  s.hp = s.ihp + pumping_hp - s.boost_loss_hp;
  s.pct_power = s.hp / p.max_hp;
}

void do_egt(EngineState& s, const EngineInputs& in, double t_amb, const PistonModel& p) {
  if (s.running && s.m_dot_air > 0.0) {
    s.combustion_eff = p.combustion.lookup(s.equivalence_ratio);
    const double enthalpy = s.m_dot_fuel * kCalorificValueFuel * s.combustion_eff * 0.30;
    const double heat_capacity = kCpAir * s.m_dot_air + kCpFuel * s.m_dot_fuel;
    s.egt_k = t_amb + enthalpy / heat_capacity;
  } else {
    s.combustion_eff = 0;
    const double d_egt_dt = (rankine_to_kelvin(in.temperature) - s.egt_k) / 100.0;
    s.egt_k += d_egt_dt * in.dt;
  }
}

void do_cht(const PistonModel& p, EngineState& s, const EngineInputs& in, double t_amb) {
  const double h1 = -95.0, h2 = -3.95, h3 = -140.0;
  const double arbitrary_area = p.displacement_in3 / 360.0;
  const double cp_head = 800.0, mass_head = p.cylinder_head_mass_kg * p.cylinders;
  const double dt_amb = s.cht_k - t_amb;
  const double v_apparent = in.vc_kts * s.cooling_factor;
  const double m_dot_cooling_air = arbitrary_area * v_apparent * s.rho_air;
  const double dqdt_combustion = s.m_dot_fuel * kCalorificValueFuel * s.combustion_eff * 0.33;
  const double dqdt_forced = (h2 * m_dot_cooling_air * dt_amb) + (h3 * s.rpm * dt_amb / p.max_rpm);
  const double dqdt_free = h1 * dt_amb * arbitrary_area;
  const double dqdt = dqdt_combustion + dqdt_forced + dqdt_free;
  s.cht_k += (dqdt / (cp_head * mass_head)) * in.dt;
}

void do_oil(const PistonModel& p, EngineState& s, const EngineInputs& in, double t_amb) {
  const double efficiency = 0.667;
  const double target = s.cht_k + efficiency * (t_amb - s.cht_k);
  const double time_constant = s.oil_press_psi > 5.0 ? 5000 / s.oil_press_psi : 1000;
  s.oil_temp_k += ((target - s.oil_temp_k) / time_constant) * in.dt;
  s.oil_press_psi = (p.oil_relief_psi / p.oil_rpm_max) * s.rpm;
  if (s.oil_press_psi >= p.oil_relief_psi) s.oil_press_psi = p.oil_relief_psi;
  s.oil_press_psi += (p.design_oil_temp - s.oil_temp_k) * p.oil_viscosity_index * s.oil_press_psi /
                     p.oil_relief_psi;
}

}  // namespace

void piston_reset(const EngineModel& e, EngineState& s, const EngineInputs& in) {
  const PistonModel& p = e.piston;
  s.map_inhg = in.pressure * kPsfToInHg;
  s.map = in.pressure * kPsfToPa;
  s.tmap = s.map;
  const double t_air = rankine_to_kelvin(in.temperature);
  s.oil_temp_k = s.cht_k = s.egt_k = t_air;
  s.thruster.rpm = 0.0;
  s.rpm = 0.0;
  s.oil_press_psi = 0.0;
  s.boost_loss_hp = 0.0;
  s.friction_hp = p.static_friction_hp;
  s.isfc = p.isfc;
  s.starter_gain = p.starter_gain;
  s.vol_eff = p.volumetric_eff;
  s.z_airbox = p.z_airbox;
  s.ram_air_factor = p.ram_air_factor;
  s.cooling_factor = p.cooling_factor;
}

void piston_calculate(const EngineModel& e, EngineState& s, const EngineInputs& in, double* v) {
  const PistonModel& p = e.piston;
  const double p_amb = in.pressure * kPsfToPa;
  const double p_ram = (in.total_pressure * kPsfToPa - p_amb) * s.ram_air_factor + p_amb;
  const double t_amb = rankine_to_kelvin(in.temperature);
  (void)v;
  s.rpm = thruster_engine_rpm(e.thruster, s.thruster);
  const double piston_speed = (s.rpm * p.stroke_in) / 360;
  do_engine_startup(p, s);
  if (p.boosted) do_boost_control(p, s, p_amb);
  do_map(p, s, in, p_amb, p_ram, piston_speed);
  do_air_flow(p, s, p_amb, t_amb);
  do_fuel_flow(e, s, in, p_amb);
  do_engine_power(p, s, piston_speed);
  if (s.ihp < 0.1250) s.running = false;
  do_egt(s, in, t_amb, p);
  do_cht(p, s, in, t_amb);
  do_oil(p, s, in, t_amb);
  s.thruster.advance = in.advance;
  s.thruster.feathered = in.feather;
  double power = s.hp * kHpToFtLbSec;
  if (s.rpm <= 0.1) power = std::max(power, 0.0);  // no negative power on a still prop
  thruster_calculate(e.thruster, s.thruster, in, power);
}

double piston_steady_excess(const EngineModel& e, EngineState& s, const EngineInputs& in,
                            double prop_rpm) {
  const PistonModel& p = e.piston;
  const double p_amb = in.pressure * kPsfToPa;
  const double p_ram = (in.total_pressure * kPsfToPa - p_amb) * s.ram_air_factor + p_amb;
  const double t_amb = rankine_to_kelvin(in.temperature);
  thruster_set_rpm(s.thruster, prop_rpm);
  s.rpm = thruster_engine_rpm(e.thruster, s.thruster);
  const double piston_speed = (s.rpm * p.stroke_in) / 360;
  do_engine_startup(p, s);
  if (p.boosted) do_boost_control(p, s, p_amb);
  EngineInputs settled = in;  // a step at least the manifold lag: the manifold at its target
  settled.dt = std::max(in.dt, p.mp_lag);
  // Twice: the boost loss uses the air flow of the step before.
  for (int i = 0; i < 2; ++i) {
    do_map(p, s, settled, p_amb, p_ram, piston_speed);
    do_air_flow(p, s, p_amb, t_amb);
  }
  do_fuel_flow(e, s, in, p_amb);
  do_engine_power(p, s, piston_speed);
  if (s.ihp < 0.1250) s.running = false;
  s.thruster.advance = in.advance;
  s.thruster.feathered = in.feather;
  double power = s.hp * kHpToFtLbSec;
  if (s.rpm <= 0.1) power = std::max(power, 0.0);
  return propeller_excess_power(e.thruster, s.thruster, in, power);
}

double piston_fuel_need(const EngineModel& /*e*/, EngineState& s, const EngineInputs& in) {
  s.fuel_expended = s.fuel_flow_rate * in.dt;
  if (!s.starved) s.fuel_used += s.fuel_expended;
  return s.fuel_expended;
}

void piston_init_running(const EngineModel& e, EngineState& s, EngineInputs& in) {
  s.magnetos = 3;
  in.mixture = in.pressure_ratio * 1.3;
  thruster_set_rpm(s.thruster, 2.0 * e.piston.idle_rpm / e.thruster.gear_ratio);
  s.running = true;
}

void piston_publish(const EngineModel& e, const EngineState& s, double* v) {
  const PistonModel& p = e.piston;
  v[p.power_hp] = s.hp;
  v[p.friction_hp] = s.friction_hp;
  v[p.bsfc] = s.isfc;
  v[p.starter_norm] = s.starter_gain;
  v[p.vol_eff] = s.vol_eff;
  v[p.map_pa] = s.map;
  v[p.map_inhg] = s.map_inhg;
  v[p.airbox] = s.z_airbox;
  v[p.ram_air] = s.ram_air_factor;
  v[p.cooling] = s.cooling_factor;
  v[p.boost_speed] = s.boost_speed;
  v[p.cht] = kelvin_to_fahrenheit(s.cht_k);
  v[p.oil_temp] = kelvin_to_fahrenheit(s.oil_temp_k);
  v[p.oil_press] = s.oil_press_psi;
  v[p.egt] = kelvin_to_fahrenheit(s.egt_k);
  if (p.boostloss_hp != kNoProp) v[p.boostloss_hp] = s.boost_loss_hp;
  v[p.afr] = s.equivalence_ratio > 0.0 ? 14.7 / s.equivalence_ratio
                                       : std::numeric_limits<double>::infinity();
}

void piston_pull(const EngineModel& e, EngineState& s, const double* v) {
  const PistonModel& p = e.piston;
  s.hp = v[p.power_hp];
  s.friction_hp = v[p.friction_hp];
  s.isfc = v[p.bsfc];
  s.starter_gain = v[p.starter_norm];
  s.vol_eff = v[p.vol_eff];
  s.map = v[p.map_pa];
  s.map_inhg = v[p.map_inhg];
  s.z_airbox = v[p.airbox];
  s.ram_air_factor = v[p.ram_air];
  s.cooling_factor = v[p.cooling];
  s.boost_speed = static_cast<int>(v[p.boost_speed]);
}

}  // namespace sortie
