#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "libfdm/model/geodesy.h"
#include "libfdm/model/gravity.h"
#include "libfdm/parse/element.h"

namespace sortie {
namespace {

// The NESC check-case planet (reference/README.md): a = 6378137 m, GM = 3.986004418e14 m^3/s^2,
// J2 = 1.08262982e-3, converted with the exact foot.
Planet nasa_planet() {
  Planet p = default_planet();
  p.semimajor_ft = 6378137.0 / 0.3048;
  p.semiminor_ft = p.semimajor_ft * (1.0 - 1.0 / 298.257223563);
  p.gm_ft3_s2 = 3.986004418e14 / (0.3048 * 0.3048 * 0.3048);
  p.j2 = 1.08262982e-3;
  p.rotation_rad_s = 7.292115e-5;
  return p;
}

TEST(Gravity, J2MatchesNasaConstantAt30kftOverTheEquator) {
  const Planet p = nasa_planet();
  const Eigen::Vector3d r = geodetic_to_ecef({0.0, 0.0, 30000.0}, p);
  // NASA TM-2015-218675: 32.1065359519 ft/s^2, given to 1e-10; we hold it to 1e-9.
  EXPECT_NEAR(gravity_magnitude(r, p, GravityModel::kWgs84J2), 32.1065359519, 1e-9);
  const Eigen::Vector3d g = gravitation_ecef(r, p, GravityModel::kWgs84J2);
  EXPECT_LT(g.x(), 0.0);
  EXPECT_EQ(g.y(), 0.0);
  EXPECT_EQ(g.z(), 0.0);
  // JSBSim's own default constants differ from NASA's in the 13th digit only.
  EXPECT_NEAR(gravity_magnitude(r, default_planet(), GravityModel::kWgs84J2), 32.1065359519, 1e-9);
}

TEST(Gravity, StandardModelIsInverseSquare) {
  const Planet p = default_planet();
  const Eigen::Vector3d r(1.2e7, -9.0e6, 1.5e7);
  const Eigen::Vector3d g = gravitation_ecef(r, p, GravityModel::kStandard);
  const double expect = p.gm_ft3_s2 / r.squaredNorm();
  EXPECT_LT(std::fabs(g.norm() - expect) / expect, 1e-15);
  EXPECT_LT((g.normalized() + r.normalized()).norm(), 1e-15);
  EXPECT_DOUBLE_EQ(gravity_accel_at_radius(r.norm(), p), p.gm_ft3_s2 / (r.norm() * r.norm()));
}

TEST(Gravity, J2ClosedFormsAtPoleAndEquator) {
  const Planet p = default_planet();
  const double r = p.semiminor_ft + 1000.0;
  const Eigen::Vector3d g_pole = gravitation_ecef({0.0, 0.0, r}, p, GravityModel::kWgs84J2);
  const double q = 1.5 * p.j2 * std::pow(p.semimajor_ft / r, 2);
  // Pole: sin(lat) = 1, factor 1 + q (3 - 5) along -z; equator: 1 + q along -x.
  EXPECT_LT(std::fabs(g_pole.z() + p.gm_ft3_s2 / (r * r) * (1.0 - 2.0 * q)) / g_pole.norm(), 1e-15);
  EXPECT_EQ(g_pole.x(), 0.0);
  const double re = p.semimajor_ft;
  const Eigen::Vector3d g_eq = gravitation_ecef({re, 0.0, 0.0}, p, GravityModel::kWgs84J2);
  const double qe = 1.5 * p.j2;
  EXPECT_LT(std::fabs(g_eq.x() + p.gm_ft3_s2 / (re * re) * (1.0 + qe)) / g_eq.norm(), 1e-15);
  // At equal radius the J2 term weakens gravitation over the pole and strengthens it over the
  // equator.
  const Eigen::Vector3d g_eq_same_r = gravitation_ecef({r, 0.0, 0.0}, p, GravityModel::kWgs84J2);
  EXPECT_GT(g_eq_same_r.norm(), g_pole.norm());
}

TEST(Gravity, PlumbFrameTiltsTowardTheEquatorByTheDeflection) {
  const Planet p = default_planet();
  const Eigen::Vector3d r = geodetic_to_ecef({45.0 * std::numbers::pi / 180, 0.0, 0.0}, p);
  const Eigen::Matrix3d plumb = plumb_ned_to_ecef(r, p, GravityModel::kWgs84J2);
  EXPECT_LT((plumb.transpose() * plumb - Eigen::Matrix3d::Identity()).norm(), 1e-14);
  // The plumb line at sea level is within 1e-3 rad of the ellipsoid normal (geodetic down),
  // and further from the geocentric down (~3.3e-3 rad at 45 deg).
  const double phi = 45.0 * std::numbers::pi / 180;
  const Eigen::Vector3d geodetic_down(-std::cos(phi), 0.0, -std::sin(phi));
  EXPECT_LT(std::acos(std::min(1.0, plumb.col(2).dot(geodetic_down))), 1e-3);
  const Eigen::Matrix3d std_frame = plumb_ned_to_ecef(r, p, GravityModel::kStandard);
  // Standard gravity: down is toward the centre (the geocentric frame).
  EXPECT_LT((std_frame - ned_to_ecef_geocentric(geocentric_latitude(r), ecef_longitude(r))).norm(),
            1e-15);
}

TEST(Planet, DefaultsAreJsbsimWgs84) {
  const Planet p = default_planet();
  EXPECT_EQ(p.semimajor_ft, 20925646.32546);
  EXPECT_EQ(p.semiminor_ft, 20855486.5951);
  EXPECT_EQ(p.rotation_rad_s, 0.00007292115);
  EXPECT_EQ(p.gm_ft3_s2, 14.0764417572E15);
  EXPECT_EQ(p.j2, 1.08262982E-03);
  EXPECT_EQ(p.default_gravity, GravityModel::kWgs84J2);
}

TEST(Planet, ParsesJsbsimPlanetElementWithUnits) {
  const Element el = parse_xml_string(
      "<planet name=\"x\">\n"
      "  <equatorial_radius unit=\"M\">6378137</equatorial_radius>\n"
      "  <polar_radius unit=\"FT\">20855487.2626682</polar_radius>\n"
      "  <rotation_rate unit=\"DEG/SEC\">0.004178</rotation_rate>\n"
      "  <GM unit=\"M3/SEC2\">3.986004418e14</GM>\n"
      "  <J2>1.0e-3</J2>\n"
      "</planet>",
      "planet.xml");
  const Planet p = parse_planet(el);
  EXPECT_DOUBLE_EQ(p.semimajor_ft, 6378137 * 3.2808399);  // JSBSim's M -> FT factor
  EXPECT_DOUBLE_EQ(p.semiminor_ft, 20855487.2626682);
  EXPECT_NEAR(p.rotation_rad_s, 0.004178 * std::numbers::pi / 180, 1e-18);
  EXPECT_NEAR(p.gm_ft3_s2, 3.986004418e14 * 35.3146667, 1.0);  // JSBSim's M3 -> FT3 factor
  EXPECT_EQ(p.j2, 1.0e-3);
}

TEST(Planet, SemimajorTakesPrecedenceAndMissingKeepsDefaults) {
  const Element el = parse_xml_string(
      "<planet><semimajor_axis>100</semimajor_axis><equatorial_radius>200</equatorial_radius>"
      "<semiminor_axis>99</semiminor_axis></planet>",
      "p.xml");
  const Planet p = parse_planet(el);
  EXPECT_EQ(p.semimajor_ft, 100.0);
  EXPECT_EQ(p.semiminor_ft, 99.0);
  EXPECT_EQ(p.gm_ft3_s2, default_planet().gm_ft3_s2);
}

TEST(Planet, BadValuesFailWithFileAndLine) {
  const char* bad[] = {
      "<planet>\n  <semimajor_axis>-5</semimajor_axis>\n</planet>",
      "<planet>\n  <J2>abc</J2>\n</planet>",
      "<planet>\n  <GM unit=\"FURLONG\">1</GM>\n</planet>",
      "<planet>\n  <polar_radius></polar_radius>\n</planet>",
  };
  for (const char* xml : bad) {
    const Element el = parse_xml_string(xml, "bad.xml");
    try {
      parse_planet(el);
      ADD_FAILURE() << "accepted " << xml;
    } catch (const LoadError& e) {
      EXPECT_EQ(e.where().file, "bad.xml");
      EXPECT_EQ(e.where().line, 2) << xml;
    }
  }
}

}  // namespace
}  // namespace sortie
