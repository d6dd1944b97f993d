#include "libfdm/sim/load.h"

#include <cmath>

#include "libfdm/sim/fcs_properties.h"
#include "libfdm/sim/load_parts.h"

namespace sortie {

namespace fs = std::filesystem;

LoadPaths default_paths(const fs::path& root) {
  return {root, root / "aircraft", root / "engine", root / "systems"};
}

fs::path find_include(const std::string& name, const fs::path& aircraft_dir,
                      const std::vector<fs::path>& extra, const SourceLoc& where) {
  std::vector<fs::path> dirs;
  if (!where.file.empty()) dirs.push_back(fs::path(where.file).parent_path());
  dirs.push_back(aircraft_dir);
  dirs.push_back(aircraft_dir / "Systems");
  dirs.push_back(aircraft_dir / "systems");
  dirs.insert(dirs.end(), extra.begin(), extra.end());
  std::string file = name;
  if (fs::path(file).extension() != ".xml") file += ".xml";
  for (const auto& d : dirs) {
    fs::path p = d / file;
    if (fs::is_regular_file(p)) return p;
  }
  std::string searched;
  for (const auto& d : dirs) searched.append(" ").append(d.string());
  throw LoadError(where, "included file \"" + name + "\" not found (searched:" + searched + ")");
}

AircraftSource read_aircraft(const LoadPaths& paths, const std::string& aircraft_name) {
  fs::path folder = paths.aircraft_dir / aircraft_name;
  fs::path file = folder / (aircraft_name + ".xml");
  if (!fs::is_regular_file(file))
    throw LoadError({file.string(), 0}, "aircraft \"" + aircraft_name + "\" not found");
  Element root = parse_xml_file(file);
  if (root.name != "fdm_config")
    root.fail("<" + root.name + "> is not a JSBSim aircraft (expected <fdm_config>)");
  return {file, folder, std::move(root)};
}

Model compile_model(const AircraftSource& src, const LoadPaths& paths,
                    std::vector<Element>& out_directives) {
  Model m;
  m.name = src.root.attr_or("name", src.folder.filename().string());
  m.aircraft_file = src.file;
  m.s = define_core_properties(m.props);
  define_fcs_properties(m);
  m.planet = default_planet();
  ModelCompiler mc{m, paths, src.folder, {m.props, {}, {}}, out_directives, {}};
  mc.compile_document(src.root);
  m.named_tables = std::move(mc.fc.named_tables);
  return m;
}

}  // namespace sortie
