#include "libfdm/sim/derived.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "libfdm/model/geodesy.h"

namespace sortie {

namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;
constexpr double kFtToM = 0.3048;

// Great-circle distance on a sphere of radius `r` [ft] (haversine, as JSBSim's
// FGLocation::GetDistanceTo), from the sines of the half differences in latitude and longitude
// and the cosines of the two latitudes.
double great_circle(double r, double s_lat, double s_lon, double c_lat1, double c_lat2) {
  const double a = s_lat * s_lat + c_lat1 * c_lat2 * s_lon * s_lon;
  return 2.0 * r * std::atan2(std::sqrt(a), std::sqrt(1.0 - a));
}

}  // namespace

void publish_orbital_elements(const Model& m, State& s) {
  const CoreSlots& k = m.s;
  auto& v = s.v;
  const Eigen::Vector3d& r_vec = s.x.r_eci;
  const Eigen::Vector3d& vel = s.x.v_eci;
  const Eigen::Vector3d h_vec = r_vec.cross(vel);
  const double h = h_vec.norm();
  if (!(h > 0.0)) return;  // on the axis or at rest: elements undefined, keep the last ones
  const double gm = m.planet.gm_ft3_s2;
  const double incl = std::acos(h_vec[2] / h) * kRadToDeg;
  Eigen::Vector3d node(1.0, 0.0, 0.0);
  double raan = 0.0, argp = v[k.orb_argp];
  if (std::abs(incl) > 1e-8) {
    node = Eigen::Vector3d::UnitZ().cross(h_vec);
    raan = std::atan2(node[1], node[0]) * kRadToDeg;
    node.normalize();
  } else {
    argp = 0.0;
  }
  const Eigen::Vector3d r_hat = r_vec.normalized();
  const double vr = r_hat.dot(vel);
  Eigen::Vector3d e_vec = vel.cross(h_vec) / gm - r_hat;
  const double ecc = e_vec.norm();
  if (ecc > 1e-8) {
    e_vec /= ecc;
    if (std::abs(incl) > 1e-8) {
      argp = std::acos(node.dot(e_vec)) * kRadToDeg;
      if (e_vec[2] < 0.0) argp = 360.0 - argp;
    }
  } else {
    e_vec = {1.0, 0.0, 0.0};
    argp = 0.0;
  }
  double nu = std::acos(std::clamp(e_vec.dot(r_hat), -1.0, 1.0)) * kRadToDeg;
  if (vr < 0.0) nu = 360.0 - nu;
  const double apo = h * h / (gm * (1.0 - ecc));
  const double peri = h * h / (gm * (1.0 + ecc));
  const double sma = 0.5 * (apo + peri);  // semi-major axis
  v[k.orb_h] = h;
  v[k.orb_incl] = incl;
  v[k.orb_raan] = raan;
  v[k.orb_ecc] = ecc;
  v[k.orb_argp] = argp;
  v[k.orb_nu] = nu;
  v[k.orb_apo] = apo;
  v[k.orb_peri] = peri;
  v[k.orb_period] =
      ecc < 1.0 ? 2.0 * std::numbers::pi * (sma * std::sqrt(sma)) / std::sqrt(gm) : 0.0;
}

void publish_distance_from_start(const Model& m, const Frames& f, State& s) {
  const CoreSlots& k = m.s;
  auto& v = s.v;
  const StartPoint& p = s.start;
  const double r = f.r_ecef.norm();
  // JSBSim measures from the geocentric latitude of the vehicle to the geodetic latitudes of
  // the start (or of the vehicle, for the longitude-only distance).
  const double lat = v[k.lat_gc_rad], lon = v[k.lon_rad], lat_geod = f.geo.lat_rad;
  const double rxy = std::hypot(f.r_ecef[0], f.r_ecef[1]);
  const double c_lat = r > 0.0 ? rxy / r : 1.0;  // cos of the geocentric latitude
  const double s_dlon = std::sin(0.5 * (p.lon_rad - lon));
  const double s_dlat_start = std::sin(0.5 * (p.lat_geod_rad - lat));
  const double s_dlat_self = std::sin(0.5 * (lat_geod - lat));
  v[k.dist_lon] = great_circle(r, s_dlat_self, s_dlon, c_lat, f.geo.cos_lat) * kFtToM;
  // Along a meridian the haversine reduces to r |dlat| (2 atan2(|sin(d/2)|, |cos(d/2)|) = |d|).
  v[k.dist_lat] = r * std::abs(p.lat_geod_rad - lat) * kFtToM;
  v[k.dist_mag] = great_circle(r, s_dlat_start, s_dlon, c_lat, p.cos_lat) * kFtToM;
  const Eigen::Vector3d ned = p.Tec2l * (f.r_ecef - p.r_ecef_ft);
  v[k.from_start_n] = ned[0];
  v[k.from_start_e] = ned[1];
  v[k.from_start_u] = -ned[2];
}

}  // namespace sortie
