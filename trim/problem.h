#pragma once
// The trim as a numerical problem: free variables scaled to [0, 1] over their bounds, weighted
// residuals from one evaluate() per point. Internal to trim/.
#include <chrono>
#include <string>
#include <vector>

#include "trim/trim.h"

namespace sortie::trim::detail {

struct VarSlot {
  std::string name;
  int op = -1;  // 0 alpha, 1 beta, 2 phi, 3 theta, 4 altitude; -1: a property
  PropId prop = kNoProp;
  std::vector<PropId> also;  // properties written with the same value
  double lo = 0.0, hi = 1.0;
  double initial = 0.0;  // unscaled
};

struct TargetSlot {
  std::string name;
  PropId prop = kNoProp;
  double value = 0.0, tolerance = 1e-6, scale = 1.0;
};

class Problem {
 public:
  Problem(const Model& m, const State& base, const TrimSpec& spec);

  std::size_t n() const { return vars_.size(); }
  std::size_t m() const { return targets_.size(); }
  const std::vector<VarSlot>& vars() const { return vars_; }
  const std::vector<TargetSlot>& targets() const { return targets_; }
  std::vector<double> initial_scaled() const;
  double unscale(std::size_t i, double xs) const {
    return vars_[i].lo + xs * (vars_[i].hi - vars_[i].lo);
  }

  // Evaluate at scaled x: weighted residuals (reached - wanted) / scale into r (size m()).
  // False when the evaluation is not finite.
  bool residuals(const double* xs, double* r);
  double cost(const double* xs);  // sum of squared weighted residuals; 1e30 when not finite
  bool within_tolerance(const double* r) const;  // r: weighted residuals
  // Central-difference Jacobian of the weighted residuals (m x n, row-major), step h (scaled).
  bool jacobian(const double* xs, double h, std::vector<double>& J);

  int evaluations() const { return evaluations_; }
  bool saw_non_finite() const { return non_finite_; }
  const State& state() const { return work_; }
  const OperatingPoint& point() const { return op_; }
  void set(const double* xs);  // write the variables into the working state (no evaluation)

 private:
  const Model& m_;
  State work_;
  OperatingPoint op_;
  std::vector<VarSlot> vars_;
  std::vector<TargetSlot> targets_;
  int evaluations_ = 0;
  bool non_finite_ = false;
};

}  // namespace sortie::trim::detail
