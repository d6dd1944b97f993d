// The P2006T against its certification figures (issue 6), each within 5%, with trim (issue 4):
// every figure is bracketed by two trims, 5% below (achievable) and 5% above (not achievable).
// Figures from the source material: max speed 154 kt at sea level; cruise 145 kt at 75% power
// and 7000 ft, 135 kt at 65% and 9000 ft; stall 47 kt flaps down; max climb 1210 ft/min at
// sea level, 350 ft/min with one engine out; service ceiling 12,800 ft (100 ft/min).
// Power is the published 95.3 hp per engine (aircraft/p2006t/Rotax_912S3.xml). All at MTOW (the
// default loading, CG 18.7% MAC).
// Six figures are met, the two climbs only with the propeller's installation loss (thrust x 0.92,
// aircraft/p2006t/MTV-21-A-C-F.xml; ClimbFiguresNeedAnInstallationLoss). The service ceiling is
// not, and the last test shows from the model's engines and propellers that no drag polar meets it
// with the climbs (CeilingNeedsAPowerLapseNoPistonEngineHas).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "tests/support/reference.h"

namespace {

using namespace sortie::test;

constexpr double kKt = 1.6878098571;  // ft/s per kt
constexpr double kMaxHp = 95.3;       // the model's maxhp (aircraft/p2006t/Rotax_912S3.xml)
// "Sea level" is 100 ft above the sea-level field: at 0 ft the tail skid and the wing tips
// (always-active structure contacts) are in the ground. The density is 0.3% lower.
constexpr double kSeaLevelFt = 100.0;

struct Trim {
  bool converged = false;
  std::string json;
  // "name": number in the JSON from sortie trim --json (variables and residuals).
  double value(const std::string& name) const {
    const auto at = json.find("\"" + name + "\": ");
    if (at == std::string::npos) return NAN;
    return std::stod(json.substr(at + name.size() + 4));
  }
  bool at_bound(const std::string& name) const {
    const auto b = json.find("\"active_bounds\"");
    return b != std::string::npos && json.find("\"" + name + "\"", b) != std::string::npos;
  }
};

// Level or climbing trim at vt [kt], altitude [ft], flight-path angle [rad], gear up, propellers
// at maximum rpm, started from 0.8 throttle (the trim starts from the current controls; at low
// throttle the piston model's power falls faster than the propeller's and a trim can stop there).
// The engine's power is monitored as a target of huge tolerance, whose residual is then the power
// itself.
Trim trim(double vt_kt, double alt_ft, double gamma, const std::string& extra = "") {
  std::ostringstream c;
  c.precision(10);
  c << sortie_exe().string() << " trim --root=" << source_dir().string()
    << " --aircraft=p2006t --initfile=cruise_init --mode=full --json --vt=" << vt_kt * kKt
    << " --altitude=" << alt_ft << " --target=flight-path/gamma-rad=" << gamma << ":1e-9"
    << " --target=propulsion/engine/power-hp=0:1e9"
    << " --property=fcs/advance-cmd-norm=1 --property=fcs/advance-cmd-norm[1]=1"
    << " --property=fcs/mixture-cmd-norm=1 --property=fcs/mixture-cmd-norm[1]=1"
    << " --property=fcs/throttle-cmd-norm=0.8 --property=fcs/throttle-cmd-norm[1]=0.8 ";
  // Both engines on one throttle unless the case brings its own trim (one engine out).
  if (extra.find("--spec=") == std::string::npos)
    c << "--spec=aircraft/p2006t/trim-symmetric.xml --property=fcs/throttle-link-norm=1 ";
  c << extra;
  auto r = run_command(c.str(), source_dir());
  Trim t;
  t.json = r.output;
  t.converged = r.exit_code == 0 && r.output.find("\"converged\": true") != std::string::npos;
  return t;
}

std::string gear_up() { return "--property=gear/gear-cmd-norm=0 --property=gear/gear-pos-norm=0"; }

// A trim holds with power to spare: converged, throttle below its stop.
bool holds(const Trim& t) { return t.converged && !t.at_bound("fcs/throttle-cmd-norm"); }

double climb_gamma(double roc_fpm, double vt_kt) {
  return std::asin(roc_fpm / 60.0 / (vt_kt * kKt));
}

// Best rate of climb lies between 70 and 100 KTAS for this aircraft (Vy 82 KIAS at sea level):
// true when some speed there holds the climb rate.
// Climbs at maximum continuous power: 5500 rpm (the Rotax 912 S's limit beyond 5 minutes at
// 5800), propellers governed at 2270 rpm (fcs/advance-cmd-norm 0.8).
bool climbs(double roc_fpm, double alt_ft, const std::string& extra) {
  const std::string mcp =
      " --property=fcs/advance-cmd-norm=0.8 --property=fcs/advance-cmd-norm[1]=0.8 ";
  for (double v = 70.0; v <= 100.0; v += 5.0)
    if (holds(trim(v, alt_ft, climb_gamma(roc_fpm, v), gear_up() + mcp + extra))) return true;
  return false;
}

// A steady climb at full power with the flight path free (aircraft/p2006t/trim-full-power.xml):
// the climb rate is read, not searched for.
struct FullPower {
  bool converged = false;
  double vt_fps = NAN, gamma = NAN, thrust_lbs = NAN, weight_lbs = NAN, sigma = NAN;
  double roc_fpm() const { return vt_fps * std::sin(gamma) * 60.0; }
  // One engine's thrust power over the weight, as a climb rate [ft/min].
  double thrust_power_fpm() const { return thrust_lbs * vt_fps / weight_lbs * 60.0; }
};

// Full power (both throttles at the stop, or the right engine stopped and feathered), gear up,
// propellers governed at `advance` (0.8: 2270 rpm, engines at 5516 rpm, maximum continuous;
// 1: 5800 rpm, take-off), over `sweep` (sortie trim --sweep=NAME=START:STOP:STEP ..., the last
// fastest). Per point: the sweep values, the flight-path angle, the left engine's thrust, the
// weight and the density ratio.
// `root` holds aircraft/p2006t (default: the bundled one).
std::vector<std::pair<std::vector<double>, FullPower>> full_power(
    double alt_ft, double advance, bool oei, const std::string& sweep,
    const std::filesystem::path& root = source_dir()) {
  const auto csv = make_temp_dir("p2006t_full_power") / "sweep.csv";
  std::ostringstream c;
  c.precision(10);
  c << sortie_exe().string() << " trim --root=" << root.string()
    << " --aircraft=p2006t --initfile=cruise_init --mode=full --altitude=" << alt_ft
    << " --spec=aircraft/p2006t/trim-full-power.xml --target=flight-path/gamma-rad=0:1e9"
    << " --target=propulsion/engine/thrust-lbs=0:1e9 --target=inertia/weight-lbs=0:1e9"
    << " --target=atmosphere/sigma=0:1e9 " << gear_up()
    << " --property=fcs/advance-cmd-norm=" << advance
    << " --property=fcs/advance-cmd-norm[1]=" << advance
    << " --property=fcs/mixture-cmd-norm=1 --property=fcs/mixture-cmd-norm[1]=1"
    << " --property=fcs/throttle-cmd-norm=1 --property=fcs/throttle-cmd-norm[1]=" << (oei ? 0 : 1)
    << (oei ? " --initfile=cruise_oei_init --property=fcs/feather-cmd-norm[1]=1" : "") << " "
    << sweep << " --sweep-output=" << csv.string();
  const auto r = run_command(c.str(), source_dir());
  std::vector<std::pair<std::vector<double>, FullPower>> out;
  std::ifstream in(csv);
  std::string line;
  if (!std::getline(in, line)) {
    ADD_FAILURE() << c.str() << "\n" << r.output;
    return out;
  }
  std::vector<std::string> names;
  std::stringstream header(line);
  for (std::string n; std::getline(header, n, ',');) names.push_back(n);
  auto col = [&](const std::string& n) {
    return static_cast<std::size_t>(std::find(names.begin(), names.end(), n) - names.begin());
  };
  const std::size_t nsweep = col("converged");
  while (std::getline(in, line)) {
    std::vector<double> f;
    std::stringstream row(line);
    for (std::string x; std::getline(row, x, ',');)
      f.push_back(x.empty() || x[0] == '"' ? NAN : std::stod(x));
    if (f.size() < names.size()) continue;
    FullPower p;
    p.converged = f[nsweep] == 1.0;
    p.vt_fps = f[col("vt")];
    p.gamma = f[col("residual:flight-path/gamma-rad")];
    p.thrust_lbs = f[col("residual:propulsion/engine/thrust-lbs")];
    p.weight_lbs = f[col("residual:inertia/weight-lbs")];
    p.sigma = f[col("residual:atmosphere/sigma")];
    out.emplace_back(std::vector<double>(f.begin(), f.begin() + nsweep), p);
  }
  return out;
}

// --sweep of the true airspeed over equivalent airspeeds 70 ... 100 kt in 5 kt steps (the climb
// speeds of climbs() at sea level) at density ratio sigma.
std::string climb_speeds(double sigma) {
  std::ostringstream s;
  s.precision(10);
  const double f = kKt / std::sqrt(sigma);
  s << "--sweep=vt=" << 70 * f << ":" << 100.01 * f << ":" << 5 * f;
  return s.str();
}

std::string read_text(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

const std::filesystem::path kPropeller = "aircraft/p2006t/MTV-21-A-C-F.xml";

// Where the element <tag> starts in XML text, outside comments (npos if nowhere).
std::size_t find_element(const std::string& text, const std::string& tag) {
  for (std::size_t at = text.find(tag); at != std::string::npos; at = text.find(tag, at + 1)) {
    const auto open = text.rfind("<!--", at), close = text.rfind("-->", at);
    if (open == std::string::npos || (close != std::string::npos && close > open)) return at;
  }
  return std::string::npos;
}

// The model's installation factor: the propeller file's <ct_factor> (NAN if absent).
double ct_factor() {
  const std::string text = read_text(source_dir() / kPropeller);
  const auto at = find_element(text, "<ct_factor>");
  return at == std::string::npos ? NAN : std::stod(text.substr(at + 11));
}

// A copy of the bundled aircraft whose propellers are the published tables in free air: the
// propeller file's <ct_factor> set to 1.
std::filesystem::path isolated_propeller_root() {
  const auto root = make_temp_dir("p2006t_isolated");
  std::filesystem::create_directories(root / "aircraft");
  std::filesystem::copy(source_dir() / "aircraft/p2006t", root / "aircraft/p2006t",
                        std::filesystem::copy_options::recursive);
  std::string text = read_text(root / kPropeller);
  const auto a = find_element(text, "<ct_factor>"), b = text.find("</ct_factor>", a);
  if (a != std::string::npos && b != std::string::npos) text.replace(a, b - a, "<ct_factor> 1.0 ");
  write_file(root / kPropeller, text);
  return root;
}

constexpr double kInf = std::numeric_limits<double>::infinity();
}  // namespace

TEST(P2006TPerformance, MaxSpeed154ktAtSeaLevel) {
  EXPECT_TRUE(holds(trim(0.95 * 154, kSeaLevelFt, 0, gear_up())));
  EXPECT_FALSE(holds(trim(1.05 * 154, kSeaLevelFt, 0, gear_up())));
}

// At the speed 5% below the figure the engines need less than the stated power, 5% above more.
TEST(P2006TPerformance, Cruise145ktAt75PercentAnd7000ft) {
  const Trim slow = trim(0.95 * 145, 7000, 0, gear_up()),
             fast = trim(1.05 * 145, 7000, 0, gear_up());
  ASSERT_TRUE(slow.converged) << slow.json;
  EXPECT_LT(slow.value("propulsion/engine/power-hp"), 0.75 * kMaxHp) << slow.json;
  EXPECT_TRUE(!fast.converged || fast.value("propulsion/engine/power-hp") > 0.75 * kMaxHp)
      << fast.json;
}

TEST(P2006TPerformance, Cruise135ktAt65PercentAnd9000ft) {
  const Trim slow = trim(0.95 * 135, 9000, 0, gear_up()),
             fast = trim(1.05 * 135, 9000, 0, gear_up());
  ASSERT_TRUE(slow.converged) << slow.json;
  EXPECT_LT(slow.value("propulsion/engine/power-hp"), 0.65 * kMaxHp) << slow.json;
  EXPECT_TRUE(!fast.converged || fast.value("propulsion/engine/power-hp") > 0.65 * kMaxHp)
      << fast.json;
}

// Full flap (35 deg), gear down, level: flies 5% above 47 kt, cannot 5% below.
TEST(P2006TPerformance, Stall47ktFlapsDown) {
  const std::string landing =
      "--property=fcs/flap-cmd-norm=1 --property=fcs/flap-pos-deg=35 "
      "--property=gear/gear-pos-norm=1";
  EXPECT_TRUE(trim(1.05 * 47, kSeaLevelFt, 0, landing).converged);
  EXPECT_FALSE(trim(0.95 * 47, kSeaLevelFt, 0, landing).converged);
}

// At maximum continuous power. Measured 1256 ft/min at 70 KTAS (+3.8%; 1326 at take-off power).
// Met only with the propeller's installation loss: see ClimbFiguresNeedAnInstallationLoss.
TEST(P2006TPerformance, MaxClimb1210fpmAtSeaLevel) {
  EXPECT_TRUE(climbs(0.95 * 1210, kSeaLevelFt, ""));
  EXPECT_FALSE(climbs(1.05 * 1210, kSeaLevelFt, ""));
}

// Right engine stopped and feathered, its throttle out of the trim (aircraft/p2006t/trim-oei.xml).
TEST(P2006TPerformance, SingleEngineClimb350fpm) {
  const std::string oei =
      "--spec=aircraft/p2006t/trim-oei.xml --property=fcs/throttle-cmd-norm[1]=0 "
      "--initfile=cruise_oei_init --property=fcs/feather-cmd-norm[1]=1";
  EXPECT_TRUE(climbs(0.95 * 350, kSeaLevelFt, oei));
  EXPECT_FALSE(climbs(1.05 * 350, kSeaLevelFt, oei));
  // The right engine is off and its propeller stopped (with cruise_init's <running> -1 and a
  // set-running=0 it was restarted and idled, feathered, at 1570 propeller rpm and -8.7 lbf).
  const Trim t = trim(85, kSeaLevelFt, 0.0,
                      gear_up() + " " + oei +
                          " --target=propulsion/engine[1]/set-running=0:1e9"
                          " --target=propulsion/engine[1]/engine-rpm=0:1e9"
                          " --target=propulsion/engine[1]/thrust-lbs=0:1e9");
  EXPECT_TRUE(t.converged) << t.json;
  EXPECT_EQ(t.value("propulsion/engine[1]/set-running"), 0.0) << t.json;
  EXPECT_EQ(t.value("propulsion/engine[1]/engine-rpm"), 0.0) << t.json;
  EXPECT_EQ(t.value("propulsion/engine[1]/thrust-lbs"), 0.0) << t.json;
}

// Service ceiling: the altitude where the best climb is 100 ft/min.
// Known failing: best climb measured 473 ft/min at 12,800 ft (510 at 12,160, 437 at 13,440; 100
// ft/min at about 19,200 ft over 70-100 KEAS), at maximum continuous power. 100 ft/min at 12,800 ft
// is not consistent with the climb figures for a normally aspirated engine: see
// CeilingNeedsAPowerLapseNoPistonEngineHas.
TEST(P2006TPerformance, DISABLED_ServiceCeiling12800ft) {
  EXPECT_TRUE(climbs(100, 0.95 * 12800, ""));
  EXPECT_FALSE(climbs(100, 1.05 * 12800, ""));
}

// Why the two climb figures need an installation loss on the published propeller. Both are best
// climbs over the same speeds (70-100 kt) with the same polar; at each speed V the all-engine
// climb exceeds the one-engine-out climb by one engine's thrust power over the weight,
// x(V) = T V / W, plus the drag of flying on one engine, d(V) >= 0 (rudder, sideslip, aileron,
// the feathered propeller). So, with V_oei the best one-engine-out speed,
//   best(all) - best(one out) >= all(V_oei) - one_out(V_oei) = x(V_oei) + d(V_oei) >= min_V x(V),
// while within 5% the figures allow at most 1.05 x 1210 - 0.95 x 350 = 938 ft/min.
// 1. The published engine (95.3 hp) and propeller tables in free air (isolated, <ct_factor> 1;
//    efficiency 0.826) give min x 948 ft/min at maximum continuous power (5516 rpm) and 988 at
//    take-off power (5800 rpm): with them no drag polar meets both climbs.
// 2. The model installs the propeller with <ct_factor> f (0.92, aircraft/p2006t/MTV-21-A-C-F.xml:
//    nacelle blockage and slipstream scrubbing), which scales the thrust alone (cp_factor 1: the
//    governor, rpm and power are the isolated propeller's): x = f x isolated (within 0.5%: the
//    climb angle, and so the flow through the disk, differ), min x 872 / 909 ft/min, and the
//    model's gap best(all) - best(one out) at 5516 rpm lies in the figures' band, 782-938
//    ft/min (measured 895 with the right engine stopped, cruise_oei_init).
TEST(P2006TPerformance, ClimbFiguresNeedAnInstallationLoss) {
  const double allowed = 1.05 * 1210 - 0.95 * 350, least = 0.95 * 1210 - 1.05 * 350;
  const double f = ct_factor();
  ASSERT_TRUE(f > 0.0 && f < 1.0) << "no installation loss in " << kPropeller;
  const auto isolated = isolated_propeller_root();
  for (double advance : {0.8, 1.0}) {
    const auto iso = full_power(kSeaLevelFt, advance, false, climb_speeds(1.0), isolated);
    const auto all = full_power(kSeaLevelFt, advance, false, climb_speeds(1.0));
    const auto out = full_power(kSeaLevelFt, advance, true, climb_speeds(1.0));
    ASSERT_EQ(iso.size(), 7u);
    ASSERT_EQ(all.size(), 7u);
    ASSERT_EQ(out.size(), 7u);
    double x_iso_min = kInf, x_min = kInf, best_all = -kInf, best_out = -kInf;
    for (std::size_t i = 0; i < all.size(); ++i) {
      const FullPower &s = iso[i].second, &a = all[i].second, &o = out[i].second;
      ASSERT_TRUE(s.converged && a.converged && o.converged)
          << "advance " << advance << " vt " << a.vt_fps;
      x_iso_min = std::min(x_iso_min, s.thrust_power_fpm());
      const double x = a.thrust_power_fpm();
      x_min = std::min(x_min, x);
      best_all = std::max(best_all, a.roc_fpm());
      best_out = std::max(best_out, o.roc_fpm());
      // 2. The installation factor scales the thrust.
      EXPECT_NEAR(a.thrust_lbs, f * s.thrust_lbs, 5e-3 * a.thrust_lbs) << "vt " << a.vt_fps;
      // The live engine gives the same thrust in both cases; the rest is the one-out drag.
      EXPECT_NEAR(o.thrust_lbs, a.thrust_lbs, 1e-3 * a.thrust_lbs);
      EXPECT_GE(a.roc_fpm() - o.roc_fpm() - x, 0.0) << "vt " << a.vt_fps;
    }
    // 1. Isolated: the climbs are inconsistent.
    EXPECT_GT(x_iso_min, allowed) << "advance " << advance;
    // 2. Installed: below the bound, and at maximum continuous power (the climb figures' power)
    // the model's own gap within the figures' band.
    EXPECT_LT(x_min, allowed) << "advance " << advance;
    if (advance == 0.8) {
      EXPECT_LT(best_all - best_out, allowed);
      EXPECT_GT(best_all - best_out, least);
    }
  }
}

// Why the service ceiling cannot be met with the climbs by a normally aspirated engine.
// At one weight the drag is a function of CL (the polar, trim drag included), so at altitude, at
// the same equivalent airspeed V_e, the power required is sea level's over sqrt(sigma). With
// lapse the ratio of an engine's thrust power there to sea level's at the same V_e (its minimum
// over the climb speeds), x_max the largest sea-level x(V) of the test above (installed) and R0
// the best sea-level climb, the best climb at altitude h is at least (taken at R0's speed)
//   R(h) >= R0 / sqrt(sigma) - 2 x_max (1 / sqrt(sigma) - lapse).                        (1)
// (1) is not exact: a steep climb carries less of the weight on the wing (L = W cos gamma), and
// the engines' thrust moment changes the trim drag; the model's trims put its error within 2% of
// R0 (part 3 checks it, kBoundError).
// 1. With the model's engines: R(13,440 ft), 5% above the 12,800 ft figure, grows with R0, and
//    the climb figures within 5% with the test above put R0 >= 0.95 x 350 + x_min (and >=
//    0.95 x 1210); so the ceiling is above 13,440 ft whenever (1) there, less its error, exceeds
//    100 ft/min. Measured at 5516 rpm: sigma 0.662, lapse 0.584, x_min 872, x_max 877:
//    R >= 0.98 x 1204.8 x 1.229 - 2 x 877 x (1.229 - 0.584) = 320 ft/min (at 5800 rpm: lapse
//    0.581, x 909-913, 313 ft/min). From the all-engine figure alone (R0 = 1149.5) the bound is
//    253 ft/min at 5516 rpm and 202 at 5800.
// 2. Whatever the engine and its installation (x nearly the same at all climb speeds, as here:
//    872-877): a ceiling below 13,440 ft needs R(h) < 100, i.e. with (1) and x <= R0 - R_oei
//    (above), R0 <= 1270.5, R_oei >= 332.5 (the climb figures within 5%):
//      lapse < 1/sqrt(sigma) - (R0/sqrt(sigma) - 100) / (2 (R0 - R_oei))
//            <= 1.229 - (1.229 x 1270.5 - 100) / (2 x 938) = 0.450,
//    where the model keeps 0.58 (JSBSim's piston model: the air flow follows the density, the
//    friction does not; ram air, volumetric efficiency, intake impedance and manifold lag leave it
//    unchanged, campaigns/p2006t_feasibility.py) and any normally aspirated engine about 0.6
//    (Gagg-Ferrar 1.132 sigma - 0.132 = 0.62). 0.45 would take friction of about 45% of the
//    indicated power at full throttle (the model's, JSBSim's FMEP: 21%), which would also leave
//    less than 75% power at 7000 ft for the cruise figure (campaigns/p2006t_feasibility.py).
// 3. Directly on the model (its engines and installed propellers), over drag polars CD0
//    0.020-0.036, k 0.036-0.076: every polar whose all-engine climb is within 5% of 1210 ft/min
//    still climbs at 100 ft/min or more at 13,440 ft (measured: at least 282 ft/min at 5516 rpm,
//    222 at 5800, both for an all-engine climb of 1151), and each satisfies (1) (its error at
//    most 15 ft/min, 1.3% of R0, at k 0.076).
TEST(P2006TPerformance, CeilingNeedsAPowerLapseNoPistonEngineHas) {
  constexpr double kBoundError = 0.02;
  const double h = 1.05 * 12800;
  const double sigma_isa = std::pow(1.0 - 6.8756e-6 * h, 4.2559);
  for (double advance : {0.8, 1.0}) {
    const auto sl = full_power(kSeaLevelFt, advance, false, climb_speeds(1.0));
    const auto up = full_power(h, advance, false, climb_speeds(sigma_isa));
    ASSERT_EQ(sl.size(), 7u);
    ASSERT_EQ(up.size(), 7u);
    double lapse = kInf, x_max = 0.0, x_min = kInf;
    for (std::size_t i = 0; i < sl.size(); ++i) {
      ASSERT_TRUE(sl[i].second.converged && up[i].second.converged);
      const double tp0 = sl[i].second.thrust_lbs * sl[i].second.vt_fps;
      const double tp = up[i].second.thrust_lbs * up[i].second.vt_fps;
      lapse = std::min(lapse, tp / tp0);
      x_max = std::max(x_max, sl[i].second.thrust_power_fpm());
      x_min = std::min(x_min, sl[i].second.thrust_power_fpm());
    }
    const double sigma = up[0].second.sigma, rs = 1.0 / std::sqrt(sigma);
    EXPECT_NEAR(sigma, sigma_isa, 1e-3);
    // 1.
    const double r0_min = std::max(0.95 * 1210, 0.95 * 350 + x_min);
    EXPECT_GT((1 - kBoundError) * r0_min * rs - 2 * x_max * (rs - lapse), 100.0)
        << "advance " << advance;
    // 2.
    const double r0 = 1.05 * 1210, r_oei = 0.95 * 350;
    const double lapse_needed = rs - (r0 * rs - 100) / (2 * (r0 - r_oei));
    EXPECT_NEAR(lapse_needed, 0.450, 0.002);
    EXPECT_GT(lapse, lapse_needed + 0.1) << "advance " << advance;
    EXPECT_GT(lapse, 0.55) << "advance " << advance;  // and no steeper than a piston engine's
    EXPECT_LT(lapse, 1.132 * sigma - 0.132) << "advance " << advance;
    // 3. Sweep values: CD0, k, vt (the fastest).
    const std::string polars =
        "--sweep=aero/p2006t/CD0=0.020:0.0361:0.004 --sweep=aero/p2006t/k=0.036:0.0761:0.01 ";
    const auto psl = full_power(kSeaLevelFt, advance, false, polars + climb_speeds(1.0));
    const auto pup = full_power(h, advance, false, polars + climb_speeds(sigma_isa));
    ASSERT_EQ(psl.size(), 25u * 7u);
    ASSERT_EQ(pup.size(), psl.size());
    int within = 0;
    for (std::size_t p = 0; p < psl.size(); p += 7) {
      double r0_best = -kInf, r_best = -kInf;
      for (std::size_t i = p; i < p + 7; ++i) {
        ASSERT_TRUE(psl[i].second.converged && pup[i].second.converged);
        r0_best = std::max(r0_best, psl[i].second.roc_fpm());
        r_best = std::max(r_best, pup[i].second.roc_fpm());
      }
      const std::string polar = "CD0 " + std::to_string(psl[p].first[0]) + " k " +
                                std::to_string(psl[p].first[1]) + " advance " +
                                std::to_string(advance);
      // (1), within its error: 2% of the sea-level climb.
      EXPECT_GE(r_best, r0_best * rs - 2 * x_max * (rs - lapse) - kBoundError * r0_best) << polar;
      if (r0_best >= 0.95 * 1210 && r0_best <= 1.05 * 1210) {
        ++within;
        EXPECT_GE(r_best, 100.0) << polar;
      }
    }
    EXPECT_GT(within, 0) << "advance " << advance << ": no polar meets the all-engine climb";
  }
}
