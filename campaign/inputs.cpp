#include <set>

#include "campaign/worker_impl.h"

namespace sortie::campaign {

namespace fs = std::filesystem;

namespace {

// The folders JSBSim searches for file= references (FGFDMExec, FGPropulsion, FGModel).
std::vector<fs::path> search_dirs(const fs::path& root, const fs::path& aircraft_dir,
                                  const fs::path& referrer) {
  return {referrer.parent_path(),
          aircraft_dir,
          aircraft_dir / "Systems",
          aircraft_dir / "systems",
          aircraft_dir / "Engines",
          aircraft_dir / "engine",
          root / "engine",
          root / "systems",
          root};
}

std::optional<fs::path> resolve(const std::string& name, const std::vector<fs::path>& dirs) {
  std::string file = name;
  if (fs::path(file).extension() != ".xml") file += ".xml";
  for (const auto& d : dirs)
    if (fs::is_regular_file(d / file)) return fs::weakly_canonical(d / file);
  return std::nullopt;
}

void walk(const Element& el, const fs::path& root, const fs::path& aircraft_dir,
          const fs::path& file, std::vector<fs::path>& out, std::set<fs::path>& seen);

void add_file(const fs::path& p, const fs::path& root, const fs::path& aircraft_dir,
              std::vector<fs::path>& out, std::set<fs::path>& seen) {
  if (!seen.insert(p).second) return;
  out.push_back(p);
  const Element doc = parse_xml_file(p);
  walk(doc, root, aircraft_dir, p, out, seen);
}

void walk(const Element& el, const fs::path& root, const fs::path& aircraft_dir,
          const fs::path& file, std::vector<fs::path>& out, std::set<fs::path>& seen) {
  if (const std::string* f = el.attr("file"))
    if (auto p = resolve(*f, search_dirs(root, aircraft_dir, file)))
      add_file(*p, root, aircraft_dir, out, seen);
  for (const auto& c : el.children) walk(c, root, aircraft_dir, file, out, seen);
}

}  // namespace

std::vector<fs::path> find_input_files(const CampaignSpec& spec, fs::path* init_file) {
  std::vector<fs::path> out;
  std::set<fs::path> seen;
  out.push_back(fs::weakly_canonical(spec.file));
  seen.insert(out.back());
  const fs::path root = fs::weakly_canonical(spec.root);
  std::string aircraft = spec.aircraft, init = spec.initfile;
  if (!spec.script.empty()) {
    const fs::path script = fs::weakly_canonical(root / spec.script);
    seen.insert(script);
    out.push_back(script);
    const Element doc = parse_xml_file(script);
    if (const Element* use = doc.child("use")) {
      if (aircraft.empty()) aircraft = use->attr_or("aircraft", "");
      if (init.empty()) init = use->attr_or("initialize", "");
    }
    for (const Element* o : doc.children_named("output"))
      if (const std::string* f = o->attr("file"))
        if (auto p = resolve(*f, {root, script.parent_path()})) add_file(*p, root, root, out, seen);
  }
  if (spec.trim && !spec.trim->spec_file.empty()) {  // <trim spec=>: replay needs it too
    const fs::path t = fs::weakly_canonical(root / spec.trim->spec_file);
    if (seen.insert(t).second) out.push_back(t);
  }
  const fs::path aircraft_dir = root / "aircraft" / aircraft;
  add_file(fs::weakly_canonical(aircraft_dir / (aircraft + ".xml")), root, aircraft_dir, out, seen);
  if (!init.empty()) {
    fs::path ip = aircraft_dir / init;  // ".xml" only when it has no extension, as JSBSim
    if (!ip.has_extension()) ip += ".xml";
    ip = fs::weakly_canonical(ip);
    if (init_file) *init_file = ip;
    add_file(ip, root, aircraft_dir, out, seen);
  }
  return out;
}

std::vector<FoundDispersion> find_dispersion_attributes(const fs::path& file) {
  std::vector<FoundDispersion> found;
  const Element doc = parse_xml_file(file);
  std::vector<const Element*> stack{&doc};
  while (!stack.empty()) {
    const Element* e = stack.back();
    stack.pop_back();
    if (e->has_attr("dispersion")) found.push_back({e->loc, e->name});
    for (auto it = e->children.rbegin(); it != e->children.rend(); ++it) stack.push_back(&*it);
  }
  return found;
}

}  // namespace sortie::campaign
