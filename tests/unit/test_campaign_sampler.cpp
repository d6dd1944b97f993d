// Sampler statistics over 10,000 draws (issue 5): each distribution's mean and standard deviation
// within 4 standard errors of the closed form, LHS strata each hit exactly once, truncation never
// violated, the requested correlation reached within 0.02; plus the inverse normal CDF.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "campaign/distributions.h"
#include "campaign/sampler.h"

namespace sortie::campaign {
namespace {

constexpr int kN = 10000;

Distribution normal(double m, double s) { return {DistKind::kNormal, m, s, 0, 0, {}, {}}; }
Distribution truncnormal(double m, double s, double lo, double hi) {
  return {DistKind::kTruncNormal, m, s, lo, hi, {}, {}};
}
Distribution uniform(double lo, double hi) { return {DistKind::kUniform, 0, 0, lo, hi, {}, {}}; }
Distribution lognormal(double median, double s) {
  return {DistKind::kLogNormal, median, s, 0, 0, {}, {}};
}
Distribution discrete() {
  return {DistKind::kDiscrete, 0, 0, 0, 0, {-1.0, 0.0, 2.5}, {0.25, 0.5, 0.25}};
}

std::vector<Distribution> all_kinds() {
  return {normal(10.0, 2.0),
          truncnormal(0.0, 1.0, -0.5, 2.0),
          uniform(-3.0, 7.0),
          lognormal(2.0, 0.3),
          discrete(),
          {DistKind::kGaussianSigned, 1.0, 0.5, 0, 0, {}, {}},
          {DistKind::kUniformSigned, 1.0, 0.5, 0, 0, {}, {}}};
}

struct Moments {
  double mean = 0, sd = 0, m4 = 0;
};
Moments moments(const std::vector<double>& x) {
  Moments m;
  for (double v : x) m.mean += v;
  m.mean /= static_cast<double>(x.size());
  double m2 = 0;
  for (double v : x) {
    const double d = v - m.mean;
    m2 += d * d;
    m.m4 += d * d * d * d;
  }
  m2 /= static_cast<double>(x.size() - 1);
  m.m4 /= static_cast<double>(x.size());
  m.sd = std::sqrt(m2);
  return m;
}

class SamplerStats : public ::testing::TestWithParam<SamplerKind> {};

// SE(mean) = sd/sqrt(n); SE(sd) = sqrt((m4/sd^4 - 1)/(4n)) * sd (delta method). LHS and Sobol
// are more accurate than random sampling, so the random-sampling bounds hold for them too.
TEST_P(SamplerStats, MeanAndSdWithinFourStandardErrors) {
  const auto dists = all_kinds();
  const Sampler s(GetParam(), 42, kN, dists, {});
  std::vector<std::vector<double>> cols(dists.size());
  for (int k = 0; k < kN; ++k) {
    const auto x = s.sample(k);
    for (std::size_t j = 0; j < x.size(); ++j) cols[j].push_back(x[j]);
  }
  for (std::size_t j = 0; j < dists.size(); ++j) {
    const Moments m = moments(cols[j]);
    const double mu = dists[j].true_mean(), sd = dists[j].true_sd();
    const double se_mean = sd / std::sqrt(kN);
    const double se_sd = std::sqrt((m.m4 / std::pow(sd, 4) - 1.0) / (4.0 * kN)) * sd;
    EXPECT_NEAR(m.mean, mu, 4 * se_mean) << to_string(dists[j].kind);
    EXPECT_NEAR(m.sd, sd, 4 * se_sd) << to_string(dists[j].kind);
  }
  for (double x : cols[1]) ASSERT_TRUE(x >= -0.5 && x <= 2.0) << "truncation violated: " << x;
  for (double x : cols[2]) ASSERT_TRUE(x >= -3.0 && x <= 7.0);
  for (double x : cols[4]) ASSERT_TRUE(x == -1.0 || x == 0.0 || x == 2.5);
}

TEST_P(SamplerStats, CorrelationReachedWithinTwoHundredths) {
  Eigen::MatrixXd C(3, 3);
  C << 1.0, 0.7, -0.3, 0.7, 1.0, 0.2, -0.3, 0.2, 1.0;
  CorrelatedGroup g{{0, 1, 2}, {}};
  std::string why;
  ASSERT_TRUE(correlation_cholesky(C, g.L, why)) << why;
  const Sampler s(GetParam(), 7, kN, {normal(0, 1), normal(5, 2), normal(-1, 0.5)}, {g});
  Eigen::MatrixXd X(kN, 3);
  for (int k = 0; k < kN; ++k) {
    const auto x = s.sample(k);
    for (int j = 0; j < 3; ++j) X(k, j) = x[j];
  }
  const Eigen::MatrixXd Z = X.rowwise() - X.colwise().mean();
  const Eigen::MatrixXd cov = Z.transpose() * Z / (kN - 1);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      EXPECT_NEAR(cov(i, j) / std::sqrt(cov(i, i) * cov(j, j)), C(i, j), 0.02) << i << "," << j;
}

INSTANTIATE_TEST_SUITE_P(AllSamplers, SamplerStats,
                         ::testing::Values(SamplerKind::kRandom, SamplerKind::kLhs,
                                           SamplerKind::kSobol),
                         [](const auto& info) { return std::string(to_string(info.param)); });

TEST(Lhs, EachStratumHitExactlyOnce) {
  const Sampler s(SamplerKind::kLhs, 99, kN, {uniform(0, 1), normal(0, 1), uniform(0, 1)}, {});
  for (int j = 0; j < 3; ++j) {
    std::set<int> strata;
    for (int k = 0; k < kN; ++k) strata.insert(static_cast<int>(s.uniforms(k)[j] * kN));
    EXPECT_EQ(strata.size(), static_cast<std::size_t>(kN)) << "dimension " << j;
    EXPECT_EQ(*strata.begin(), 0);
    EXPECT_EQ(*strata.rbegin(), kN - 1);
  }
}

TEST(Sampler, RunValuesDependOnlyOnSeedAndIndex) {
  const Sampler a(SamplerKind::kRandom, 5, 100, {normal(0, 1)}, {});
  const Sampler b(SamplerKind::kRandom, 5, 100, {normal(0, 1)}, {});
  const Sampler c(SamplerKind::kRandom, 6, 100, {normal(0, 1)}, {});
  EXPECT_EQ(a.sample(57), b.sample(57));  // bitwise
  EXPECT_NE(a.sample(57), c.sample(57));
}

TEST(Sobol, FirstDimensionIsAShiftedVanDerCorputNet) {
  // Any 2^m consecutive points from the start put exactly one point in each interval [i/2^m,
  // (i+1)/2^m) in every dimension (a digital shift preserves this).
  const Sampler s(SamplerKind::kSobol, 3, 1024, {uniform(0, 1), uniform(0, 1), uniform(0, 1)}, {});
  for (int j = 0; j < 3; ++j) {
    std::set<int> cells;
    for (int k = 0; k < 1023; ++k) cells.insert(static_cast<int>(s.uniforms(k)[j] * 1024));
    // points 1..1023 plus the skipped origin fill all 1024 cells: 1023 distinct cells here
    EXPECT_EQ(cells.size(), 1023u) << "dimension " << j;
  }
}

TEST(NormalQuantile, KnownValuesAndRoundTrip) {
  // Reference quantiles (Abramowitz and Stegun table 26.5 / any statistics table), 1e-12.
  EXPECT_NEAR(normal_quantile(0.975), 1.959963984540054, 1e-12);
  EXPECT_NEAR(normal_quantile(0.5), 0.0, 1e-15);
  EXPECT_NEAR(normal_quantile(0.001), -3.090232306167814, 1e-12);
  EXPECT_NEAR(normal_quantile(1e-10), -6.361340902404056, 1e-9);
  for (double p : {1e-15, 1e-12, 0.01, 0.3, 0.6, 0.99, 1 - 1e-12})
    EXPECT_NEAR(normal_cdf(normal_quantile(p)) / p, 1.0, 1e-11) << p;
}

TEST(Correlation, RejectsWhatIsNotACorrelationMatrix) {
  Eigen::MatrixXd L, C(2, 2);
  std::string why;
  C << 1.0, 1.2, 1.2, 1.0;
  EXPECT_FALSE(correlation_cholesky(C, L, why));
  C << 1.0, 0.5, 0.4, 1.0;
  EXPECT_FALSE(correlation_cholesky(C, L, why));
  Eigen::MatrixXd D(3, 3);
  D << 1.0, 0.9, -0.9, 0.9, 1.0, 0.9, -0.9, 0.9, 1.0;  // not positive definite
  EXPECT_FALSE(correlation_cholesky(D, L, why));
  EXPECT_NE(why.find("positive definite"), std::string::npos);
}

}  // namespace
}  // namespace sortie::campaign
