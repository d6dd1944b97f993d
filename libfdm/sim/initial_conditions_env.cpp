// IcEnvironment on libfdm's own atmosphere and air-data conversions.
#include "libfdm/model/airspeed.h"
#include "libfdm/sim/initial_conditions.h"

namespace sortie {

IcEnvironment make_ic_environment(const Planet& planet, const AtmosphereConfig& cfg,
                                  const AtmosphereInputs& inputs) {
  IcEnvironment env;
  env.planet = planet;
  env.air_at = [cfg, inputs](double h_ft) {
    AirState a = evaluate_atmosphere(cfg, inputs, h_ft);
    return IcAir{a.temperature_r, a.pressure_psf, a.density_slug_ft3, a.sound_speed_fps};
  };
  AirState sl = evaluate_atmosphere(cfg, inputs, 0.0);
  env.sea_level = IcAir{sl.t_sl_r, sl.p_sl_psf, sl.rho_sl_slug_ft3, sl.a_sl_fps};
  env.vcal_from_mach = [](double mach, double p) { return vcalibrated_from_mach(mach, p); };
  env.mach_from_vcal = [](double vc, double p) { return mach_from_vcalibrated(vc, p); };
  return env;
}

}  // namespace sortie
