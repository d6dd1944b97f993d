#include "libfdm/sim/stages.h"

namespace sortie {

void run_systems(const Model& m, State& s, Discrete /*mode*/) {
  for (const auto& c : m.systems.fcs) {
    double x = c.expr.eval(s.v.data(), s.rng);
    if (c.clip) {
      const double lo = c.clip_min.eval(s.v.data(), s.rng);
      const double hi = c.clip_max.eval(s.v.data(), s.rng);
      x = x < lo ? lo : (x > hi ? hi : x);
    }
    s.v[c.out] = x;
    for (PropId o : c.outputs) s.v[o] = x;
  }
}

}  // namespace sortie
