#include <algorithm>
#include <cmath>
#include <filesystem>
#include <span>

#include "libfdm/parse/units.h"
#include "libfdm/sim/fcs_properties.h"
#include "libfdm/sim/propulsion_load.h"

namespace sortie {

namespace fs = std::filesystem;

namespace {

// JSBSim's FGPropulsion::FindFullPathName while reading engines: <aircraft>/Engines (any
// capitalisation), then the engine directory.
fs::path find_engine_file(const ModelCompiler& mc, const Element& el, const std::string& name) {
  std::string file = name;
  if (fs::path(file).extension() != ".xml") file += ".xml";
  const fs::path dirs[] = {mc.aircraft_dir / "Engines",
                           mc.aircraft_dir / "engines",
                           mc.aircraft_dir / "Engine",
                           mc.aircraft_dir / "engine",
                           mc.aircraft_dir,
                           mc.paths.engine_dir};
  for (const auto& d : dirs)
    if (fs::is_regular_file(d / file)) return d / file;
  el.fail("engine or thruster file \"" + name + "\" not found in " +
          (mc.aircraft_dir / "Engines").string() + " or " + mc.paths.engine_dir.string());
}

// The element that holds the definition: the referenced file's root (file=) or `el` itself.
const Element& open_part(const ModelCompiler& mc, const Element& el, Element& storage) {
  const std::string* file = el.attr("file");
  if (!file) return el;
  storage = parse_xml_file(find_engine_file(mc, el, *file));
  return storage;
}

// The child (or the opened document itself) named one of `names`.
const Element* find_kind(const Element& holder, const Element& doc,
                         std::initializer_list<const char*> names) {
  for (const char* n : names) {
    if (doc.name == n) return &doc;
    if (const Element* c = doc.child(n)) return c;
    if (const Element* c = holder.child(n)) return c;
  }
  return nullptr;
}

void define_controls(Model& m, EngineModel& e, int n, const SourceLoc& loc) {
  add_engine_controls(m);  // FGFCS's per-engine command/position channels, in engine order
  auto def = [&](const char* base) {
    return m.props.define(indexed_name(base, n), kReadWrite, 0.0, loc);
  };
  e.throttle_cmd = def("fcs/throttle-cmd-norm");
  e.throttle_pos = def("fcs/throttle-pos-norm");
  e.mixture_cmd = def("fcs/mixture-cmd-norm");
  e.mixture_pos = def("fcs/mixture-pos-norm");
  e.advance_cmd = def("fcs/advance-cmd-norm");
  e.advance_pos = def("fcs/advance-pos-norm");
  e.feather_cmd = def("fcs/feather-cmd-norm");
  e.feather_pos = def("fcs/feather-pos-norm");
}

void load_functions(ModelCompiler& mc, const Element& doc, int n, EngineModel& e) {
  const std::string saved = mc.fc.index_substitution;
  mc.fc.index_substitution = std::to_string(n);
  for (const Element* f : doc.children_named("function")) {
    const std::string type = f->attr_or("type", "");
    if (type == "template") {
      mc.fc.add_template(*f);
      continue;
    }
    Function fn;
    const std::string name = f->attr_or("name", "");
    if (!name.empty() && name.find('#') == std::string::npos) {
      // JSBSim: a numbered prefix without "#" in the name gives the function no property.
      fn.loc = f->loc;
      fn.expr = mc.fc.compile(*f);
    } else {
      fn = mc.fc.compile_named(*f);
    }
    (type == "post" ? e.post_functions : e.pre_functions).push_back(std::move(fn));
  }
  mc.fc.index_substitution = saved;
}

// FGTurbine::Load and FGTurboProp::Load name their lookup functions propulsion/engine[#]/NAME.
void load_engine_functions(ModelCompiler& mc, const Element& kind, int n, EngineModel& e) {
  static constexpr const char* kTurbineNames[] = {"IdleThrust", "MilThrust",  "AugThrust",
                                                  "Injection",  "N1SpoolUp",  "N1SpoolDown",
                                                  "N2SpoolUp",  "N2SpoolDown"};
  static constexpr const char* kTurbopropNames[] = {"EnginePowerVC"};
  std::span<const char* const> names;
  if (e.type == EngineType::kTurbine) names = kTurbineNames;
  if (e.type == EngineType::kTurboprop) names = kTurbopropNames;
  if (names.empty()) {
    load_functions(mc, kind, n, e);
    return;
  }
  Element renamed = kind;
  for (auto& c : renamed.children) {
    if (c.name != "function") continue;
    for (auto& [key, value] : c.attrs)
      if (key == "name" && std::find(names.begin(), names.end(), value) != names.end())
        value = "propulsion/engine[#]/" + value;
  }
  load_functions(mc, renamed, n, e);
}

void define_engine_base(Model& m, EngineModel& e, int n, const SourceLoc& loc) {
  const std::string b = indexed_name("propulsion/engine", n) + "/";
  e.set_running = m.props.define(b + "set-running", kReadWrite, 0.0, loc);
  e.thrust = m.props.define(b + "thrust-lbs", kRead, 0.0, loc);
  e.ff_pps = m.props.define(b + "fuel-flow-rate-pps", kRead, 0.0, loc);
  e.ff_gph = m.props.define(b + "fuel-flow-rate-gph", kRead, 0.0, loc);
  e.fuel_used = m.props.define(b + "fuel-used-lbs", kRead, 0.0, loc);
}

}  // namespace

EngineModel load_engine(ModelCompiler& mc, const Element& el, int index) {
  EngineModel e;
  e.loc = el.loc;
  Element storage;
  const Element& doc = open_part(mc, el, storage);
  const Element* kind = find_kind(el, doc,
                                  {"piston_engine", "turbine_engine", "turboprop_engine",
                                   "rocket_engine", "electric_engine", "brushless_dc_motor"});
  if (!kind)
    el.fail(
        "unknown engine type (expected piston_engine, turbine_engine, "
        "turboprop_engine, rocket_engine, electric_engine or brushless_dc_motor)");
  const std::string k = kind->name;
  e.type = k == "piston_engine"        ? EngineType::kPiston
           : k == "rocket_engine"      ? EngineType::kRocket
           : k == "turboprop_engine"   ? EngineType::kTurboprop
           : k == "electric_engine"    ? EngineType::kElectric
           : k == "brushless_dc_motor" ? EngineType::kBrushlessDC
                                       : EngineType::kTurbine;
  e.name = kind->attr_or("name", "");
  const Element* thruster = el.child("thruster");
  if (!thruster) el.fail("no thruster definition supplied with this engine");
  for (const Element* f : el.children_named("feed")) {
    const double id = f->number();
    if (id < 0 || id != std::floor(id) || id >= static_cast<double>(mc.m.propulsion.tanks.size()))
      f->fail("feed tank " + f->trimmed_text() + " does not exist (" +
              std::to_string(mc.m.propulsion.tanks.size()) + " tanks defined)");
    e.feeds.push_back(static_cast<int>(id));
  }
  mc.declare_properties(*kind);
  load_engine_functions(mc, *kind, index, e);
  load_thruster(mc, *thruster, index, e);
  define_engine_base(mc.m, e, index, el.loc);
  define_controls(mc.m, e, index, el.loc);
  if (e.type == EngineType::kPiston) {
    e.max_throttle = kind->child_number_in_or("maxthrottle", "", 1.0);
    e.min_throttle = kind->child_number_in_or("minthrottle", "", 0.0);
  }
  if (e.type == EngineType::kPiston) load_piston(mc, *kind, index, e);
  if (e.type == EngineType::kTurbine) load_turbine(mc, *kind, index, e);
  if (e.type == EngineType::kRocket) load_rocket(mc, *kind, index, e);
  if (e.type == EngineType::kElectric) load_electric(mc, *kind, index, e);
  if (e.type == EngineType::kBrushlessDC) load_bldc(mc, *kind, index, e);
  if (e.type == EngineType::kTurboprop) load_turboprop(mc, *kind, index, e);
  return e;
}

}  // namespace sortie
