// <ground_reactions>: JSBSim's FGLGear constructor and bind(), one <contact> at a time.
#include <cfloat>
#include <numbers>

#include "libfdm/sim/frames.h"
#include "libfdm/sim/load_parts.h"

namespace sortie {

namespace {

using Contact = GroundModel::Contact;

// JSBSim's CreateIndexedPropertyName: "base" for 0, "base[n]" otherwise.
std::string indexed(const std::string& base, int n) {
  return n == 0 ? base : base + "[" + std::to_string(n) + "]";
}

// <damping_coeff type="SQUARE"> takes LBS/FT2/SEC2, the linear one LBS/FT/SEC.
void read_damping(const Element& el, double& b, DampType& type) {
  type = el.attr_or("type", "") == "SQUARE" ? DampType::kSquare : DampType::kLinear;
  b = el.number_in(type == DampType::kSquare ? "LBS/FT2/SEC2" : "LBS/FT/SEC");
}

void read_strut(const Element& c, Contact& g, FunctionCompiler& fc) {
  if (const Element* sf = c.child("strut_force")) {
    const Element* fn = sf->child("function");
    if (!fn) sf->fail("<strut_force> needs a <function>");
    g.has_strut_function = true;
    g.strut_force = fc.compile(*fn);
    return;
  }
  const Element* spring = c.child("spring_coeff");
  if (spring) {
    g.k_spring = spring->number_in("LBS/FT");
  } else if (g.type == ContactType::kBogey) {
    c.fail("<contact type=\"BOGEY\"> \"" + g.name + "\" needs a <spring_coeff> or <strut_force>");
  }
  if (const Element* d = c.child("damping_coeff")) read_damping(*d, g.b_damp, g.damp);
  if (const Element* r = c.child("damping_coeff_rebound")) {
    read_damping(*r, g.b_rebound, g.damp_rebound);
  } else {
    g.b_rebound = g.b_damp;
    g.damp_rebound = g.damp;
  }
}

BrakeGroup read_brake_group(const Element& c) {
  const Element* b = c.child("brake_group");
  if (!b) return BrakeGroup::kNone;
  const std::string s = b->trimmed_text();
  if (s == "LEFT") return BrakeGroup::kLeft;
  if (s == "RIGHT") return BrakeGroup::kRight;
  if (s == "CENTER" || s == "NOSE" || s == "TAIL") return BrakeGroup::kCenter;
  if (s == "NONE" || s.empty()) return BrakeGroup::kNone;
  b->fail("unknown brake group \"" + s + "\" (LEFT, RIGHT, CENTER, NOSE, TAIL or NONE)");
}

void read_steering(const Element& c, Contact& g) {
  if (const Element* s = c.child("max_steer")) g.max_steer_deg = s->number_in("DEG");
  const Element* castered = c.child("castered");
  if ((g.max_steer_deg == 360.0 && !castered) || (castered && castered->number() != 0.0))
    g.steer = SteerType::kCaster;
  else if (g.max_steer_deg == 0.0)
    g.steer = SteerType::kFixed;
  else
    g.steer = SteerType::kSteer;
}

void read_tables_and_orientation(const Element& c, Contact& g) {
  for (const Element* t : c.children_named("table")) {
    if (t->attr_or("name", "") != "CORNERING_COEFF")
      t->fail("unknown contact table \"" + t->attr_or("name", "") + "\" (CORNERING_COEFF)");
    g.cornering = compile_internal_table(*t);
    if (g.cornering.dim != 1) t->fail("CORNERING_COEFF must be a 1-D table of slip angle [deg]");
    g.has_cornering = true;
    break;
  }
  const Element* o = c.child("orientation");
  if (o && g.type == ContactType::kBogey) {
    const std::string unit = o->attr_or("unit", "RAD");
    const double k = unit == "DEG" ? std::numbers::pi / 180.0 : 1.0;
    if (unit != "DEG" && unit != "RAD") o->fail("<orientation> unit must be DEG or RAD");
    auto angle = [&](const char* a, const char* b) {
      const Element* e = o->child(a);
      if (!e) e = o->child(b);
      return e ? e->number() * k : 0.0;
    };
    g.T_gear =
        quat_to_matrix(euler_to_quat(angle("roll", "x"), angle("pitch", "y"), angle("yaw", "z")));
  }
}

// FGLGear::bind: the same names, flags and order as JSBSim's catalog.
void bind_contact(Model& m, Contact& g, int n, const Eigen::Vector3d& r_in, double static_mu,
                  double dynamic_mu, double rolling_mu) {
  const bool bogey = g.type == ContactType::kBogey;
  const std::string base = indexed(bogey ? "gear/unit" : "contact/unit", n) + "/";
  auto def = [&](const char* name, std::uint8_t flags, double initial) {
    const PropId id = m.props.define(base + name, flags, initial, g.loc);
    m.props.set_initial(id, initial);
    return id;
  };
  g.agl = def("AGL-ft", kReadWrite, 0.0);
  g.wow = def("WOW", kReadWrite, 0.0);
  g.x = def("x-position", kReadWrite, r_in[0]);
  g.y = def("y-position", kReadWrite, r_in[1]);
  g.z = def("z-position", kReadWrite, r_in[2]);
  g.compression = def("compression-ft", kReadWrite, 0.0);
  g.compression_speed = def("compression-velocity-fps", kReadWrite, 0.0);
  g.static_mu = def("static_friction_coeff", kReadWrite, static_mu);
  g.dynamic_mu = def("dynamic_friction_coeff", kReadWrite, dynamic_mu);
  if (bogey) {
    g.slip_deg = def("slip-angle-deg", kReadWrite, 0.0);
    g.wheel_speed = def("wheel-speed-fps", kRead, 0.0);
    g.side_mu = def("side_friction_coeff", kReadWrite, 0.0);
    g.rolling_mu = def("rolling_friction_coeff", kReadWrite, rolling_mu);
    if (g.steer == SteerType::kCaster) {
      g.steering_deg = def("steering-angle-deg", kRead, 0.0);
      g.castered = def("castered", kReadWrite, 1.0);
    }
  } else {
    g.rolling_mu = kNoProp;
  }
  if (g.retractable) g.pos_norm = def("pos-norm", kReadWrite, 1.0);
  g.solid = def("solid", kReadWrite, 1.0);
  g.bumpiness = def("bumpiness", kReadWrite, 0.0);
  g.max_force = def("maximum-force-lbs", kReadWrite, DBL_MAX);
  g.rolling_factor = def("rolling_friction-factor", kReadWrite, 1.0);
  g.static_factor = def("static-friction-factor", kReadWrite, 1.0);
  if (g.steer != SteerType::kFixed)
    g.steer_pos_deg = m.props.define(indexed("fcs/steer-pos-deg", n), kReadWrite, 0.0, g.loc);
}

}  // namespace

void ModelCompiler::ground_reactions(const Element& el) {
  int n = static_cast<int>(m.ground.contacts.size());
  for (const Element* c : el.children_named("contact")) {
    Contact g;
    g.loc = c->loc;
    g.name = c->attr_or("name", "");
    const std::string type = c->attr_or("type", "");
    if (type == "BOGEY")
      g.type = ContactType::kBogey;
    else if (type == "STRUCTURE")
      g.type = ContactType::kStructure;
    else
      c->fail("unknown contact type \"" + type + "\" (BOGEY or STRUCTURE)");
    double static_mu = 0.0, dynamic_mu = 0.0;
    if (g.type == ContactType::kStructure) {
      // JSBSim's defaults for structural contacts.
      g.k_spring = g.b_damp = m.mass.empty_weight_lbs;
      g.b_rebound = 10.0 * g.k_spring;
      static_mu = dynamic_mu = 1.0;
    }
    read_strut(*c, g, fc);
    if (const Element* e = c->child("dynamic_friction")) dynamic_mu = e->number();
    if (const Element* e = c->child("static_friction")) static_mu = e->number();
    const Element* rolling = c->child("rolling_friction");
    const double rolling_mu = rolling ? rolling->number() : 0.0;
    if (const Element* r = c->child("retractable")) g.retractable = r->number() >= 1.0;
    read_steering(*c, g);
    read_tables_and_orientation(*c, g);
    const Element* loc = c->child("location");
    if (!loc) c->fail("<contact> \"" + g.name + "\" needs a <location>");
    const Eigen::Vector3d r = read_location(*loc, "IN");
    g.brake = read_brake_group(*c);
    bind_contact(m, g, n, r, static_mu, dynamic_mu, rolling_mu);
    m.ground.contacts.push_back(std::move(g));
    ++n;
  }
  m.props.set_initial(m.s.gear_num_units, n);
  // FGFCS starts with the gear down.
  m.props.set_initial(m.s.gear_pos, 1.0);
  m.props.set_initial(m.s.gear_cmd, 1.0);
}

}  // namespace sortie
