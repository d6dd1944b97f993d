#pragma once
// The US 1976 standard atmosphere as JSBSim's FGStandardAtmosphere computes it (its table in
// geopotential ft, its R, g0 and Earth radius, its order of operations), with JSBSim's
// temperature bias, graded delta-T, sea-level pressure, humidity and override hooks.
//
// Use: build an AtmosphereConfig once for the sea-level inputs (make_atmosphere_config), call the
// pure evaluate_atmosphere() every step, and rebuild only when sea_level_changed() says so (a
// script wrote atmosphere/delta-T, atmosphere/SL-graded-delta-T or atmosphere/P-sl-psf).
#include <array>
#include <cmath>
#include <limits>

namespace sortie {

// JSBSim's ISA constants, in its units (FGAtmosphere.h / FGStandardAtmosphere.h / FGJSBBase.h).
namespace atmo {
inline constexpr double kFtToM = 0.3048;
inline constexpr double kKgToSlug = 0.06852168;
inline constexpr double kPsfToPa = 47.88;
inline constexpr double kRstar = 8.31432 * kKgToSlug / (1.8 * (kFtToM * kFtToM));  // [ft lbf/R/mol]
inline constexpr double kMair = 28.9645 * kKgToSlug / 1000.0;                      // [slug/mol]
inline constexpr double kMwater = 18.016 * kKgToSlug / 1000.0;                     // [slug/mol]
inline constexpr double kRdry = kRstar / kMair;               // [ft lbf/(slug R)], JSBSim's Reng0
inline constexpr double kRwater = kRstar / kMwater;           // [ft lbf/(slug R)]
inline constexpr double kG0 = 9.80665 / kFtToM;               // [ft/s^2]
inline constexpr double kGamma = 1.4;                         // SHRatio [-]
inline constexpr double kEarthRadiusFt = 6356766.0 / kFtToM;  // ISA r0 [ft]
inline constexpr double kStdSlTemperatureR = 518.67;          // [R]
inline constexpr double kStdSlPressurePsf = 2116.228;         // [psf]
inline constexpr double kStdSlDensity =
    kStdSlPressurePsf / (kRdry * kStdSlTemperatureR);  // [slug/ft^3]
inline constexpr double kSutherlandR = 198.72;         // [R]
inline constexpr double kBeta = 2.269690E-08;          // [slug/(s ft R^0.5)]
inline constexpr int kRows = 9;                        // rows of the temperature table
inline constexpr int kVaporRows = 10;                  // rows of the max vapour fraction table
}  // namespace atmo

// Standard-day sea-level speed of sound [ft/s] (FGAtmosphere::StdDaySLsoundspeed).
double std_sea_level_sound_speed();

double geopotential_altitude(double geometric_ft);  // [ft], ISA r0
double geometric_altitude(double geopotential_ft);  // [ft]

// The inputs that change the layer tables (JSBSim recomputes lapse rates / pressure breakpoints
// when one is written). Units are the properties' own.
struct SeaLevelInputs {
  double delta_t_r = 0.0;         // atmosphere/delta-T: bias at every altitude [R]
  double graded_delta_t_r = 0.0;  // atmosphere/SL-graded-delta-T: ramped out by 86 km [R]
  double p_sl_psf = atmo::kStdSlPressurePsf;  // atmosphere/P-sl-psf [psf]
  bool operator==(const SeaLevelInputs&) const = default;
};

// Tables for one set of sea-level inputs. Values are after JSBSim's caps (the bias and graded
// delta are limited so that no temperature falls below 1 K; P_sl at least 1e-15 Pa).
struct AtmosphereConfig {
  SeaLevelInputs built_for;                              // what the tables below were computed from
  double temperature_bias_r = 0.0;                       // [R] (capped delta-T)
  double gradient_r_per_ft = 0.0;                        // TemperatureDeltaGradient [R/ft]
  double fadeout_alt_ft = 0.0;                           // gradient fade-out, geopotential [ft]
  std::array<double, atmo::kRows> base_alt_ft{};         // geopotential [ft]
  std::array<double, atmo::kRows> base_temp_r{};         // standard table [R]
  std::array<double, atmo::kRows - 1> lapse_r_per_ft{};  // with the gradient [R/ft]
  std::array<double, atmo::kRows> pressure_psf{};        // with bias, gradient and P_sl [psf]
  std::array<double, atmo::kRows - 1> std_lapse_r_per_ft{};  // standard day [R/ft]
  std::array<double, atmo::kRows> std_pressure_psf{};        // standard day [psf]
  std::array<double, atmo::kRows> std_density_slug_ft3{};    // standard day [slug/ft^3]
  std::array<double, atmo::kVaporRows> vapor_alt_ft{};       // geopotential [ft]
  std::array<double, atmo::kVaporRows> vapor_max_ppm{};      // [ppm of dry air]
  double t_sl_r = atmo::kStdSlTemperatureR;                  // atmosphere/T-sl-R [R]
  double p_sl_psf = atmo::kStdSlPressurePsf;                 // [psf]
};

AtmosphereConfig make_atmosphere_config(const SeaLevelInputs& sl = {});

// Runtime values of the atmosphere properties. An override is used when it is not NaN (the
// JSBSim equivalent: the property atmosphere/override/{temperature,pressure,density} exists).
struct AtmosphereInputs {
  SeaLevelInputs sea_level;
  // Water vapour mass fraction of dry air [kg/kg] held from the previous step (JSBSim's
  // VaporMassFraction; set it with vapor_fraction_from_* below). Validated and capped here.
  double vapor_mass_fraction = 0.0;
  double override_temperature_r = std::numeric_limits<double>::quiet_NaN();     // [R]
  double override_pressure_psf = std::numeric_limits<double>::quiet_NaN();      // [psf]
  double override_density_slug_ft3 = std::numeric_limits<double>::quiet_NaN();  // [slug/ft^3]
};

// Everything JSBSim publishes under atmosphere/ (plus the viscosities it hands to aero/Re).
struct AirState {
  double temperature_r;                 // atmosphere/T-R [R]
  double pressure_psf;                  // atmosphere/P-psf [psf]
  double density_slug_ft3;              // atmosphere/rho-slugs_ft3 [slug/ft^3]
  double sound_speed_fps;               // atmosphere/a-fps [ft/s]
  double t_sl_r;                        // atmosphere/T-sl-R [R]
  double p_sl_psf;                      // atmosphere/P-sl-psf [psf]
  double rho_sl_slug_ft3;               // atmosphere/rho-sl-slugs_ft3 [slug/ft^3]
  double a_sl_fps;                      // atmosphere/a-sl-fps [ft/s]
  double theta;                         // atmosphere/theta = T/T_sl [-]
  double sigma;                         // atmosphere/sigma = rho/rho_sl [-]
  double delta;                         // atmosphere/delta = P/P_sl [-]
  double a_ratio;                       // atmosphere/a-ratio = a/a_sl [-]
  double density_altitude_ft;           // atmosphere/density-altitude [ft]
  double pressure_altitude_ft;          // atmosphere/pressure-altitude [ft]
  double delta_t_r;                     // atmosphere/delta-T [R] (after the cap)
  double graded_delta_t_gradient;       // atmosphere/SL-graded-delta-T as JSBSim reads it back:
                                        // the gradient [R/ft], not the delta that was written
  double viscosity_slug_ft_s;           // absolute viscosity (Sutherland) [slug/(ft s)]
  double kinematic_viscosity_ft2_s;     // [ft^2/s]
  double vapor_mass_fraction;           // validated fraction to carry to the next step [kg/kg]
  double vapor_fraction_ppm;            // atmosphere/vapor-fraction-ppm [ppm]
  double vapor_pressure_psf;            // atmosphere/vapor-pressure-psf [psf]
  double saturated_vapor_pressure_psf;  // atmosphere/saturated-vapor-pressure-psf [psf]
  double relative_humidity_pct;         // atmosphere/RH [%]
  double dew_point_r;                   // atmosphere/dew-point-R [R]
  double gas_constant;                  // the R used for density and sound speed [ft lbf/(slug R)]
};

bool sea_level_changed(const AtmosphereConfig& cfg, const AtmosphereInputs& in);

// The atmosphere at a geometric altitude above sea level [ft]. Pure.
AirState evaluate_atmosphere(const AtmosphereConfig& cfg, const AtmosphereInputs& in,
                             double geometric_altitude_ft);

// Modelled (biased) temperature and pressure at a geometric altitude, without overrides.
double atmosphere_temperature(const AtmosphereConfig& cfg, double geometric_altitude_ft);  // [R]
double atmosphere_pressure(const AtmosphereConfig& cfg, double geometric_altitude_ft);     // [psf]
// Standard-day values (no bias, gradient or P_sl change).
double std_temperature(const AtmosphereConfig& cfg, double geometric_altitude_ft);  // [R]
double std_pressure(const AtmosphereConfig& cfg, double geometric_altitude_ft);     // [psf]
// Geometric altitudes at which the standard day has this pressure / density [ft].
double pressure_altitude(const AtmosphereConfig& cfg, double pressure_psf);
double density_altitude(const AtmosphereConfig& cfg, double density_slug_ft3);

// Saturated vapour pressure over water at this temperature (Sonntag/Magnus) [psf].
double saturated_vapor_pressure(double temperature_r);
// Vapour mass fraction that JSBSim stores when atmosphere/dew-point-R, atmosphere/RH,
// atmosphere/vapor-pressure-psf or atmosphere/vapor-fraction-ppm is written while the air is
// `air` (the current state). The result is capped as JSBSim caps it.
double vapor_fraction_from_vapor_pressure(const AtmosphereConfig& cfg, const AirState& air,
                                          double vapor_pressure_psf);
double vapor_fraction_from_dew_point(const AtmosphereConfig& cfg, const AirState& air,
                                     double dew_point_r);
double vapor_fraction_from_relative_humidity(const AtmosphereConfig& cfg, const AirState& air,
                                             double rh_pct);
double vapor_fraction_from_ppm(const AtmosphereConfig& cfg, const AirState& air, double ppm);

}  // namespace sortie
