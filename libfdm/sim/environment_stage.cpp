#include "libfdm/sim/environment_stage.h"

#include <cmath>

#include "libfdm/model/airspeed.h"

namespace sortie {

namespace {

// JSBSim's fpstokts, 1 / (1852 / (3600 fttom)): c1723's vc-kts is 8.47e-8 below JSBSim's with
// 1 / 1.68781 where every other airspeed column agrees to 1e-12.
constexpr double kFpsToKts = 1.0 / (1852.0 / (3600 * 0.3048));

// atmosphere/override/* written by the model's own functions (evaluated here, first).
void apply_atmosphere_overrides(const Model& m, State& s, AtmosphereInputs& in) {
  using A = Model::AtmosphereOverride;
  for (const auto& o : m.atmosphere_functions) {
    const double x = o.fn.expr.eval(s.v.data(), s.rng);
    s.v[o.fn.output] = x;
    if (o.kind == A::kTemperature) in.override_temperature_r = x;
    if (o.kind == A::kPressure) in.override_pressure_psf = x;
    if (o.kind == A::kDensity) in.override_density_slug_ft3 = x;
  }
}

}  // namespace

void run_atmosphere(const Model& m, State& s) {
  const CoreSlots& k = m.s;
  auto& v = s.v;
  AtmosphereInputs in;
  in.sea_level.delta_t_r = v[k.delta_T];
  in.sea_level.graded_delta_t_r = s.atmosphere.built_for.graded_delta_t_r;
  in.sea_level.p_sl_psf = v[k.P_sl_psf];
  in.vapor_mass_fraction = s.vapor_mass_fraction;
  apply_atmosphere_overrides(m, s, in);
  if (sea_level_changed(s.atmosphere, in)) s.atmosphere = make_atmosphere_config(in.sea_level);
  const AirState a = evaluate_atmosphere(s.atmosphere, in, v[k.h_sl]);
  v[k.T_R] = a.temperature_r;
  v[k.P_psf] = a.pressure_psf;
  v[k.rho] = a.density_slug_ft3;
  v[k.a_fps] = a.sound_speed_fps;
  v[k.T_sl] = a.t_sl_r;
  v[k.P_sl_psf] = a.p_sl_psf;
  v[k.rho_sl] = a.rho_sl_slug_ft3;
  v[k.a_sl] = a.a_sl_fps;
  v[k.atm_theta] = a.theta;
  v[k.atm_sigma] = a.sigma;
  v[k.atm_delta] = a.delta;
  v[k.atm_a_ratio] = a.a_ratio;
  v[k.density_alt] = a.density_altitude_ft;
  v[k.pressure_alt] = a.pressure_altitude_ft;
  v[k.delta_T] = a.delta_t_r;
  v[k.sat_vapor_pressure] = a.saturated_vapor_pressure_psf;
  v[k.vapor_pressure] = a.vapor_pressure_psf;
  v[k.vapor_ppm] = a.vapor_fraction_ppm;
  v[k.rel_humidity] = a.relative_humidity_pct;
  v[k.dew_point] = a.dew_point_r;
  s.kinematic_viscosity = a.kinematic_viscosity_ft2_s;
  v[k.abs_visc] = a.viscosity_slug_ft_s;
  v[k.kin_visc] = a.kinematic_viscosity_ft2_s;
  s.vapor_mass_fraction = a.vapor_mass_fraction;
}

void reset_atmosphere(const Model& m, State& s) {
  s.v[m.s.delta_T] = 0.0;
  s.v[m.s.sl_graded_delta_T] = 0.0;
  s.v[m.s.P_sl_psf] = atmo::kStdSlPressurePsf;
  s.atmosphere = make_atmosphere_config();
}

void publish_airspeeds(double mach, double p_psf, double t_r, double qbar, const CoreSlots& k,
                       std::vector<double>& v) {
  const AirData d = air_data(mach, qbar, p_psf, t_r);
  v[k.vc_fps] = d.vcas_fps;
  v[k.vc_kts] = d.vcas_fps * kFpsToKts;
  v[k.ve_fps] = d.veas_fps;
  v[k.ve_kts] = d.veas_fps * kFpsToKts;
  v[k.pt_psf] = d.total_pressure_psf;
  v[k.tat_r] = d.total_temperature_r;
  v[k.tat_c] = (d.total_temperature_r - 491.67) / 1.8;
}

// The load factors' reference (FGAuxiliary's in.StandardGravity): the standard 9.80665 m/s^2,
// whatever the planet. JSBSim's n-pilot-z-norm over a-pilot-z-ft_sec2 in c1723's output is
// 1/32.17404855643 to 13 digits, where GM/a^2 of the WGS84 Earth would be 32.1466.
double standard_gravity_fps2(const Planet& /*p*/) { return 9.80665 / 0.3048; }

}  // namespace sortie
