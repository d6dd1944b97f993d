#pragma once
// Distributions of dispersed parameters as our own inverse-CDF transforms of a uniform u in (0, 1)
// (or, for the Gaussian family, of a standard normal z), so results never depend on the standard
// library's distributions. The samplers (random, LHS, Sobol) supply u; correlated groups supply z.
#include <string>
#include <vector>

namespace sortie::campaign {

// Standard normal CDF and its inverse (Wichura's AS 241 with one Newton polish, |error| ~1e-15).
double normal_cdf(double z);
double normal_quantile(double p);

enum class DistKind {
  kNormal,          // mean, sigma
  kTruncNormal,     // mean, sigma, lo, hi
  kUniform,         // lo, hi
  kLogNormal,       // median (= exp(mu)), sigma of ln x
  kDiscrete,        // values with weights
  kGaussianSigned,  // JSBSim: (mean + sigma z) * sign(z)
  kUniformSigned,   // JSBSim: w = 2u - 1, (mean + sigma w) * sign(w); sigma is the half-width
};

struct Distribution {
  DistKind kind = DistKind::kNormal;
  double mean = 0.0;                    // normal family: mean; lognormal: median
  double sigma = 0.0;                   // sd (lognormal: of ln x; uniformsigned: half-width)
  double lo = 0.0, hi = 0.0;            // uniform bounds, truncation bounds
  std::vector<double> values, weights;  // discrete (weights sum to 1)

  // Value from a standard normal z; exact for kNormal/kLogNormal/kGaussianSigned, through
  // u = Phi(z) for the others.
  double from_normal(double z) const;
  // Value from a uniform u in [0, 1).
  double from_uniform(double u) const;
  // Closed-form mean and standard deviation (tests, reports).
  double true_mean() const;
  double true_sd() const;
};

const char* to_string(DistKind k);

}  // namespace sortie::campaign
