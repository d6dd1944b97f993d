#include "libfdm/sim/load_parts.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "libfdm/model/dispersion.h"
#include "libfdm/parse/units.h"
#include "libfdm/sim/daveml_hook.h"
#include "libfdm/sim/mass_dispersion.h"

namespace sortie {

namespace fs = std::filesystem;

Eigen::Vector3d read_location(const Element& loc, const char* unit) {
  Eigen::Vector3d r = Eigen::Vector3d::Zero();
  const std::string given = loc.attr_or("unit", unit);
  const char* names[3] = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i)
    if (const Element* c = loc.child(names[i]))
      r[i] = convert_units(c->number(), given, unit, c->loc);
  return r;
}

void set_initial(Model& m, PropId id, double value) { m.props.set_initial(id, value); }

const Element& ModelCompiler::resolve(const Element& el, const std::vector<fs::path>& extra) {
  const std::string* file = el.attr("file");
  if (!file) return el;
  fs::path p = find_include(*file, aircraft_dir, extra, el.loc);
  included.push_back(parse_xml_file(p));
  return included.back();
}

void ModelCompiler::compile_document(const Element& root) {
  included.reserve(64);  // references into `included` must stay valid
  for (const auto& el : root.children) {
    const std::string& n = el.name;
    if (n == "fileheader" || is_documentation(el)) continue;
    if (n == "planet") {
      m.planet = parse_planet(el);
    } else if (n == "metrics") {
      metrics(resolve(el, {}));
    } else if (n == "mass_balance") {
      mass_balance(resolve(el, {}));
    } else if (n == "aerodynamics") {
      aerodynamics(resolve(el, {}));
    } else if (n == "external_reactions") {
      external_reactions(resolve(el, {}));
    } else if (n == "ground_reactions") {
      ground_reactions(resolve(el, {}));
    } else if (n == "propulsion") {
      propulsion(resolve(el, {paths.engine_dir}));
    } else if (n == "system" || n == "autopilot" || n == "flight_control") {
      systems(resolve(el, {paths.systems_dir}));
      // FGModel::Upload: the referring element's <property> declarations come after the
      // file's and override their values (c172x sets guidance/roll-angle-limit this way).
      if (el.has_attr("file")) declare_properties(el);
    } else if (n == "output") {
      directives.push_back(el);
    } else if (n == "buoyant_forces") {
      el.fail(
          "<buoyant_forces> (gas cells) is not supported yet; refusing to fly this model "
          "without them");
    } else if (n == "input") {
      // A socket for an external program (FlightGear, a GUI): nothing to do in a batch run,
      // which is how JSBSim's batch executable treats it when no client connects.
      m.notes.push_back("<input> (socket input) ignored: sortie runs in batch mode");
    } else {
      el.fail("unknown top-level element <" + n + "> in an aircraft file");
    }
  }
}

void ModelCompiler::metrics(const Element& el) {
  auto& v0 = m.props;
  const CoreSlots& k = m.s;
  const double Sw = el.child_number_in_or("wingarea", "FT2", 0.0);
  const double bw = el.child_number_in_or("wingspan", "FT", 0.0);
  const double cbar = el.child_number_in_or("chord", "FT", 0.0);
  const double iw = el.child_number_in_or("wing_incidence", "RAD", 0.0);
  const double Sh = el.child_number_in_or("htailarea", "FT2", 0.0);
  const double lh = el.child_number_in_or("htailarm", "FT", 0.0);
  const double Sv = el.child_number_in_or("vtailarea", "FT2", 0.0);
  const double lv = el.child_number_in_or("vtailarm", "FT", 0.0);
  v0.set_initial(k.Sw, Sw);
  v0.set_initial(k.bw, bw);
  v0.set_initial(k.cbarw, cbar);
  v0.set_initial(k.iw_rad, iw);
  v0.set_initial(k.iw_deg, iw * 180.0 / std::numbers::pi);
  v0.set_initial(k.Sh, Sh);
  v0.set_initial(k.lh, lh);
  v0.set_initial(k.Sv, Sv);
  v0.set_initial(k.lv, lv);
  const double lbarh = cbar != 0.0 ? lh / cbar : 0.0;
  const double lbarv = bw != 0.0 ? lv / bw : 0.0;
  v0.set_initial(k.lh_norm, lbarh);
  v0.set_initial(k.lv_norm, lbarv);
  v0.set_initial(k.vbarh, Sw != 0.0 ? Sh * lbarh / Sw : 0.0);
  v0.set_initial(k.vbarv, Sw != 0.0 ? Sv * lbarv / Sw : 0.0);
  for (const Element* loc : el.children_named("location")) {
    const std::string name = loc->attr_or("name", "");
    const Eigen::Vector3d r = read_location(*loc, "IN");
    PropId x, y, z;
    if (name == "AERORP") {
      x = k.rp_x, y = k.rp_y, z = k.rp_z;
    } else if (name == "EYEPOINT") {
      x = k.ep_x, y = k.ep_y, z = k.ep_z;
    } else if (name == "VRP") {
      x = k.vrp_x, y = k.vrp_y, z = k.vrp_z;
    } else {
      loc->fail("unknown <location name=\"" + name + "\"> in <metrics>");
    }
    v0.set_initial(x, r[0]);
    v0.set_initial(y, r[1]);
    v0.set_initial(z, r[2]);
  }
}

namespace {

// A dispersible number of <mass_balance>: its value, and its hidden slot when dispersed.
double mass_number(Model& m, const Element& parent, const char* name, const char* unit,
                   PropId& slot) {
  const Element* c = parent.child(name);
  if (!c) return 0.0;
  const double x = c->number_in(unit);
  slot = dispersed_slot(m.props, *c, std::string("mass_balance/") + name, x, unit);
  return x;
}

void dispersible_location(Model& m, const Element& loc, const char* context, PropId* slots,
                          const Eigen::Vector3d& r, bool existing) {
  const char* names[3] = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i) {
    const Element* c = loc.child(names[i]);
    if (!c) continue;
    const std::string where = std::string(context) + "/" + names[i];
    if (existing)
      record_dispersion(m.props, *c, where, slots[i], r[i], "IN");
    else
      slots[i] = dispersed_slot(m.props, *c, where, r[i], "IN");
  }
}

// The own inertia of a <pointmass> <form> per pound of its weight, about the point's axes with
// the shape's axis along body x (JSBSim's FGMassBalance::PointMass::CalculateShapeInertia):
// tube (thin shell) m r^2 and m (6 r^2 + l^2) / 12, solid cylinder m r^2 / 2 and
// m (3 r^2 + l^2) / 12, sphere (thin shell) 2 m r^2 / 3, ball (solid) 2 m r^2 / 5.
Eigen::Matrix3d shape_inertia_per_lb(const Element& form) {
  constexpr double kSlugToLb = 32.174049;  // JSBSim's slugtolb
  const std::string shape = form.attr_or("shape", "");
  const double r = form.child_number_in_or("radius", "FT", 0.0);
  const double l = form.child_number_in_or("length", "FT", 0.0);
  const double m = 1.0 / kSlugToLb;  // slugs in one pound
  double axial = 0.0, transverse = 0.0;
  if (shape == "tube") {
    axial = m * r * r;
    transverse = m * (6.0 * r * r + l * l) / 12.0;
  } else if (shape == "cylinder") {
    axial = m * r * r / 2.0;
    transverse = m * (3.0 * r * r + l * l) / 12.0;
  } else if (shape == "sphere") {
    axial = transverse = 2.0 * m * r * r / 3.0;
  } else if (shape == "ball") {
    axial = transverse = 2.0 * m * r * r / 5.0;
  } else {
    form.fail("<form shape=\"" + shape +
              "\"> is not a point-mass shape (tube, cylinder, sphere, ball)");
  }
  Eigen::Matrix3d I = Eigen::Matrix3d::Zero();
  I.diagonal() << axial, transverse, transverse;
  return I;
}

}  // namespace

void ModelCompiler::mass_balance(const Element& el) {
  if (el.child("daveml")) {  // DAVE-ML mass properties, evaluated once (daveml_hook.h)
    const CoreSlots& k = m.s;
    const Eigen::Vector3d rp(m.props.info(k.rp_x).initial, m.props.info(k.rp_y).initial,
                             m.props.info(k.rp_z).initial);
    included.push_back(expand_daveml_mass_balance(el, aircraft_dir, rp));
    return mass_balance(included.back());
  }
  MassBalance& mb = m.mass;
  double I[6];
  const char* inames[6] = {"ixx", "iyy", "izz", "ixy", "ixz", "iyz"};
  for (int i = 0; i < 6; ++i) I[i] = mass_number(m, el, inames[i], "SLUG*FT2", mb.inertia_slot[i]);
  mb.negated_crossproduct = el.attr_or("negated_crossproduct_inertia", "true") != "false";
  mb.J_empty = empty_inertia(I, mb.negated_crossproduct);
  if (!el.child("emptywt")) el.fail("<mass_balance> needs <emptywt>");
  mb.empty_weight_lbs = mass_number(m, el, "emptywt", "LBS", mb.empty_weight_slot);
  if (!(mb.empty_weight_lbs > 0.0)) el.fail("<emptywt> must be positive");
  for (const Element* loc : el.children_named("location"))
    if (loc->attr_or("name", "") == "CG") {
      mb.cg_empty_in = read_location(*loc, "IN");
      dispersible_location(m, *loc, "mass_balance/location[CG]", mb.cg_slot, mb.cg_empty_in, false);
    }
  int i = 0;
  for (const Element* pm : el.children_named("pointmass")) {
    const std::string idx = i == 0 ? "" : "[" + std::to_string(i) + "]";
    PointMass p;
    p.name = pm->attr_or("name", "");
    p.weight = m.props.define("inertia/pointmass-weight-lbs" + idx, kReadWrite, 0.0, pm->loc);
    p.x = m.props.define("inertia/pointmass-location-X-inches" + idx, kReadWrite, 0.0, pm->loc);
    p.y = m.props.define("inertia/pointmass-location-Y-inches" + idx, kReadWrite, 0.0, pm->loc);
    p.z = m.props.define("inertia/pointmass-location-Z-inches" + idx, kReadWrite, 0.0, pm->loc);
    const double w = pm->child_number_in("weight", "LBS");
    m.props.set_initial(p.weight, w);
    record_dispersion(m.props, *pm->child("weight"), "mass_balance/pointmass/weight", p.weight, w,
                      "LBS");
    const Element* loc = pm->child("location");
    if (!loc) pm->fail("<pointmass> needs a <location>");
    const Eigen::Vector3d r = read_location(*loc, "IN");
    m.props.set_initial(p.x, r[0]);
    m.props.set_initial(p.y, r[1]);
    m.props.set_initial(p.z, r[2]);
    PropId xyz[3] = {p.x, p.y, p.z};
    dispersible_location(m, *loc, "mass_balance/pointmass/location", xyz, r, true);
    if (const Element* form = pm->child("form")) p.inertia_per_lb = shape_inertia_per_lb(*form);
    p.inertia.diagonal() << pm->child_number_in_or("ixx", "SLUG*FT2", 0.0),
        pm->child_number_in_or("iyy", "SLUG*FT2", 0.0),
        pm->child_number_in_or("izz", "SLUG*FT2", 0.0);
    mb.point_masses.push_back(p);
    ++i;
  }
}

}  // namespace sortie
