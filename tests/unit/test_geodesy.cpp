#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "libfdm/model/geodesy.h"

namespace sortie {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// Round trip geodetic -> ECEF -> geodetic. One ulp of |r| ~ 2.1e7 ft is 3.7e-9 ft, so a round
// trip cannot be held to 1e-9 ft in doubles; measured worst over all latitudes (0.5 deg steps) is
// 8e-9 ft in height and 9e-9 ft in position up to 30 kft (about 2 ulp). Tolerances: 1.5e-8 ft
// (4 ulp) in height and 2e-8 ft in position up to 60 kft; latitude 2e-15 rad (2e-8 ft / a).
TEST(Geodesy, RoundTripEquatorPoleMidLatitudes) {
  const Planet p = default_planet();
  const double lats[] = {0.0, 90.0, -90.0, 45.0, -37.5, 60.0, 89.999, 1e-7};
  const double hs[] = {0.0, 30000.0, -1000.0, 60000.0};
  for (double lat : lats) {
    for (double h : hs) {
      const Geodetic g{lat * kDeg, 25.0 * kDeg, h};
      const Eigen::Vector3d r = geodetic_to_ecef(g, p);
      const Geodetic back = ecef_to_geodetic(r, p);
      const Eigen::Vector3d r2 = geodetic_to_ecef(back, p);
      EXPECT_LT((r2 - r).norm(), 2e-8) << lat << " " << h;
      EXPECT_NEAR(back.h_ft, h, 1.5e-8) << lat << " " << h;
      EXPECT_NEAR(back.lat_rad, g.lat_rad, 2e-15) << lat << " " << h;
      if (std::fabs(lat) < 90.0) {
        EXPECT_NEAR(back.lon_rad, g.lon_rad, 1e-15) << lat;
      }
    }
  }
}

// Higher up the single Halley step is no longer exact (JSBSim has the same error): measured
// 3.4e-8 ft at 100 kft and 4.4e-7 ft at 400 kft; bounded at 1e-6 ft so a regression would show.
TEST(Geodesy, SingleIterationErrorStaysSmallAloft) {
  const Planet p = default_planet();
  for (double lat : {-37.5, 60.0}) {
    const Geodetic g100{lat * kDeg, 0.3, 100000.0};
    EXPECT_LT((geodetic_to_ecef(ecef_to_geodetic(geodetic_to_ecef(g100, p), p), p) -
               geodetic_to_ecef(g100, p))
                  .norm(),
              1e-7);
    const Geodetic g{lat * kDeg, 0.3, 400000.0};
    const Geodetic back = ecef_to_geodetic(geodetic_to_ecef(g, p), p);
    EXPECT_NEAR(back.h_ft, g.h_ft, 1e-6);
    EXPECT_NEAR(back.lat_rad, g.lat_rad, 1e-13);
  }
}

TEST(Geodesy, EquatorAndPoleClosedForms) {
  const Planet p = default_planet();
  const Eigen::Vector3d eq = geodetic_to_ecef({0.0, 0.0, 30000.0}, p);
  EXPECT_DOUBLE_EQ(eq.x(), p.semimajor_ft + 30000.0);
  EXPECT_EQ(eq.y(), 0.0);
  EXPECT_EQ(eq.z(), 0.0);
  const Eigen::Vector3d pole(0.0, 0.0, p.semiminor_ft + 1234.5);
  const Geodetic g = ecef_to_geodetic(pole, p);
  EXPECT_DOUBLE_EQ(g.lat_rad, std::numbers::pi / 2);
  EXPECT_NEAR(g.h_ft, 1234.5, 1e-8);
  EXPECT_EQ(g.lon_rad, 0.0);
  const Geodetic s = ecef_to_geodetic(-pole, p);
  EXPECT_DOUBLE_EQ(s.lat_rad, -std::numbers::pi / 2);
  EXPECT_NEAR(s.h_ft, 1234.5, 1e-8);
}

TEST(Geodesy, SphereGivesGeocentricLatitude) {
  Planet sphere = default_planet();
  sphere.semiminor_ft = sphere.semimajor_ft;
  const Eigen::Vector3d r = geocentric_to_ecef(0.7, -1.2, sphere.semimajor_ft + 5000.0);
  const Geodetic g = ecef_to_geodetic(r, sphere);
  EXPECT_NEAR(g.lat_rad, 0.7, 1e-15);
  EXPECT_NEAR(g.lon_rad, -1.2, 1e-15);
  EXPECT_NEAR(g.h_ft, 5000.0, 1e-8);
  EXPECT_NEAR(geocentric_latitude(r), 0.7, 1e-15);
}

TEST(Geodesy, GeodeticLatitudeExceedsGeocentricAt45) {
  // tan(psi) = (1 - e^2) tan(phi) on the ellipsoid surface.
  const Planet p = default_planet();
  const double phi = 45.0 * kDeg;
  const Eigen::Vector3d r = geodetic_to_ecef({phi, 0.0, 0.0}, p);
  const double e2 = 1.0 - std::pow(p.semiminor_ft / p.semimajor_ft, 2);
  EXPECT_NEAR(geocentric_latitude(r), std::atan((1.0 - e2) * std::tan(phi)), 1e-15);
}

TEST(Geodesy, NedFrameIsGeodeticAndOrthonormal) {
  const Planet p = default_planet();
  const Eigen::Vector3d r = geodetic_to_ecef({40.0 * kDeg, -75.0 * kDeg, 10000.0}, p);
  const Eigen::Matrix3d m = ned_to_ecef(r, p);
  EXPECT_LT((m.transpose() * m - Eigen::Matrix3d::Identity()).norm(), 1e-15);
  EXPECT_NEAR(m.determinant(), 1.0, 1e-15);
  // Down is along the ellipsoid normal: JSBSim 1.3's FGLocation builds the local frame from the
  // geodetic latitude (the gear of c172x/f16 stand level on flat ground only in that frame).
  const double lat = 40.0 * kDeg, lon = -75.0 * kDeg;
  const Eigen::Vector3d normal(std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon),
                               std::sin(lat));
  EXPECT_LT((m.col(2) + normal).norm(), 1e-13);
  // East is horizontal and along +lon.
  EXPECT_NEAR(m(2, 1), 0.0, 0.0);
  EXPECT_NEAR(m.col(1).dot(Eigen::Vector3d(-std::sin(-75 * kDeg), std::cos(-75 * kDeg), 0)), 1.0,
              1e-15);
  EXPECT_LT((ned_to_ecef_geocentric(lat, ecef_longitude(r)) - m).norm(), 1e-13);
}

TEST(Geodesy, SeaLevelRadius) {
  const Planet p = default_planet();
  EXPECT_DOUBLE_EQ(sea_level_radius(geodetic_to_ecef({0.0, 1.0, 30000.0}, p), p), p.semimajor_ft);
  EXPECT_NEAR(sea_level_radius(geodetic_to_ecef({90 * kDeg, 0.0, 100.0}, p), p), p.semiminor_ft,
              1e-7);
}

TEST(Geodesy, EarthRotationMatrices) {
  const Planet p = default_planet();
  const double epa = earth_position_angle(3600.0, p);
  EXPECT_DOUBLE_EQ(epa, p.rotation_rad_s * 3600.0);
  // A point fixed in ECI appears to move westward in ECEF.
  const Eigen::Vector3d x_eci(1.0, 0.0, 0.0);
  const Eigen::Vector3d x_ecef = eci_to_ecef(epa) * x_eci;
  EXPECT_NEAR(x_ecef.x(), std::cos(epa), 1e-16);
  EXPECT_NEAR(x_ecef.y(), -std::sin(epa), 1e-16);
  EXPECT_LT((ecef_to_eci(epa) * eci_to_ecef(epa) - Eigen::Matrix3d::Identity()).norm(), 1e-15);
}

}  // namespace
}  // namespace sortie
