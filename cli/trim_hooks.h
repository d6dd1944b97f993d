#pragma once
// Wires JSBSim's simulation/do_simple_trim, simulation/do_linearization and the initialization
// file's <trim> into a Simulation (trim/ and linearize/ behind libfdm's hooks).
#include <filesystem>

#include "libfdm/sim/simulation.h"

namespace sortie::cli {

// The linearization writes <aircraft>_lin.sce into out_dir, as JSBSim does into its root.
void install_trim_hooks(Simulation& sim, const std::filesystem::path& out_dir);

}  // namespace sortie::cli
