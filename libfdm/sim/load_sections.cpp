#include "libfdm/parse/units.h"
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
    {"DRAG", true, 0, AeroAxes::kWind},
    {"SIDE", true, 1, AeroAxes::kWind},
    {"LIFT", true, 2, AeroAxes::kWind},
    {"X", true, 0, AeroAxes::kBodyXYZ},
    {"Y", true, 1, AeroAxes::kBodyXYZ},
    {"Z", true, 2, AeroAxes::kBodyXYZ},
    {"AXIAL", true, 0, AeroAxes::kBodyAxialNormal},
    {"NORMAL", true, 2, AeroAxes::kBodyAxialNormal},
    {"ROLL", false, 0, AeroAxes::kBodyXYZ},
    {"PITCH", false, 1, AeroAxes::kBodyXYZ},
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
        // X|Y|Z take their frame from frame= (JSBSim's ProcessAxesNameAndFrame).
        if (sys == AeroAxes::kBodyXYZ && frame == "STABILITY") sys = AeroAxes::kStability;
        if (sys == AeroAxes::kBodyXYZ && frame == "WIND") sys = AeroAxes::kWind;
        if (!frame.empty() && frame != "BODY" && frame != "STABILITY" && frame != "WIND")
          c.fail("unknown axis frame \"" + frame + "\" (BODY, STABILITY or WIND)");
        if (have_force_system && sys != a.force_axes)
          c.fail("axis " + name + " mixes aerodynamic axis systems");
        a.force_axes = sys;
        have_force_system = true;
      } else if (frame == "STABILITY") {
        a.moment_axes = MomentAxes::kStability;
      } else if (frame == "WIND") {
        a.moment_axes = MomentAxes::kWind;
      }
      declare_properties(c);
      for (const Element* f : c.children_named("function")) {
        const bool at_cg = info->force && f->attr_or("apply_at_cg", "false") == "true";
        auto& list = !info->force ? a.moment[info->index]
                     : at_cg      ? a.force_at_cg[info->index]
                                  : a.force[info->index];
        list.push_back(fc.compile_named(*f));
      }
    } else if (c.name == "alphalimits" || c.name == "hysteresis_limits") {
      const std::string unit = c.attr_or("unit", "RAD");
      const Element* lo = c.child("min");
      const Element* hi = c.child("max");
      if (!lo || !hi) c.fail("<" + c.name + "> needs <min> and <max>");
      const double lo_rad = convert_units(lo->number(), unit, "RAD", lo->loc);
      const double hi_rad = convert_units(hi->number(), unit, "RAD", hi->loc);
      if (c.name == "alphalimits") {
        m.props.set_initial(m.s.alpha_min, lo_rad);
        m.props.set_initial(m.s.alpha_max, hi_rad);
      } else {
        a.hyst_min_rad = lo_rad;
        a.hyst_max_rad = hi_rad;
      }
    } else if (c.name == "aero_ref_pt_shift_x") {
      const Element* fn = c.child("function");
      if (!fn) c.fail("<aero_ref_pt_shift_x> needs a <function>");
      a.rp_shift = fc.compile(*fn);
      a.has_rp_shift = true;
    } else if (c.name != "property" && !is_documentation(c)) {
      c.fail("unknown element <" + c.name + "> in <aerodynamics>");
    }
  }
}

void ModelCompiler::external_reactions(const Element& el) {
  declare_properties(el);
  for (const auto& c : el.children) {
    if (c.name == "property" || is_documentation(c)) continue;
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

}  // namespace sortie
