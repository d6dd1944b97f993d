// The ic/* property names and their getters/setters (JSBSim's FGInitialCondition::bind).
#include <array>
#include <cmath>

#include "libfdm/sim/initial_conditions.h"
#include "libfdm/sim/initial_conditions_math.h"

namespace sortie {

using namespace ic_detail;

namespace {

using P = IcProperty;

struct Entry {
  P prop;
  std::string_view name;
  bool writable;
};

constexpr std::array kTable = {
    Entry{P::kVcKts, "ic/vc-kts", true},
    Entry{P::kVeKts, "ic/ve-kts", true},
    Entry{P::kVgKts, "ic/vg-kts", true},
    Entry{P::kVtKts, "ic/vt-kts", true},
    Entry{P::kMach, "ic/mach", true},
    Entry{P::kRocFpm, "ic/roc-fpm", true},
    Entry{P::kGammaDeg, "ic/gamma-deg", true},
    Entry{P::kAlphaDeg, "ic/alpha-deg", true},
    Entry{P::kBetaDeg, "ic/beta-deg", true},
    Entry{P::kThetaDeg, "ic/theta-deg", true},
    Entry{P::kPhiDeg, "ic/phi-deg", true},
    Entry{P::kPsiTrueDeg, "ic/psi-true-deg", true},
    Entry{P::kLatGcDeg, "ic/lat-gc-deg", true},
    Entry{P::kLongGcDeg, "ic/long-gc-deg", true},
    Entry{P::kHSlFt, "ic/h-sl-ft", true},
    Entry{P::kHAglFt, "ic/h-agl-ft", true},
    Entry{P::kTerrainElevationFt, "ic/terrain-elevation-ft", true},
    Entry{P::kVgFps, "ic/vg-fps", true},
    Entry{P::kVtFps, "ic/vt-fps", true},
    Entry{P::kVwBxFps, "ic/vw-bx-fps", false},
    Entry{P::kVwByFps, "ic/vw-by-fps", false},
    Entry{P::kVwBzFps, "ic/vw-bz-fps", false},
    Entry{P::kVwNorthFps, "ic/vw-north-fps", false},
    Entry{P::kVwEastFps, "ic/vw-east-fps", false},
    Entry{P::kVwDownFps, "ic/vw-down-fps", false},
    Entry{P::kVwMagFps, "ic/vw-mag-fps", true},
    Entry{P::kVwDirDeg, "ic/vw-dir-deg", true},
    Entry{P::kRocFps, "ic/roc-fps", true},
    Entry{P::kUFps, "ic/u-fps", true},
    Entry{P::kVFps, "ic/v-fps", true},
    Entry{P::kWFps, "ic/w-fps", true},
    Entry{P::kVnFps, "ic/vn-fps", true},
    Entry{P::kVeFps, "ic/ve-fps", true},
    Entry{P::kVdFps, "ic/vd-fps", true},
    Entry{P::kGammaRad, "ic/gamma-rad", true},
    Entry{P::kAlphaRad, "ic/alpha-rad", true},
    Entry{P::kThetaRad, "ic/theta-rad", true},
    Entry{P::kBetaRad, "ic/beta-rad", true},
    Entry{P::kPhiRad, "ic/phi-rad", true},
    Entry{P::kPsiTrueRad, "ic/psi-true-rad", true},
    Entry{P::kLatGcRad, "ic/lat-gc-rad", true},
    Entry{P::kLongGcRad, "ic/long-gc-rad", true},
    Entry{P::kPRadSec, "ic/p-rad_sec", true},
    Entry{P::kQRadSec, "ic/q-rad_sec", true},
    Entry{P::kRRadSec, "ic/r-rad_sec", true},
    Entry{P::kLatGeodRad, "ic/lat-geod-rad", true},
    Entry{P::kLatGeodDeg, "ic/lat-geod-deg", true},
    Entry{P::kGeodAltFt, "ic/geod-alt-ft", false},
    Entry{P::kTargetNlf, "ic/targetNlf", true},
};

const Entry& entry(P p) { return kTable[static_cast<size_t>(p)]; }

std::optional<double> get_speed(const InitialConditions& ic, const IcEnvironment& env, P p) {
  switch (p) {
    case P::kVcKts:
      return ic.vc_kts(env);
    case P::kVeKts:
      return ic.ve_kts(env);
    case P::kVgKts:
      return ic.vg_fps() * kFpsToKts;
    case P::kVtKts:
      return ic.vt_fps * kFpsToKts;
    case P::kMach:
      return ic.mach(env);
    case P::kVgFps:
      return ic.vg_fps();
    case P::kVtFps:
      return ic.vt_fps;
    case P::kRocFpm:
      return ic.roc_fps() * 60;
    case P::kRocFps:
      return ic.roc_fps();
    case P::kUFps:
      return ic.uvw_fps()(0);
    case P::kVFps:
      return ic.uvw_fps()(1);
    case P::kWFps:
      return ic.uvw_fps()(2);
    case P::kVnFps:
      return ic.v_ned_fps(0);
    case P::kVeFps:
      return ic.v_ned_fps(1);
    case P::kVdFps:
      return ic.v_ned_fps(2);
    case P::kVwBxFps:
      return ic.wind_body_fps()(0);
    case P::kVwByFps:
      return ic.wind_body_fps()(1);
    case P::kVwBzFps:
      return ic.wind_body_fps()(2);
    case P::kVwNorthFps:
      return ic.wind_ned_fps()(0);
    case P::kVwEastFps:
      return ic.wind_ned_fps()(1);
    case P::kVwDownFps:
      return ic.wind_ned_fps()(2);
    case P::kVwMagFps:
      return ic.wind_mag_fps();
    case P::kVwDirDeg:
      return ic.wind_dir_deg();
    default:
      return std::nullopt;
  }
}

double get_other(const InitialConditions& ic, P p) {
  switch (p) {
    case P::kGammaDeg:
      return ic.gamma_rad() * kRadToDeg;
    case P::kGammaRad:
      return ic.gamma_rad();
    case P::kAlphaDeg:
      return ic.alpha_rad * kRadToDeg;
    case P::kAlphaRad:
      return ic.alpha_rad;
    case P::kBetaDeg:
      return ic.beta_rad * kRadToDeg;
    case P::kBetaRad:
      return ic.beta_rad;
    case P::kPhiDeg:
      return ic.phi_rad() * kRadToDeg;
    case P::kPhiRad:
      return ic.phi_rad();
    case P::kThetaDeg:
      return ic.theta_rad() * kRadToDeg;
    case P::kThetaRad:
      return ic.theta_rad();
    case P::kPsiTrueDeg:
      return ic.psi_rad() * kRadToDeg;
    case P::kPsiTrueRad:
      return ic.psi_rad();
    case P::kLatGcDeg:
      return ic.lat_gc_rad() * kRadToDeg;
    case P::kLatGcRad:
      return ic.lat_gc_rad();
    case P::kLongGcDeg:
      return ic.lon_rad() * kRadToDeg;
    case P::kLongGcRad:
      return ic.lon_rad();
    case P::kLatGeodDeg:
      return ic.lat_geod_rad() * kRadToDeg;
    case P::kLatGeodRad:
      return ic.lat_geod_rad();
    case P::kHSlFt:
      return ic.h_sl_ft();
    case P::kHAglFt:
      return ic.h_agl_ft();
    case P::kGeodAltFt:
      return ic.geod_alt_ft();
    case P::kTerrainElevationFt:
      return ic.terrain_elevation_recomputed_ft();
    case P::kPRadSec:
      return ic.pqr_rad_s(0);
    case P::kQRadSec:
      return ic.pqr_rad_s(1);
    case P::kRRadSec:
      return ic.pqr_rad_s(2);
    case P::kTargetNlf:
      return ic.target_nlf;
    default:
      return std::nan("");
  }
}

bool set_speed(InitialConditions& ic, const IcEnvironment& env, P p, double x) {
  switch (p) {
    case P::kVcKts:
      ic.set_vc_kts(env, x);
      return true;
    case P::kVeKts:
      ic.set_ve_kts(env, x);
      return true;
    case P::kVgKts:
      ic.set_vg_kts(x);
      return true;
    case P::kVtKts:
      ic.set_vt_kts(x);
      return true;
    case P::kMach:
      ic.set_mach(env, x);
      return true;
    case P::kVgFps:
      ic.set_vg_fps(x);
      return true;
    case P::kVtFps:
      ic.set_vt_fps(x);
      return true;
    case P::kRocFpm:
      return ic.set_roc_fpm(x);
    case P::kRocFps:
      return ic.set_roc_fps(x);
    case P::kUFps:
      ic.set_body_velocity_fps(0, x);
      return true;
    case P::kVFps:
      ic.set_body_velocity_fps(1, x);
      return true;
    case P::kWFps:
      ic.set_body_velocity_fps(2, x);
      return true;
    case P::kVnFps:
      ic.set_ned_velocity_fps(0, x);
      return true;
    case P::kVeFps:
      ic.set_ned_velocity_fps(1, x);
      return true;
    case P::kVdFps:
      ic.set_ned_velocity_fps(2, x);
      return true;
    case P::kVwMagFps:
      ic.set_wind_mag_fps(x);
      return true;
    case P::kVwDirDeg:
      ic.set_wind_dir_deg(x);
      return true;
    default:
      return false;
  }
}

bool set_other(InitialConditions& ic, const IcEnvironment& env, P p, double x) {
  switch (p) {
    case P::kGammaDeg:
      return ic.set_gamma_deg(x);
    case P::kGammaRad:
      return ic.set_gamma_rad(x);
    case P::kAlphaDeg:
      return ic.set_alpha_deg(x);
    case P::kAlphaRad:
      return ic.set_alpha_rad(x);
    case P::kBetaDeg:
      ic.set_beta_deg(x);
      return true;
    case P::kBetaRad:
      ic.set_beta_rad(x);
      return true;
    case P::kPhiDeg:
      ic.set_euler_rad(0, x * kDegToRad);
      return true;
    case P::kPhiRad:
      ic.set_euler_rad(0, x);
      return true;
    case P::kThetaDeg:
      ic.set_euler_rad(1, x * kDegToRad);
      return true;
    case P::kThetaRad:
      ic.set_euler_rad(1, x);
      return true;
    case P::kPsiTrueDeg:
      ic.set_euler_rad(2, x * kDegToRad);
      return true;
    case P::kPsiTrueRad:
      ic.set_euler_rad(2, x);
      return true;
    case P::kLatGcDeg:
      ic.set_lat_gc_rad(env, x * kDegToRad);
      return true;
    case P::kLatGcRad:
      ic.set_lat_gc_rad(env, x);
      return true;
    case P::kLongGcDeg:
      ic.set_lon_rad(env, x * kDegToRad);
      return true;
    case P::kLongGcRad:
      ic.set_lon_rad(env, x);
      return true;
    case P::kLatGeodDeg:
      ic.set_lat_geod_rad(env, x * kDegToRad);
      return true;
    case P::kLatGeodRad:
      ic.set_lat_geod_rad(env, x);
      return true;
    case P::kHSlFt:
      ic.set_h_sl_ft(env, x);
      return true;
    case P::kHAglFt:
      ic.set_h_agl_ft(env, x);
      return true;
    case P::kTerrainElevationFt:
      ic.set_terrain_elevation_ft(env, x);
      return true;
    case P::kPRadSec:
      ic.pqr_rad_s(0) = x;
      return true;
    case P::kQRadSec:
      ic.pqr_rad_s(1) = x;
      return true;
    case P::kRRadSec:
      ic.pqr_rad_s(2) = x;
      return true;
    case P::kTargetNlf:
      ic.target_nlf = x;
      return true;
    default:
      return false;
  }
}

}  // namespace

std::optional<IcProperty> ic_property_from_name(std::string_view name) {
  for (const Entry& e : kTable)
    if (e.name == name || e.name.substr(3) == name) return e.prop;
  return std::nullopt;
}

std::string_view ic_property_name(IcProperty p) { return entry(p).name; }
bool ic_property_writable(IcProperty p) { return entry(p).writable; }

double ic_get(const InitialConditions& ic, const IcEnvironment& env, IcProperty p) {
  return get_speed(ic, env, p).value_or(get_other(ic, p));
}

bool ic_set(InitialConditions& ic, const IcEnvironment& env, IcProperty p, double value) {
  if (!ic_property_writable(p)) return false;
  return set_speed(ic, env, p, value) || set_other(ic, env, p, value);
}

}  // namespace sortie
