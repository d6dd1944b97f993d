#pragma once
// Gravitation (no centrifugal term) as JSBSim's FGInertial computes it, in ECEF.
#include <Eigen/Dense>

#include "libfdm/model/planet.h"

namespace sortie {

// Gravitational acceleration at this ECEF position [ft/s^2], ECEF axes.
//  kStandard: GM/r^2 toward the centre.
//  kWgs84J2:  JSBSim's J2 formula (Stevens & Lewis eq. 1.4-16) with the geocentric latitude.
Eigen::Vector3d gravitation_ecef(const Eigen::Vector3d& r_ecef_ft, const Planet& p,
                                 GravityModel model);

// What JSBSim publishes as accelerations/gravity-ft_sec2: |gravitation_ecef| [ft/s^2].
double gravity_magnitude(const Eigen::Vector3d& r_ecef_ft, const Planet& p, GravityModel model);

// GM/r^2 [ft/s^2] (FGInertial::GetGAccel).
double gravity_accel_at_radius(double radius_ft, const Planet& p);

// FGInertial::GetTl2ec: a local NED -> ECEF rotation whose "down" is the gravity direction
// (J2 gravitation minus the centrifugal term at the sea-level point below) for kWgs84J2, or the
// direction to the centre for kStandard. JSBSim uses it where it needs a plumb-line frame; its
// state propagation uses the geodetic local frame of geodesy.h instead.
Eigen::Matrix3d plumb_ned_to_ecef(const Eigen::Vector3d& r_ecef_ft, const Planet& p,
                                  GravityModel model);

}  // namespace sortie
