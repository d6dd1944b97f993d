// Position semantics of the initial conditions: latitude (geocentric or geodetic), longitude,
// altitude above sea level or ground, terrain elevation, and the airspeeds that depend on the
// atmosphere (JSBSim's FGInitialCondition with FGLocation and the default ground callback).
#include <algorithm>
#include <cmath>

#include "libfdm/model/geodesy.h"
#include "libfdm/sim/initial_conditions.h"
#include "libfdm/sim/initial_conditions_math.h"

namespace sortie {

using namespace ic_detail;

namespace {

IcAir air(const IcEnvironment& env, double h_ft) {
  if (!env.air_at) throw LoadError({}, "initial conditions: an atmosphere is needed here");
  return env.air_at(h_ft);
}

double vcal_from_mach(const IcEnvironment& env, double mach, double p) {
  if (!env.vcal_from_mach) throw LoadError({}, "initial conditions: no Mach -> vc conversion");
  return env.vcal_from_mach(mach, p);
}

double mach_from_vcal(const IcEnvironment& env, double vc, double p) {
  if (!env.mach_from_vcal) throw LoadError({}, "initial conditions: no vc -> Mach conversion");
  return env.mach_from_vcal(vc, p);
}

// Radius of the ellipsoid under r along the radius vector: a / sqrt(1 + e2 sin^2(lat_gc) / ec2).
// JSBSim's reference outputs (h-sl-ft 30000.168 ft at 47 deg, 30000 ft above ground) are
// reproduced with the geocentric latitude here; geodesy.h's sea_level_radius uses the geodetic
// one (234 ft higher there) and is not used until the two agree.
double sea_level_radius_gc(const V3& r, const Planet& p) {
  double ec = p.semiminor_ft / p.semimajor_ft, ec2 = ec * ec, e2 = 1.0 - ec2;
  double s = std::sin(geocentric_latitude(r));
  return p.semimajor_ft / std::sqrt(1 + e2 * s * s / ec2);
}

double longitude(const V3& r) { return r(0) == 0.0 && r(1) == 0.0 ? 0.0 : std::atan2(r(1), r(0)); }

// FGLocation::SetLongitude: keep the distance to the polar axis and z.
void set_longitude(V3& r, double lon) {
  double rxy = mag2(r, 0, 1);
  if (mag(r) == 0.0) rxy = 1.0;
  if (rxy == 0.0) return;
  r(0) = rxy * std::cos(lon);
  r(1) = rxy * std::sin(lon);
}

// FGLocation::SetLatitude (geocentric): keep the radius and the longitude.
void set_latitude(V3& r, double lat) {
  double rad = mag(r);
  if (rad == 0.0) {
    r(0) = 1.0;
    rad = 1.0;
  }
  double rxy = mag2(r, 0, 1);
  if (rxy != 0.0) {
    double fac = rad / rxy * std::cos(lat);
    r(0) *= fac;
    r(1) *= fac;
  } else {
    r(0) = rad * std::cos(lat);
    r(1) = 0.0;
  }
  r(2) = rad * std::sin(lat);
}

void set_radius(V3& r, double radius) {
  double rold = mag(r);
  if (rold == 0.0)
    r(0) = radius;
  else
    r *= radius / rold;
}

void set_geodetic(InitialConditions& ic, double lon, double glat, double h) {
  ic.r_ecef_ft = geodetic_to_ecef(Geodetic{glat, lon, h}, ic.planet);
}

// Terrain height under (lon, glat) as the ground callback reports it (re-read from ECEF).
double ground_height(const InitialConditions& ic, double lon, double glat) {
  V3 contact = geodetic_to_ecef(Geodetic{glat, lon, ic.terrain_elevation_ft}, ic.planet);
  return ecef_to_geodetic(contact, ic.planet).h_ft;
}

// FGInertial::SetAltitudeAGL: keep the geodetic latitude and longitude.
void inertial_set_agl(InitialConditions& ic, double agl) {
  double lon = longitude(ic.r_ecef_ft);
  double glat = ic.lat_geod_rad();
  set_geodetic(ic, lon, glat, ground_height(ic, lon, glat) + agl);
}

// Airspeed to hold across an altitude change (only when set through vc, Mach or ve).
struct HeldSpeed {
  double mach0 = 0.0, vc0 = 0.0, ve0 = 0.0;
};

bool holds_speed(const InitialConditions& ic) {
  return ic.last_speed == IcSpeedSet::kVc || ic.last_speed == IcSpeedSet::kMach ||
         ic.last_speed == IcSpeedSet::kVe;
}

HeldSpeed held_speed(const InitialConditions& ic, const IcEnvironment& env) {
  HeldSpeed s;
  if (!holds_speed(ic)) return s;
  IcAir a = air(env, ic.h_sl_ft());
  s.mach0 = ic.vt_fps / a.a_fps;
  if (ic.last_speed == IcSpeedSet::kVc) s.vc0 = vcal_from_mach(env, s.mach0, a.P_psf);
  if (ic.last_speed == IcSpeedSet::kVe)
    s.ve0 = ic.vt_fps * std::sqrt(a.rho_slug_ft3 / env.sea_level.rho_slug_ft3);
  return s;
}

void reapply_speed(InitialConditions& ic, const IcEnvironment& env, const HeldSpeed& s,
                   double h_ft) {
  if (!holds_speed(ic)) return;
  IcAir a = air(env, h_ft);
  switch (ic.last_speed) {
    case IcSpeedSet::kVc:
      ic.set_vt_fps(mach_from_vcal(env, s.vc0, a.P_psf) * a.a_fps);
      break;
    case IcSpeedSet::kMach:
      ic.set_vt_fps(s.mach0 * a.a_fps);
      break;
    default:
      ic.set_vt_fps(s.ve0 * std::sqrt(env.sea_level.rho_slug_ft3 / a.rho_slug_ft3));
      break;
  }
}

// Geodetic altitude that puts a point at geodetic latitude glat at altitude `alt` above sea
// level (radius - sea-level radius); Stevens & Lewis 1.6-14 iterated, as JSBSim does.
double geod_alt_for_asl(const Planet& p, double glat, double alt) {
  double a = p.semimajor_ft, b = p.semiminor_ft;
  double e2 = 1.0 - b * b / (a * a);
  double cg = std::cos(glat), sg = std::sin(glat);
  double N = a / std::sqrt(1 - e2 * sg * sg);
  double n = e2, prev_n = 1.0;
  int iter = 0;
  if (cg > std::fabs(sg)) {
    double tg = sg / cg, x0 = N * e2 * cg, x = 0.0;
    while (std::fabs(n - prev_n) > 1E-15 && iter < 10) {
      double tan_lat = (1 - n) * tg;
      double cos2 = 1. / (1. + tan_lat * tan_lat);
      double slr = b / std::sqrt(1. - e2 * cos2);
      x = (slr + alt) * std::sqrt(cos2);
      prev_n = n;
      n = x0 / x;
      iter++;
    }
    return x / cg - N;
  }
  double cotg = cg / sg, z0 = N * e2 * sg, z = 0.0;
  while (std::fabs(n - prev_n) > 1E-15 && iter < 10) {
    double cot_lat = cotg / (1 - n);
    double sin2 = 1. / (1. + cot_lat * cot_lat);
    double cos2 = 1. - sin2;
    double slr = b / std::sqrt(1. - e2 * cos2);
    z = (slr + alt) * (cot_lat >= 0.0 ? 1.0 : -1.0) * std::sqrt(sin2);
    prev_n = n;
    n = z0 / (z0 + z);
    iter++;
  }
  return z / sg - N * (1 - e2);
}

// Altitude above ground at the current geocentric latitude: the geodetic latitude and altitude
// are iterated together (JSBSim's SetAltitudeAGLFtIC, geocentric branch).
void set_agl_keep_geocentric(InitialConditions& ic, double agl) {
  double a = ic.planet.semimajor_ft, b = ic.planet.semiminor_ft;
  double e2 = 1.0 - b * b / (a * a);
  double tanlat = std::tan(ic.lat_gc_rad());
  double n = e2, prev_n = 1.0;
  int iter = 0;
  double lon = longitude(ic.r_ecef_ft);
  double alt = ic.geod_alt_ft();
  double h = -2.0 * std::max(a, b);
  while ((std::fabs(n - prev_n) > 1E-15 || std::fabs(h - agl) > 1E-10) && iter < 10) {
    double glat = std::atan(tanlat / (1 - n));
    set_geodetic(ic, lon, glat, alt);
    h = ic.h_agl_ft();
    alt += agl - h;
    double sg = std::sin(glat);
    double N = a / std::sqrt(1 - e2 * sg * sg);
    prev_n = n;
    n = e2 * N / (N + alt);
    iter++;
  }
}

}  // namespace

double InitialConditions::lat_gc_rad() const { return geocentric_latitude(r_ecef_ft); }
double InitialConditions::lat_geod_rad() const {
  return ecef_to_geodetic(r_ecef_ft, planet).lat_rad;
}
double InitialConditions::lon_rad() const { return longitude(r_ecef_ft); }
double InitialConditions::radius_ft() const { return mag(r_ecef_ft); }
double InitialConditions::h_sl_ft() const {
  return radius_ft() - sea_level_radius_gc(r_ecef_ft, planet);
}
double InitialConditions::geod_alt_ft() const { return ecef_to_geodetic(r_ecef_ft, planet).h_ft; }
double InitialConditions::h_agl_ft() const { return geod_alt_ft() - terrain_elevation_ft; }
double InitialConditions::terrain_elevation_recomputed_ft() const {
  return ground_height(*this, lon_rad(), lat_geod_rad());
}
Eigen::Matrix3d InitialConditions::t_ecef_to_ned() const {
  return ned_to_ecef(r_ecef_ft, planet).transpose();
}

double InitialConditions::mach(const IcEnvironment& env) const {
  return vt_fps / air(env, h_sl_ft()).a_fps;
}

double InitialConditions::vc_kts(const IcEnvironment& env) const {
  IcAir a = air(env, h_sl_ft());
  return kFpsToKts * vcal_from_mach(env, vt_fps / a.a_fps, a.P_psf);
}

double InitialConditions::ve_kts(const IcEnvironment& env) const {
  IcAir a = air(env, h_sl_ft());
  return kFpsToKts * vt_fps * std::sqrt(a.rho_slug_ft3 / env.sea_level.rho_slug_ft3);
}

void InitialConditions::set_mach(const IcEnvironment& env, double m) {
  set_vt_fps(m * air(env, h_sl_ft()).a_fps);
  last_speed = IcSpeedSet::kMach;
}

void InitialConditions::set_vc_kts(const IcEnvironment& env, double vc) {
  IcAir a = air(env, h_sl_ft());
  double m = mach_from_vcal(env, std::fabs(vc) * kKtsToFps, a.P_psf);
  set_vt_fps(m * a.a_fps);
  last_speed = IcSpeedSet::kVc;
}

void InitialConditions::set_ve_kts(const IcEnvironment& env, double ve) {
  IcAir a = air(env, h_sl_ft());
  set_vt_fps(ve * kKtsToFps * std::sqrt(env.sea_level.rho_slug_ft3 / a.rho_slug_ft3));
  last_speed = IcSpeedSet::kVe;
}

void InitialConditions::set_h_sl_ft(const IcEnvironment& env, double alt) {
  HeldSpeed s = held_speed(*this, env);
  if (last_latitude == IcLatitudeSet::kGeodetic) {
    double glat = lat_geod_rad();
    double lon = longitude(r_ecef_ft);
    set_geodetic(*this, lon, glat, geod_alt_for_asl(planet, glat, alt));
  } else {
    set_radius(r_ecef_ft, sea_level_radius_gc(r_ecef_ft, planet) + alt);
  }
  reapply_speed(*this, env, s, geod_alt_ft());
  last_altitude = IcAltitudeSet::kAsl;
}

void InitialConditions::set_h_agl_ft(const IcEnvironment& env, double agl) {
  HeldSpeed s = held_speed(*this, env);
  if (last_latitude == IcLatitudeSet::kGeodetic)
    inertial_set_agl(*this, agl);
  else
    set_agl_keep_geocentric(*this, agl);
  reapply_speed(*this, env, s, h_sl_ft());
  last_altitude = IcAltitudeSet::kAgl;
}

void InitialConditions::set_terrain_elevation_ft(const IcEnvironment& env, double elev) {
  double agl = h_agl_ft();
  terrain_elevation_ft = elev;
  if (last_altitude == IcAltitudeSet::kAgl) set_h_agl_ft(env, agl);
}

void InitialConditions::set_lat_geod_rad(const IcEnvironment& env, double glat) {
  double lon = longitude(r_ecef_ft);
  last_latitude = IcLatitudeSet::kGeodetic;
  if (last_altitude == IcAltitudeSet::kAgl) {
    double agl = h_agl_ft();
    set_geodetic(*this, lon, glat, 0.);
    inertial_set_agl(*this, agl);
  } else {
    double asl = h_sl_ft();
    set_geodetic(*this, lon, glat, 0.);
    set_h_sl_ft(env, asl);
  }
}

void InitialConditions::set_lat_gc_rad(const IcEnvironment& env, double lat) {
  last_latitude = IcLatitudeSet::kGeocentric;
  if (last_altitude == IcAltitudeSet::kAgl) {
    double agl = h_agl_ft();
    set_latitude(r_ecef_ft, lat);
    set_h_agl_ft(env, agl);
  } else {
    double asl = h_sl_ft();
    set_latitude(r_ecef_ft, lat);
    set_h_sl_ft(env, asl);
  }
}

void InitialConditions::set_lon_rad(const IcEnvironment& env, double lon) {
  if (last_altitude == IcAltitudeSet::kAgl) {
    double agl = h_agl_ft();
    set_longitude(r_ecef_ft, lon);
    set_h_agl_ft(env, agl);
  } else {
    set_longitude(r_ecef_ft, lon);
  }
}

}  // namespace sortie
