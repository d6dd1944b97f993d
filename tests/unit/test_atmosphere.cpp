#include <gtest/gtest.h>

#include <cmath>

#include "libfdm/model/airspeed.h"
#include "libfdm/model/atmosphere.h"

namespace sortie {
namespace {

constexpr double kPaToPsf = 1.0 / 47.880259;  // exact-enough SI conversion for the ISA tables

double rel(double a, double b) { return std::fabs(a - b) / std::fabs(b); }

// Independent closed form of the layered atmosphere in geopotential altitude: integrate layer by
// layer from sea level with JSBSim's constants. Tolerance against it: 1e-12 relative (round-off
// of pow/exp over at most eight layers).
struct ClosedForm {
  double t_r, p_psf;
};
ClosedForm closed_form(double h_geopot, double bias = 0.0, double p_sl = 2116.228) {
  const double hb[] = {0.0,         36089.2388,  65616.7979,  104986.8766, 154199.4751,
                       167322.8346, 232939.6325, 278385.8268, 298556.4304};
  const double tb[] = {518.67, 389.97, 389.97, 411.57, 487.17, 487.17, 386.37, 336.5028, 336.5028};
  const double r = atmo::kRdry, g0 = atmo::kG0;
  double p = p_sl;
  for (int i = 0; i < 8; ++i) {
    const double lapse = (tb[i + 1] - tb[i]) / (hb[i + 1] - hb[i]);
    const bool last = (i == 7) || h_geopot < hb[i + 1];
    const double dh = (last ? h_geopot : hb[i + 1]) - hb[i];
    const double t0 = tb[i] + bias;
    p = lapse == 0.0 ? p * std::exp(-g0 * dh / (r * t0))
                     : p * std::pow(t0 / (t0 + lapse * dh), g0 / (r * lapse));
    if (last) return {t0 + lapse * dh, p};
  }
  return {0, 0};
}

TEST(Atmosphere, SeaLevelStandardDay) {
  const auto cfg = make_atmosphere_config();
  const AirState s = evaluate_atmosphere(cfg, {}, 0.0);
  EXPECT_DOUBLE_EQ(s.temperature_r, 518.67);
  EXPECT_DOUBLE_EQ(s.pressure_psf, 2116.228);  // JSBSim's P_sl (textbook 2116.22, 1 Pa rounding)
  EXPECT_NEAR(s.pressure_psf, 2116.22, 0.01);
  // Textbook rho_sl 0.0023769 slug/ft^3, given to 5 significant digits.
  EXPECT_NEAR(s.density_slug_ft3, 0.0023769, 0.5e-7);
  EXPECT_NEAR(s.sound_speed_fps, 1116.45, 0.01);  // textbook 1116.45 ft/s
  // Sutherland viscosity at 518.67 R: textbook 3.737e-7 slug/(ft s), 4 digits.
  EXPECT_NEAR(s.viscosity_slug_ft_s, 3.737e-7, 0.0005e-7);
  EXPECT_DOUBLE_EQ(s.theta, 1.0);
  EXPECT_DOUBLE_EQ(s.sigma, 1.0);
  EXPECT_DOUBLE_EQ(s.delta, 1.0);
  EXPECT_DOUBLE_EQ(s.a_ratio, 1.0);
  EXPECT_NEAR(s.pressure_altitude_ft, 0.0, 1e-9);
  EXPECT_NEAR(s.density_altitude_ft, 0.0, 1e-9);
  EXPECT_EQ(s.vapor_mass_fraction, 0.0);
  EXPECT_DOUBLE_EQ(s.gas_constant, atmo::kRdry);
}

TEST(Atmosphere, TropopauseAt11km) {
  const auto cfg = make_atmosphere_config();
  const double z = geometric_altitude(36089.2388);  // 11 km geopotential
  const AirState s = evaluate_atmosphere(cfg, {}, z);
  EXPECT_NEAR(s.temperature_r, 389.97, 1e-9);
  const double lapse = (389.97 - 518.67) / 36089.2388;
  const double p11 = 2116.228 * std::pow(389.97 / 518.67, -atmo::kG0 / (atmo::kRdry * lapse));
  EXPECT_LT(rel(s.pressure_psf, p11), 1e-12);
  // ISA table: 22632.06 Pa; JSBSim's constants (M = 28.9645, P_sl = 2116.228 psf) sit within 2e-5.
  EXPECT_LT(rel(s.pressure_psf, 22632.06 * kPaToPsf), 2e-5);
  EXPECT_LT(rel(s.density_slug_ft3, p11 / (atmo::kRdry * 389.97)), 1e-12);
}

TEST(Atmosphere, OnePointInEachLayerMatchesClosedForm) {
  const auto cfg = make_atmosphere_config();
  const double mids[] = {18000.0,  50000.0,  85000.0,  130000.0, 160000.0,
                         200000.0, 255000.0, 290000.0, 310000.0};
  for (double h : mids) {
    const double z = geometric_altitude(h);
    const AirState s = evaluate_atmosphere(cfg, {}, z);
    const ClosedForm c = closed_form(h);
    if (h < 298556.4304) {
      EXPECT_LT(rel(s.temperature_r, c.t_r), 1e-12) << h;
    }
    EXPECT_LT(rel(s.pressure_psf, c.p_psf), 1e-12) << h;
    EXPECT_LT(rel(s.density_slug_ft3, s.pressure_psf / (atmo::kRdry * s.temperature_r)), 1e-14);
    EXPECT_LT(rel(s.sound_speed_fps, std::sqrt(1.4 * atmo::kRdry * s.temperature_r)), 1e-14);
  }
}

TEST(Atmosphere, LayerBasesMatchPublishedUs1976) {
  // US 1976 Table I pressures at the layer bases (geopotential km -> Pa). JSBSim's rounded
  // base temperatures (411.57 vs 411.57 exact, 336.5028) and M = 28.9645 keep it within 2e-4.
  const auto cfg = make_atmosphere_config();
  const double km[] = {20.0, 32.0, 47.0, 51.0, 71.0};
  const double pa[] = {5474.889, 868.0187, 110.9063, 66.93887, 3.956420};
  for (int i = 0; i < 5; ++i) {
    const double z = geometric_altitude(km[i] * 1000.0 / 0.3048);
    EXPECT_LT(rel(atmosphere_pressure(cfg, z), pa[i] * kPaToPsf), 2e-4) << km[i];
  }
}

TEST(Atmosphere, TemperatureBiasShiftsEveryAltitude) {
  SeaLevelInputs sl;
  sl.delta_t_r = 10.0;
  const auto cfg = make_atmosphere_config(sl);
  AtmosphereInputs in;
  in.sea_level = sl;
  for (double h : {0.0, 20000.0, 36089.2388, 60000.0, 150000.0}) {
    const double z = geometric_altitude(h);
    const AirState s = evaluate_atmosphere(cfg, in, z);
    const ClosedForm c = closed_form(h, 10.0);
    EXPECT_NEAR(s.temperature_r, closed_form(h).t_r + 10.0, 1e-9) << h;
    EXPECT_LT(rel(s.pressure_psf, c.p_psf), 1e-12) << h;
  }
  const AirState sl_state = evaluate_atmosphere(cfg, in, 0.0);
  EXPECT_DOUBLE_EQ(sl_state.t_sl_r, 528.67);
  EXPECT_DOUBLE_EQ(sl_state.delta_t_r, 10.0);
  EXPECT_DOUBLE_EQ(sl_state.pressure_psf, 2116.228);
  // Warmer air is thinner: density altitude above the geometric one (about 66 ft per R low down).
  const AirState s5k = evaluate_atmosphere(cfg, in, 5000.0);
  EXPECT_GT(s5k.density_altitude_ft, 5000.0 + 500.0);
  EXPECT_LT(s5k.density_altitude_ft, 5000.0 + 800.0);
}

TEST(Atmosphere, StandardDayFunctionsIgnoreTheBias) {
  SeaLevelInputs sl;
  sl.delta_t_r = 15.0;
  sl.p_sl_psf = 2050.0;
  const auto cfg = make_atmosphere_config(sl);
  const auto std_cfg = make_atmosphere_config();
  for (double z : {0.0, 25000.0, 70000.0}) {
    EXPECT_DOUBLE_EQ(std_temperature(cfg, z), atmosphere_temperature(std_cfg, z)) << z;
    EXPECT_DOUBLE_EQ(std_pressure(cfg, z), atmosphere_pressure(std_cfg, z)) << z;
  }
}

TEST(Atmosphere, BiasIsCappedAboveAbsoluteZero) {
  SeaLevelInputs sl;
  sl.delta_t_r = -1000.0;
  const auto cfg = make_atmosphere_config(sl);
  EXPECT_DOUBLE_EQ(cfg.temperature_bias_r,
                   1.8 - 336.5028);  // JSBSim's cap: min table T + bias = 1 K
}

TEST(Atmosphere, GradedDeltaRampsOutAtTheTableTop) {
  SeaLevelInputs sl;
  sl.graded_delta_t_r = 20.0;
  const auto cfg = make_atmosphere_config(sl);
  AtmosphereInputs in;
  in.sea_level = sl;
  const double top = 298556.4304;
  EXPECT_NEAR(evaluate_atmosphere(cfg, in, 0.0).temperature_r, 538.67, 1e-9);
  for (double h : {10000.0, 36089.2388, 100000.0, 250000.0, top}) {
    const double z = geometric_altitude(h);
    const double expect = closed_form(h).t_r + 20.0 * (1.0 - h / top);
    EXPECT_NEAR(evaluate_atmosphere(cfg, in, z).temperature_r, expect, 1e-9) << h;
  }
  const AirState s = evaluate_atmosphere(cfg, in, 0.0);
  EXPECT_DOUBLE_EQ(s.t_sl_r, 538.67);
  EXPECT_DOUBLE_EQ(s.graded_delta_t_gradient, 20.0 / top);  // JSBSim reads back the gradient
  // Hydrostatics: pressure from the warmer profile integrates to more pressure aloft.
  EXPECT_GT(evaluate_atmosphere(cfg, in, 30000.0).pressure_psf,
            evaluate_atmosphere(make_atmosphere_config(), {}, 30000.0).pressure_psf);
}

TEST(Atmosphere, SeaLevelPressureScalesTheProfile) {
  SeaLevelInputs sl;
  sl.p_sl_psf = 2000.0;
  const auto cfg = make_atmosphere_config(sl);
  AtmosphereInputs in;
  in.sea_level = sl;
  const auto std_cfg = make_atmosphere_config();
  for (double z : {0.0, 12000.0, 45000.0, 120000.0}) {
    const AirState s = evaluate_atmosphere(cfg, in, z);
    const AirState ref = evaluate_atmosphere(std_cfg, {}, z);
    EXPECT_LT(rel(s.pressure_psf / 2000.0, ref.pressure_psf / 2116.228), 1e-13) << z;
    EXPECT_LT(rel(s.delta, ref.delta), 1e-13) << z;
    EXPECT_DOUBLE_EQ(s.temperature_r, ref.temperature_r);
  }
  // Lower pressure: sea level reads a positive pressure altitude. Closed form
  // h = T0/L ((P/P0)^(-R L/g0) - 1) = 1554.779 ft geopotential = 1554.895 ft geometric.
  EXPECT_NEAR(evaluate_atmosphere(cfg, in, 0.0).pressure_altitude_ft, 1554.895, 1e-3);
}

TEST(Atmosphere, RebuildOnlyWhenSeaLevelInputsChange) {
  const auto cfg = make_atmosphere_config();
  AtmosphereInputs in;
  EXPECT_FALSE(sea_level_changed(cfg, in));
  in.vapor_mass_fraction = 0.001;
  EXPECT_FALSE(sea_level_changed(cfg, in));
  in.sea_level.delta_t_r = 1.0;
  EXPECT_TRUE(sea_level_changed(cfg, in));
}

TEST(Atmosphere, PressureAndDensityAltitudeInvertTheStandardDay) {
  const auto cfg = make_atmosphere_config();
  for (double z : {-1000.0, 0.0, 8000.0, 36151.8, 50000.0, 100000.0, 200000.0}) {
    const AirState s = evaluate_atmosphere(cfg, {}, z);
    EXPECT_NEAR(s.pressure_altitude_ft, z, 1e-6 * std::max(1.0, std::fabs(z))) << z;
    EXPECT_NEAR(s.density_altitude_ft, z, 1e-6 * std::max(1.0, std::fabs(z))) << z;
  }
}

TEST(Atmosphere, OverridesReplaceComputedValues) {
  const auto cfg = make_atmosphere_config();
  AtmosphereInputs in;
  in.override_temperature_r = 400.0;
  AirState s = evaluate_atmosphere(cfg, in, 10000.0);
  EXPECT_DOUBLE_EQ(s.temperature_r, 400.0);
  EXPECT_DOUBLE_EQ(s.pressure_psf, atmosphere_pressure(cfg, 10000.0));
  EXPECT_DOUBLE_EQ(s.density_slug_ft3, s.pressure_psf / (atmo::kRdry * 400.0));
  EXPECT_DOUBLE_EQ(s.sound_speed_fps, std::sqrt(1.4 * atmo::kRdry * 400.0));
  in.override_pressure_psf = 1500.0;
  in.override_density_slug_ft3 = 0.002;
  s = evaluate_atmosphere(cfg, in, 10000.0);
  EXPECT_DOUBLE_EQ(s.pressure_psf, 1500.0);
  EXPECT_DOUBLE_EQ(s.density_slug_ft3, 0.002);
  EXPECT_DOUBLE_EQ(s.sigma, 0.002 / s.rho_sl_slug_ft3);
}

TEST(Atmosphere, HumidityFromRelativeHumidityAndDewPoint) {
  const auto cfg = make_atmosphere_config();
  AtmosphereInputs in;
  const AirState dry = evaluate_atmosphere(cfg, in, 0.0);
  // Saturation at 15 C by Sonntag's Magnus form: 611.2 exp(17.62*15/(243.12+15)) = 1701.672 Pa
  // (JSBSim converts with 47.88 Pa/psf both ways, so the product returns the Pa value).
  EXPECT_NEAR(dry.saturated_vapor_pressure_psf * 47.88, 1701.672, 1e-3);
  in.vapor_mass_fraction = vapor_fraction_from_relative_humidity(cfg, dry, 50.0);
  AirState wet = evaluate_atmosphere(cfg, in, 0.0);
  EXPECT_NEAR(wet.relative_humidity_pct, 50.0, 1e-9);
  EXPECT_LT(wet.dew_point_r, wet.temperature_r);
  // Moist air is lighter (R grows with the vapour fraction): rho < rho_dry.
  EXPECT_GT(wet.gas_constant, atmo::kRdry);
  EXPECT_LT(wet.density_slug_ft3, dry.density_slug_ft3);
  // Writing the dew point back gives the same fraction (to the Magnus inversion's round-off).
  EXPECT_NEAR(vapor_fraction_from_dew_point(cfg, wet, wet.dew_point_r), wet.vapor_mass_fraction,
              1e-12);
  // Supersaturation is capped at 100 %.
  in.vapor_mass_fraction = vapor_fraction_from_ppm(cfg, dry, 30000.0);
  EXPECT_NEAR(evaluate_atmosphere(cfg, in, 0.0).relative_humidity_pct, 100.0, 1e-9);
}

TEST(Airspeed, CalibratedEqualsTrueAtStandardSeaLevel) {
  const double a0 = std_sea_level_sound_speed();
  for (double m : {0.3, 0.8, 1.5, 2.5}) {
    EXPECT_LT(rel(vcalibrated_from_mach(m, 2116.228), m * a0), 1e-9) << m;
    EXPECT_LT(rel(mach_from_vcalibrated(m * a0, 2116.228), m), 1e-9) << m;
  }
}

TEST(Airspeed, PitotPressureClosedForms) {
  // Isentropic: pt/p = (1 + 0.2 M^2)^3.5. Rayleigh at M = 2: pt/p = 5.6404 (NACA 1135, 5 digits).
  EXPECT_LT(rel(pitot_total_pressure(0.6, 1000.0), 1000.0 * std::pow(1.072, 3.5)), 1e-14);
  EXPECT_NEAR(pitot_total_pressure(2.0, 1.0), 5.6404, 0.5e-4);
  EXPECT_DOUBLE_EQ(pitot_total_pressure(-0.1, 700.0), 700.0);
}

TEST(Airspeed, RoundTripAloftAndAirData) {
  const auto cfg = make_atmosphere_config();
  const AirState s = evaluate_atmosphere(cfg, {}, 30000.0);
  for (double m : {0.4, 0.95, 1.8}) {
    const double vc = vcalibrated_from_mach(m, s.pressure_psf);
    EXPECT_LT(vc, m * s.sound_speed_fps);  // thinner air: CAS below TAS
    // JSBSim's fixed ten iterations of AFFTC eq. 4.17 leave ~1e-8 above Mach 1 aloft.
    EXPECT_LT(rel(mach_from_vcalibrated(vc, s.pressure_psf), m), 1e-7) << m;
  }
  const double m = 0.8, vt = m * s.sound_speed_fps;
  const double qbar = 0.5 * s.density_slug_ft3 * vt * vt;
  const AirData d = air_data(m, qbar, s.pressure_psf, s.temperature_r);
  EXPECT_DOUBLE_EQ(d.total_temperature_r, s.temperature_r * (1 + 0.2 * m * m));
  EXPECT_LT(rel(d.veas_fps, vt * std::sqrt(s.density_slug_ft3 / atmo::kStdSlDensity)), 1e-14);
  const AirData zero = air_data(0.0, 0.0, s.pressure_psf, s.temperature_r);
  EXPECT_EQ(zero.vcas_fps, 0.0);
  EXPECT_EQ(zero.veas_fps, 0.0);
}

}  // namespace
}  // namespace sortie
