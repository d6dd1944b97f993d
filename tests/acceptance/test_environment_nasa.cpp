// Our atmosphere and gravitation against NASA TM-2015-218675 (NESC check cases), SIM 05: at each
// recorded row, evaluate the US 1976 atmosphere at the row's altitude and the J2 gravitation at
// the row's geodetic position with the NESC planet constants, and compare with the row.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "libfdm/model/airspeed.h"
#include "libfdm/model/atmosphere.h"
#include "libfdm/model/geodesy.h"
#include "libfdm/model/gravity.h"
#include "tests/support/reference.h"

namespace sortie {
namespace {

using Table = std::map<std::string, std::vector<double>>;

// A NESC CSV: one header line, then numbers. Repeated column names keep the first column.
Table read_csv(const std::filesystem::path& path) {
  std::ifstream in(path);
  Table t;
  if (!in) {
    ADD_FAILURE() << "cannot read " << path;
    return t;
  }
  std::string line, cell;
  std::getline(in, line);
  std::vector<std::string> names;
  std::stringstream hs(line);
  while (std::getline(hs, cell, ',')) names.push_back(cell);
  while (std::getline(in, line)) {
    std::stringstream ls(line);
    std::map<std::string, bool> seen;
    for (size_t i = 0; std::getline(ls, cell, ',') && i < names.size(); ++i) {
      if (seen[names[i]]) continue;
      seen[names[i]] = true;
      t[names[i]].push_back(cell.empty() ? std::nan("") : std::stod(cell));
    }
  }
  return t;
}

// NESC planet (CASES.md): a = 6378137 m, 1/f = 298.257223563, GM = 3.986004418e14 m^3/s^2,
// J2 = 1.08262982e-3, converted with the exact foot.
Planet nesc_planet() {
  Planet p;
  p.semimajor_ft = 6378137.0 / 0.3048;
  p.semiminor_ft = p.semimajor_ft * (1.0 - 1.0 / 298.257223563);
  p.gm_ft3_s2 = 1.407644175720511e16;
  p.j2 = 1.08262982e-3;
  p.rotation_rad_s = 7.292115e-5;
  return p;
}

struct Worst {
  double atmos_rel = 0.0;    // worst relative error over the four atmosphere columns
  double gravity_abs = 0.0;  // [ft/s^2]
  size_t rows = 0;
};

double rel_err(double ours, double theirs) { return std::fabs(ours - theirs) / std::fabs(theirs); }

Worst compare_case(const std::string& folder, const std::string& file) {
  const Table t = read_csv(test::reference_dir() / "nasa" / "atmos" / folder / file);
  Worst w;
  const char* need[] = {"altitudeMsl_ft",         "latitude_deg",        "longitude_deg",
                        "localGravity_ft_s2",     "airDensity_slug_ft3", "ambientPressure_lbf_ft2",
                        "ambientTemperature_dgR", "speedOfSound_ft_s"};
  for (const char* c : need)
    if (!t.count(c)) {
      ADD_FAILURE() << file << " has no column " << c;
      return w;
    }
  const AtmosphereConfig cfg = make_atmosphere_config();
  const Planet planet = nesc_planet();
  constexpr double kDeg = std::numbers::pi / 180.0;
  const size_t n = t.at("altitudeMsl_ft").size();
  for (size_t i = 0; i < n; ++i) {
    const double h = t.at("altitudeMsl_ft")[i];
    const AirState s = evaluate_atmosphere(cfg, {}, h);
    w.atmos_rel =
        std::max({w.atmos_rel, rel_err(s.density_slug_ft3, t.at("airDensity_slug_ft3")[i]),
                  rel_err(s.pressure_psf, t.at("ambientPressure_lbf_ft2")[i]),
                  rel_err(s.temperature_r, t.at("ambientTemperature_dgR")[i]),
                  rel_err(s.sound_speed_fps, t.at("speedOfSound_ft_s")[i])});
    const Geodetic g{t.at("latitude_deg")[i] * kDeg, t.at("longitude_deg")[i] * kDeg, h};
    const double grav =
        gravity_magnitude(geodetic_to_ecef(g, planet), planet, GravityModel::kWgs84J2);
    w.gravity_abs = std::max(w.gravity_abs, std::fabs(grav - t.at("localGravity_ft_s2")[i]));
    ++w.rows;
  }
  return w;
}

struct Case {
  const char* folder;
  const char* file;
};

// Tolerances: atmosphere 1e-5 relative (SIM 05 uses its own US 1976 constants: its sea-level
// pressure is 2116.22 psf where JSBSim's is 2116.228, 3.8e-6; density 0.0023769 vs 0.00237691),
// gravitation 1e-6 ft/s^2 (same J2 formula and constants; the column is printed to ~1e-14).
TEST(EnvironmentNasa, AtmosphereAndGravityAgreeWithSim05) {
  const Case cases[] = {
      {"Atmos_01_DroppedSphere", "Atmos_01_sim_05.csv"},
      {"Atmos_02_TumblingBrickNoDamping", "Atmos_02_sim_05.csv"},
      {"Atmos_03_TumblingBrickDamping", "Atmos_03_sim_05.csv"},
      {"Atmos_06_DroppedSphereEllipsoidalNoWind", "Atmos_06_sim_05.csv"},
      {"Atmos_07_DroppedSphereSteadyWind", "Atmos_07_sim_05.csv"},
      {"Atmos_09_EastwardCannonball", "Atmos_09_sim_05.csv"},
      {"Atmos_11_TrimCheckSubsonicF16", "Atmos_11_sim_05.csv"},
      {"Atmos_13p1_SubsonicAltitudeChangeF16", "Atmos_13p1_sim_05.csv"},
      {"Atmos_13p2_SubsonicAirspeedChangeF16", "Atmos_13p2_sim_05.csv"},
  };
  for (const Case& c : cases) {
    const Worst w = compare_case(c.folder, c.file);
    EXPECT_GT(w.rows, 500u) << c.file;
    EXPECT_LT(w.atmos_rel, 1e-5) << c.file;
    EXPECT_LT(w.gravity_abs, 1e-6) << c.file;
    std::printf("%-24s rows %5zu  worst atmosphere rel %.3g  worst gravity %.3g ft/s^2\n", c.file,
                w.rows, w.atmos_rel, w.gravity_abs);
  }
}

// JSBSim itself at t = 0 of each recorded script (jsbsim/outputs/*/reference.csv, printed to 18
// digits): its density, Mach and calibrated airspeed against ours at its altitude and true
// airspeed. Altitudes from 4 ft to 800,000 ft. Tolerance 1e-14 relative (measured: 0 to 2.2e-16).
TEST(EnvironmentNasa, MatchesJsbsimAtInitialConditions) {
  const char* scripts[] = {"737_cruise", "737_cruise_steady_turn_linearize",
                           "ball",       "c1721",
                           "c1723",      "c172_cruise_8K",
                           "f16_test",   "mk82_script"};
  const AtmosphereConfig cfg = make_atmosphere_config();
  constexpr double kKtsToFps = 1852.0 / (3600 * 0.3048);  // JSBSim's ktstofps
  for (const char* name : scripts) {
    const Table t = read_csv(test::reference_dir() / "jsbsim" / "outputs" / name / "reference.csv");
    const auto col = [&](const char* prop) {
      const auto it = t.find(std::string("/fdm/jsbsim/") + prop);
      if (it == t.end() || it->second.empty()) {
        ADD_FAILURE() << name << " has no " << prop;
        return std::nan("");
      }
      return it->second.front();
    };
    const AirState s = evaluate_atmosphere(cfg, {}, col("position/h-sl-ft"));
    const double mach = col("velocities/vt-fps") / s.sound_speed_fps;
    EXPECT_LT(rel_err(s.density_slug_ft3, col("atmosphere/rho-slugs_ft3")), 1e-14) << name;
    if (mach == 0.0) continue;
    EXPECT_LT(rel_err(mach, col("velocities/mach")), 1e-14) << name;
    const double vc_kts = vcalibrated_from_mach(mach, s.pressure_psf) / kKtsToFps;
    EXPECT_LT(rel_err(vc_kts, col("velocities/vc-kts")), 1e-14) << name;
  }
}

}  // namespace
}  // namespace sortie
