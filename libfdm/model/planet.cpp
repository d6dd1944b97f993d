#include "libfdm/model/planet.h"

#include <cmath>
#include <initializer_list>
#include <string>
#include <string_view>

namespace sortie {

Planet default_planet() {
  // JSBSim's FGInertial defaults: WGS-84 written in ft (its own conversion of a and b).
  Planet p;
  p.semimajor_ft = 20925646.32546;
  p.semiminor_ft = 20855486.5951;
  p.rotation_rad_s = 0.00007292115;
  p.gm_ft3_s2 = 14.0764417572E15;
  p.j2 = 1.08262982E-03;
  p.default_gravity = GravityModel::kWgs84J2;
  return p;
}

namespace {

// The first of `names` present among the children, or nullptr (JSBSim tries them in order).
const Element* first_child(const Element& el, std::initializer_list<std::string_view> names) {
  for (auto n : names)
    if (const Element* c = el.child(n)) return c;
  return nullptr;
}

double checked(const Element& c, double v, bool must_be_positive) {
  if (!std::isfinite(v)) c.fail("<" + c.name + "> must be a finite number");
  if (must_be_positive && !(v > 0.0)) c.fail("<" + c.name + "> must be positive");
  return v;
}

}  // namespace

Planet parse_planet(const Element& planet_el) {
  Planet p = default_planet();
  if (const Element* c = first_child(planet_el, {"semimajor_axis", "equatorial_radius"}))
    p.semimajor_ft = checked(*c, c->number_in("FT"), true);
  if (const Element* c = first_child(planet_el, {"semiminor_axis", "polar_radius"}))
    p.semiminor_ft = checked(*c, c->number_in("FT"), true);
  if (const Element* c = planet_el.child("rotation_rate"))
    p.rotation_rad_s = checked(*c, c->number_in("RAD/SEC"), false);
  if (const Element* c = planet_el.child("GM"))
    p.gm_ft3_s2 = checked(*c, c->number_in("FT3/SEC2"), true);
  // J2 is dimensionless: JSBSim reads it without a unit conversion.
  if (const Element* c = planet_el.child("J2")) p.j2 = checked(*c, c->number(), false);
  // JSBSim (through GeographicLib) rejects a flattening of 1 or more, i.e. b <= 0, already checked;
  // a polar radius larger than 1.5 a is certainly a unit mistake.
  if (p.semiminor_ft > 1.5 * p.semimajor_ft)
    planet_el.fail("<planet>: polar radius " + std::to_string(p.semiminor_ft) +
                   " ft is implausibly larger than the equatorial radius " +
                   std::to_string(p.semimajor_ft) + " ft");
  return p;
}

}  // namespace sortie
