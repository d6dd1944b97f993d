#pragma once
// Initial conditions as JSBSim's FGInitialCondition holds them: ECEF position, local->body
// quaternion, Earth-relative velocity in local NED, true airspeed with its wind-to-body matrix
// (the wind is implicit: airspeed vector minus ground velocity), Earth-relative body rates.
// Setters mirror the ic/* properties with JSBSim's rules for what is held fixed; the same
// sequence of operations is performed so that the result agrees with JSBSim to round-off.
#include <Eigen/Dense>
#include <cstdint>
#include <functional>
#include <optional>
#include <string_view>

#include "libfdm/model/atmosphere.h"
#include "libfdm/model/planet.h"
#include "libfdm/parse/element.h"

namespace sortie {

// Air at one altitude (the atmosphere model is passed in; see IcEnvironment).
struct IcAir {
  double T_R = 0.0;           // temperature [R]
  double P_psf = 0.0;         // static pressure [psf]
  double rho_slug_ft3 = 0.0;  // density [slug/ft^3]
  double a_fps = 0.0;         // speed of sound [ft/s]
};

// What the initial conditions need from elsewhere. The atmosphere and the pitot conversions are
// callbacks until libfdm/model/atmosphere.h and airspeed.h exist; only files that use vc, ve or
// mach (or change altitude after them) call them, and a missing callback is a LoadError then.
struct IcEnvironment {
  Planet planet = default_planet();
  std::function<IcAir(double h_sl_ft)> air_at;  // air at an altitude above sea level [ft]
  IcAir sea_level;                              // its sea-level values (rho_SL for ve)
  // JSBSim's FGAuxiliary::VcalibratedFromMach / MachFromVcalibrated [ft/s], [-].
  std::function<double(double mach, double p_psf)> vcal_from_mach;
  std::function<double(double vcal_fps, double p_psf)> mach_from_vcal;
};

// The environment wired to libfdm's standard atmosphere (atmosphere.h) and pitot formulas
// (airspeed.h) for these sea-level inputs.
IcEnvironment make_ic_environment(const Planet& planet, const AtmosphereConfig& cfg,
                                  const AtmosphereInputs& inputs);

enum class IcSpeedSet { kVt, kVc, kVe, kMach, kUvw, kNed, kVg };
enum class IcAltitudeSet { kAsl, kAgl };
enum class IcLatitudeSet { kGeocentric, kGeodetic };
// JSBSim's <trim> values (v1 files): 1|ground, longitudinal, full, pullup, custom, turn.
enum class TrimRequest { kNone, kLongitudinal, kFull, kGround, kPullup, kCustom, kTurn };

struct InitialConditions {
  Planet planet;                                // ellipsoid the position refers to
  Eigen::Vector3d r_ecef_ft{0, 0, 0};           // [ft]
  Eigen::Vector4d q_local_to_body{1, 0, 0, 0};  // JSBSim quaternion (q0 scalar), NED -> body
  Eigen::Vector3d v_ned_fps{0, 0, 0};           // Earth-relative velocity in local NED [ft/s]
  Eigen::Vector3d pqr_rad_s{0, 0, 0};           // body rates relative to ECEF, body axes [rad/s]
  double vt_fps = 0.0;                          // true airspeed [ft/s]
  double alpha_rad = 0.0;                       // [rad]
  double beta_rad = 0.0;                        // [rad]
  Eigen::Matrix3d t_wind_to_body = Eigen::Matrix3d::Identity();  // JSBSim Tw2b
  double terrain_elevation_ft = 0.0;                             // [ft] above the ellipsoid
  double epa_rad = 0.0;                                          // Earth position angle (v2) [rad]
  std::optional<double> planet_rotation_rad_s;  // v2 <planet_rotation_rate> override [rad/s]
  double target_nlf = 1.0;                      // v1 <targetNlf> [-]
  std::uint32_t engines_running = 0;            // bit n: engine n starts running (-1: all bits)
  TrimRequest trim = TrimRequest::kNone;
  IcSpeedSet last_speed = IcSpeedSet::kVt;
  IcAltitudeSet last_altitude = IcAltitudeSet::kAsl;
  IcLatitudeSet last_latitude = IcLatitudeSet::kGeocentric;

  // JSBSim's InitializeIC: on the ellipsoid at lat 0, lon 0, level, at rest.
  static InitialConditions at_rest(const Planet& planet);

  // Position.
  double lat_gc_rad() const;
  double lat_geod_rad() const;
  double lon_rad() const;
  double radius_ft() const;
  double h_sl_ft() const;   // radius - sea-level radius (JSBSim's altitude ASL)
  double h_agl_ft() const;  // geodetic altitude - terrain elevation
  double geod_alt_ft() const;
  double terrain_elevation_recomputed_ft() const;  // ic/terrain-elevation-ft as JSBSim reads it
  Eigen::Matrix3d t_ecef_to_ned() const;
  // Orientation.
  Eigen::Matrix3d t_local_to_body() const;
  Eigen::Vector3d euler_rad() const;  // phi, theta, psi (psi in [0, 2pi))
  double phi_rad() const { return euler_rad()(0); }
  double theta_rad() const { return euler_rad()(1); }
  double psi_rad() const { return euler_rad()(2); }
  // Velocities.
  Eigen::Vector3d uvw_fps() const;           // Earth-relative, body axes
  Eigen::Vector3d airspeed_ned_fps() const;  // true airspeed vector in NED
  Eigen::Vector3d wind_ned_fps() const;
  Eigen::Vector3d wind_body_fps() const;
  double wind_mag_fps() const;  // horizontal
  double wind_dir_deg() const;
  double vg_fps() const;
  double roc_fps() const;  // from the airspeed vector, as JSBSim
  double gamma_rad() const;
  double mach(const IcEnvironment& env) const;
  double vc_kts(const IcEnvironment& env) const;
  double ve_kts(const IcEnvironment& env) const;
  bool engine_running(unsigned n) const { return n < 32 && ((engines_running >> n) & 1u) != 0; }

  // Airspeed (hold the airspeed direction, change its magnitude).
  void set_vt_fps(double vt);
  void set_vt_kts(double vt);
  void set_mach(const IcEnvironment& env, double mach);
  void set_vc_kts(const IcEnvironment& env, double vc);
  void set_ve_kts(const IcEnvironment& env, double ve);
  void set_vg_fps(double vg);  // along psi, level (vertical ground speed set to 0)
  void set_vg_kts(double vg);
  // Angles. Refused (false, unchanged) when JSBSim refuses: |roc| > vt, unreachable alpha.
  bool set_roc_fps(double roc);
  bool set_roc_fpm(double roc);
  bool set_gamma_rad(double gamma);
  bool set_gamma_deg(double gamma);
  bool set_alpha_rad(double alpha);
  bool set_alpha_deg(double alpha);
  void set_beta_rad(double beta);
  void set_beta_deg(double beta);
  void set_euler_rad(int index, double angle);  // 0 phi, 1 theta, 2 psi
  // Velocity components (keep the wind).
  void set_body_velocity_fps(int index, double value);  // 0 u, 1 v, 2 w
  void set_ned_velocity_fps(int index, double value);   // 0 north, 1 east, 2 down
  // Wind (keep the ground velocity, change the airspeed).
  void set_wind_ned_fps(double wn, double we, double wd);
  void set_wind_mag_kts(double mag);
  void set_wind_mag_fps(double mag);
  void set_wind_dir_deg(double dir);
  void set_head_wind_kts(double head);
  void set_cross_wind_kts(double cross);
  void set_wind_down(double wd);  // JSBSim SetWindDownKtsIC: the value is applied as ft/s
  // Position (vc/mach/ve, when last set, are held across altitude changes).
  void set_h_sl_ft(const IcEnvironment& env, double h);
  void set_h_agl_ft(const IcEnvironment& env, double h);
  void set_terrain_elevation_ft(const IcEnvironment& env, double elevation);
  void set_lat_gc_rad(const IcEnvironment& env, double lat);
  void set_lat_geod_rad(const IcEnvironment& env, double lat);
  void set_lon_rad(const IcEnvironment& env, double lon);
};

// One <initialize> element (version 1 or "2.0"). Throws LoadError with file:line on a bad unit,
// a non-number, an unsupported frame or version, a latitude beyond +-90 deg, an impossible
// gamma/roc/alpha. Unknown elements are ignored, as JSBSim does.
InitialConditions parse_initial_conditions(const Element& initialize_el, const IcEnvironment& env);

// The ic/* properties (names as in JSBSim's catalog).
enum class IcProperty {
  kVcKts,
  kVeKts,
  kVgKts,
  kVtKts,
  kMach,
  kRocFpm,
  kGammaDeg,
  kAlphaDeg,
  kBetaDeg,
  kThetaDeg,
  kPhiDeg,
  kPsiTrueDeg,
  kLatGcDeg,
  kLongGcDeg,
  kHSlFt,
  kHAglFt,
  kTerrainElevationFt,
  kVgFps,
  kVtFps,
  kVwBxFps,
  kVwByFps,
  kVwBzFps,
  kVwNorthFps,
  kVwEastFps,
  kVwDownFps,
  kVwMagFps,
  kVwDirDeg,
  kRocFps,
  kUFps,
  kVFps,
  kWFps,
  kVnFps,
  kVeFps,
  kVdFps,
  kGammaRad,
  kAlphaRad,
  kThetaRad,
  kBetaRad,
  kPhiRad,
  kPsiTrueRad,
  kLatGcRad,
  kLongGcRad,
  kPRadSec,
  kQRadSec,
  kRRadSec,
  kLatGeodRad,
  kLatGeodDeg,
  kGeodAltFt,
  kTargetNlf,
};

// "ic/vc-kts" (or "vc-kts") -> kVcKts; nullopt for an unknown name.
std::optional<IcProperty> ic_property_from_name(std::string_view name);
std::string_view ic_property_name(IcProperty p);  // "ic/vc-kts"
bool ic_property_writable(IcProperty p);
double ic_get(const InitialConditions& ic, const IcEnvironment& env, IcProperty p);
// False when the property is read-only or JSBSim refuses the value (state unchanged).
bool ic_set(InitialConditions& ic, const IcEnvironment& env, IcProperty p, double value);

}  // namespace sortie
