#pragma once
// Position on the planet: ECEF <-> geodetic / geocentric, and the local NED frame, computed as
// JSBSim's FGLocation does so that latitudes and altitudes agree to round-off.
#include <Eigen/Dense>

#include "libfdm/model/planet.h"

namespace sortie {

struct Geodetic {
  double lat_rad = 0.0;  // geodetic latitude [rad]
  double lon_rad = 0.0;  // longitude [rad]
  double h_ft = 0.0;     // height above the ellipsoid [ft]
};

Eigen::Vector3d geodetic_to_ecef(const Geodetic& g, const Planet& p);  // [ft]
Geodetic ecef_to_geodetic(const Eigen::Vector3d& r_ecef_ft, const Planet& p);
double geocentric_latitude(const Eigen::Vector3d& r_ecef_ft);  // [rad]
// ECEF position from geocentric latitude, longitude and radius (JSBSim's FGLocation(lon,lat,r)).
Eigen::Vector3d geocentric_to_ecef(double lat_gc_rad, double lon_rad, double radius_ft);
// Rotation from the local NED frame to ECEF at this position, built on the same latitude JSBSim
// uses for its local frame (see geodesy.cpp); its transpose is ECEF -> NED.
Eigen::Matrix3d ned_to_ecef(const Eigen::Vector3d& r_ecef_ft, const Planet& p);
// Ellipsoid radius under this position (JSBSim's sea-level radius) [ft].
double sea_level_radius(const Eigen::Vector3d& r_ecef_ft, const Planet& p);

}  // namespace sortie
