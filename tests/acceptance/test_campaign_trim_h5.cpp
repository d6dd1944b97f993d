// Per-run trim and linear models in the campaign archive (<trim mode="longitudinal"
// linearize="true"/>, issue 5 item 4) on the bundled Stevens & Lewis F-16 with the initial
// airspeed drawn from {120, 502, 600} ft/s: each run's /trim row equals `sortie trim` at the same
// initial condition, the 120 ft/s runs (below the F-16's trimmable speed: alpha and elevator at
// their bounds) are marked failed with the reason and no linear model, the flight itself is
// unchanged by <trim>, and 2 MPI ranks record the same bits as 1 thread.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include "campaign/hdf5_util.h"
#include "tests/acceptance/campaign_support/campaign_test.h"

namespace {

using namespace sortie::test;
namespace h5 = sortie::campaign::h5;

void write_campaign(const std::filesystem::path& file, bool trim) {
  std::ofstream(file)
      << "<campaign name=\"f16trim\">\n  <aircraft root=\"" << source_dir().string()
      << "\" name=\"f16-stevens-lewis\" initialize=\"cruise-502\" end_time=\"0.5\"/>\n"
         "  <runs>6</runs> <seed>7</seed>\n  <dispersions>\n"
         "    <dispersion name=\"vt\" property=\"ic/vt-fps\" distribution=\"discrete\" "
         "values=\"120 502 600\" weights=\"1 1 1\"/>\n  </dispersions>\n"
         "  <metrics><metric name=\"h_final\" kind=\"final\"><property>position/h-sl-ft"
         "</property></metric></metrics>\n"
      << (trim ? "  <trim mode=\"longitudinal\" linearize=\"true\"/>\n" : "") << "</campaign>\n";
}

std::vector<double> doubles(hid_t f, const char* name) {
  std::size_t n = 1;
  for (auto d : h5::dims(f, name)) n *= d;
  std::vector<double> v(n);
  h5::read_array(f, name, H5T_NATIVE_DOUBLE, v.data());
  return v;
}

// The value of "key": in sortie trim's JSON.
double json_value(const std::string& json, const std::string& key) {
  const auto p = json.find("\"" + key + "\": ");
  EXPECT_NE(p, std::string::npos) << key << "\n" << json;
  return p == std::string::npos ? NAN : std::strtod(json.c_str() + p + key.size() + 4, nullptr);
}

TEST(CampaignTrim, PerRunTrimAndLinearModel) {
  const auto dir = make_temp_dir("campaign_trim");
  write_campaign(dir / "trim.xml", true);
  write_campaign(dir / "plain.xml", false);
  for (const char* c : {"trim", "plain"}) {
    const auto r =
        run_command(sortie_cmd() + " campaign " + c + ".xml --jobs 1 --output " + c + ".h5", dir);
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
  const auto mpi =
      run_command(mpirun_cmd(2) + sortie_cmd() + " campaign trim.xml --output mpi.h5", dir);
  ASSERT_EQ(mpi.exit_code, 0) << mpi.output;
  expect_same_results(dir / "trim.h5", dir / "plain.h5");  // <trim> does not change the flight

  h5::Handle f(H5Fopen((dir / "trim.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  ASSERT_GE(f.get(), 0);
  const auto vt = doubles(f, "samples/values");
  const auto names = h5::read_strings(f, "trim/variable_names");
  const auto values = doubles(f, "trim/values");
  const auto a = doubles(f, "linear/A");
  std::vector<std::int32_t> ok(6);
  h5::read_array(f, "trim/converged", H5T_NATIVE_INT32, ok.data());
  const auto reason = h5::read_strings(f, "trim/reason");
  ASSERT_EQ(vt.size(), 6u);
  ASSERT_EQ(values.size(), 6 * names.size());
  ASSERT_EQ(a.size(), 6u * 144u);
  ASSERT_EQ(h5::read_strings(f, "linear/states").size(), 12u);
  int failed = 0, checked = 0;
  for (std::size_t k = 0; k < 6; ++k) {
    if (vt[k] == 120.0) {
      ++failed;
      EXPECT_EQ(ok[k], 0) << k;
      EXPECT_NE(reason[k].find("alpha=upper"), std::string::npos) << reason[k];
      EXPECT_TRUE(std::isnan(a[k * 144])) << "no linear model for a failed trim";
      continue;
    }
    EXPECT_EQ(ok[k], 1) << k << " " << reason[k];
    // dVt/dTheta = -g cos(gamma) with gamma = 0: the model's flat-Earth g, 32.17 ft/s^2.
    EXPECT_NEAR(a[k * 144 + 2], -32.17, 1e-3) << k;
    if (vt[k] != 600.0 || checked) continue;
    char v[40];
    std::snprintf(v, sizeof v, "%.17g", vt[k]);
    const auto cli = run_command(sortie_cmd() + " trim --root=" + source_dir().string() +
                                     " --aircraft=f16-stevens-lewis --initfile=cruise-502"
                                     " --mode=longitudinal --json --property=ic/vt-fps=" +
                                     v,
                                 dir);
    ASSERT_EQ(cli.exit_code, 0) << cli.output;
    // The same solver from the same initial state: equal well inside its 1e-6 tolerances.
    for (std::size_t i = 0; i < names.size(); ++i)
      EXPECT_NEAR(values[k * names.size() + i], json_value(cli.output, names[i]), 1e-9) << names[i];
    ++checked;
  }
  EXPECT_GE(failed, 1);
  EXPECT_EQ(checked, 1);

  h5::Handle g(H5Fopen((dir / "mpi.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  ASSERT_GE(g.get(), 0);
  EXPECT_TRUE(same_bits(values, doubles(g, "trim/values"))) << "MPI trim differs";
  EXPECT_TRUE(same_bits(a, doubles(g, "linear/A"))) << "MPI linear model differs";
  EXPECT_EQ(reason, h5::read_strings(g, "trim/reason"));
}

}  // namespace
