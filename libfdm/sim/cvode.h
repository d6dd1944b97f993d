#pragma once
// SUNDIALS CVODE (variable-order, variable-step Adams with fixed-point iteration) over the whole
// EOM state for one frame: our addition to JSBSim's integrators (value 11 of
// simulation/integrator/rate/rotational), with relative and absolute tolerances from
// simulation/integrator/cvode/{rtol,atol}. The solver memory is a per-run scratch cache, rebuilt
// on first use after a copy, so State stays copyable and each thread gets its own.
#include <memory>
#include <string>

namespace sortie {

struct Model;
struct State;

class CvodeScratch {
 public:
  CvodeScratch();
  ~CvodeScratch();
  CvodeScratch(const CvodeScratch&);             // a copy starts empty
  CvodeScratch& operator=(const CvodeScratch&);  // so does an assignment
  CvodeScratch(CvodeScratch&&) noexcept;
  CvodeScratch& operator=(CvodeScratch&&) noexcept;

  struct Impl;

 private:
  friend bool integrate_cvode(const Model& m, State& s, std::string& error);
  std::unique_ptr<Impl> impl_;
};

// Advance s.x by s.dt; false (with a reason) when CVODE fails (error-test or convergence
// failures at the minimum step, non-finite derivatives).
bool integrate_cvode(const Model& m, State& s, std::string& error);

}  // namespace sortie
