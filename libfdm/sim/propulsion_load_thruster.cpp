#include <algorithm>
#include <cmath>

#include "libfdm/sim/propulsion_load.h"
#include "libfdm/sim/propulsion_parts.h"

namespace sortie {

namespace {

void define_thruster_base(Model& m, ThrusterModel& t, int n, const SourceLoc& loc) {
  const std::string b = indexed_name("propulsion/engine", n) + "/";
  auto def = [&](const char* name, std::uint8_t f, double init) {
    PropId id = m.props.define(b + name, f, 0.0, loc);
    m.props.set_initial(id, init);
    return id;
  };
  t.x_ref = def("x-reference-position", kRead, t.xyz_in[0]);
  t.y_ref = def("y-reference-position", kRead, t.xyz_in[1]);
  t.z_ref = def("z-reference-position", kRead, t.xyz_in[2]);
  t.x_pos = def("x-position", kReadWrite, t.xyz_in[0]);
  t.y_pos = def("y-position", kReadWrite, t.xyz_in[1]);
  t.z_pos = def("z-position", kReadWrite, t.xyz_in[2]);
  if (t.pointing) return;
  t.pitch_angle = def("pitch-angle-rad", kReadWrite, t.orient[1]);
  t.yaw_angle = def("yaw-angle-rad", kReadWrite, t.orient[2]);
  if (t.type == ThrusterType::kDirect) t.reverser = def("reverser-angle-rad", kReadWrite, 0.0);
}

void load_propeller(const Element& thr, const Element& p, ThrusterModel& t) {
  t.ixx = std::max(p.child_number_in_or("ixx", "SLUG*FT2", 0.0), 1e-06);
  if (p.has_attr("version") && p.attr_number("version") > 1.0) t.sense_multiplier = -1.0;
  t.diameter = std::max(p.child_number_in_or("diameter", "FT", 0.0), 0.001);
  t.diameter5 = std::pow(t.diameter, 5);
  t.blades = static_cast<int>(p.child_number_in_or("numblades", "", 0.0));
  t.gear_ratio = std::max(p.child_number_in_or("gearratio", "", 1.0), 0.001);
  t.min_pitch = p.child_number_in_or("minpitch", "", 0.0);
  t.max_pitch = p.child_number_in_or("maxpitch", "", 0.0);
  t.min_rpm = p.child_number_in_or("minrpm", "", 0.0);
  if (p.child("maxrpm")) {
    t.max_rpm = p.child_number_in_or("maxrpm", "", 0.0);
    t.constant_speed = 1;
  }
  if (p.child("constspeed")) t.constant_speed = static_cast<int>(p.child("constspeed")->number());
  t.reverse_pitch = p.child_number_in_or("reversepitch", "", 0.0);
  bool have_ct = false, have_cp = false;
  for (const Element* tab : p.children_named("table")) {
    const std::string name = tab->attr_or("name", "");
    if (name == "C_THRUST") {
      t.c_thrust = compile_internal_table(*tab);
      have_ct = true;
    } else if (name == "C_POWER") {
      t.c_power = compile_internal_table(*tab);
      have_cp = true;
    } else if (name == "CT_MACH") {
      t.ct_mach = compile_internal_table(*tab);
      t.has_ct_mach = true;
    } else if (name == "CP_MACH") {
      t.cp_mach = compile_internal_table(*tab);
      t.has_cp_mach = true;
    } else {
      tab->fail("unknown table \"" + name + "\" in a propeller definition");
    }
  }
  if (!have_ct || !have_cp) p.fail("a propeller needs C_THRUST and C_POWER tables");
  if (const Element* s = thr.child("sense")) t.sense = s->number() >= 0.0 ? 1.0 : -1.0;
  if (const Element* pf = thr.child("p_factor")) {
    t.p_factor = pf->number();
    if (t.p_factor < 0) pf->fail("the P-factor must not be negative");
  }
  t.ct_factor = p.child_number_in_or("ct_factor", "", 1.0);
  t.cp_factor = p.child_number_in_or("cp_factor", "", 1.0);
}

void define_propeller(Model& m, ThrusterModel& t, int n, const SourceLoc& loc) {
  const std::string b = indexed_name("propulsion/engine", n) + "/";
  auto def = [&](const char* name, std::uint8_t f, double init) {
    PropId id = m.props.define(b + name, f, 0.0, loc);
    m.props.set_initial(id, init);
    return id;
  };
  t.engine_rpm = def("engine-rpm", kRead, 0.0);
  t.advance_ratio = def("advance-ratio", kReadWrite, 0.0);
  t.blade_angle = def("blade-angle", kReadWrite, t.min_pitch);
  t.thrust_coeff = def("thrust-coefficient", kRead, 0.0);
  t.prop_rpm = def("propeller-rpm", kRead, 0.0);
  t.tip_mach = def("helical-tip-Mach", kRead, 0.0);
  t.cs_mode = def("constant-speed-mode", kReadWrite, t.constant_speed);
  t.induced_vel = def("prop-induced-velocity_fps", kReadWrite, 0.0);
  t.prop_power = def("propeller-power-ftlbps", kReadWrite, 0.0);
  t.prop_torque = def("propeller-torque-ftlb", kRead, 0.0);
  t.sense_p = def("propeller-sense", kReadWrite, t.sense);
}

}  // namespace

void load_thruster(ModelCompiler& mc, const Element& thr, int index, EngineModel& e) {
  ThrusterModel& t = e.thruster;
  Element storage;
  const Element* doc = &thr;
  if (const std::string* file = thr.attr("file")) {
    (void)file;
    // The referenced file's root is the thruster (<propeller>, <nozzle>, <direct>).
    std::string name = *thr.attr("file");
    std::filesystem::path p;
    const std::filesystem::path dirs[] = {mc.aircraft_dir / "Engines",
                                          mc.aircraft_dir / "engines",
                                          mc.aircraft_dir / "Engine",
                                          mc.aircraft_dir / "engine",
                                          mc.aircraft_dir,
                                          mc.paths.engine_dir};
    if (std::filesystem::path(name).extension() != ".xml") name += ".xml";
    for (const auto& d : dirs)
      if (p.empty() && std::filesystem::is_regular_file(d / name)) p = d / name;
    if (p.empty()) thr.fail("thruster file \"" + *thr.attr("file") + "\" not found");
    storage = parse_xml_file(p);
    doc = &storage;
  }
  const Element* kind = nullptr;
  for (const char* n : {"propeller", "nozzle", "rotor", "direct"}) {
    if (kind) break;
    if (doc->name == n)
      kind = doc;
    else if (const Element* c = doc->child(n))
      kind = c;
  }
  if (!kind) thr.fail("unknown thruster type (expected propeller, nozzle or direct)");
  if (kind->name == "rotor") kind->fail("<rotor> thrusters are not supported yet");
  t.name = kind->attr_or("name", "");
  t.type = kind->name == "propeller" ? ThrusterType::kPropeller
           : kind->name == "nozzle"  ? ThrusterType::kNozzle
                                     : ThrusterType::kDirect;
  if (const Element* l = thr.child("location")) t.xyz_in = read_triplet(*l, "IN");
  if (const Element* pt = thr.child("pointing")) {
    t.pointing = true;
    const Eigen::Vector3d d = read_triplet(*pt, "RAD");
    t.pointing_T = Eigen::Matrix3d::Zero();
    t.pointing_T.col(0) = d;
  } else if (const Element* o = thr.child("orient")) {
    t.orient = read_triplet(*o, "RAD");
  }
  define_thruster_base(mc.m, t, index, thr.loc);
  if (t.type == ThrusterType::kPropeller) {
    load_propeller(thr, *kind, t);
    define_propeller(mc.m, t, index, thr.loc);
  } else if (t.type == ThrusterType::kNozzle) {
    if (!kind->child("area")) kind->fail("a nozzle needs its exit <area>");
    t.nozzle_area = kind->child_number_in_or("area", "FT2", 0.0);
  }
}

}  // namespace sortie
