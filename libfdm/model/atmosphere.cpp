#include "libfdm/model/atmosphere.h"

#include <algorithm>
#include <cmath>

namespace sortie {

using namespace atmo;

namespace {

// US 1976 temperature profile in geopotential ft (JSBSim's StdAtmosTemperatureTable).
constexpr std::array<double, kRows> kTableAlt = {0.0,         36089.2388,  65616.7979,
                                                 104986.8766, 154199.4751, 167322.8346,
                                                 232939.6325, 278385.8268, 298556.4304};
constexpr std::array<double, kRows> kTableTemp = {518.67, 389.97, 389.97,   411.57,  487.17,
                                                  487.17, 386.37, 336.5028, 336.5028};
// Maximum water vapour in ppm of dry air against geopotential ft (JSBSim's table from the ISA).
constexpr std::array<double, kVaporRows> kVaporAlt = {
    0.0,        3280.8399,  6561.6798,  13123.3596, 19685.0394,
    26246.7192, 32808.3990, 39370.0787, 45931.7585, 52493.4383};
constexpr std::array<double, kVaporRows> kVaporPpm = {35000., 31000., 28000., 22000., 8900.,
                                                      4700.,  1300.,  230.,   48.,    38.};
// Sonntag's Magnus constants: a [psf], b [-], c [degC].
constexpr double kMagnusA = 611.2 / kPsfToPa;
constexpr double kMagnusB = 17.62;
constexpr double kMagnusC = 243.12;
constexpr double kMinTemperatureR = 1.8;                  // 1 K
constexpr double kMinPressurePsf = 1E-15 * 0.0208854342;  // 1e-15 Pa

double rankine_to_celsius(double r) { return (r - 491.67) / 1.8; }
double celsius_to_rankine(double c) { return c * 1.8 + 491.67; }

// FGTable's 1-D lookup: clamped at both ends, linear in between.
template <size_t N>
double lookup(const std::array<double, N>& x, const std::array<double, N>& y, double key) {
  if (key <= x[0]) return y[0];
  if (key >= x[N - 1]) return y[N - 1];
  size_t r = 1;
  while (x[r] < key) ++r;
  const double x0 = x[r - 1];
  const double factor = (key - x0) / (x[r] - x0);
  const double y0 = y[r - 1];
  return factor * (y[r] - y0) + y0;
}

// Barometric step from a layer base: lapse rate L [R/ft], base temperature Tb [R], dh [ft].
double layer_pressure(double p_base, double lapse, double t_base, double dh) {
  if (lapse != 0.0) {
    const double expo = kG0 / (kRdry * lapse);
    const double factor = t_base / (t_base + lapse * dh);
    return p_base * std::pow(factor, expo);
  }
  return p_base * std::exp(-kG0 * dh / (kRdry * t_base));
}

// Index of the layer holding this geopotential altitude (the last layer extends upwards).
int layer_index(const AtmosphereConfig& cfg, double gpa, double& base_alt) {
  base_alt = cfg.base_alt_ft[0];
  int b = 0;
  for (; b < kRows - 2; ++b) {
    const double test = cfg.base_alt_ft[b + 1];
    if (gpa < test) break;
    base_alt = test;
  }
  return b;
}

void fill_lapse_rates(const AtmosphereConfig& cfg, std::array<double, kRows - 1>& out) {
  for (int b = 0; b < kRows - 1; ++b)
    out[b] = (cfg.base_temp_r[b + 1] - cfg.base_temp_r[b]) /
                 (cfg.base_alt_ft[b + 1] - cfg.base_alt_ft[b]) -
             cfg.gradient_r_per_ft;
}

void fill_pressure_breakpoints(AtmosphereConfig& cfg, double p_sl) {
  cfg.pressure_psf[0] = p_sl;
  for (int b = 0; b < kRows - 1; ++b) {
    const double base_alt = cfg.base_alt_ft[b];
    const double dh = cfg.base_alt_ft[b + 1] - base_alt;
    const double t_base = cfg.base_temp_r[b] + cfg.temperature_bias_r +
                          (cfg.fadeout_alt_ft - base_alt) * cfg.gradient_r_per_ft;
    cfg.pressure_psf[b + 1] =
        layer_pressure(cfg.pressure_psf[b], cfg.lapse_r_per_ft[b], t_base, dh);
  }
}

// JSBSim caps the bias and the graded delta so that no temperature drops below 1 K.
void apply_temperature_inputs(AtmosphereConfig& cfg, const SeaLevelInputs& sl) {
  const double min_table_t = *std::min_element(kTableTemp.begin(), kTableTemp.end());
  cfg.temperature_bias_r = sl.delta_t_r;
  if (min_table_t + cfg.temperature_bias_r < kMinTemperatureR)
    cfg.temperature_bias_r = kMinTemperatureR - min_table_t;
  double graded = sl.graded_delta_t_r;
  const double min_delta = min_table_t - kStdSlTemperatureR;
  if (graded <= min_delta) graded = min_delta;
  cfg.gradient_r_per_ft = graded / (cfg.fadeout_alt_ft - geopotential_altitude(0.0));
}

}  // namespace

double std_sea_level_sound_speed() { return std::sqrt(kGamma * kRdry * kStdSlTemperatureR); }

double geopotential_altitude(double z) { return (z * kEarthRadiusFt) / (kEarthRadiusFt + z); }
double geometric_altitude(double h) { return (h * kEarthRadiusFt) / (kEarthRadiusFt - h); }

AtmosphereConfig make_atmosphere_config(const SeaLevelInputs& sl) {
  AtmosphereConfig cfg;
  cfg.built_for = sl;
  cfg.base_alt_ft = kTableAlt;
  cfg.base_temp_r = kTableTemp;
  cfg.vapor_alt_ft = kVaporAlt;
  cfg.vapor_max_ppm = kVaporPpm;
  cfg.fadeout_alt_ft = kTableAlt[kRows - 1];
  // Standard day first: zero bias and gradient, standard sea-level pressure.
  fill_lapse_rates(cfg, cfg.std_lapse_r_per_ft);
  cfg.lapse_r_per_ft = cfg.std_lapse_r_per_ft;
  fill_pressure_breakpoints(cfg, kStdSlPressurePsf);
  cfg.std_pressure_psf = cfg.pressure_psf;
  for (int i = 0; i < kRows; ++i)
    cfg.std_density_slug_ft3[i] = cfg.std_pressure_psf[i] / (kRdry * kTableTemp[i]);
  // Then this day.
  apply_temperature_inputs(cfg, sl);
  fill_lapse_rates(cfg, cfg.lapse_r_per_ft);
  cfg.p_sl_psf = std::max(sl.p_sl_psf, kMinPressurePsf);
  fill_pressure_breakpoints(cfg, cfg.p_sl_psf);
  cfg.t_sl_r = atmosphere_temperature(cfg, 0.0);
  return cfg;
}

bool sea_level_changed(const AtmosphereConfig& cfg, const AtmosphereInputs& in) {
  return !(cfg.built_for == in.sea_level);
}

double atmosphere_temperature(const AtmosphereConfig& cfg, double z) {
  const double gpa = geopotential_altitude(z);
  double t;
  if (gpa >= 0.0) {
    t = lookup(cfg.base_alt_ft, cfg.base_temp_r, gpa);
    if (gpa <= cfg.fadeout_alt_ft) t -= cfg.gradient_r_per_ft * gpa;
  } else {
    // Below sea level the first lapse rate already carries the gradient.
    t = lookup(cfg.base_alt_ft, cfg.base_temp_r, 0.0) + gpa * cfg.lapse_r_per_ft[0];
  }
  t += cfg.temperature_bias_r;
  if (gpa <= cfg.fadeout_alt_ft) t += cfg.gradient_r_per_ft * cfg.fadeout_alt_ft;
  return t;
}

double atmosphere_pressure(const AtmosphereConfig& cfg, double z) {
  const double gpa = geopotential_altitude(z);
  double base_alt;
  const int b = layer_index(cfg, gpa, base_alt);
  const double t_base = atmosphere_temperature(cfg, geometric_altitude(base_alt));
  return layer_pressure(cfg.pressure_psf[b], cfg.lapse_r_per_ft[b], t_base, gpa - base_alt);
}

// JSBSim's standard-day functions use the current (gradient-carrying) lapse rates below sea
// level and in the pressure layers; kept as they are.
double std_temperature(const AtmosphereConfig& cfg, double z) {
  const double gpa = geopotential_altitude(z);
  if (gpa >= 0.0) return lookup(cfg.base_alt_ft, cfg.base_temp_r, gpa);
  return lookup(cfg.base_alt_ft, cfg.base_temp_r, 0.0) + gpa * cfg.lapse_r_per_ft[0];
}

double std_pressure(const AtmosphereConfig& cfg, double z) {
  const double gpa = geopotential_altitude(z);
  double base_alt;
  const int b = layer_index(cfg, gpa, base_alt);
  const double t_base = std_temperature(cfg, geometric_altitude(base_alt));
  return layer_pressure(cfg.std_pressure_psf[b], cfg.lapse_r_per_ft[b], t_base, gpa - base_alt);
}

double pressure_altitude(const AtmosphereConfig& cfg, double p) {
  int b = 0;
  for (; b < kRows - 2; ++b)
    if (p >= cfg.std_pressure_psf[b + 1]) break;
  const double t_base = cfg.base_temp_r[b];
  const double h_base = cfg.base_alt_ft[b];
  const double lapse = cfg.std_lapse_r_per_ft[b];
  const double p_base = cfg.std_pressure_psf[b];
  double h;
  if (lapse != 0.0) {
    const double expo = -kRdry * lapse / kG0;
    h = h_base + (t_base / lapse) * (std::pow(p / p_base, expo) - 1);
  } else {
    h = h_base + (-kRdry * t_base / kG0) * std::log(p / p_base);
  }
  return geometric_altitude(h);
}

double density_altitude(const AtmosphereConfig& cfg, double rho) {
  int b = 0;
  for (; b < kRows - 2; ++b)
    if (rho >= cfg.std_density_slug_ft3[b + 1]) break;
  const double t_base = cfg.base_temp_r[b];
  const double h_base = cfg.base_alt_ft[b];
  const double lapse = cfg.std_lapse_r_per_ft[b];
  const double rho_base = cfg.std_density_slug_ft3[b];
  double h;
  if (lapse != 0.0) {
    const double expo = -1.0 / (1.0 + kG0 / (kRdry * lapse));
    h = h_base + (t_base / lapse) * (std::pow(rho / rho_base, expo) - 1);
  } else {
    h = h_base + (-kRdry * t_base / kG0) * std::log(rho / rho_base);
  }
  return geometric_altitude(h);
}

double saturated_vapor_pressure(double temperature_r) {
  const double tc = rankine_to_celsius(temperature_r);
  return kMagnusA * std::exp(kMagnusB * tc / (kMagnusC + tc));
}

namespace {

double gas_constant_of(double vapor_fraction) {
  return (vapor_fraction * kRwater + kRdry) / (1.0 + vapor_fraction);
}

double partial_vapor_pressure(double p, double fraction) {
  return p * fraction / (fraction + kRdry / kRwater);
}

// JSBSim's ValidateVaporMassFraction: no supersaturation, and no more than the ISA record
// (a negative fraction also becomes the record, as in JSBSim).
double validate_vapor_fraction(const AtmosphereConfig& cfg, double fraction, double p, double p_sat,
                               double geometric_alt) {
  if (p_sat < p && partial_vapor_pressure(p, fraction) > p_sat)
    fraction = kRdry * p_sat / (kRwater * (p - p_sat));
  const double max_fraction =
      1E-6 * lookup(cfg.vapor_alt_ft, cfg.vapor_max_ppm, geopotential_altitude(geometric_alt));
  if (fraction > max_fraction || fraction < 0.0) fraction = max_fraction;
  return fraction;
}

double dew_point_of(double vapor_pressure) {
  double dew_c = -kMagnusC;
  if (vapor_pressure > 0.0) {
    const double x = std::log(vapor_pressure / kMagnusA);
    dew_c = kMagnusC * x / (kMagnusB - x);
  }
  return celsius_to_rankine(dew_c);
}

void fill_humidity(const AtmosphereConfig& cfg, double z, AirState& s) {
  s.saturated_vapor_pressure_psf = saturated_vapor_pressure(s.temperature_r);
  s.vapor_mass_fraction = validate_vapor_fraction(cfg, s.vapor_mass_fraction, s.pressure_psf,
                                                  s.saturated_vapor_pressure_psf, z);
  s.vapor_fraction_ppm = s.vapor_mass_fraction * 1E6;
  s.vapor_pressure_psf = partial_vapor_pressure(s.pressure_psf, s.vapor_mass_fraction);
  s.relative_humidity_pct = 100.0 * s.vapor_pressure_psf / s.saturated_vapor_pressure_psf;
  s.dew_point_r = dew_point_of(s.vapor_pressure_psf);
}

void fill_sea_level(const AtmosphereConfig& cfg, AirState& s) {
  // JSBSim computes the sea-level density and sound speed when the sea-level inputs are set;
  // with dry air (or unchanged humidity since then) that is the dry gas constant.
  s.t_sl_r = cfg.t_sl_r;
  s.p_sl_psf = cfg.p_sl_psf;
  s.rho_sl_slug_ft3 = cfg.p_sl_psf / (kRdry * cfg.t_sl_r);
  s.a_sl_fps = std::sqrt(kGamma * kRdry * cfg.t_sl_r);
  s.delta_t_r = cfg.temperature_bias_r;
  s.graded_delta_t_gradient = cfg.gradient_r_per_ft;
}

}  // namespace

AirState evaluate_atmosphere(const AtmosphereConfig& cfg, const AtmosphereInputs& in, double z) {
  AirState s{};
  // The gas constant of this step comes from the vapour fraction validated last step.
  s.gas_constant = gas_constant_of(in.vapor_mass_fraction);
  const double t = std::isnan(in.override_temperature_r) ? atmosphere_temperature(cfg, z)
                                                         : in.override_temperature_r;
  s.temperature_r = std::max(t, kMinTemperatureR);
  const double p =
      std::isnan(in.override_pressure_psf) ? atmosphere_pressure(cfg, z) : in.override_pressure_psf;
  s.pressure_psf = std::max(p, kMinPressurePsf);
  s.density_slug_ft3 = std::isnan(in.override_density_slug_ft3)
                           ? s.pressure_psf / (s.gas_constant * s.temperature_r)
                           : in.override_density_slug_ft3;
  s.sound_speed_fps = std::sqrt(kGamma * s.gas_constant * s.temperature_r);
  s.pressure_altitude_ft = pressure_altitude(cfg, s.pressure_psf);
  s.density_altitude_ft = density_altitude(cfg, s.density_slug_ft3);
  s.viscosity_slug_ft_s = kBeta * std::pow(s.temperature_r, 1.5) / (kSutherlandR + s.temperature_r);
  s.kinematic_viscosity_ft2_s = s.viscosity_slug_ft_s / s.density_slug_ft3;
  fill_sea_level(cfg, s);
  s.theta = s.temperature_r / s.t_sl_r;
  s.sigma = s.density_slug_ft3 / s.rho_sl_slug_ft3;
  s.delta = s.pressure_psf / s.p_sl_psf;
  s.a_ratio = s.sound_speed_fps / s.a_sl_fps;
  s.vapor_mass_fraction = in.vapor_mass_fraction;
  fill_humidity(cfg, z, s);
  return s;
}

double vapor_fraction_from_vapor_pressure(const AtmosphereConfig& cfg, const AirState& air,
                                          double vp) {
  const double p = air.pressure_psf;
  if (vp < 0.0) vp = 0.0;
  if (vp >= p) vp = p - 1.0;
  const double fraction = kRdry * vp / (kRwater * (p - vp));
  return validate_vapor_fraction(cfg, fraction, p, air.saturated_vapor_pressure_psf,
                                 air.pressure_altitude_ft);
}

double vapor_fraction_from_dew_point(const AtmosphereConfig& cfg, const AirState& air,
                                     double dew_point_r) {
  const double min_dew_point = celsius_to_rankine(-kMagnusC) + 1.0;
  dew_point_r = std::max(dew_point_r, min_dew_point);
  return vapor_fraction_from_vapor_pressure(cfg, air, saturated_vapor_pressure(dew_point_r));
}

double vapor_fraction_from_relative_humidity(const AtmosphereConfig& cfg, const AirState& air,
                                             double rh_pct) {
  rh_pct = std::clamp(rh_pct, 0.0, 100.0);
  return vapor_fraction_from_vapor_pressure(cfg, air,
                                            0.01 * rh_pct * air.saturated_vapor_pressure_psf);
}

double vapor_fraction_from_ppm(const AtmosphereConfig& cfg, const AirState& air, double ppm) {
  return validate_vapor_fraction(cfg, ppm * 1E-6, air.pressure_psf,
                                 air.saturated_vapor_pressure_psf, air.pressure_altitude_ft);
}

}  // namespace sortie
