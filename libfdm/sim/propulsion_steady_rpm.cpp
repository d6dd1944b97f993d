// The steady RPM of a piston engine on a propeller whose pitch cannot move by itself, solved
// directly: the RPM at which the engine's power equals the power the propeller absorbs (the fixed
// point FGPropulsion::GetSteadyState marches to), by a bracketed secant (Illinois) warm-started
// from the RPM the state holds. The march stays for every other engine and as the fallback.
#include <cmath>

#include "libfdm/sim/propulsion_parts.h"

namespace sortie {

namespace {

struct Excess {
  const EngineModel& e;
  const EngineState& start;
  const EngineInputs& in;
  EngineState scratch;
  int calls = 0;
  double operator()(double rpm) {
    scratch = start;
    ++calls;
    return piston_steady_excess(e, scratch, in, rpm);
  }
};

// A sign change of f around the root near r0: [a, b] with fa * fb <= 0. False when none is found
// within reach (no positive RPM at which the propeller takes the engine's power).
bool bracket(Excess& f, double r0, double& a, double& fa, double& b, double& fb) {
  a = r0;
  fa = f(a);
  if (!std::isfinite(fa)) return false;
  if (fa == 0.0) {
    b = a;
    fb = fa;
    return true;
  }
  const double dir = fa > 0.0 ? 1.0 : -1.0;  // power left over: the RPM rises
  const double delta = dir * 1e-3 * r0;
  const double f1 = f(r0 + delta);
  double step = 0.01 * r0 * dir;
  const double slope = (f1 - fa) / delta;
  if (std::isfinite(f1) && slope < 0.0) step = 1.5 * (-fa / slope) + 1e-9 * r0 * dir;
  for (int i = 0; i < 40; ++i) {
    b = a + step;
    if (b <= 0.0) b = 0.5 * a;  // approach zero RPM geometrically
    fb = f(b);
    if (!std::isfinite(fb)) return false;
    if (fa * fb <= 0.0) return true;
    a = b;
    fa = fb;
    step *= 4.0;
    if (a < 1e-3 * r0 || a > 1e3 * r0) return false;
  }
  return false;
}

}  // namespace

bool piston_steady_rpm(const EngineModel& e, EngineState& es, const EngineInputs& in) {
  if (e.type != EngineType::kPiston || !propeller_pitch_fixed(e.thruster, es.thruster))
    return false;
  const double r0 = es.thruster.rpm;
  if (!(r0 > 1.0)) return false;  // a still propeller: the march decides whether it turns
  Excess f{e, es, in, es};
  double a, fa, b, fb;
  if (!bracket(f, r0, a, fa, b, fb)) return false;
  // Illinois: regula falsi, halving the weight of an end that stays.
  double c = b, fc = fb;
  for (int it = 0; it < 60 && fc != 0.0 && std::abs(b - a) > 1e-12 * std::abs(b); ++it) {
    c = b - fb * (b - a) / (fb - fa);
    fc = f(c);
    if (!std::isfinite(fc)) return false;
    if (fc * fb < 0.0) {
      a = b;
      fa = fb;
    } else {
      fa *= 0.5;
    }
    b = c;
    fb = fc;
  }
  f(c);
  es = f.scratch;  // the engine settled at the steady RPM
  return true;
}

}  // namespace sortie
