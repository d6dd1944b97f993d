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
  // Sines and cosines of lat_rad and lon_rad, from the same intermediate terms (no trigonometry):
  // they agree with std::sin/std::cos of the angles to round-off.
  double sin_lat = 0.0, cos_lat = 1.0, sin_lon = 0.0, cos_lon = 1.0;
};

Eigen::Vector3d geodetic_to_ecef(const Geodetic& g, const Planet& p);  // [ft]
// Fukushima's one-iteration Halley method, as FGLocation. Undefined (NaN) at the Earth's centre.
Geodetic ecef_to_geodetic(const Eigen::Vector3d& r_ecef_ft, const Planet& p);
// The same without the angles themselves (lat_rad and lon_rad stay 0): the height and the sines
// and cosines only, for callers that need the local vertical (ground contacts).
Geodetic ecef_to_geodetic_no_angles(const Eigen::Vector3d& r_ecef_ft, const Planet& p);
// FGLocation's ellipse terms of a planet (ec = b/a, e2 = 1 - ec^2, c = a e2), worked out once
// for converting many points (the ground contacts of a frame): same results as with the Planet.
struct Ellipse {
  double a, ec, ec2, e2, c;
};
Ellipse ellipse_of(const Planet& p);
Geodetic ecef_to_geodetic_no_angles(const Eigen::Vector3d& r_ecef_ft, const Ellipse& e);
double geocentric_latitude(const Eigen::Vector3d& r_ecef_ft);  // [rad]
double ecef_longitude(const Eigen::Vector3d& r_ecef_ft);       // [rad], 0 on the polar axis
// ECEF position from geocentric latitude, longitude and radius (JSBSim's FGLocation(lon,lat,r)).
Eigen::Vector3d geocentric_to_ecef(double lat_gc_rad, double lon_rad, double radius_ft);
// Rotation from the local NED frame to ECEF at this position, built on the same latitude JSBSim
// uses for its local frame: the GEOCENTRIC latitude (FGLocation's Tl2ec, used by FGPropagate).
// Its transpose is ECEF -> NED.
Eigen::Matrix3d ned_to_ecef(const Eigen::Vector3d& r_ecef_ft, const Planet& p);
// The same rotation from a position already converted (ecef_to_geodetic of r_ecef_ft).
Eigen::Matrix3d ned_to_ecef(const Geodetic& g);
// The same rotation from a geocentric latitude and a longitude.
Eigen::Matrix3d ned_to_ecef_geocentric(double lat_gc_rad, double lon_rad);
// Ellipsoid radius under this position (JSBSim's inertial/sea-level-radius_ft) [ft]. JSBSim
// evaluates the geocentric-latitude radius formula at the geodetic latitude; so do we.
double sea_level_radius(const Eigen::Vector3d& r_ecef_ft, const Planet& p);
double sea_level_radius(const Geodetic& g, const Planet& p);

// Earth rotation. JSBSim's ECI frame coincides with ECEF at t = 0 and turns about +z; the Earth
// position angle at time t is epa0 + omega t [rad]. (JSBSim accumulates omega*dt each step; a
// caller that must match it to the last bit should accumulate the same way.)
double earth_position_angle(double t_s, const Planet& p, double epa0_rad = 0.0);
Eigen::Matrix3d eci_to_ecef(double epa_rad);  // JSBSim's Ti2ec
Eigen::Matrix3d ecef_to_eci(double epa_rad);  // JSBSim's Tec2i

}  // namespace sortie
