#include <cctype>

#include "libfdm/sim/daveml_hook.h"
#include "libfdm/sim/load_parts.h"

namespace sortie {

namespace {

std::string component_property(const std::string& name) {
  if (name.find('/') != std::string::npos) return name;
  std::string out = "fcs/";
  for (char c : name) out.push_back(c == ' ' ? '-' : static_cast<char>(std::tolower(c)));
  return out;
}

}  // namespace

void ModelCompiler::systems(const Element& el) {
  declare_properties(el);
  for (const auto& c : el.children) {
    if (c.name == "property" || c.name == "documentation" || c.name == "sensor_group") continue;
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
    for (const auto& comp : c.children) {
      if (comp.name == "property" || comp.name == "documentation") continue;
      if (comp.name != "fcs_function")
        comp.fail("flight-control component <" + comp.name +
                  "> is not supported yet; refusing to fly this model without it");
      FcsFunction f;
      f.name = comp.attr_or("name", "");
      if (f.name.empty()) comp.fail("<fcs_function> needs a name");
      f.out = m.props.define(component_property(f.name), kReadWrite, 0.0, comp.loc);
      const Element* fn = comp.child("function");
      if (!fn) comp.fail("<fcs_function> needs a <function>");
      f.expr = fc.compile(*fn);
      for (const Element* o : comp.children_named("output"))
        f.outputs.push_back(m.props.reference(o->trimmed_text(), o->loc));
      if (const Element* clip = comp.child("clipto")) {
        const Element* lo = clip->child("min");
        const Element* hi = clip->child("max");
        if (!lo || !hi) clip->fail("<clipto> needs <min> and <max>");
        f.clip = true;
        double x;
        f.clip_min = parse_double(lo->text, x)
                         ? Expr::constant(x)
                         : Expr::property(m.props.reference(lo->trimmed_text(), lo->loc));
        f.clip_max = parse_double(hi->text, x)
                         ? Expr::constant(x)
                         : Expr::property(m.props.reference(hi->trimmed_text(), hi->loc));
      }
      m.systems.fcs.push_back(std::move(f));
    }
  }
}

}  // namespace sortie
