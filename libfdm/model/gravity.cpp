#include "libfdm/model/gravity.h"

#include <cmath>

#include "libfdm/model/geodesy.h"

namespace sortie {

double gravity_accel_at_radius(double radius_ft, const Planet& p) {
  return p.gm_ft3_s2 / (radius_ft * radius_ft);
}

namespace {

// Written in JSBSim's order of operations so the result matches it to round-off.
Eigen::Vector3d j2_gravitation(const Eigen::Vector3d& r_ecef, const Planet& p) {
  const double r = r_ecef.norm();
  const double sin_lat = r > 0.0 ? r_ecef.z() / r : 0.0;  // sine of the geocentric latitude
  const double a_over_r = p.semimajor_ft / r;
  const double pre = 1.5 * p.j2 * a_over_r * a_over_r;
  const double xy = 1.0 - 5.0 * (sin_lat * sin_lat);
  const double z = 3.0 - 5.0 * (sin_lat * sin_lat);
  const double gm_over_r2 = p.gm_ft3_s2 / (r * r);
  return {-gm_over_r2 * ((1.0 + (pre * xy)) * r_ecef.x() / r),
          -gm_over_r2 * ((1.0 + (pre * xy)) * r_ecef.y() / r),
          -gm_over_r2 * ((1.0 + (pre * z)) * r_ecef.z() / r)};
}

}  // namespace

Eigen::Vector3d gravitation_ecef(const Eigen::Vector3d& r_ecef_ft, const Planet& p,
                                 GravityModel model) {
  if (model == GravityModel::kWgs84J2) return j2_gravitation(r_ecef_ft, p);
  const double radius = r_ecef_ft.norm();
  return -(gravity_accel_at_radius(radius, p) / radius) * r_ecef_ft;
}

double gravity_magnitude(const Eigen::Vector3d& r_ecef_ft, const Planet& p, GravityModel model) {
  return gravitation_ecef(r_ecef_ft, p, model).norm();
}

Eigen::Matrix3d plumb_ned_to_ecef(const Eigen::Vector3d& r_ecef_ft, const Planet& p,
                                  GravityModel model) {
  Eigen::Vector3d down;
  if (model == GravityModel::kStandard) {
    down = -r_ecef_ft;
  } else {
    Geodetic sea_level = ecef_to_geodetic(r_ecef_ft, p);
    sea_level.h_ft = 0.0;
    const Eigen::Vector3d omega(0.0, 0.0, p.rotation_rad_s);
    down = j2_gravitation(r_ecef_ft, p) - omega.cross(omega.cross(geodetic_to_ecef(sea_level, p)));
  }
  Eigen::Vector3d east(-r_ecef_ft.y(), r_ecef_ft.x(), 0.0);
  down.normalize();
  east.normalize();
  const Eigen::Vector3d north = east.cross(down);
  Eigen::Matrix3d m;
  m.col(0) = north;
  m.col(1) = east;
  m.col(2) = down;
  m(2, 1) = 0.0;
  return m;
}

}  // namespace sortie
