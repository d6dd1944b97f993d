#pragma once
// Shared by the campaign acceptance tests: the bundled test campaign and bitwise comparisons of
// two archives.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <string>

#include "campaign/archive.h"
#include "tests/support/reference.h"

namespace sortie::test {

inline std::filesystem::path campaign_data() {
  return source_dir() / "tests" / "data" / "campaign";
}

inline std::string sortie_cmd() { return "'" + sortie_exe().string() + "'"; }

inline std::string mpirun_cmd(int np) {
  return "mpirun --allow-run-as-root --oversubscribe -np " + std::to_string(np) + " ";
}

inline bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() &&
         (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
}

// Samples, statuses, seeds, messages, metrics and every time series identical bit for bit.
inline void expect_same_results(const std::filesystem::path& a, const std::filesystem::path& b) {
  using campaign::read_archive;
  const auto x = read_archive(a), y = read_archive(b);
  ASSERT_EQ(x.runs, y.runs);
  EXPECT_TRUE(same_bits(x.samples, y.samples)) << "samples differ";
  EXPECT_EQ(x.status, y.status);
  EXPECT_EQ(x.run_seed, y.run_seed);
  EXPECT_EQ(x.message, y.message);
  EXPECT_TRUE(same_bits(x.metrics, y.metrics)) << "metrics differ";
  for (int k = 0; k < x.runs; ++k) {
    int fa = 0, fb = 0;
    const auto ta = campaign::read_timeseries(a, k, fa), tb = campaign::read_timeseries(b, k, fb);
    ASSERT_EQ(fa, fb) << "run " << k;
    ASSERT_TRUE(same_bits(ta, tb)) << "time series of run " << k << " differ";
  }
}

}  // namespace sortie::test
