#include "libfdm/model/geodesy.h"

#include <cmath>

namespace sortie {

Ellipse ellipse_of(const Planet& p) {
  Ellipse e{};
  e.a = p.semimajor_ft;
  e.ec = p.semiminor_ft / e.a;
  e.ec2 = e.ec * e.ec;
  e.e2 = 1.0 - e.ec2;
  e.c = e.a * e.e2;
  return e;
}

namespace {

double rxy_of(const Eigen::Vector3d& r) { return std::sqrt(r.x() * r.x() + r.y() * r.y()); }

}  // namespace

Eigen::Vector3d geodetic_to_ecef(const Geodetic& g, const Planet& p) {
  const Ellipse e = ellipse_of(p);
  const double slat = std::sin(g.lat_rad);
  const double clat = std::cos(g.lat_rad);
  const double rn = e.a / std::sqrt(1.0 - e.e2 * slat * slat);
  return {(rn + g.h_ft) * clat * std::cos(g.lon_rad), (rn + g.h_ft) * clat * std::sin(g.lon_rad),
          ((1 - e.e2) * rn + g.h_ft) * slat};
}

double ecef_longitude(const Eigen::Vector3d& r) {
  if (r.x() == 0.0 && r.y() == 0.0) return 0.0;
  return std::atan2(r.y(), r.x());
}

double geocentric_latitude(const Eigen::Vector3d& r) {
  const double rxy = rxy_of(r);
  if (rxy == 0.0 && r.z() == 0.0) return 0.0;
  return std::atan2(r.z(), rxy);
}

// Fukushima (2006), "Transformation from Cartesian to geodetic coordinates accelerated by
// Halley's method", one iteration, arranged as JSBSim arranges it so the round-off matches.
namespace {

Geodetic fukushima(const Eigen::Vector3d& r, const Ellipse& e, bool angles) {
  const double rxy = rxy_of(r);
  const double s0 = std::fabs(r.z());
  const double zc = e.ec * s0;
  const double c0 = e.ec * rxy;
  const double c02 = c0 * c0;
  const double s02 = s0 * s0;
  const double a02 = c02 + s02;
  const double a0 = std::sqrt(a02);
  const double a03 = a02 * a0;
  double s1 = zc * a03 + e.c * s02 * s0;
  const double c1 = rxy * a03 - e.c * c02 * c0;
  const double cs0c0 = e.c * c0 * s0;
  const double b0 = 1.5 * cs0c0 * ((rxy * s0 - zc * c0) * a0 - cs0c0);
  s1 = s1 * a03 - b0 * s0;
  const double cc = e.ec * (c1 * a03 - b0 * c0);
  const double s12 = s1 * s1;
  const double cc2 = cc * cc;
  Geodetic g;
  const double sign = r.z() >= 0.0 ? 1.0 : -1.0;
  const double t = s1 / cc;
  if (angles) {
    g.lat_rad = sign * std::atan(t);
    g.lon_rad = ecef_longitude(r);
  }
  const double norm = std::sqrt(s12 + cc2);
  g.h_ft = (rxy * cc + s0 * s1 - e.a * std::sqrt(e.ec2 * s12 + cc2)) / norm;
  // sin(atan(t)) = t / sqrt(1 + t^2), cos(atan(t)) = 1 / sqrt(1 + t^2).
  if (std::isfinite(t)) {
    g.cos_lat = 1.0 / std::sqrt(1.0 + t * t);
    g.sin_lat = sign * t * g.cos_lat;
  } else {
    g.cos_lat = 0.0;
    g.sin_lat = std::isnan(t) ? t : sign * (t > 0.0 ? 1.0 : -1.0);
  }
  if (rxy != 0.0) {
    g.sin_lon = r.y() / rxy;
    g.cos_lon = r.x() / rxy;
  }
  return g;
}

}  // namespace

Geodetic ecef_to_geodetic(const Eigen::Vector3d& r, const Planet& p) {
  return fukushima(r, ellipse_of(p), true);
}

Geodetic ecef_to_geodetic_no_angles(const Eigen::Vector3d& r, const Planet& p) {
  return fukushima(r, ellipse_of(p), false);
}

Geodetic ecef_to_geodetic_no_angles(const Eigen::Vector3d& r, const Ellipse& e) {
  return fukushima(r, e, false);
}

Eigen::Vector3d geocentric_to_ecef(double lat_gc_rad, double lon_rad, double radius_ft) {
  const double slat = std::sin(lat_gc_rad), clat = std::cos(lat_gc_rad);
  const double slon = std::sin(lon_rad), clon = std::cos(lon_rad);
  return {radius_ft * clat * clon, radius_ft * clat * slon, radius_ft * slat};
}

Eigen::Matrix3d ned_to_ecef_geocentric(double lat_gc_rad, double lon_rad) {
  const double slat = std::sin(lat_gc_rad), clat = std::cos(lat_gc_rad);
  const double slon = std::sin(lon_rad), clon = std::cos(lon_rad);
  Eigen::Matrix3d ecef_to_ned;
  ecef_to_ned << -clon * slat, -slon * slat, clat,  //
      -slon, clon, 0.0,                             //
      -clon * clat, -slon * clat, -slat;
  return ecef_to_ned.transpose();
}

// Built from the direction cosines of the position vector, as FGLocation does (not from atan2
// and sin/cos of the angle), so that the matrix matches JSBSim's to round-off.
Eigen::Matrix3d ned_to_ecef(const Eigen::Vector3d& r, const Planet& p) {
  return ned_to_ecef(ecef_to_geodetic(r, p));
}

Eigen::Matrix3d ned_to_ecef(const Geodetic& g) {
  const double slon = g.sin_lon, clon = g.cos_lon;
  const double slat = g.sin_lat, clat = g.cos_lat;
  Eigen::Matrix3d ecef_to_ned;
  ecef_to_ned << -clon * slat, -slon * slat, clat,  //
      -slon, clon, 0.0,                             //
      -clon * clat, -slon * clat, -slat;
  return ecef_to_ned.transpose();
}

double sea_level_radius(const Eigen::Vector3d& r, const Planet& p) {
  return sea_level_radius(ecef_to_geodetic(r, p), p);
}

double sea_level_radius(const Geodetic& g, const Planet& p) {
  const Ellipse e = ellipse_of(p);
  const double s = g.sin_lat;
  return e.a / std::sqrt(1 + e.e2 * s * s / e.ec2);
}

double earth_position_angle(double t_s, const Planet& p, double epa0_rad) {
  return epa0_rad + p.rotation_rad_s * t_s;
}

Eigen::Matrix3d eci_to_ecef(double epa_rad) {
  const double c = std::cos(epa_rad), s = std::sin(epa_rad);
  Eigen::Matrix3d m;
  m << c, s, 0.0,  //
      -s, c, 0.0,  //
      0.0, 0.0, 1.0;
  return m;
}

Eigen::Matrix3d ecef_to_eci(double epa_rad) { return eci_to_ecef(epa_rad).transpose(); }

}  // namespace sortie
