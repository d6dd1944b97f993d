// Issue 5 acceptance: 1 thread, 2 threads and `mpirun -np 3` give bitwise-identical archives;
// replay of randomly chosen runs is bit-exact; an exported deck reproduces its run.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "campaign/archive.h"
#include "tests/acceptance/campaign_support/campaign_test.h"
#include "tests/support/csv.h"

namespace sortie::test {
namespace {

class CampaignParallel : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new std::filesystem::path(make_temp_dir("campaign_parallel"));
    const std::string c = "'" + (campaign_data() / "ball.xml").string() + "'";
    for (const auto& [name, cmd] : std::vector<std::pair<std::string, std::string>>{
             {"t1.h5", sortie_cmd() + " campaign " + c + " --jobs 1 -o t1.h5"},
             {"t2.h5", sortie_cmd() + " campaign " + c + " --jobs 2 -o t2.h5"},
             {"m3.h5", mpirun_cmd(3) + sortie_cmd() + " campaign " + c + " -o m3.h5"}}) {
      const auto r = run_command(cmd, *dir_);
      ASSERT_EQ(r.exit_code, 0) << cmd << "\n" << r.output;
    }
  }
  static void TearDownTestSuite() {
    std::filesystem::remove_all(*dir_);
    delete dir_;
  }
  static std::filesystem::path* dir_;
};
std::filesystem::path* CampaignParallel::dir_ = nullptr;

TEST_F(CampaignParallel, ThreadsAndRanksGiveIdenticalArchives) {
  const auto a = campaign::read_archive(*dir_ / "t1.h5");
  ASSERT_EQ(a.runs, 24);
  // The criterion "stays up" fails some runs (status 2, with its name); the others pass.
  int ok = 0, criterion = 0;
  for (int k = 0; k < a.runs; ++k) {
    ok += a.status[k] == 1;
    if (a.status[k] == 2) {
      ++criterion;
      EXPECT_NE(a.message[k].find("criterion \"stays up\" failed"), std::string::npos)
          << a.message[k];
    }
  }
  EXPECT_GT(ok, 0);
  EXPECT_GT(criterion, 0);
  EXPECT_EQ(ok + criterion, a.runs);
  EXPECT_EQ(a.param_names.size(), 9u);  // 5 model-file + 4 campaign-file dispersions
  expect_same_results(*dir_ / "t1.h5", *dir_ / "t2.h5");
  expect_same_results(*dir_ / "t1.h5", *dir_ / "m3.h5");
}

TEST_F(CampaignParallel, ArchiveHoldsProvenanceAndInputs) {
  const auto a = campaign::read_archive(*dir_ / "m3.h5");
  for (const char* key : {"sortie_version", "git_commit", "git_dirty", "compiler", "flags",
                          "libraries", "host", "command_line", "start_time", "end_time"})
    EXPECT_TRUE(a.provenance.count(key) && !a.provenance.at(key).empty()) << key;
  ASSERT_EQ(a.inputs.size(), 4u);  // campaign, script, aircraft, init file
  for (const auto& in : a.inputs) EXPECT_EQ(in.sha256, campaign::sha256_hex(in.text)) << in.path;
  // SHA-256 of "abc" (FIPS 180-2, appendix B.1).
  EXPECT_EQ(campaign::sha256_hex("abc"),
            "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
}

TEST_F(CampaignParallel, ReplayOfRandomRunsIsBitExact) {
  for (int k : {3, 11, 22}) {  // chosen once with a die; any run must do
    const auto r = run_command(sortie_cmd() + " replay m3.h5 --run " + std::to_string(k), *dir_);
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("bitwise identical"), std::string::npos) << r.output;
  }
}

TEST_F(CampaignParallel, ExportedDeckReproducesItsRun) {
  const int k = 5;
  const auto deck = *dir_ / "deck5";
  auto r = run_command(sortie_cmd() + " export t1.h5 --run " + std::to_string(k) + " deck5", *dir_);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = run_command("./run.sh", deck);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  // The deck records the campaign's channels at the campaign's rate with %.18g: every value
  // must equal the archived time series exactly (time is written with 10 digits).
  const auto a = campaign::read_archive(*dir_ / "t1.h5");
  int frames = 0;
  const auto ts = campaign::read_timeseries(*dir_ / "t1.h5", k, frames);
  std::ifstream in(deck / ("run_" + std::to_string(k) + ".csv"));
  std::string line;
  std::getline(in, line);  // header
  const std::size_t cols = 1 + a.channel_names.size();
  int row = 0;
  while (std::getline(in, line) && row < frames) {
    std::stringstream ss(line);
    std::string cell;
    for (std::size_t c = 0; std::getline(ss, cell, ','); ++c) {
      const double v = std::stod(cell), want = ts[row * cols + c];
      if (c == 0)
        EXPECT_NEAR(v, want, 1e-9 * std::max(1.0, std::fabs(want)));
      else
        EXPECT_EQ(v, want) << "row " << row << " column " << c;
    }
    ++row;
  }
  EXPECT_EQ(row, frames);
  // The last row is the final state: the "final" metric h_final (metric 0) is its first channel.
  EXPECT_EQ(a.metrics[k * a.metric_names.size() + 0], ts[(frames - 1) * cols + 1]);
}

}  // namespace
}  // namespace sortie::test
