// JSBSim's trim and linearization requests reach trim/ and linearize/ from `sortie run`:
// a script setting simulation/do_simple_trim and simulation/do_linearization, and an
// initialization file's <trim>. The <aircraft>_lin.sce written has the layout of JSBSim's own
// (../shared/reference/jsbsim/outputs/737_cruise_steady_turn_linearize/737_lin.sce: same
// 12 states and 4 inputs, so the same lines and the same column widths).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "tests/support/reference.h"

namespace {

using namespace sortie::test;
namespace fs = std::filesystem;

std::vector<std::string> lines_of(const fs::path& p) {
  std::ifstream in(p);
  std::vector<std::string> out;
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

fs::path f16_root() {
  const fs::path root = make_temp_dir("trim_hooks");
  fs::create_directory_symlink(source_dir() / "aircraft", root / "aircraft");
  fs::create_directory(root / "scripts");
  std::ofstream(root / "scripts" / "f16_trim.xml")
      << "<?xml version=\"1.0\"?>\n<runscript name=\"F-16 trim and linearize\">\n"
         "  <use aircraft=\"f16-stevens-lewis\" initialize=\"cruise-502\"/>\n"
         "  <run start=\"0.0\" end=\"1.0\" dt=\"0.01\">\n"
         "    <event name=\"trim and linearize\">\n"
         "      <condition> simulation/sim-time-sec ge 0.0 </condition>\n"
         "      <set name=\"simulation/do_simple_trim\" value=\"1\"/>\n"
         "      <set name=\"simulation/do_linearization\" value=\"0\"/>\n"
         "    </event>\n  </run>\n</runscript>\n";
  return root;
}

TEST(TrimScriptHooks, DoSimpleTrimAndLinearization) {
  const fs::path root = f16_root();
  const auto r = run_command(sortie_exe().string() + " run --root=" + root.string() +
                                 " --script=scripts/f16_trim.xml --output-dir=" + root.string(),
                             root);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("Trim (full) successful"), std::string::npos) << r.output;
  // Table 3.6-3 at xcg 0.35: throttle 0.1385.
  EXPECT_NE(r.output.find("fcs/throttle-cmd-norm = 0.1385"), std::string::npos) << r.output;
  const auto ours = lines_of(root / "f16-stevens-lewis_lin.sce");
  const auto jsb =
      lines_of(reference_dir() / "jsbsim/outputs/737_cruise_steady_turn_linearize/737_lin.sce");
  ASSERT_EQ(ours.size(), jsb.size());
  for (std::size_t i = 0; i < ours.size(); ++i) {
    // Same line lengths once the aircraft name is taken out.
    std::string a = ours[i], b = jsb[i];
    if (auto p = a.find("f16-stevens-lewis"); p != std::string::npos) a.replace(p, 17, "737");
    if (auto p = a.find("f16-stevens-lewis"); p != std::string::npos) a.replace(p, 17, "737");
    EXPECT_EQ(a.size(), b.size()) << "line " << i + 1 << ":\n" << a << "\n" << b;
  }
  EXPECT_EQ(ours[1].substr(0, 20), "[   5.0200000000e+02");
}

TEST(TrimScriptHooks, InitializationFileTrim) {
  const fs::path root = f16_root();
  const auto r =
      run_command(sortie_exe().string() + " run --root=" + root.string() +
                      " --aircraft=f16-stevens-lewis --initfile=cruise-502-trim --end-time=1",
                  root);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("Trim (longitudinal) successful"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("alpha = 0.03691"), std::string::npos) << r.output;
}

}  // namespace
