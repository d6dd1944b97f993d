// Frames per second of the flight dynamics loop with output off, median of 5 runs each.
// Usage: build/bench/bench_fdm [reference_dir [case [runs]]]   (default: ../shared/reference, all
// cases) The JSBSim figures to compare with, on this machine kind: ball.xml, 1,080,000 frames in
// about 3.7 s (about 290,000 frames/s, issue 2); c1723, 24,001 frames in about 0.36 s and
// 737_cruise, 12,002 frames in about 0.14 s with output on, about 10 ms of that start-up (issue 3).
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "libfdm/sim/simulation.h"

namespace {

struct Case {
  const char* name;
  std::string root;
  const char* script;
};

double thread_cpu_s() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// Wall seconds of the run; `cpu_s` gets this thread's CPU seconds (robust when other jobs share
// the machine's two cores).
double run_once(const Case& c, long& frames, double& cpu_s) {
  sortie::RunOptions o;
  o.root = c.root;
  o.script = c.script;
  o.outputs = false;
  o.output_dir = std::filesystem::temp_directory_path() / "sortie_bench_fdm";  // state files
  std::filesystem::create_directories(o.output_dir);
  sortie::Simulation sim = sortie::Simulation::load(o);
  const auto t0 = std::chrono::steady_clock::now();
  const double c0 = thread_cpu_s();
  sim.run();
  cpu_s = thread_cpu_s() - c0;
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
      {"c1723 (c172x takeoff and climb, 24,001 frames)", ref + "/jsbsim", "scripts/c1723.xml"},
      {"737_cruise (12,002 frames)", ref + "/jsbsim", "scripts/737_cruise.xml"},
  };
  // JSBSim's frame rates with its start-up (about 10 ms) taken out.
  const double jsbsim_rate[] = {1080000.0 / 3.7, 0.0, 24001.0 / 0.35, 12002.0 / 0.13};
  std::printf("command: %s %s\n", argv[0], ref.c_str());
  for (std::size_t ci = 0; ci < cases.size(); ++ci) {
    const Case& c = cases[ci];
    if (argc > 2 && std::string(c.name).find(argv[2]) == std::string::npos) continue;
    std::vector<double> rates, cpu_rates;
    long frames = 0;
    const int n_runs = argc > 3 ? std::max(1, std::atoi(argv[3])) : 5;
    for (int i = 0; i < n_runs; ++i) {
      double cpu_s = 0.0;
      const double s = run_once(c, frames, cpu_s);
      rates.push_back(static_cast<double>(frames) / s);
      cpu_rates.push_back(static_cast<double>(frames) / cpu_s);
    }
    std::sort(rates.begin(), rates.end());
    std::sort(cpu_rates.begin(), cpu_rates.end());
    const double median = rates[rates.size() / 2];
    std::printf("%-48s %8ld frames  median %10.0f frames/s  (min %.0f, max %.0f, %zu runs)", c.name,
                frames, median, rates.front(), rates.back(), rates.size());
    std::printf("  CPU: median %.0f frames per CPU-second (max %.0f)",
                cpu_rates[cpu_rates.size() / 2], cpu_rates.back());
    if (jsbsim_rate[ci] > 0.0)
      std::printf("  = %.2fx JSBSim (%.0f frames/s)", median / jsbsim_rate[ci], jsbsim_rate[ci]);
    std::printf("\n");
  }
  return 0;
}
