// `sortie linearize` with an FCS state (issue 4): the bundled F-16 in a temp root with its
// elevator command scaled to degrees (x25) and passed through a 20/s lag actuator whose output,
// fcs/elevator-lagged-deg, is the surface. Every export names the new state, its unit (deg,
// from its output's name) and carries its row: JSON, .mat, .sce (comment lines) and HDF5;
// --no-fcs-states gives JSBSim's 12 states back.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "campaign/hdf5_util.h"
#include "tests/support/reference.h"

namespace {

using namespace sortie::test;
namespace h5 = sortie::campaign::h5;
namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

fs::path lagged_f16_root() {
  const fs::path src = source_dir() / "aircraft/f16-stevens-lewis";
  const fs::path root = make_temp_dir("linearize_cli_fcs");
  const fs::path ac = root / "aircraft/f16-stevens-lewis";
  fs::create_directories(ac);
  for (const auto& e : fs::directory_iterator(src))
    fs::copy_file(e.path(), ac / e.path().filename());
  std::string xml = slurp(src / "f16-stevens-lewis.xml");
  const std::string fn = "<fcs_function name=\"fcs/elevator-pos-deg\">";
  const auto at = xml.find(fn);
  EXPECT_NE(at, std::string::npos);
  const std::string product =
      "<product> <property>fcs/elevator-cmd-norm</property> <value> 25.0 </value> </product>";
  const auto p = xml.find(product, at);
  EXPECT_NE(p, std::string::npos);
  xml.replace(p, product.size(), "<property>fcs/elevator-lagged-deg</property>");
  xml.insert(at,
             "<pure_gain name=\"fcs/elevator-cmd-deg\"><input>fcs/elevator-cmd-norm</input>"
             "<gain>25.0</gain></pure_gain>\n"
             "<actuator name=\"fcs/elevator-actuator\"><input>fcs/elevator-cmd-deg</input>"
             "<lag>20</lag><output>fcs/elevator-lagged-deg</output></actuator>\n");
  std::ofstream(ac / "f16-stevens-lewis.xml") << xml;
  return root;
}

std::string cmd(const fs::path& root) {
  return sortie_exe().string() + " linearize --root=" + root.string() +
         " --aircraft=f16-stevens-lewis --spec=aircraft/f16-stevens-lewis/trim-level.xml";
}

// `s` in the UTF-16LE a MAT-file may store characters in.
std::string utf16(const std::string& s) {
  std::string out;
  for (char c : s) out += std::string{c, '\0'};
  return out;
}

TEST(LinearizeCliFcs, ExportsCarryTheFcsState) {
  const fs::path root = lagged_f16_root();
  const auto r = run_command(cmd(root) + " --json --mat=" + (root / "f16.mat").string() +
                                 " --sce=" + (root / "f16_lin.sce").string() +
                                 " --h5=" + (root / "f16.h5").string(),
                             root);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  // JSON: the 13th state and its unit.
  EXPECT_NE(r.output.find("\"Alt\", \"fcs/elevator-actuator\"]"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("\"ft\", \"deg\"]"), std::string::npos) << r.output;
  // .sce: JSBSim's layout after comment lines naming x, u, y.
  const std::string sce = slurp(root / "f16_lin.sce");
  EXPECT_NE(sce.find("// x(13) fcs/elevator-actuator [deg]\n"), std::string::npos) << sce;
  EXPECT_NE(sce.find("// u(3) fcs/elevator-cmd-norm\n"), std::string::npos) << sce;
  // .mat: the name and the unit among its strings.
  const std::string mat = slurp(root / "f16.mat");
  const bool named = mat.find("fcs/elevator-actuator") != std::string::npos ||
                     mat.find(utf16("fcs/elevator-actuator")) != std::string::npos;
  EXPECT_TRUE(named);
  // HDF5: 13 states, the lag's row: A = -20 on the diagonal, B = 20 * 25 deg from the command.
  h5::Handle f(H5Fopen((root / "f16.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  ASSERT_GE(f.get(), 0);
  const auto states = h5::read_strings(f, "states");
  ASSERT_EQ(states.size(), 13u);
  EXPECT_EQ(states[12], "fcs/elevator-actuator");
  EXPECT_EQ(h5::read_strings(f, "state_units")[12], "deg");
  EXPECT_EQ(h5::dims(f, "A"), (std::vector<hsize_t>{13, 13}));
  std::vector<double> a(13 * 13), b(13 * 4);
  h5::read_array(f, "A", H5T_NATIVE_DOUBLE, a.data());
  h5::read_array(f, "B", H5T_NATIVE_DOUBLE, b.data());
  EXPECT_NEAR(a[12 * 13 + 12], -20.0, 1e-9);
  EXPECT_NEAR(b[12 * 4 + 2], 500.0, 1e-7);  // inputs: throttle aileron elevator rudder
  // JSBSim's state set on request.
  const auto off = run_command(cmd(root) + " --json --no-fcs-states", root);
  ASSERT_EQ(off.exit_code, 0) << off.output;
  EXPECT_EQ(off.output.find("fcs/elevator-actuator\""), std::string::npos);
  EXPECT_NE(off.output.find("\"Longitude\", \"Alt\"]"), std::string::npos);
  fs::remove_all(root);
}

}  // namespace
