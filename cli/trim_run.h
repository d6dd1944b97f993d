#pragma once
// Shared by `sortie trim` and `sortie linearize`: load, initialise and trim from trim options.
#include <string>
#include <vector>

#include "libfdm/sim/simulation.h"
#include "trim/trim.h"

namespace sortie::cli {

struct TrimRun {
  Simulation sim;
  trim::TrimSpec spec;
  trim::TrimResult result;
};

// Throws LoadError / std::invalid_argument for bad options or input files.
TrimRun trim_from_args(const std::vector<std::string>& args);

}  // namespace sortie::cli
