#pragma once
// Air-data conversions as JSBSim's FGAuxiliary computes them: pitot total pressure (isentropic
// below Mach 1, Rayleigh pitot formula above), calibrated and equivalent airspeed, total
// temperature. All pure; the standard-day constants are JSBSim's (atmosphere.h).

namespace sortie {

// Total pressure a pitot tube reads at this Mach number and static pressure [psf]
// (propulsion/pt-lbs_sqft). A negative Mach returns the static pressure.
double pitot_total_pressure(double mach, double pressure_psf);
// Mach number from impact pressure qc = pt - p and static pressure (AFFTC-TIH-99-01 4.12/4.17,
// ten fixed-point iterations above Mach 1, as JSBSim).
double mach_from_impact_pressure(double qc_psf, double pressure_psf);
// Calibrated airspeed [ft/s] (velocities/vc-fps) for this Mach at this static pressure.
double vcalibrated_from_mach(double mach, double pressure_psf);
// Mach number at this static pressure that gives this calibrated airspeed [ft/s].
double mach_from_vcalibrated(double vcas_fps, double pressure_psf);
// Equivalent airspeed [ft/s] (velocities/ve-fps) from dynamic pressure [psf].
double vequivalent_from_qbar(double qbar_psf);
// Total temperature [R] (propulsion/tat-r), isentropic: T (1 + 0.2 M^2).
double total_temperature(double temperature_r, double mach);

struct AirData {
  double total_pressure_psf;   // propulsion/pt-lbs_sqft [psf]
  double total_temperature_r;  // propulsion/tat-r [R]
  double vcas_fps;             // velocities/vc-fps [ft/s]; 0 at Mach 0, as JSBSim
  double veas_fps;             // velocities/ve-fps [ft/s]; 0 at Mach 0, as JSBSim
};
// The air data JSBSim's FGAuxiliary::Run publishes, from Mach, qbar and the ambient air.
AirData air_data(double mach, double qbar_psf, double pressure_psf, double temperature_r);

}  // namespace sortie
