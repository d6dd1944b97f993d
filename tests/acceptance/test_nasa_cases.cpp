// NASA/TM-2015-218675 (NESC) check cases Atmos_01..09 flown by `sortie run` on our own decks
// (tests/acceptance/nasa, a JSBSim root) and compared with the NESC simulations and the exact
// solutions in ../shared/reference. Every tolerance names its source next to it.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "tests/support/csv.h"
#include "tests/support/reference.h"

namespace sortie::test {
namespace {

namespace fs = std::filesystem;

enum class Ref { kSim04, kSim05, kExactBrick, kClosedForm04 };
enum class Kind { kAbs, kRelative, kAngle };  // kAngle: degrees, compared modulo 360

struct Check {
  std::string column;  // NESC column name = caption in our output
  Ref ref;
  double tol;
  Kind kind;
  const char* why;  // where the tolerance comes from
};

struct Case {
  std::string id;      // Atmos_NN: script scripts/<id>.xml writes <id>.csv
  std::string folder;  // nasa/atmos/<folder>
  std::vector<Check> checks;
  std::string extra_args = {};  // further sortie run arguments
  std::string label = {};       // test name when it differs from the id
};

constexpr const char* kPosWhy = "issue tolerance; SIM 04 and SIM 05 agree to 1e-2 ft, 4e-8 deg";
constexpr const char* kGravWhy = "issue tolerance; SIM 04 and 05 agree to 3e-8 ft/s^2";
constexpr const char* kAtmWhy =
    "issue tolerance vs SIM 05, within 1.2e-6 of the 1976 standard pressure at 30 kft from its "
    "defining constants (SIM 04 is 1.0e-5 high)";
constexpr const char* kVelWhy = "SIM 04 and SIM 05 agree to 6.1e-4 ft/s (Atmos_09); 3x that";

// Translational checks shared by every case: the fall (or climb) and the air around it.
std::vector<Check> translational(double alt_tol) {
  std::vector<Check> c = {
      {"altitudeMsl_ft", Ref::kSim04, alt_tol, Kind::kAbs, kPosWhy},
      {"latitude_deg", Ref::kSim04, 1e-6, Kind::kAbs, kPosWhy},
      {"longitude_deg", Ref::kSim04, 1e-6, Kind::kAbs, kPosWhy},
      {"localGravity_ft_s2", Ref::kSim04, 1e-6, Kind::kAbs, kGravWhy},
      {"feVelocity_ft_s_X", Ref::kSim04, 2e-3, Kind::kAbs, kVelWhy},
      {"feVelocity_ft_s_Y", Ref::kSim04, 2e-3, Kind::kAbs, kVelWhy},
      {"feVelocity_ft_s_Z", Ref::kSim04, 2e-3, Kind::kAbs, kVelWhy},
  };
  for (const char* col : {"speedOfSound_ft_s", "airDensity_slug_ft3", "ambientPressure_lbf_ft2",
                          "ambientTemperature_dgR"})
    c.push_back({col, Ref::kSim05, 1e-5, Kind::kRelative, kAtmWhy});
  return c;
}

void add_attitude(std::vector<Check>& c, Ref euler_ref, double euler_tol, const char* euler_why,
                  Ref rate_ref, double rate_tol, const char* rate_why) {
  for (const char* axis : {"Yaw", "Pitch", "Roll"})
    c.push_back(
        {std::string("eulerAngle_deg_") + axis, euler_ref, euler_tol, Kind::kAngle, euler_why});
  for (const char* axis : {"Roll", "Pitch", "Yaw"})
    c.push_back({std::string("bodyAngularRateWrtEi_deg_s_") + axis, rate_ref, rate_tol, Kind::kAbs,
                 rate_why});
}

constexpr const char* kSphereEulerWhy =
    "SIM 04 and SIM 05 agree to 1.6e-7 deg (roll follows -omega_E t)";
constexpr const char* kSphereRateWhy = "spherical inertia: body rates are constant";

Case sphere_case(const std::string& id, const std::string& folder, double alt_tol) {
  Case c{id, folder, translational(alt_tol)};
  add_attitude(c.checks, Ref::kSim04, 1e-6, kSphereEulerWhy, Ref::kSim04, 1e-6, kSphereRateWhy);
  return c;
}

std::vector<Case> all_cases() {
  std::vector<Case> cases;
  cases.push_back(sphere_case("Atmos_01", "Atmos_01_DroppedSphere", 0.02));

  Case c02{"Atmos_02", "Atmos_02_TumblingBrickNoDamping", translational(0.02)};
  add_attitude(c02.checks, Ref::kSim04, 1e-3,
               "issue tolerance; SIM 04 matches the exact attitude to 6e-9 deg", Ref::kExactBrick,
               1e-4,
               "issue tolerance vs the exact (Jacobi elliptic) solution; JSBSim AB4 1 kHz: 3.2e-7");
  cases.push_back(c02);
  // The same tumbling brick with SUNDIALS CVODE (our integrator 11) at its default tolerances.
  Case c02cv = c02;
  c02cv.extra_args = "--property=simulation/integrator/rate/rotational=11";
  c02cv.label = "Atmos_02_cvode";
  cases.push_back(c02cv);

  // Damping on air-relative rates (JSBSim's p-aero) is the SIM 05/06 family; SIM 01/02/04 damp
  // inertial rates and differ from it by 3.3e-3 deg/s and 0.09 deg.
  Case c03{"Atmos_03", "Atmos_03_TumblingBrickDamping", translational(0.02)};
  add_attitude(c03.checks, Ref::kSim05, 1e-2,
               "SIM 05 family; 1/9 of the 0.09 deg gap to the other family", Ref::kSim05, 1e-3,
               "SIM 05 family; 30x SIM 05's own rate error on Atmos_02 (3e-5 deg/s)");
  cases.push_back(c03);

  Case c04{"Atmos_04", "Atmos_04_DroppedSphereRoundNonRotation", translational(0.02)};
  add_attitude(c04.checks, Ref::kClosedForm04, 1e-6,
               "issue tolerance vs the closed form; SIM 04/05/06 match it to 1e-8 deg", Ref::kSim04,
               1e-6, kSphereRateWhy);
  cases.push_back(c04);

  cases.push_back(sphere_case("Atmos_06", "Atmos_06_DroppedSphereEllipsoidalNoWind", 0.02));
  cases.push_back(sphere_case("Atmos_07", "Atmos_07_DroppedSphereSteadyWind", 0.02));
  cases.push_back(sphere_case("Atmos_09", "Atmos_09_EastwardCannonball", 0.05));
  return cases;
}

// gtest prints a parameter that fails; name the case instead of dumping its bytes.
void PrintTo(const Case& c, std::ostream* os) { *os << (c.label.empty() ? c.id : c.label); }

// The exact brick rates (rad/s, header-less) as a table of NESC-named columns in deg/s.
Table exact_brick_rates(const fs::path& file) {
  std::vector<std::string> names = {"time", "wx", "wy", "wz"};
  for (int i = 0; i < 9; ++i) names.push_back("A" + std::to_string(i));
  const Table raw = read_whitespace_table(file, names);
  Table t;
  t.source = raw.source;
  t.names = {"time", "bodyAngularRateWrtEi_deg_s_Roll", "bodyAngularRateWrtEi_deg_s_Pitch",
             "bodyAngularRateWrtEi_deg_s_Yaw"};
  t.columns.push_back(raw.column("time"));
  for (const char* w : {"wx", "wy", "wz"}) {
    std::vector<double> deg = raw.column(w);
    for (double& v : deg) v *= 180.0 / std::numbers::pi;
    t.columns.push_back(std::move(deg));
  }
  return t;
}

class References {
 public:
  References(fs::path ref_dir, const Case& c) : dir_(std::move(ref_dir)), case_(c) {}
  const Table& get(Ref r) {
    auto it = tables_.find(r);
    if (it == tables_.end()) it = tables_.emplace(r, load(r)).first;
    return it->second;
  }

 private:
  Table load(Ref r) const {
    const fs::path atmos = dir_ / "nasa" / "atmos" / case_.folder;
    switch (r) {
      case Ref::kSim04:
        return read_csv(atmos / (case_.id + "_sim_04.csv"));
      case Ref::kSim05:
        return read_csv(atmos / (case_.id + "_sim_05.csv"));
      case Ref::kExactBrick:
        return exact_brick_rates(dir_ / "analytic/free_rigid_body/brick_Atmos02_exact_10Hz.txt");
      case Ref::kClosedForm04:
        return read_csv(dir_ / "analytic/constant_body_rate/atmos04_euler_closed_form_0.1s.csv");
    }
    throw std::logic_error("unknown reference");
  }
  fs::path dir_;
  const Case& case_;
  std::map<Ref, Table> tables_;
};

// Single-quoted for /bin/sh (built by appending: GCC 12 -O3 warns falsely on "'" + s + "'").
std::string quoted(const fs::path& p) {
  std::string q(1, '\'');
  q.append(p.string()).push_back('\'');
  return q;
}

// "exit 3", or "exit 139 = signal 11" for a crash.
std::string exit_text(int code) {
  std::string t = "exit " + std::to_string(code);
  if (code >= 128) t += " = signal " + std::to_string(code - 128);
  return t;
}

std::string tail(const std::string& s, std::size_t n = 3000) {
  return s.size() <= n ? s : "..." + s.substr(s.size() - n);
}

// A JSBSim root in a fresh temp dir whose aircraft/ and scripts/ link to the decks, so that
// outputs (which JSBSim writes relative to --root) land in the temp dir; cwd is the same dir,
// so a simulator writing relative to cwd lands there too.
fs::path make_run_root(const std::string& id, const fs::path& deck) {
  const fs::path root = make_temp_dir("nasa-" + id);
  fs::create_directory_symlink(deck / "aircraft", root / "aircraft");
  fs::create_directory_symlink(deck / "scripts", root / "scripts");
  return root;
}

std::string describe(const Case& c, const Check& k, const Deviation& d) {
  std::ostringstream os;
  os.precision(12);
  os << c.id << " " << k.column << ": |error| " << d.max_abs
     << (k.kind == Kind::kRelative ? " (rel)" : "") << " > " << k.tol << " at t = " << d.time
     << " s (sortie " << d.actual << ", reference " << d.expected << "; " << d.compared
     << " points); tolerance: " << k.why;
  return os.str();
}

void run_checks(const Case& c, const Table& out, References& refs) {
  for (const Check& k : c.checks) {
    try {
      const Table& ref = refs.get(k.ref);
      CompareOptions opt;
      opt.actual_time = "Time";
      opt.expected_time = "time";
      opt.wrap_period = k.kind == Kind::kAngle ? 360.0 : 0.0;
      opt.relative = k.kind == Kind::kRelative;
      const Deviation d = compare_by_time(out, k.column, ref, k.column, opt);
      EXPECT_GT(d.compared, 290u) << c.id << " " << k.column << ": only " << d.compared
                                  << " points overlap the reference " << ref.source;
      EXPECT_LE(d.max_abs, k.tol) << describe(c, k, d);
    } catch (const std::exception& e) {
      ADD_FAILURE() << c.id << " " << k.column << ": " << e.what();
    }
  }
}

class NasaCase : public ::testing::TestWithParam<Case> {};

TEST_P(NasaCase, MatchesReference) {
  const Case& c = GetParam();
  const fs::path ref_dir = reference_dir();  // fails the test if absent
  ASSERT_TRUE(fs::is_directory(ref_dir / "nasa" / "atmos" / c.folder))
      << c.id << ": NESC reference data missing under " << ref_dir;
  const fs::path exe = sortie_exe();
  ASSERT_TRUE(fs::exists(exe)) << c.id << ": sortie executable not found at " << exe;
  const fs::path deck = source_dir() / "tests" / "acceptance" / "nasa";
  ASSERT_TRUE(fs::exists(deck / "scripts" / (c.id + ".xml"))) << "deck missing: " << deck;

  const fs::path root = make_run_root(c.id, deck);
  const std::string cmd = quoted(exe) + " run --script=scripts/" + c.id +
                          ".xml --root=" + quoted(root) + " " + c.extra_args;
  const CommandResult r = run_command(cmd, root);
  ASSERT_EQ(r.exit_code, 0) << c.id << ": `" << cmd << "` failed (" << exit_text(r.exit_code)
                            << "):\n"
                            << tail(r.output);
  const fs::path csv = root / (c.id + ".csv");
  ASSERT_TRUE(fs::exists(csv)) << c.id << ": no output " << csv << "\n" << tail(r.output);

  const Table out = read_csv(csv);
  // 10 Hz over 0..30 s: 301 records, so that no check passes on a truncated run.
  ASSERT_EQ(out.rows(), 301u) << c.id << ": " << csv;
  EXPECT_NEAR(out.column("Time").back(), 30.0, 1e-6) << c.id;
  References refs(ref_dir, c);
  run_checks(c, out, refs);
  if (!HasFailure()) fs::remove_all(root);
}

INSTANTIATE_TEST_SUITE_P(Nesc, NasaCase, ::testing::ValuesIn(all_cases()),
                         [](const ::testing::TestParamInfo<Case>& info) {
                           return info.param.label.empty() ? info.param.id : info.param.label;
                         });

}  // namespace
}  // namespace sortie::test
