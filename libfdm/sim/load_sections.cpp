#include <cctype>

#include "libfdm/sim/daveml_hook.h"
#include "libfdm/sim/load_parts.h"

namespace sortie {

namespace {

struct AxisInfo {
  const char* name;
  bool force;
  int index;
  AeroAxes system;  // for forces
};

constexpr AxisInfo kAxes[] = {
    {"DRAG", true, 0, AeroAxes::kWind},        {"SIDE", true, 1, AeroAxes::kWind},
    {"LIFT", true, 2, AeroAxes::kWind},        {"X", true, 0, AeroAxes::kBodyXYZ},
    {"Y", true, 1, AeroAxes::kBodyXYZ},        {"Z", true, 2, AeroAxes::kBodyXYZ},
    {"AXIAL", true, 0, AeroAxes::kBodyAxialNormal}, {"NORMAL", true, 2, AeroAxes::kBodyAxialNormal},
    {"ROLL", false, 0, AeroAxes::kBodyXYZ},    {"PITCH", false, 1, AeroAxes::kBodyXYZ},
    {"YAW", false, 2, AeroAxes::kBodyXYZ},
};

ForceFrame parse_frame(const Element& el) {
  const std::string f = el.attr_or("frame", "BODY");
  if (f == "BODY") return ForceFrame::kBody;
  if (f == "WIND") return ForceFrame::kWind;
  if (f == "LOCAL") return ForceFrame::kLocal;
  if (f == "INERTIAL") return ForceFrame::kInertial;
  el.fail("unknown frame=\"" + f + "\" (BODY, WIND, LOCAL or INERTIAL)");
}

std::string component_property(const std::string& name) {
  if (name.find('/') != std::string::npos) return name;
  std::string out = "fcs/";
  for (char c : name) out.push_back(c == ' ' ? '-' : static_cast<char>(std::tolower(c)));
  return out;
}

}  // namespace

void ModelCompiler::declare_properties(const Element& el) {
  for (const Element* p : el.children_named("property")) {
    const std::string name = p->trimmed_text();
    if (name.empty()) p->fail("<property> needs a name");
    PropId id = m.props.define(name, kReadWrite, 0.0, p->loc);
    if (p->has_attr("value")) m.props.set_initial(id, p->attr_number("value"));
    if (p->attr_or("persistent", "false") == "true") m.props.set_persistent(id);
  }
}

void ModelCompiler::aerodynamics(const Element& el) {
  Aerodynamics& a = m.aero;
  declare_properties(el);
  bool have_force_system = false;
  for (const auto& c : el.children) {
    if (c.name == "function") {
      a.functions.push_back(fc.compile_named(c));
    } else if (c.name == "daveml") {
      append_daveml(c, aircraft_dir, m.props, a.functions);
    } else if (c.name == "axis") {
      const std::string name = c.attr_or("name", "");
      const AxisInfo* info = nullptr;
      for (const auto& ax : kAxes)
        if (name == ax.name) info = &ax;
      if (!info) c.fail("unknown aerodynamic axis \"" + name + "\"");
      const std::string frame = c.attr_or("frame", "");
      if (info->force) {
        AeroAxes sys = info->system;
        if (name == "SIDE" && have_force_system) sys = a.force_axes;
        if (frame == "STABILITY" && sys == AeroAxes::kWind) sys = AeroAxes::kStability;
        if (have_force_system && sys != a.force_axes)
          c.fail("axis " + name + " mixes aerodynamic axis systems");
        a.force_axes = sys;
        have_force_system = true;
      } else if (frame == "STABILITY") {
        a.moment_axes = MomentAxes::kStability;
      } else if (frame == "WIND") {
        a.moment_axes = MomentAxes::kWind;
      }
      auto& list = info->force ? a.force[info->index] : a.moment[info->index];
      declare_properties(c);
      for (const Element* f : c.children_named("function")) list.push_back(fc.compile_named(*f));
    } else if (c.name == "alphalimits" || c.name == "hysteresis_limits") {
      continue;
    } else if (c.name != "property") {
      c.fail("unknown element <" + c.name + "> in <aerodynamics>");
    }
  }
}

void ModelCompiler::external_reactions(const Element& el) {
  declare_properties(el);
  for (const auto& c : el.children) {
    if (c.name == "property") continue;
    if (c.name != "force" && c.name != "moment")
      c.fail("unknown element <" + c.name + "> in <external_reactions>");
    ExternalForce f;
    f.name = c.attr_or("name", "");
    if (f.name.empty()) c.fail("<" + c.name + "> needs a name");
    f.frame = parse_frame(c);
    f.is_moment = c.name == "moment";
    const std::string base = "external_reactions/" + f.name + "/";
    if (const Element* fn = c.child("function")) {
      f.magnitude = fc.compile(*fn);
    } else {
      f.magnitude_out = m.props.define(base + "magnitude", kReadWrite, 0.0, c.loc);
      f.magnitude = Expr::property(f.magnitude_out);
    }
    const char* dir_names[3] = {"x", "y", "z"};
    PropId* dirs[3] = {&f.dir_x, &f.dir_y, &f.dir_z};
    const Element* dir = c.child("direction");
    for (int i = 0; i < 3; ++i) {
      *dirs[i] = m.props.define(base + dir_names[i], kReadWrite, 0.0, c.loc);
      if (dir)
        if (const Element* d = dir->child(dir_names[i])) m.props.set_initial(*dirs[i], d->number());
    }
    if (!f.is_moment) {
      f.loc_x = m.props.define(base + "location-x-in", kReadWrite, 0.0, c.loc);
      f.loc_y = m.props.define(base + "location-y-in", kReadWrite, 0.0, c.loc);
      f.loc_z = m.props.define(base + "location-z-in", kReadWrite, 0.0, c.loc);
      if (const Element* loc = c.child("location")) {
        const Eigen::Vector3d r = read_location(*loc, "IN");
        m.props.set_initial(f.loc_x, r[0]);
        m.props.set_initial(f.loc_y, r[1]);
        m.props.set_initial(f.loc_z, r[2]);
      }
    }
    m.external.push_back(std::move(f));
  }
}

void ModelCompiler::ground_reactions(const Element& el) {
  int i = 0;
  for (const Element* c : el.children_named("contact")) {
    const std::string type = c->attr_or("type", "BOGEY");
    if (type != "BOGEY" && type != "STRUCTURE")
      c->fail("unknown contact type \"" + type + "\" (BOGEY or STRUCTURE)");
    if (!c->child("spring_coeff")) c->fail("<contact> needs a <spring_coeff>");
    const Element* loc = c->child("location");
    if (!loc) c->fail("<contact> needs a <location>");
    m.contacts.push_back({read_location(*loc, "IN"), c->loc});
    const std::string base = "gear/unit" + (i == 0 ? std::string() : "[" + std::to_string(i) + "]") + "/";
    for (const char* p : {"AGL-ft", "WOW", "x-position", "y-position", "z-position", "compression-ft",
                          "compression-velocity-fps", "static_friction_coeff",
                          "dynamic_friction_coeff", "slip-angle-deg", "side_friction_coeff",
                          "rolling_friction_coeff", "solid", "bumpiness", "maximum-force-lbs",
                          "rolling_friction-factor", "static-friction-factor"})
      m.props.define(base + p, kReadWrite, 0.0, c->loc);
    m.props.define(base + "wheel-speed-fps", kRead, 0.0, c->loc);
    ++i;
  }
  m.props.set_initial(m.s.gear_num_units, i);
}

void ModelCompiler::propulsion(const Element& el) {
  declare_properties(el);
  for (const auto& c : el.children)
    if (c.name != "property")
      c.fail("<" + c.name + "> in <propulsion> is not supported yet (engines, thrusters and tanks "
             "arrive with the aircraft-systems work); refusing to fly this model without it");
}

void ModelCompiler::systems(const Element& el) {
  declare_properties(el);
  for (const auto& c : el.children) {
    if (c.name == "property" || c.name == "documentation" || c.name == "sensor_group") continue;
    if (c.name == "function") {
      m.system_functions.push_back(fc.compile_named(c));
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
        f.clip_min = parse_double(lo->text, x) ? Expr::constant(x)
                                               : Expr::property(m.props.reference(lo->trimmed_text(), lo->loc));
        f.clip_max = parse_double(hi->text, x) ? Expr::constant(x)
                                               : Expr::property(m.props.reference(hi->trimmed_text(), hi->loc));
      }
      m.fcs.push_back(std::move(f));
    }
  }
}

}  // namespace sortie
