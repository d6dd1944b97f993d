#include "campaign/sampler.h"

#include <cmath>
#include <numeric>
#include <string>

#include "libfdm/model/random.h"

namespace sortie::campaign {

namespace {

struct SobolPoly {
  int degree;
  std::uint32_t a;  // interior coefficients of the primitive polynomial
  std::uint32_t m[8];
};

// Joe and Kuo (2008), new-joe-kuo-6.21201, dimensions 2..21 (dimension 1 is van der Corput).
constexpr SobolPoly kSobolTable[kSobolMaxDimensions - 1] = {
    {1, 0, {1}},
    {2, 1, {1, 3}},
    {3, 1, {1, 3, 1}},
    {3, 2, {1, 1, 1}},
    {4, 1, {1, 1, 3, 3}},
    {4, 4, {1, 3, 5, 13}},
    {5, 2, {1, 1, 5, 5, 17}},
    {5, 4, {1, 1, 5, 5, 5}},
    {5, 7, {1, 1, 7, 11, 19}},
    {5, 11, {1, 1, 5, 1, 1}},
    {5, 13, {1, 1, 1, 3, 11}},
    {5, 14, {1, 3, 5, 5, 31}},
    {6, 1, {1, 3, 3, 9, 7, 49}},
    {6, 13, {1, 1, 1, 15, 21, 21}},
    {6, 16, {1, 3, 1, 13, 27, 49}},
    {6, 19, {1, 1, 1, 15, 7, 5}},
    {6, 22, {1, 3, 1, 15, 13, 25}},
    {6, 25, {1, 1, 5, 5, 19, 61}},
    {7, 1, {1, 3, 7, 11, 23, 15, 103}},
    {7, 4, {1, 3, 7, 13, 25, 43, 69}},
};

// Bratley and Fox's recurrence for the 32 direction numbers V_k = m_k * 2^(32-k).
std::vector<std::uint32_t> sobol_directions(int dim) {
  std::vector<std::uint32_t> v(32);
  if (dim == 0) {
    for (int k = 0; k < 32; ++k) v[k] = 1u << (31 - k);
    return v;
  }
  const SobolPoly& p = kSobolTable[dim - 1];
  const int s = p.degree;
  for (int k = 0; k < s && k < 32; ++k) v[k] = p.m[k] << (31 - k);
  for (int k = s; k < 32; ++k) {
    std::uint32_t x = v[k - s] ^ (v[k - s] >> s);
    for (int i = 1; i < s; ++i)
      if ((p.a >> (s - 1 - i)) & 1u) x ^= v[k - i];
    v[k] = x;
  }
  return v;
}

// Fisher-Yates with a Philox stream: a permutation that depends only on (seed, dim, n).
std::vector<std::uint32_t> permutation(std::uint64_t seed, int dim, int n) {
  std::vector<std::uint32_t> p(static_cast<std::size_t>(n));
  std::iota(p.begin(), p.end(), 0u);
  RngStream rng{stream_key(seed, static_cast<std::uint64_t>(dim), "lhs-permutation"), 0};
  for (int i = n - 1; i > 0; --i) {
    const auto j = static_cast<int>(rng.uniform() * (i + 1));
    std::swap(p[i], p[j]);
  }
  return p;
}

}  // namespace

const char* to_string(SamplerKind k) {
  switch (k) {
    case SamplerKind::kRandom:
      return "random";
    case SamplerKind::kLhs:
      return "lhs";
    case SamplerKind::kSobol:
      return "sobol";
  }
  return "?";
}

Sampler::Sampler(SamplerKind kind, std::uint64_t seed, int runs, std::vector<Distribution> dists,
                 std::vector<CorrelatedGroup> groups)
    : kind_(kind), seed_(seed), runs_(runs), dists_(std::move(dists)), groups_(std::move(groups)) {
  group_of_.assign(dists_.size(), -1);
  for (std::size_t g = 0; g < groups_.size(); ++g)
    for (int m : groups_[g].members) group_of_[m] = static_cast<int>(g);
  const int n = dimensions();
  if (kind_ == SamplerKind::kLhs)
    for (int j = 0; j < n; ++j) lhs_.push_back(permutation(seed_, j, runs_));
  if (kind_ == SamplerKind::kSobol) {
    for (int j = 0; j < n; ++j) {
      sobol_v_.push_back(sobol_directions(j));
      RngStream rng{stream_key(seed_, static_cast<std::uint64_t>(j), "sobol-shift"), 0};
      sobol_shift_.push_back(static_cast<std::uint32_t>(rng.next_u64() >> 32));
    }
  }
}

double Sampler::sobol(int run, int dim) const {
  // Point run+1 of the Gray-code ordered sequence (point 0, the origin, is skipped).
  const auto i = static_cast<std::uint32_t>(run + 1);
  const std::uint32_t g = i ^ (i >> 1);
  std::uint32_t x = 0;
  for (int k = 0; k < 32; ++k)
    if ((g >> k) & 1u) x ^= sobol_v_[dim][k];
  x ^= sobol_shift_[dim];
  return (static_cast<double>(x) + 0.5) * 0x1.0p-32;
}

std::vector<double> Sampler::uniforms(int run) const {
  const int n = dimensions();
  std::vector<double> u(static_cast<std::size_t>(n));
  const std::uint64_t key = stream_key(seed_, static_cast<std::uint64_t>(run), "sample");
  for (int j = 0; j < n; ++j) {
    RngStream rng{key, static_cast<std::uint64_t>(j)};
    switch (kind_) {
      case SamplerKind::kRandom:
        u[j] = rng.uniform();
        break;
      case SamplerKind::kLhs:
        u[j] = (lhs_[j][run] + rng.uniform()) / runs_;
        break;
      case SamplerKind::kSobol:
        u[j] = sobol(run, j);
        break;
    }
  }
  return u;
}

std::vector<double> Sampler::sample(int run) const {
  const std::vector<double> u = uniforms(run);
  std::vector<double> x(u.size());
  for (std::size_t j = 0; j < u.size(); ++j)
    if (group_of_[j] < 0) x[j] = dists_[j].from_uniform(u[j]);
  for (const auto& g : groups_) {
    Eigen::VectorXd z(static_cast<Eigen::Index>(g.members.size()));
    for (std::size_t i = 0; i < g.members.size(); ++i) z[i] = normal_quantile(u[g.members[i]]);
    const Eigen::VectorXd zc = g.L * z;
    for (std::size_t i = 0; i < g.members.size(); ++i)
      x[g.members[i]] = dists_[g.members[i]].from_normal(zc[i]);
  }
  return x;
}

bool correlation_cholesky(const Eigen::MatrixXd& C, Eigen::MatrixXd& L, std::string& why) {
  const auto n = C.rows();
  if (C.cols() != n) {
    why = "the correlation matrix is not square";
    return false;
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    if (C(i, i) != 1.0) {
      why = "diagonal entry " + std::to_string(i + 1) + " is not 1";
      return false;
    }
    for (Eigen::Index j = 0; j < n; ++j) {
      if (C(i, j) != C(j, i) || std::fabs(C(i, j)) > 1.0) {
        why = "the correlation matrix is not symmetric with entries in [-1, 1]";
        return false;
      }
    }
  }
  Eigen::LLT<Eigen::MatrixXd> llt(C);
  if (llt.info() != Eigen::Success) {
    why = "the correlation matrix is not positive definite";
    return false;
  }
  L = llt.matrixL();
  // LLT succeeds on some semi-definite matrices; require a clearly positive pivot.
  for (Eigen::Index i = 0; i < n; ++i)
    if (!(L(i, i) > 1e-12)) {
      why = "the correlation matrix is not positive definite";
      return false;
    }
  return true;
}

}  // namespace sortie::campaign
