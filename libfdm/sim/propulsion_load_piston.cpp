#include <cmath>

#include "libfdm/sim/propulsion_load.h"
#include "libfdm/sim/propulsion_parts.h"

namespace sortie {

namespace {

constexpr double kStandardPressurePa = 101320.73;

Table table_1d(std::initializer_list<std::pair<double, double>> rows) {
  Table t;
  t.dim = 1;
  for (const auto& [x, y] : rows) {
    t.rows.push_back(x);
    t.values.push_back(y);
  }
  return t;
}

// FGPiston::GetStdPressure100K [psf].
double std_pressure_100k(double altitude) {
  if (altitude > 100000.0) altitude = 100000.0;
  const double coef[5] = {2116.217, -7.648932746E-2, 1.0925498604E-6, -7.1135726027E-12,
                          1.7470331356E-17};
  double alt = 1.0, press = 0.0;
  for (int i = 0; i <= 4; ++i) {
    press += coef[i] * alt;
    alt *= altitude;
  }
  return press;
}

void read_piston_numbers(const Element& el, PistonModel& p, EngineModel& e) {
  auto num = [&](const char* n, const char* unit, double& out) {
    out = el.child_number_in_or(n, unit, out);
  };
  num("minmp", "INHG", p.min_mp_inhg);
  num("maxmp", "INHG", p.max_mp_inhg);
  num("man-press-lag", "", p.mp_lag);
  num("displacement", "IN3", p.displacement_in3);
  num("maxhp", "HP", p.max_hp);
  num("static-friction", "HP", p.static_friction_hp);
  if (const Element* s = el.child("sparkfaildrop"))
    p.spark_fail_drop = std::clamp(1.0 - s->number(), 0.0, 1.0);
  num("cycles", "", p.cycles);
  num("idlerpm", "", p.idle_rpm);
  num("maxrpm", "", p.max_rpm);
  num("bsfc", "LBS/HP*HR", p.isfc);
  num("volumetric-efficiency", "", p.volumetric_eff);
  num("compression-ratio", "", p.compression_ratio);
  num("bore", "IN", p.bore_in);
  num("stroke", "IN", p.stroke_in);
  num("cylinders", "", p.cylinders);
  num("cylinder-head-mass", "KG", p.cylinder_head_mass_kg);
  num("air-intake-impedance-factor", "", p.z_airbox);
  num("ram-air-factor", "", p.ram_air_factor);
  num("cooling-factor", "", p.cooling_factor);
  num("starter-rpm", "", p.starter_rpm);
  num("starter-torque", "", p.starter_torque);
  num("dynamic-fmep", "PA", p.fmep_dynamic);
  num("static-fmep", "PA", p.fmep_static);
  num("peak-piston-speed", "", p.peak_piston_speed_fps);
  (void)e;
}

void read_boost(const Element& el, PistonModel& p, double rated_boost[3], double rated_power[3],
                double rated_alt[3], double& takeoff_boost) {
  if (!el.child("numboostspeeds")) return;
  p.boost_speeds = static_cast<int>(el.child("numboostspeeds")->number());
  p.boost_override = el.child_number_in_or("boostoverride", "", 0.0) == 1.0;
  p.boost_manual = el.child_number_in_or("boostmanual", "", 0.0) == 1.0;
  takeoff_boost = el.child_number_in_or("takeoffboost", "PSI", 0.0);
  p.boost_loss_factor = el.child_number_in_or("boost-loss-factor", "", 0.0);
  for (int i = 0; i < 3; ++i) {
    const std::string k = std::to_string(i + 1);
    rated_boost[i] = el.child_number_in_or("ratedboost" + k, "PSI", 0.0);
    rated_power[i] = el.child_number_in_or("ratedpower" + k, "HP", 0.0);
    p.rated_rpm[i] = el.child_number_in_or("ratedrpm" + k, "", 2500.0);
    rated_alt[i] = el.child_number_in_or("ratedaltitude" + k, "FT", 0.0);
  }
}

// FGPiston's supercharger set-up and sanity checks.
void setup_boost(PistonModel& p, const double rated_boost[3], const double rated_power[3],
                 const double rated_alt[3], double takeoff_boost) {
  p.takeoff_boost = takeoff_boost > rated_boost[0];
  double switch_alt[2] = {0.0, 0.0};
  for (int i = 0; i < p.boost_speeds; ++i) {
    bool bad = rated_boost[i] <= 0.0 || rated_power[i] <= 0.0 || rated_alt[i] < 0.0;
    if (i > 0 && rated_alt[i] < rated_alt[i - 1]) bad = true;
    if (bad) {
      p.boost_speeds--;
      break;
    }
    if (i < p.boost_speeds - 1) {
      if (switch_alt[i] < rated_alt[i]) switch_alt[i] = rated_alt[i] + 1000;
      p.boost_switch_pressure[i] = std_pressure_100k(switch_alt[i]) * kPsfToPa;
      p.boost_switch_hysteresis = 1000;
    }
    p.rated_map[i] = kStandardPressurePa + rated_boost[i] * 6895;
    if (takeoff_boost > rated_boost[0]) {
      p.takeoff_map[i] = p.rated_map[i] + (takeoff_boost - rated_boost[0]) * 6895;
      p.takeoff_boost = true;
    } else {
      p.takeoff_map[i] = p.rated_map[i];
      p.takeoff_boost = false;
    }
    p.boost_mul[i] = p.rated_map[i] / (std_pressure_100k(rated_alt[i]) * kPsfToPa);
  }
  p.boosted = p.boost_speeds > 0;
}

void derive_piston(PistonModel& p) {
  if (p.starter_rpm < 0.) p.starter_rpm = 2 * p.idle_rpm;
  if (p.starter_torque < 0) p.starter_torque = p.max_hp * 0.4;
  p.displacement_si = p.displacement_in3 * kIn3ToM3;
  p.rated_piston_speed_fps = (p.max_rpm * p.stroke_in) / 360;
  if (p.isfc < 0) {
    double pmep = 29.92 - p.max_mp_inhg;
    pmep *= kInHgToPa * p.volumetric_eff;
    const double fmep = p.fmep_dynamic * p.rated_piston_speed_fps * kFtToM + p.fmep_static;
    const double hp_loss = ((pmep + fmep) * p.displacement_si * p.max_rpm) / (p.cycles * 22371);
    p.isfc = (1.1 * p.displacement_in3 * p.max_rpm * p.volumetric_eff * (p.max_mp_inhg / 29.92)) /
             (9411 * (p.max_hp + hp_loss - p.static_friction_hp));
  }
  if (p.max_mp_inhg > 29.9) p.max_mp_inhg = 29.9;
  p.min_map = p.min_mp_inhg * kInHgToPa;
  p.max_map = p.max_mp_inhg * kInHgToPa;
  if (p.z_airbox < 0.0) {
    const double ze = p.peak_piston_speed_fps / p.rated_piston_speed_fps;
    p.z_airbox = (kStandardPressurePa * ze / p.max_map) - ze;
  }
  p.z_throttle = (p.peak_piston_speed_fps / ((p.idle_rpm * p.stroke_in) / 360)) *
                     (kStandardPressurePa / p.min_map - 1) -
                 p.z_airbox;
}

void define_piston(Model& m, PistonModel& p, int n, const SourceLoc& loc) {
  const std::string b = indexed_name("propulsion/engine", n) + "/";
  auto def = [&](const char* name, std::uint8_t f, double init) {
    PropId id = m.props.define(b + name, f, 0.0, loc);
    m.props.set_initial(id, init);
    return id;
  };
  p.power_hp = def("power-hp", kReadWrite, 0.0);
  p.friction_hp = def("friction-hp", kReadWrite, p.static_friction_hp);
  p.bsfc = def("bsfc-lbs_hphr", kReadWrite, p.isfc);
  p.starter_norm = def("starter-norm", kReadWrite, p.starter_gain);
  p.vol_eff = def("volumetric-efficiency", kReadWrite, p.volumetric_eff);
  p.map_pa = def("map-pa", kReadWrite, 0.0);
  p.map_inhg = def("map-inhg", kReadWrite, 0.0);
  p.airbox = def("air-intake-impedance-factor", kReadWrite, p.z_airbox);
  p.ram_air = def("ram-air-factor", kReadWrite, p.ram_air_factor);
  p.cooling = def("cooling-factor", kReadWrite, p.cooling_factor);
  p.boost_speed = def("boost-speed", kReadWrite, 0.0);
  p.cht = def("cht-degF", kRead, 0.0);
  p.oil_temp = def("oil-temperature-degF", kRead, 0.0);
  p.oil_press = def("oil-pressure-psi", kRead, 0.0);
  p.egt = def("egt-degF", kRead, 0.0);
  if (p.boost_loss_factor > 0.0) {
    p.boostloss_factor = def("boostloss-factor", kReadWrite, p.boost_loss_factor);
    p.boostloss_hp = def("boostloss-hp", kReadWrite, 0.0);
  }
  p.afr = def("AFR", kRead, 0.0);
}

}  // namespace

void load_piston(ModelCompiler& mc, const Element& el, int index, EngineModel& e) {
  PistonModel& p = e.piston;
  read_piston_numbers(el, p, e);
  double rated_boost[3] = {0, 0, 0}, rated_power[3] = {0, 0, 0}, rated_alt[3] = {0, 0, 0};
  double takeoff_boost = 0.0;
  read_boost(el, p, rated_boost, rated_power, rated_alt, takeoff_boost);
  p.oil_rpm_max = p.max_rpm * 0.75;
  p.oil_relief_psi = el.child_number_in_or("oil-pressure-relief-valve-psi", "PSI", 60.0);
  p.design_oil_temp = el.child_number_in_or("design-oil-temp-degK", "DEGK", 358.0);
  p.oil_rpm_max = el.child_number_in_or("oil-pressure-rpm-max", "", p.oil_rpm_max);
  p.oil_viscosity_index = el.child_number_in_or("oil-viscosity-index", "", 0.25);
  bool have_comb = false, have_mix = false;
  for (const Element* t : el.children_named("table")) {
    const std::string name = t->attr_or("name", "");
    if (name == "COMBUSTION") {
      p.combustion = compile_internal_table(*t);
      have_comb = true;
    } else if (name == "MIXTURE") {
      p.mixture = compile_internal_table(*t);
      have_mix = true;
    }
  }
  derive_piston(p);
  if (!have_comb)
    p.combustion = table_1d({{0.00, 0.980},
                             {0.90, 0.980},
                             {1.00, 0.970},
                             {1.05, 0.950},
                             {1.10, 0.900},
                             {1.15, 0.850},
                             {1.20, 0.790},
                             {1.30, 0.700},
                             {1.40, 0.630},
                             {1.50, 0.570},
                             {1.60, 0.525},
                             {2.00, 0.345}});
  if (!have_mix)
    p.mixture = table_1d({{0.05000, 0.00000},
                          {0.05137, 0.00862},
                          {0.05179, 0.21552},
                          {0.05430, 0.48276},
                          {0.05842, 0.70690},
                          {0.06312, 0.83621},
                          {0.06942, 0.93103},
                          {0.07786, 1.00000},
                          {0.08845, 1.00000},
                          {0.09270, 0.98276},
                          {0.10120, 0.93103},
                          {0.11455, 0.72414},
                          {0.12158, 0.45690},
                          {0.12435, 0.23276},
                          {0.12500, 0.00000}});
  define_piston(mc.m, p, index, el.loc);
  setup_boost(p, rated_boost, rated_power, rated_alt, takeoff_boost);
  p.boost_override = p.boost_override;
}

}  // namespace sortie
