#pragma once
// Loading a JSBSim-format aircraft into a const Model. Throws LoadError (file, line, reason) on
// any input it cannot honour.
#include <filesystem>
#include <string>
#include <vector>

#include "libfdm/sim/model.h"

namespace sortie {

struct LoadPaths {
  std::filesystem::path root;          // --root (JSBSim's root directory)
  std::filesystem::path aircraft_dir;  // root/aircraft by default
  std::filesystem::path engine_dir;    // root/engine
  std::filesystem::path systems_dir;   // root/systems
};
LoadPaths default_paths(const std::filesystem::path& root);

// Resolve a file= reference the way JSBSim searches: the referring file's folder, the aircraft
// folder, its Systems/ and systems/ subfolders, and the given extra folders; ".xml" is appended
// when missing. Throws LoadError at `where` when nothing is found.
std::filesystem::path find_include(const std::string& name,
                                   const std::filesystem::path& aircraft_dir,
                                   const std::vector<std::filesystem::path>& extra,
                                   const SourceLoc& where);

// The aircraft element and the paths it was found in.
struct AircraftSource {
  std::filesystem::path file;
  std::filesystem::path folder;
  Element root;
};
AircraftSource read_aircraft(const LoadPaths& paths, const std::string& aircraft_name);

// Compile the aircraft (the caller adds script and output references, then calls
// m.props.finalize()). `out_directives` receives every <output> element met (aircraft and
// included files), copied, for the output module.
Model compile_model(const AircraftSource& src, const LoadPaths& paths,
                    std::vector<Element>& out_directives);

}  // namespace sortie
