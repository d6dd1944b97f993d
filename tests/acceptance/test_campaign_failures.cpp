// Issue 5 acceptance: runs that diverge (inertia dispersed to zero or below) are recorded as failed
// with their reason while all others complete; dispersions that cannot apply fail before any run,
// naming file and line.
#include <gtest/gtest.h>

#include <fstream>

#include "campaign/archive.h"
#include "tests/acceptance/campaign_support/campaign_test.h"

namespace sortie::test {
namespace {

TEST(CampaignFailures, DivergingRunsAreRecordedAndTheOthersComplete) {
  const auto dir = make_temp_dir("campaign_fragile");
  const auto r =
      run_command(sortie_cmd() + " campaign '" + (campaign_data() / "fragile.xml").string() +
                      "' --jobs 2 -o fragile.h5",
                  dir);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto a = campaign::read_archive(dir / "fragile.h5");
  ASSERT_EQ(a.param_names.at(0), "mass_balance/ixx@fragile.xml:14");
  const std::size_t np = a.param_names.size();
  int failed = 0;
  for (int k = 0; k < a.runs; ++k) {
    const double ixx = a.samples[k * np];
    if (ixx <= 0.0) {
      ++failed;
      EXPECT_EQ(a.status[k], 4) << "run " << k << " ixx " << ixx;
      EXPECT_NE(a.message[k].find("inertia tensor is not positive definite"), std::string::npos)
          << a.message[k];
      EXPECT_TRUE(std::isnan(a.metrics[k])) << "a failed run before t = 0 has no metric";
    } else {
      EXPECT_EQ(a.status[k], 1) << "run " << k << ": " << a.message[k];
      EXPECT_TRUE(std::isfinite(a.metrics[k]));
    }
  }
  EXPECT_GT(failed, 0) << "the seed must give at least one diverging run";
  EXPECT_LT(failed, a.runs);
  std::filesystem::remove_all(dir);
}

struct BadCase {
  const char* what;
  const char* dispersion;  // a <dispersions> body
  int line;                // line of the offending element in the written file
  const char* message;
};

TEST(CampaignFailures, BadDispersionsFailBeforeAnyRunWithFileAndLine) {
  const auto dir = make_temp_dir("campaign_bad");
  const BadCase cases[] = {
      {"unknown property", "<dispersion property=\"fcs/nothing\" sigma=\"1\"/>", 7,
       "unknown property"},
      {"negative sigma", "<dispersion property=\"ic/theta-deg\" sigma=\"-1\"/>", 7,
       "sigma must not be negative"},
      {"min above max",
       "<dispersion property=\"ic/theta-deg\" distribution=\"uniform\" min=\"3\" max=\"1\"/>", 7,
       "min must not exceed max"},
      {"not positive definite",
       "<dispersion name=\"a\" property=\"ic/theta-deg\" sigma=\"1\"/>\n"
       "<dispersion name=\"b\" property=\"ic/psi-true-deg\" sigma=\"1\"/>\n"
       "<dispersion name=\"c\" property=\"ic/phi-deg\" sigma=\"1\"/>\n"
       "<correlation names=\"a b c\"> 1 0.9 -0.9  0.9 1 0.9  -0.9 0.9 1 </correlation>",
       10, "not positive definite"},
  };
  for (const auto& c : cases) {
    const auto file = dir / "bad.xml";
    std::ofstream(file) << "<?xml version=\"1.0\"?>\n<campaign name=\"bad\">\n<script root=\""
                        << campaign_data().string()
                        << "\" file=\"scripts/ball.xml\"/>\n<runs>3</runs>\n\n"
                        << "<dispersions>\n"
                        << c.dispersion << "\n</dispersions>\n</campaign>\n";
    const auto r = run_command(sortie_cmd() + " campaign bad.xml -o bad.h5", dir);
    EXPECT_NE(r.exit_code, 0) << c.what;
    EXPECT_NE(r.output.find("bad.xml:" + std::to_string(c.line) + ":"), std::string::npos)
        << c.what << "\n"
        << r.output;
    EXPECT_NE(r.output.find(c.message), std::string::npos) << c.what << "\n" << r.output;
    EXPECT_FALSE(std::filesystem::exists(dir / "bad.h5"))
        << c.what << ": no archive before the checks pass";
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace sortie::test
