#include <algorithm>
#include <cctype>

#include "libfdm/sim/daveml_hook.h"
#include "libfdm/sim/fcs_load.h"
#include "libfdm/sim/load_parts.h"

namespace sortie {

// JSBSim's FGFCS::Load: interface <property> declarations, <function>s, then each <channel>
// with its optional execute= on/off property and execrate=.
void ModelCompiler::systems(const Element& el) {
  declare_properties(el);
  for (const auto& c : el.children) {
    if (c.name == "property" || c.name == "documentation" || c.name == "description" ||
        c.name == "sensor_group")
      continue;
    if (c.name == "function") {
      Function f = fc.compile_named(c);
      using A = Model::AtmosphereOverride;
      if (f.name == "atmosphere/override/temperature")
        m.atmosphere_functions.push_back({A::kTemperature, std::move(f)});
      else if (f.name == "atmosphere/override/pressure")
        m.atmosphere_functions.push_back({A::kPressure, std::move(f)});
      else if (f.name == "atmosphere/override/density")
        m.atmosphere_functions.push_back({A::kDensity, std::move(f)});
      else
        m.system_functions.push_back(std::move(f));
      continue;
    }
    if (c.name == "daveml") {
      append_daveml(c, aircraft_dir, m.props, m.system_functions);
      continue;
    }
    if (c.name != "channel") c.fail("unknown element <" + c.name + "> in <" + el.name + ">");
    FcsChannel ch;
    ch.name = c.attr_or("name", "");
    ch.section = el.name == "system" ? 0 : (el.name == "autopilot" ? 1 : 2);
    if (const std::string* exe = c.attr("execute")) ch.execute = m.props.reference(*exe, c.loc);
    if (c.has_attr("execrate")) ch.rate = std::max(1, static_cast<int>(c.attr_number("execrate")));
    ch.first = static_cast<std::uint32_t>(m.systems.components.size());
    FcsLoader loader{m, fc, ch.rate};
    for (const auto& comp : c.children) {
      if (comp.name == "property" || comp.name == "documentation" || comp.name == "description")
        continue;
      m.systems.components.push_back(loader.compile(comp));
    }
    ch.count = static_cast<std::uint32_t>(m.systems.components.size()) - ch.first;
    // Keep channels in JSBSim's load order whatever the order of the sections in the file.
    auto& chans = m.systems.channels;
    auto at = std::upper_bound(chans.begin(), chans.end(), ch.section,
                               [](int sec, const FcsChannel& x) { return sec < x.section; });
    chans.insert(at, std::move(ch));
  }
}

}  // namespace sortie
