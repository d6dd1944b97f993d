#pragma once
// The samples table: for run k, one value per dispersed parameter, a pure function of
// (seed, k, the plan). Random sampling draws dimension j of run k from the Philox block j of the
// stream (seed, k, "sample"); Latin hypercube permutes N strata per dimension with a stream keyed
// by the dimension; Sobol uses Joe and Kuo's direction numbers with a random digital shift.
// Correlated groups map the members' uniforms to normals, multiply by the Cholesky factor of the
// correlation matrix and take each marginal from its correlated normal (a Gaussian copula).
#include <Eigen/Dense>
#include <cstdint>
#include <vector>

#include "campaign/distributions.h"

namespace sortie::campaign {

enum class SamplerKind { kRandom, kLhs, kSobol };
const char* to_string(SamplerKind k);

struct CorrelatedGroup {
  std::vector<int> members;  // parameter indices
  Eigen::MatrixXd L;         // lower Cholesky factor of the correlation matrix
};

// Maximum number of dispersed parameters the Sobol sampler supports.
inline constexpr int kSobolMaxDimensions = 21;

class Sampler {
 public:
  Sampler(SamplerKind kind, std::uint64_t seed, int runs, std::vector<Distribution> dists,
          std::vector<CorrelatedGroup> groups);
  // The uniforms of run k (one per parameter, in [0, 1)).
  std::vector<double> uniforms(int run) const;
  // The parameter values of run k.
  std::vector<double> sample(int run) const;
  int dimensions() const { return static_cast<int>(dists_.size()); }

 private:
  double sobol(int run, int dim) const;

  SamplerKind kind_;
  std::uint64_t seed_;
  int runs_;
  std::vector<Distribution> dists_;
  std::vector<CorrelatedGroup> groups_;
  std::vector<int> group_of_;                        // per parameter: group index or -1
  std::vector<std::vector<std::uint32_t>> lhs_;      // per dimension: stratum of each run
  std::vector<std::vector<std::uint32_t>> sobol_v_;  // per dimension: 32 direction numbers
  std::vector<std::uint32_t> sobol_shift_;
};

// Lower Cholesky factor of a correlation matrix; false when it is not symmetric with unit
// diagonal and entries in [-1, 1], or not positive definite.
bool correlation_cholesky(const Eigen::MatrixXd& C, Eigen::MatrixXd& L, std::string& why);

}  // namespace sortie::campaign
