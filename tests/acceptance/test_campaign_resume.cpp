// Issue 5 acceptance: a campaign killed with SIGKILL part-way and resumed with --resume ends
// identical to an uninterrupted one (every run exactly once).
#include <gtest/gtest.h>

#include "campaign/archive.h"
#include "tests/acceptance/campaign_support/campaign_test.h"

namespace sortie::test {
namespace {

TEST(CampaignResume, KilledThenResumedEqualsUninterrupted) {
  const auto dir = make_temp_dir("campaign_resume");
  const std::string c = "'" + (campaign_data() / "ball.xml").string() + "'";
  auto r = run_command(sortie_cmd() + " campaign " + c + " --runs 160 -o full.h5", dir);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  // Start the same campaign and SIGKILL it once its archive has grown past ~40 runs of time
  // series (a run adds about 20 kB), whatever the machine's speed.
  r = run_command("{ " + sortie_cmd() + " campaign " + c +
                      " --runs 160 -o cut.h5 --quiet & pid=$!; i=0; "
                      "while [ $i -lt 1200 ]; do s=$(stat -c %s cut.h5 2>/dev/null || echo 0); "
                      "[ \"$s\" -gt 800000 ] && break; sleep 0.02; i=$((i+1)); done; "
                      "kill -9 $pid; wait $pid; echo killed $?; }",
                  dir);
  ASSERT_NE(r.output.find("killed 137"), std::string::npos) << "the campaign was not killed:\n"
                                                            << r.output;
  const auto cut = campaign::read_archive(dir / "cut.h5");  // readable after SIGKILL
  int done = 0;
  for (int s : cut.status) done += s != 0;
  ASSERT_GT(done, 0);
  ASSERT_LT(done, cut.runs) << "killed too late to test anything";
  r = run_command(sortie_cmd() + " campaign " + c + " --resume cut.h5", dir);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("campaign: " + std::to_string(cut.runs - done) + " runs"),
            std::string::npos)
      << "only the missing runs are run again:\n"
      << r.output;
  expect_same_results(dir / "full.h5", dir / "cut.h5");
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace sortie::test
