// Frames per second of the flight dynamics loop with output off, median of 5 runs each.
// Usage: build/bench/bench_fdm [reference_dir]   (default: ../shared/reference)
// The JSBSim figure to compare with (issue 2): ball.xml, 1,080,000 frames in about 3.7 s
// (about 290,000 frames/s) on this machine kind.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "libfdm/sim/simulation.h"

namespace {

struct Case {
  const char* name;
  std::string root;
  const char* script;
};

double run_once(const Case& c, long& frames) {
  sortie::RunOptions o;
  o.root = c.root;
  o.script = c.script;
  o.outputs = false;
  sortie::Simulation sim = sortie::Simulation::load(o);
  const auto t0 = std::chrono::steady_clock::now();
  sim.run();
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  frames = sim.state().frame;
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string ref = argc > 1 ? argv[1] : SORTIE_REFERENCE_DIR;
  const std::vector<Case> cases = {
      {"ball.xml (3 h orbit, dt 0.01)", ref + "/jsbsim", "scripts/ball.xml"},
      {"brick Atmos_02 (JSBSim deck, 30 s, dt 0.01)", ref + "/jsbsim/check_cases/NASA_EOM_2015",
       "scripts/Atmos_02.xml"},
  };
  std::printf("command: %s %s\n", argv[0], ref.c_str());
  for (const auto& c : cases) {
    std::vector<double> rates;
    long frames = 0;
    for (int i = 0; i < 5; ++i) {
      const double s = run_once(c, frames);
      rates.push_back(static_cast<double>(frames) / s);
    }
    std::sort(rates.begin(), rates.end());
    std::printf("%-46s %8ld frames  median %10.0f frames/s  (min %.0f, max %.0f, 5 runs)\n",
                c.name, frames, rates[2], rates.front(), rates.back());
  }
  return 0;
}
