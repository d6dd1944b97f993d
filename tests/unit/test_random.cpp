#include <gtest/gtest.h>

#include <cmath>

#include "libfdm/model/random.h"

namespace sortie {
namespace {

constexpr int kN = 100000;

TEST(Random, PhiloxKnownAnswer) {
  // Random123's kat_vectors: philox4x32_10, counter 0, key 0 -> 6627e8d5 e169c58d ...
  RngStream s{0, 0};
  EXPECT_EQ(s.next_u64(), 0xe169c58d6627e8d5ull);
  EXPECT_EQ(s.counter, 1u);
}

TEST(Random, UniformMeanAndVarianceWithinFourStandardErrors) {
  RngStream s{stream_key(1, 2, "uniform"), 0};
  double sum = 0, sum2 = 0;
  for (int i = 0; i < kN; ++i) {
    double u = s.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
    sum2 += u * u;
  }
  double mean = sum / kN, var = sum2 / kN - mean * mean;
  // U(0,1): sigma^2 = 1/12, fourth central moment 1/80.
  EXPECT_NEAR(mean, 0.5, 4 * std::sqrt(1.0 / 12 / kN));
  EXPECT_NEAR(var, 1.0 / 12, 4 * std::sqrt((1.0 / 80 - 1.0 / 144) / kN));
}

TEST(Random, NormalMeanAndVarianceWithinFourStandardErrors) {
  RngStream s{stream_key(7, 0, "normal"), 0};
  double sum = 0, sum2 = 0;
  for (int i = 0; i < kN; ++i) {
    double z = s.normal();
    ASSERT_TRUE(std::isfinite(z));
    sum += z;
    sum2 += z * z;
  }
  double mean = sum / kN, var = sum2 / kN - mean * mean;
  // N(0,1): SE(mean) = 1/sqrt(N), SE(variance) = sqrt(2/N).
  EXPECT_NEAR(mean, 0.0, 4 / std::sqrt(double(kN)));
  EXPECT_NEAR(var, 1.0, 4 * std::sqrt(2.0 / kN));
  EXPECT_EQ(s.counter, std::uint64_t(kN));  // one block per normal draw
}

TEST(Random, SameKeyAndCounterGiveSameNumbers) {
  RngStream a{stream_key(42, 3, "winds"), 17};
  RngStream b = a;
  for (int i = 0; i < 100; ++i) {
    EXPECT_EQ(a.uniform(), b.uniform());
    EXPECT_EQ(a.normal(), b.normal());
  }
  RngStream c{a.key, 17};
  RngStream d{a.key, 17};
  c.next_u64();
  d.next_u64();
  EXPECT_EQ(c.normal(), d.normal());
}

TEST(Random, StreamsDifferByNameRunAndSeed) {
  auto k = stream_key(42, 3, "winds");
  EXPECT_EQ(k, stream_key(42, 3, "winds"));
  EXPECT_NE(k, stream_key(42, 3, "gusts"));
  EXPECT_NE(k, stream_key(42, 4, "winds"));
  EXPECT_NE(k, stream_key(43, 3, "winds"));
  RngStream a{k, 0}, b{stream_key(42, 3, "gusts"), 0};
  int same = 0;
  for (int i = 0; i < 1000; ++i) same += a.next_u64() == b.next_u64();
  EXPECT_EQ(same, 0);
}

}  // namespace
}  // namespace sortie
