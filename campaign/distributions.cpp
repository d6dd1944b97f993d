#include "campaign/distributions.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace sortie::campaign {

namespace {

double poly8(const double (&c)[8], double x) {
  double r = c[7];
  for (int i = 6; i >= 0; --i) r = r * x + c[i];
  return r;
}

// Keep u inside (0, 1) so that quantiles stay finite (2^-54 is below the samplers' resolution).
double open_unit(double u) {
  constexpr double kEps = 0x1.0p-54;
  return std::clamp(u, kEps, 1.0 - kEps);
}

double sign(double x) { return x < 0.0 ? -1.0 : 1.0; }

// AS 241 (PPND16), Wichura 1988.
double as241(double p) {
  static constexpr double a[8] = {
      3.387132872796366608,  133.14166789178437745, 1971.5909503065514427, 13731.693765509461125,
      45921.953931549871457, 67265.770927008700853, 33430.575583588128105, 2509.0809287301226727};
  static constexpr double b[8] = {1.0,
                                  42.313330701600911252,
                                  687.1870074920579083,
                                  5394.1960214247511077,
                                  21213.794301586595867,
                                  39307.89580009271061,
                                  28729.085735721942674,
                                  5226.495278852545925};
  static constexpr double c[8] = {1.42343711074968357734,   4.6303378461565452959,
                                  5.7694972214606914055,    3.64784832476320460504,
                                  1.27045825245236838258,   0.24178072517745061177,
                                  0.0227238449892691845833, 7.7454501427834140764e-4};
  static constexpr double d[8] = {1.0,
                                  2.05319162663775882187,
                                  1.6763848301838038494,
                                  0.68976733498510000455,
                                  0.14810397642748007459,
                                  0.0151986665636164571966,
                                  5.475938084995344946e-4,
                                  1.05075007164441684324e-9};
  static constexpr double e[8] = {6.6579046435011037772,     5.4637849111641143699,
                                  1.7848265399172913358,     0.29656057182850489123,
                                  0.026532189526576123093,   0.0012426609473880784386,
                                  2.71155556874348757815e-5, 2.01033439929228813265e-7};
  static constexpr double f[8] = {1.0,
                                  0.59983220655588793769,
                                  0.13692988092273580531,
                                  0.0148753612908506148525,
                                  7.868691311456132591e-4,
                                  1.8463183175100546818e-5,
                                  1.4215117583164458887e-7,
                                  2.04426310338993978564e-15};
  const double q = p - 0.5;
  if (std::fabs(q) <= 0.425) {
    const double r = 0.180625 - q * q;
    return q * poly8(a, r) / poly8(b, r);
  }
  double r = std::sqrt(-std::log(q < 0.0 ? p : 1.0 - p));
  double x;
  if (r <= 5.0) {
    r -= 1.6;
    x = poly8(c, r) / poly8(d, r);
  } else {
    r -= 5.0;
    x = poly8(e, r) / poly8(f, r);
  }
  return q < 0.0 ? -x : x;
}

}  // namespace

double normal_cdf(double z) { return 0.5 * std::erfc(-z / std::numbers::sqrt2); }

double normal_quantile(double p) {
  p = open_unit(p);
  double x = as241(p);
  // One Newton step on Phi(x) = p, with the tail-accurate complement where p > 0.5.
  const double pdf = std::exp(-0.5 * x * x) / std::sqrt(2.0 * std::numbers::pi);
  if (pdf > 0.0) {
    const double err =
        p < 0.5 ? normal_cdf(x) - p : (1.0 - p) - 0.5 * std::erfc(x / std::numbers::sqrt2);
    x -= p < 0.5 ? err / pdf : -err / pdf;
  }
  return x;
}

double Distribution::from_normal(double z) const {
  switch (kind) {
    case DistKind::kNormal:
      return mean + sigma * z;
    case DistKind::kLogNormal:
      return mean * std::exp(sigma * z);
    case DistKind::kGaussianSigned:
      return (mean + sigma * z) * sign(z);
    default:
      return from_uniform(normal_cdf(z));
  }
}

double Distribution::from_uniform(double u) const {
  u = open_unit(u);
  switch (kind) {
    case DistKind::kNormal:
    case DistKind::kLogNormal:
    case DistKind::kGaussianSigned:
      return from_normal(normal_quantile(u));
    case DistKind::kTruncNormal: {
      const double a = normal_cdf((lo - mean) / sigma), b = normal_cdf((hi - mean) / sigma);
      const double x = mean + sigma * normal_quantile(a + u * (b - a));
      return std::clamp(x, lo, hi);  // round-off at the bounds
    }
    case DistKind::kUniform:
      return lo + u * (hi - lo);
    case DistKind::kUniformSigned: {
      const double w = 2.0 * u - 1.0;
      return (mean + sigma * w) * sign(w);
    }
    case DistKind::kDiscrete: {
      double acc = 0.0;
      for (std::size_t i = 0; i + 1 < values.size(); ++i) {
        acc += weights[i];
        if (u < acc) return values[i];
      }
      return values.back();
    }
  }
  return mean;
}

double Distribution::true_mean() const {
  switch (kind) {
    case DistKind::kNormal:
      return mean;
    case DistKind::kLogNormal:
      return mean * std::exp(0.5 * sigma * sigma);
    case DistKind::kUniform:
      return 0.5 * (lo + hi);
    case DistKind::kTruncNormal: {
      const double a = (lo - mean) / sigma, b = (hi - mean) / sigma;
      const double Z = normal_cdf(b) - normal_cdf(a);
      auto phi = [](double x) {
        return std::exp(-0.5 * x * x) / std::sqrt(2.0 * std::numbers::pi);
      };
      return mean + sigma * (phi(a) - phi(b)) / Z;
    }
    case DistKind::kDiscrete: {
      double m = 0.0;
      for (std::size_t i = 0; i < values.size(); ++i) m += weights[i] * values[i];
      return m;
    }
    case DistKind::kGaussianSigned: {
      // E[(m + s z) sign z] = s E|z| = s sqrt(2/pi).
      return sigma * std::sqrt(2.0 / std::numbers::pi);
    }
    case DistKind::kUniformSigned:
      return 0.5 * sigma;  // E[(m + s w) sign w] = s E|w| = s/2
  }
  return 0.0;
}

double Distribution::true_sd() const {
  switch (kind) {
    case DistKind::kNormal:
      return sigma;
    case DistKind::kLogNormal: {
      const double s2 = sigma * sigma;
      return mean * std::sqrt((std::exp(s2) - 1.0) * std::exp(s2));
    }
    case DistKind::kUniform:
      return (hi - lo) / std::sqrt(12.0);
    case DistKind::kTruncNormal: {
      const double a = (lo - mean) / sigma, b = (hi - mean) / sigma;
      const double Z = normal_cdf(b) - normal_cdf(a);
      auto phi = [](double x) {
        return std::exp(-0.5 * x * x) / std::sqrt(2.0 * std::numbers::pi);
      };
      const double t = (phi(a) - phi(b)) / Z;
      return sigma * std::sqrt(1.0 + (a * phi(a) - b * phi(b)) / Z - t * t);
    }
    case DistKind::kDiscrete: {
      const double m = true_mean();
      double v = 0.0;
      for (std::size_t i = 0; i < values.size(); ++i)
        v += weights[i] * (values[i] - m) * (values[i] - m);
      return std::sqrt(v);
    }
    case DistKind::kGaussianSigned: {
      // E[x^2] = m^2 + s^2 (sign^2 = 1)
      const double m = true_mean();
      return std::sqrt(mean * mean + sigma * sigma - m * m);
    }
    case DistKind::kUniformSigned: {
      const double m = true_mean();  // E[x^2] = m^2 + s^2/3
      return std::sqrt(mean * mean + sigma * sigma / 3.0 - m * m);
    }
  }
  return 0.0;
}

const char* to_string(DistKind k) {
  switch (k) {
    case DistKind::kNormal:
      return "normal";
    case DistKind::kTruncNormal:
      return "truncated_normal";
    case DistKind::kUniform:
      return "uniform";
    case DistKind::kLogNormal:
      return "lognormal";
    case DistKind::kDiscrete:
      return "discrete";
    case DistKind::kGaussianSigned:
      return "gaussiansigned";
    case DistKind::kUniformSigned:
      return "uniformsigned";
  }
  return "?";
}

}  // namespace sortie::campaign
