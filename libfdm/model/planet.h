#pragma once
// The planet: reference ellipsoid, rotation and gravitation constants. WGS-84 by default, or a
// JSBSim <planet> element. Pure data; see gravity.h and geodesy.h for what uses it.
#include "libfdm/parse/element.h"

namespace sortie {

enum class GravityModel { kStandard = 0, kWgs84J2 = 1 };  // simulation/gravity-model values

struct Planet {
  double semimajor_ft = 0.0;    // a [ft]
  double semiminor_ft = 0.0;    // b [ft]
  double rotation_rad_s = 0.0;  // omega [rad/s]
  double gm_ft3_s2 = 0.0;       // GM [ft^3/s^2]
  double j2 = 0.0;              // [-]
  GravityModel default_gravity = GravityModel::kWgs84J2;
};

// JSBSim's default planet (its WGS-84 constants, in its units).
Planet default_planet();
// A JSBSim <planet> element (radii, rotation rate, GM, J2 with unit= attributes).
Planet parse_planet(const Element& planet_el);

}  // namespace sortie
