// Initial conditions: v1/v2 files against closed forms, the atmosphere-dependent airspeeds, the
// ic/* property table, load errors with file:line, and JSBSim's own t=0 state for its decks.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>

#include "libfdm/model/airspeed.h"
#include "libfdm/model/geodesy.h"
#include "libfdm/sim/initial_conditions.h"
#include "tests/support/reference.h"

namespace sortie {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kKts = 1852.0 / (3600 * 0.3048);  // JSBSim's ktstofps [ft/s per kt]

// A toy troposphere (closed form) so that airspeed tests do not depend on atmosphere.cpp.
IcAir toy_air(double h) {
  double T = 518.67 - 0.00356616 * h;
  double P = 2116.22 * std::pow(T / 518.67, 5.2559);
  return IcAir{T, P, P / (1716.49 * T), std::sqrt(1.4 * 1716.49 * T)};
}

IcEnvironment toy_env(Planet planet = default_planet()) {
  IcEnvironment env;
  env.planet = planet;
  env.air_at = toy_air;
  env.sea_level = toy_air(0.0);
  env.vcal_from_mach = [](double m, double p) { return vcalibrated_from_mach(m, p); };
  env.mach_from_vcal = [](double v, double p) { return mach_from_vcalibrated(v, p); };
  return env;
}

Planet sphere(double radius_ft) {
  Planet p = default_planet();
  p.semimajor_ft = p.semiminor_ft = radius_ft;
  return p;
}

InitialConditions parse(const std::string& xml, const IcEnvironment& env) {
  return parse_initial_conditions(parse_xml_string(xml, "ic.xml"), env);
}

// Round-off tolerances: positions ~2e7 ft carry ~4e-9 ft of double precision; 1e-6 ft leaves
// room for the iterations in the geodetic conversions (JSBSim stops them at 1e-10 ft).
constexpr double kPosTol = 1e-6;  // [ft]

TEST(InitialConditions, V1BodyVelocityAndAttitudeOnASphereAreClosedForm) {
  const double R = 20925646.32546;
  IcEnvironment env = toy_env(sphere(R));
  auto ic = parse(R"(<initialize name="t">
      <ubody unit="FT/SEC"> 300 </ubody> <vbody unit="FT/SEC"> -20 </vbody>
      <wbody unit="FT/SEC"> 15 </wbody>
      <latitude unit="DEG"> 35 </latitude> <longitude unit="DEG"> -120 </longitude>
      <phi unit="DEG"> 10 </phi> <theta unit="DEG"> 5 </theta> <psi unit="DEG"> 250 </psi>
      <altitude unit="FT"> 5000 </altitude> </initialize>)",
                  env);
  double lat = 35 * kDeg, lon = -120 * kDeg, r = R + 5000;
  Eigen::Vector3d expect(r * std::cos(lat) * std::cos(lon), r * std::cos(lat) * std::sin(lon),
                         r * std::sin(lat));
  EXPECT_LT((ic.r_ecef_ft - expect).norm(), kPosTol);
  EXPECT_NEAR(ic.uvw_fps()(0), 300, 1e-10);  // round-off of two rotations of ~300 ft/s
  EXPECT_NEAR(ic.uvw_fps()(1), -20, 1e-10);
  EXPECT_NEAR(ic.uvw_fps()(2), 15, 1e-10);
  EXPECT_NEAR(ic.phi_rad(), 10 * kDeg, 1e-14);
  EXPECT_NEAR(ic.theta_rad(), 5 * kDeg, 1e-14);
  EXPECT_NEAR(ic.psi_rad(), 250 * kDeg, 1e-14);
  EXPECT_NEAR(ic.vt_fps, std::sqrt(300.0 * 300 + 400 + 225), 1e-10);
  EXPECT_NEAR(ic.alpha_rad, std::atan2(15.0, 300.0), 1e-14);
  EXPECT_EQ(ic.pqr_rad_s, Eigen::Vector3d::Zero());  // JSBSim's v1: no rates relative to ECEF
}

TEST(InitialConditions, V1OnTheEllipsoidKeepsGeocentricLatitudeAndAltitudeAboveGround) {
  IcEnvironment env = toy_env();
  auto ic = parse(R"(<initialize> <latitude unit="DEG"> 47 </latitude>
      <longitude unit="DEG"> 122 </longitude> <altitude unit="FT"> 30000 </altitude>
      <elevation unit="FT"> 1200 </elevation> </initialize>)",
                  env);
  EXPECT_NEAR(ic.lat_gc_rad(), 47 * kDeg, 1e-14);
  EXPECT_NEAR(ic.lon_rad(), 122 * kDeg, 1e-14);
  EXPECT_NEAR(ic.h_agl_ft(), 30000, kPosTol);
  EXPECT_NEAR(ic.geod_alt_ft(), 31200, kPosTol);
  // Closed form: the point at geodetic (lat, h) has this ECEF position.
  Geodetic g = ecef_to_geodetic(ic.r_ecef_ft, env.planet);
  double a = env.planet.semimajor_ft, b = env.planet.semiminor_ft, e2 = 1 - b * b / (a * a);
  double N = a / std::sqrt(1 - e2 * std::sin(g.lat_rad) * std::sin(g.lat_rad));
  double rho = (N + 31200) * std::cos(g.lat_rad), z = (N * (1 - e2) + 31200) * std::sin(g.lat_rad);
  EXPECT_NEAR(std::hypot(ic.r_ecef_ft(0), ic.r_ecef_ft(1)), rho, kPosTol);
  EXPECT_NEAR(ic.r_ecef_ft(2), z, kPosTol);
}

TEST(InitialConditions, GeodeticLatitudeTypeIsGeodetic) {
  IcEnvironment env = toy_env();
  auto ic = parse(R"(<initialize> <latitude unit="DEG" type="geodetic"> 47 </latitude>
      <altitude> 100 </altitude> </initialize>)",
                  env);
  EXPECT_NEAR(ic.lat_geod_rad(), 47 * kDeg, 1e-13);
  EXPECT_NEAR(ic.h_agl_ft(), 100, kPosTol);
}

TEST(InitialConditions, CalibratedAirspeedAndMachGiveTheTrueAirspeedOfTheAtmosphere) {
  IcEnvironment env = toy_env();
  auto ic = parse(R"(<initialize> <altitudeMSL unit="FT"> 8000 </altitudeMSL>
      <vc unit="KTS"> 150 </vc> </initialize>)",
                  env);
  IcAir air = toy_air(ic.h_sl_ft());
  double mach = mach_from_vcalibrated(150 * kKts, air.P_psf);
  EXPECT_NEAR(ic.vt_fps, mach * air.a_fps, 1e-9);
  EXPECT_NEAR(ic.vc_kts(env), 150, 1e-9);  // Mach <-> vc round trip converges to ~1e-12
  EXPECT_GT(ic.vt_fps, 150 * kKts);        // thinner air: true airspeed above calibrated
  // Changing altitude afterwards holds vc, as JSBSim does.
  ASSERT_TRUE(ic_set(ic, env, IcProperty::kHSlFt, 15000));
  EXPECT_NEAR(ic.vc_kts(env), 150, 1e-9);

  auto icm = parse(
      "<initialize> <altitudeMSL> 20000 </altitudeMSL> <mach> 0.6 </mach> </initialize>", env);
  EXPECT_NEAR(icm.vt_fps, 0.6 * toy_air(icm.h_sl_ft()).a_fps, 1e-9);
  EXPECT_NEAR(icm.mach(env), 0.6, 1e-14);
  ASSERT_TRUE(ic_set(icm, env, IcProperty::kVeKts, 200));
  IcAir a2 = toy_air(icm.h_sl_ft());
  EXPECT_NEAR(icm.vt_fps, 200 * kKts * std::sqrt(env.sea_level.rho_slug_ft3 / a2.rho_slug_ft3),
              1e-9);
}

TEST(InitialConditions, AlphaAndGammaGivePitchWhenWingsLevel) {
  IcEnvironment env = toy_env();
  auto ic = parse(R"(<initialize> <altitude> 3000 </altitude> <psi unit="DEG"> 30 </psi>
      <vt unit="KTS"> 250 </vt> <gamma unit="DEG"> 5 </gamma> <alpha unit="DEG"> 3 </alpha>
      </initialize>)",
                  env);
  EXPECT_NEAR(ic.theta_rad(), 8 * kDeg, 1e-13);
  EXPECT_NEAR(ic.gamma_rad(), 5 * kDeg, 1e-13);
  EXPECT_NEAR(ic.alpha_rad, 3 * kDeg, 1e-15);
  EXPECT_NEAR(ic.psi_rad(), 30 * kDeg, 1e-13);
  EXPECT_NEAR(ic.vt_fps, 250 * kKts, 1e-10);
  EXPECT_NEAR(ic.roc_fps(), 250 * kKts * std::sin(5 * kDeg), 1e-10);
  Eigen::Vector3d uvw = ic.uvw_fps();
  EXPECT_NEAR(uvw(0), ic.vt_fps * std::cos(3 * kDeg), 1e-10);
  EXPECT_NEAR(uvw(1), 0.0, 1e-10);
  EXPECT_NEAR(uvw(2), ic.vt_fps * std::sin(3 * kDeg), 1e-10);
}

TEST(InitialConditions, WindKeepsGroundVelocity) {
  IcEnvironment env = toy_env();
  auto ic = parse(R"(<initialize> <altitude> 3000 </altitude> <vt unit="KTS"> 100 </vt>
      <vwind unit="KTS"> 20 </vwind> <winddir unit="DEG"> 90 </winddir> </initialize>)",
                  env);
  EXPECT_NEAR(ic.v_ned_fps(0), 100 * kKts, 1e-10);
  EXPECT_NEAR(ic.v_ned_fps(1), 0.0, 1e-10);
  EXPECT_NEAR(ic.wind_ned_fps()(0), 0.0, 1e-10);
  EXPECT_NEAR(ic.wind_ned_fps()(1), 20 * kKts, 1e-10);
  EXPECT_NEAR(ic.vt_fps, std::hypot(100.0, 20.0) * kKts, 1e-10);
  EXPECT_NEAR(ic.wind_dir_deg(), 90, 1e-10);
  EXPECT_NEAR(ic.beta_rad, std::atan2(20.0, 100.0), 1e-13);
}

TEST(InitialConditions, V2EcefPositionAndBodyRates) {
  IcEnvironment env = toy_env();
  auto ic = parse(R"(<initialize name="C1.2" version="2.0">
      <position frame="ECEF"> <altitudeMSL unit="FT"> 30000.0 </altitudeMSL> </position>
      <velocity frame="LOCAL"> <x> 0 </x> <y> 0 </y> <z> 0 </z> </velocity>
      <attitude_rate unit="DEG/SEC" frame="BODY">
        <x> 9.995821927 </x> <y> 20.0 </y> <z> 30.0 </z> </attitude_rate> </initialize>)",
                  env);
  EXPECT_NEAR(ic.r_ecef_ft(0), env.planet.semimajor_ft + 30000, kPosTol);
  EXPECT_EQ(ic.r_ecef_ft(1), 0.0);
  EXPECT_EQ(ic.r_ecef_ft(2), 0.0);
  EXPECT_NEAR(ic.pqr_rad_s(0), 9.995821927 * kDeg, 1e-16);
  EXPECT_NEAR(ic.pqr_rad_s(1), 20 * kDeg, 1e-16);
  EXPECT_NEAR(ic.pqr_rad_s(2), 30 * kDeg, 1e-16);
  EXPECT_EQ(ic.vt_fps, 0.0);
  EXPECT_EQ(ic.q_local_to_body, Eigen::Vector4d(1, 0, 0, 0));
}

TEST(InitialConditions, V2EciRatesRemoveTheEarthRotation) {
  IcEnvironment env = toy_env();
  auto ic = parse(R"(<initialize version="2.0">
      <position frame="ECEF" unit="KM"> <x> 7000 </x> <y> 0 </y> <z> 0 </z> </position>
      <orientation unit="DEG" frame="LOCAL"> <yaw> 0 </yaw> </orientation>
      <attitude_rate unit="DEG/SEC" frame="ECI"> <x> 10 </x> <y> 20 </y> <z> 30 </z>
      </attitude_rate> </initialize>)",
                  env);
  EXPECT_NEAR(ic.r_ecef_ft(0), 7000 * 3280.8399, kPosTol);
  // At lat 0, lon 0, level: north = +z, east = +y, down = -x (ECEF/ECI at epa 0).
  double w = env.planet.rotation_rad_s;
  EXPECT_NEAR(ic.pqr_rad_s(0), 30 * kDeg - w, 1e-15);
  EXPECT_NEAR(ic.pqr_rad_s(1), 20 * kDeg, 1e-15);
  EXPECT_NEAR(ic.pqr_rad_s(2), -10 * kDeg, 1e-15);
}

TEST(InitialConditions, UnitConversionsFollowJsbsimTable) {
  IcEnvironment env = toy_env(sphere(2.0e7));
  auto ic = parse(R"(<initialize> <altitude unit="M"> 2010 </altitude>
      <vt unit="FT/SEC"> 750 </vt> <psi unit="RAD"> 1.0 </psi> </initialize>)",
                  env);
  EXPECT_NEAR(ic.h_agl_ft(), 2010 * 3.2808399, kPosTol);
  // ft/s -> kts with the file table (1.6878098571) then kts -> ft/s with JSBSim's ktstofps.
  EXPECT_NEAR(ic.vt_fps, 750 / 1.6878098571 * kKts, 1e-12);
  EXPECT_NEAR(ic.psi_rad(), 1.0, 1e-14);
  auto in = parse(R"(<initialize> <altitude unit="IN"> 49 </altitude> </initialize>)", env);
  EXPECT_NEAR(in.h_agl_ft(), 49.0 / 12.0, kPosTol);
}

void expect_error_at(const std::string& xml, int line, const std::string& fragment) {
  try {
    parse(xml, toy_env());
    ADD_FAILURE() << "no LoadError for: " << xml;
  } catch (const LoadError& e) {
    EXPECT_EQ(e.where().file, "ic.xml");
    EXPECT_EQ(e.where().line, line) << e.what();
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(InitialConditions, BadInputIsALoadErrorWithFileAndLine) {
  expect_error_at("<initialize>\n<altitude unit=\"FURLONG\"> 3 </altitude>\n</initialize>", 2,
                  "FURLONG");
  expect_error_at("<initialize>\n\n<psi unit=\"DEG\"> north </psi>\n</initialize>", 3, "north");
  expect_error_at("<initialize>\n<latitude unit=\"DEG\"> 95 </latitude></initialize>", 2,
                  "latitude");
  expect_error_at("<initialize version=\"2.0\">\n<position> <x> 1 </x> </position></initialize>", 2,
                  "ECEF");
  expect_error_at("<initialize version=\"3.0\"></initialize>", 1, "version");
  expect_error_at("<initialize>\n<vt> 100 </vt>\n<roc unit=\"FT/SEC\"> 500 </roc></initialize>", 3,
                  "roc");
  expect_error_at("<initialize>\n<running> 1.5 </running></initialize>", 2, "running");
  expect_error_at("<initialize>\n<trim> sideways </trim></initialize>", 2, "trim");
}

TEST(InitialConditions, RunningAndTrimAreRecorded) {
  auto ic = parse(
      "<initialize> <running> 0 </running> <running> 2 </running> <trim> 1 </trim>"
      "</initialize>",
      toy_env());
  EXPECT_TRUE(ic.engine_running(0));
  EXPECT_FALSE(ic.engine_running(1));
  EXPECT_TRUE(ic.engine_running(2));
  EXPECT_EQ(ic.trim, TrimRequest::kGround);
  auto all = parse("<initialize> <running> -1 </running> </initialize>", toy_env());
  EXPECT_TRUE(all.engine_running(5));
}

TEST(InitialConditions, PropertyTableRoundTrips) {
  IcEnvironment env = toy_env();
  int n = 0;
  for (int i = 0; i <= static_cast<int>(IcProperty::kTargetNlf); ++i, ++n) {
    auto p = static_cast<IcProperty>(i);
    EXPECT_EQ(ic_property_from_name(ic_property_name(p)), p);
  }
  EXPECT_EQ(n, 49);  // the ic/* names in JSBSim's catalog (ball_catalog.txt)
  EXPECT_EQ(ic_property_from_name("vc-kts"), IcProperty::kVcKts);
  EXPECT_FALSE(ic_property_from_name("ic/nonsense").has_value());
  InitialConditions ic = InitialConditions::at_rest(env.planet);
  ASSERT_TRUE(ic_set(ic, env, IcProperty::kHSlFt, 5000));
  ASSERT_TRUE(ic_set(ic, env, IcProperty::kVtKts, 120));
  ASSERT_TRUE(ic_set(ic, env, IcProperty::kPsiTrueDeg, 90));
  ASSERT_TRUE(ic_set(ic, env, IcProperty::kQRadSec, 0.1));
  EXPECT_NEAR(ic_get(ic, env, IcProperty::kHSlFt), 5000, kPosTol);
  EXPECT_NEAR(ic_get(ic, env, IcProperty::kVtKts), 120, 1e-12);
  EXPECT_NEAR(ic_get(ic, env, IcProperty::kPsiTrueDeg), 90, 1e-12);
  EXPECT_NEAR(ic_get(ic, env, IcProperty::kUFps), 120 * kKts, 1e-10);
  EXPECT_EQ(ic_get(ic, env, IcProperty::kQRadSec), 0.1);
  EXPECT_FALSE(ic_set(ic, env, IcProperty::kVwNorthFps, 3.0));  // read-only
  EXPECT_FALSE(ic_set(ic, env, IcProperty::kRocFps, 1e4));      // |roc| > vt: refused
}

// JSBSim's state at t=0 (reference.csv, first row) for decks without trim.
std::map<std::string, double> first_row(const std::filesystem::path& csv) {
  std::ifstream in(csv);
  std::string header, row;
  std::getline(in, header);
  std::getline(in, row);
  std::stringstream hs(header), rs(row);
  std::map<std::string, double> out;
  std::string h, v;
  while (std::getline(hs, h, ',') && std::getline(rs, v, ',')) out[h] = std::stod(v);
  return out;
}

TEST(InitialConditions, MatchesJsbsimInitialStateOfItsDecks) {
  auto ref = sortie::test::reference_dir() / "jsbsim";
  IcEnvironment env = toy_env();
  struct Case {
    const char* init;
    const char* output;
  };
  for (Case c : {Case{"aircraft/737/cruise_init.xml", "outputs/737_cruise/reference.csv"},
                 Case{"aircraft/mk82/reset00.xml", "outputs/mk82_script/reference.csv"},
                 Case{"aircraft/ball/reset00.xml", "outputs/ball/reference.csv"},
                 Case{"aircraft/c172r/reset00.xml", "outputs/c1721/reference.csv"},
                 Case{"aircraft/c172x/reset00.xml", "outputs/c1723/reference.csv"},
                 Case{"aircraft/f16/reset00.xml", "outputs/f16_test/reference.csv"}}) {
    SCOPED_TRACE(c.init);
    auto ic = parse_initial_conditions(parse_xml_file(ref / c.init), env);
    auto row = first_row(ref / c.output);
    ASSERT_FALSE(row.empty());
    const std::string p = "/fdm/jsbsim/";
    EXPECT_NEAR(ic.h_sl_ft(), row[p + "position/h-sl-ft"], kPosTol);
    EXPECT_NEAR(ic.h_agl_ft(), row[p + "position/h-agl-ft"], kPosTol);
    EXPECT_NEAR(ic.lat_geod_rad() / kDeg, row[p + "position/lat-geod-deg"], 1e-11);
    EXPECT_NEAR(ic.psi_rad() / kDeg, row[p + "attitude/psi-deg"], 1e-11);
    EXPECT_NEAR(ic.uvw_fps()(0), row[p + "velocities/u-fps"], 1e-9);
    EXPECT_NEAR(ic.uvw_fps()(2), row[p + "velocities/w-fps"], 1e-9);
    EXPECT_NEAR(ic.vt_fps, row[p + "velocities/vt-fps"], 1e-9);
  }
}

TEST(InitialConditions, StandardAtmosphereEnvironmentHoldsCalibratedAirspeed) {
  auto ref = sortie::test::reference_dir() / "jsbsim";
  IcEnvironment env = make_ic_environment(default_planet(), make_atmosphere_config(), {});
  auto ic = parse_initial_conditions(parse_xml_file(ref / "aircraft/c172r/reset01.xml"), env);
  EXPECT_NEAR(ic.vc_kts(env), 90, 1e-9);  // vc 90 kts at 2000 ft above ground, gamma 3 deg
  EXPECT_NEAR(ic.gamma_rad(), 3 * kDeg, 1e-13);
  EXPECT_NEAR(ic.psi_rad(), 150 * kDeg, 1e-12);
  EXPECT_GT(ic.vt_fps, 90 * kKts);
  EXPECT_LT(ic.vt_fps, 90 * kKts * 1.04);  // sigma^-1/2 at ~2000 ft is about 1.03
}

TEST(InitialConditions, MatchesJsbsimAtmos02Start) {
  auto ref = sortie::test::reference_dir() / "jsbsim";
  Element brick = parse_xml_file(ref / "check_cases/NASA_EOM_2015/aircraft/brick/brick.xml");
  ASSERT_NE(brick.child("planet"), nullptr);
  IcEnvironment env = toy_env(parse_planet(*brick.child("planet")));
  auto ic = parse_initial_conditions(
      parse_xml_file(ref / "check_cases/NASA_EOM_2015/aircraft/brick/reset_Atmos_02.xml"), env);
  auto row = first_row(ref / "outputs/Atmos_02/Atmos_02_JSBSim_AB4_1kHz.csv");
  EXPECT_NEAR(ic.r_ecef_ft(0), row["gePosition_ft_X"], kPosTol);
  EXPECT_NEAR(ic.h_sl_ft(), row["altitudeMsl_ft"], kPosTol);
  // Inertial roll rate = Earth-relative rate + Earth rotation (body x along the polar axis).
  double pi_deg = ic.pqr_rad_s(0) / kDeg + env.planet.rotation_rad_s / kDeg;
  EXPECT_NEAR(pi_deg, row["bodyAngularRateWrtEi_deg_s_Roll"], 1e-8);  // file gives 10 digits
  EXPECT_NEAR(ic.pqr_rad_s(2) / kDeg, row["bodyAngularRateWrtEi_deg_s_Yaw"], 1e-12);
}

}  // namespace
}  // namespace sortie
