#include "libfdm/model/airspeed.h"

#include <cmath>

#include "libfdm/model/atmosphere.h"

namespace sortie {

double pitot_total_pressure(double mach, double p) {
  constexpr double g = atmo::kGamma;
  constexpr double a = (g - 1.0) / 2.0;
  constexpr double b = g / (g - 1.0);
  constexpr double c = 2.0 * b;
  constexpr double d = 1.0 / (g - 1.0);
  if (mach < 0) return p;
  if (mach < 1) {
    // x^(gamma/(gamma-1)) with gamma 1.4: x^3.5 (b is 3.5 to 4e-16; pow is slow here).
    const double x = 1.0 + a * mach * mach;
    return p * (x * x * x * std::sqrt(x));
  }
  // A normal shock stands ahead of the probe: Rayleigh pitot formula.
  const double coeff = std::pow(0.5 * (g + 1.0), b) * std::pow((g + 1.0) / (g - 1.0), d);
  return p * coeff * std::pow(mach, c) / std::pow(c * mach * mach - 1.0, d);
}

double mach_from_impact_pressure(double qc, double p) {
  constexpr double g = atmo::kGamma;
  constexpr double a = 2.0 / (g - 1.0);
  constexpr double b = (g - 1.0) / g;
  constexpr double c = 2.0 / b;
  constexpr double d = 0.5 * a;
  const double ratio = qc / p + 1;
  double m = std::sqrt(a * (std::pow(ratio, b) - 1.0));
  if (m > 1.0) {
    const double coeff =
        std::pow(0.5 * (g + 1.0), -0.25 * c) * std::pow(0.5 * (g + 1.0) / g, -0.5 * d);
    for (int i = 0; i < 10; i++) m = coeff * std::sqrt(ratio * std::pow(1 - 1.0 / (c * m * m), d));
  }
  return m;
}

double vcalibrated_from_mach(double mach, double p) {
  const double qc = pitot_total_pressure(mach, p) - p;
  return std_sea_level_sound_speed() * mach_from_impact_pressure(qc, atmo::kStdSlPressurePsf);
}

double mach_from_vcalibrated(double vcas, double p) {
  constexpr double p0 = atmo::kStdSlPressurePsf;
  const double qc = pitot_total_pressure(vcas / std_sea_level_sound_speed(), p0) - p0;
  return mach_from_impact_pressure(qc, p);
}

double vequivalent_from_qbar(double qbar) { return std::sqrt(2 * qbar / atmo::kStdSlDensity); }

double total_temperature(double t, double mach) { return t * (1 + 0.2 * mach * mach); }

AirData air_data(double mach, double qbar, double p, double t) {
  AirData d{};
  d.total_temperature_r = total_temperature(t, mach);
  d.total_pressure_psf = pitot_total_pressure(mach, p);
  if (std::abs(mach) > 0.0) {
    // vcalibrated_from_mach, reusing the total pressure.
    d.vcas_fps = std_sea_level_sound_speed() *
                 mach_from_impact_pressure(d.total_pressure_psf - p, atmo::kStdSlPressurePsf);
    d.veas_fps = vequivalent_from_qbar(qbar);
  }
  return d;
}

}  // namespace sortie
