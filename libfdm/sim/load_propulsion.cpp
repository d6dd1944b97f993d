#include <cmath>

#include "libfdm/parse/units.h"
#include "libfdm/sim/propulsion_load.h"
#include "libfdm/sim/propulsion_parts.h"

namespace sortie {

namespace {

constexpr double kLbToSlug = 1.0 / 32.174049;

// JSBSim's FGTank::ProcessFuelName [lbs/gal]; 6.6 for a name it does not know.
double fuel_density(const std::string& name) {
  static constexpr std::pair<const char*, double> kFuels[] = {
      {"AVGAS", 6.02},   {"JET-A", 6.74},     {"JET-A1", 6.74},   {"JET-B", 6.48}, {"JP-1", 6.76},
      {"JP-2", 6.38},    {"JP-3", 6.34},      {"JP-4", 6.48},     {"JP-5", 6.81},  {"JP-6", 6.55},
      {"JP-7", 6.61},    {"JP-8", 6.66},      {"JP-8+100", 6.66}, {"RP-1", 6.73},  {"T-1", 6.88},
      {"ETHANOL", 6.58}, {"HYDRAZINE", 8.61}, {"F-34", 6.66},     {"F-35", 6.74},  {"F-40", 6.48},
      {"F-44", 6.81},    {"AVTAG", 6.48},     {"AVCAT", 6.81}};
  for (const auto& [n, d] : kFuels)
    if (name == n) return d;
  return 6.6;
}

void load_grain(ModelCompiler& mc, const Element& g, TankModel& t) {
  const std::string type = g.attr_or("type", "");
  if (type == "CYLINDRICAL") {
    t.grain = GrainType::kCylindrical;
  } else if (type == "ENDBURNING") {
    t.grain = GrainType::kEndBurning;
  } else if (type == "FUNCTION") {
    t.grain = GrainType::kFunction;
    const char* axes[3] = {"ixx", "iyy", "izz"};
    Expr* fns[3] = {&t.ixx_fn, &t.iyy_fn, &t.izz_fn};
    double* units[3] = {&t.ixx_unit, &t.iyy_unit, &t.izz_unit};
    for (int i = 0; i < 3; ++i) {
      const Element* a = g.child(axes[i]);
      if (!a) g.fail(std::string("a FUNCTION grain needs <") + axes[i] + ">");
      if (a->attr_or("unit", "") == "KG*M2") *units[i] = 1.0 / 1.35594;
      if (const Element* f = a->child("function")) *fns[i] = mc.fc.compile(*f);
    }
  } else {
    g.fail("unknown propellant grain type \"" + type + "\"");
  }
  t.length_in = g.child_number_in_or("length", "IN", 0.0);
  t.inner_radius_in = g.child_number_in_or("bore_diameter", "IN", 0.0) / 2.0;
  double volume = 1.0;  // [in^3]; irrelevant for FUNCTION grains but not zero
  if (t.grain == GrainType::kCylindrical) {
    if (t.radius_in <= t.inner_radius_in)
      g.fail("the bore diameter should be smaller than the total grain diameter");
    volume = std::numbers::pi * t.length_in *
             (t.radius_in * t.radius_in - t.inner_radius_in * t.inner_radius_in);
  } else if (t.grain == GrainType::kEndBurning) {
    volume = std::numbers::pi * t.length_in * t.radius_in * t.radius_in;
  }
  t.density = (t.capacity_lbs * kLbToSlug) / volume;  // [slug/in^3]
}

void define_tank_properties(Model& m, TankModel& t, int index, const TankState& s0,
                            const SourceLoc& loc) {
  const std::string b = indexed_name("propulsion/tank", index) + "/";
  auto def = [&](const char* n, std::uint8_t f, double init) {
    PropId id = m.props.define(b + n, f, 0.0, loc);
    m.props.set_initial(id, init);
    return id;
  };
  t.contents = def("contents-lbs", kReadWrite, s0.contents);
  t.unusable = def("unusable-volume-gal", kReadWrite, t.unusable_gal);
  t.pct_full = def("pct-full", kRead, s0.pct_full);
  t.density_p = def("density-lbs_per_gal", kRead, t.density);
  t.priority = def("priority", kReadWrite, t.initial_priority);
  t.external_flow = def("external-flow-rate-pps", kReadWrite, 0.0);
  t.ixx = def("local-ixx-slug_ft2", kRead, s0.ixx);
  t.iyy = def("local-iyy-slug_ft2", kRead, s0.iyy);
  t.izz = def("local-izz-slug_ft2", kRead, s0.izz);
  t.x = def("x-position", kReadWrite, t.xyz_in[0]);
  t.y = def("y-position", kReadWrite, t.xyz_in[1]);
  t.z = def("z-position", kReadWrite, t.xyz_in[2]);
}

void define_globals(Model& m, PropulsionModel& p, const SourceLoc& loc) {
  auto def = [&](const char* n, std::uint8_t f) { return m.props.define(n, f, 0.0, loc); };
  p.set_running = def("propulsion/set-running", kWrite);
  m.props.set_initial(p.set_running, std::nan(""));
  if (p.have_turbo || p.have_piston) p.starter_cmd = def("propulsion/starter_cmd", kReadWrite);
  if (p.have_turbo) {
    p.cutoff_cmd = def("propulsion/cutoff_cmd", kReadWrite);
    m.props.set_initial(p.cutoff_cmd, 1.0);
  }
  if (p.have_piston) {
    p.magneto_cmd = def("propulsion/magneto_cmd", kWrite);
    m.props.set_initial(p.magneto_cmd, std::nan(""));
  }
  p.active_engine = def("propulsion/active_engine", kReadWrite);
  m.props.set_initial(p.active_engine, -1.0);
  p.fbx = def("forces/fbx-prop-lbs", kRead);
  p.fby = def("forces/fby-prop-lbs", kRead);
  p.fbz = def("forces/fbz-prop-lbs", kRead);
  p.l = def("moments/l-prop-lbsft", kRead);
  p.m = def("moments/m-prop-lbsft", kRead);
  p.n = def("moments/n-prop-lbsft", kRead);
  p.total_fuel = def("propulsion/total-fuel-lbs", kReadWrite);
  p.total_oxidizer = def("propulsion/total-oxidizer-lbs", kReadWrite);
  p.refuel = def("propulsion/refuel", kReadWrite);
  p.fuel_dump = def("propulsion/fuel_dump", kReadWrite);
  p.fuel_freeze = def("propulsion/fuel_freeze", kWrite);
}

}  // namespace

std::string indexed_name(const std::string& base, int n) {
  return n == 0 ? base : base + "[" + std::to_string(n) + "]";
}

Eigen::Vector3d read_triplet(const Element& el, const char* unit) {
  Eigen::Vector3d r = Eigen::Vector3d::Zero();
  const std::string given = el.attr_or("unit", unit);
  const char* xyz[3] = {"x", "y", "z"};
  const char* rpy[3] = {"roll", "pitch", "yaw"};
  for (int i = 0; i < 3; ++i) {
    const Element* c = el.child(xyz[i]);
    if (!c) c = el.child(rpy[i]);
    if (c) r[i] = convert_units(c->number(), given, unit, c->loc);
  }
  return r;
}

TankModel load_tank(ModelCompiler& mc, const Element& el, int index) {
  TankModel t;
  const std::string type = el.attr_or("type", "");
  if (type == "FUEL") {
    t.type = TankType::kFuel;
  } else if (type == "OXIDIZER") {
    t.type = TankType::kOxidizer;
  } else {
    el.fail("unknown tank type \"" + type + "\" (FUEL or OXIDIZER)");
  }
  t.name = el.attr_or("name", "");
  if (const Element* l = el.child("location")) t.xyz_in = read_triplet(*l, "IN");
  t.drain_in = t.xyz_in;
  if (const Element* d = el.child("drain_location")) t.drain_in = read_triplet(*d, "IN");
  t.radius_in = el.child_number_in_or("radius", "IN", 0.0);
  t.inertia_factor = el.child_number_in_or("inertia_factor", "", 1.0);
  t.capacity_lbs = el.child_number_in_or("capacity", "LBS", 0.00001);
  t.initial_contents_lbs = el.child_number_in_or("contents", "LBS", 0.0);
  t.unusable_gal = el.child_number_in_or("unusable-volume", "GAL", 0.0);
  if (const Element* c = el.child("temperature")) t.initial_temperature_c = c->number();
  t.initial_standpipe_lbs = el.child_number_in_or("standpipe", "LBS", 0.0);
  t.initial_priority = static_cast<int>(el.child_number_in_or("priority", "", 1.0));
  t.density = el.child_number_in_or("density", "LBS/GAL", 6.6);
  const Element* fuel_name = el.child("type");
  if (t.capacity_lbs == 0.0) {
    t.capacity_lbs = 0.00001;
    t.initial_contents_lbs = 0.0;
  }
  if (t.capacity_lbs <= t.unusable_gal * t.density)
    el.fail("tank " + std::to_string(index) + ": capacity is lower than its unusable fuel");
  if (t.initial_contents_lbs > t.capacity_lbs)
    el.fail("tank " + std::to_string(index) + ": contents exceed the capacity");
  if (const Element* g = el.child("grain_config")) load_grain(mc, *g, t);
  if (t.initial_temperature_c != -9999.0)
    t.initial_temperature_c = (t.initial_temperature_c - 32.0) * 5.0 / 9.0;
  t.area = 40.0 * std::pow(t.capacity_lbs / 1975.0, 0.666666667);
  if (fuel_name) t.density = fuel_density(fuel_name->trimmed_text());
  TankState s0 = initial_tank_state(t);
  RngStream rng;
  std::vector<double> none;
  if (t.grain != GrainType::kFunction) tank_inertias(t, s0, nullptr, rng);
  define_tank_properties(mc.m, t, index, s0, el.loc);
  return t;
}

void ModelCompiler::propulsion(const Element& el) {
  declare_properties(el);
  PropulsionModel& p = m.propulsion;
  for (const auto& c : el.children) {
    if (c.name == "tank") {
      p.tanks.push_back(load_tank(*this, c, static_cast<int>(p.tanks.size())));
    } else if (c.name == "thruster") {
      c.fail("a <thruster> must sit inside an <engine>");
    } else if (c.name != "property" && c.name != "engine" && c.name != "dump-rate" &&
               c.name != "refuel-rate" && c.name != "documentation") {
      c.fail("unknown element <" + c.name + "> in <propulsion>");
    }
  }
  double fuel_density_last = 6.0;
  for (const auto& t : p.tanks)
    if (t.type == TankType::kFuel) fuel_density_last = t.density;
  for (const Element* e : el.children_named("engine")) {
    EngineModel em = load_engine(*this, *e, static_cast<int>(p.engines.size()));
    em.fuel_density = fuel_density_last;
    if (em.type == EngineType::kPiston) p.have_piston = true;
    if (em.type == EngineType::kTurbine || em.type == EngineType::kTurboprop) p.have_turbo = true;
    p.engines.push_back(std::move(em));
  }
  if (!p.engines.empty()) define_globals(m, p, el.loc);
  p.dump_rate_lbs_min = el.child_number_in_or("dump-rate", "LBS/MIN", 0.0);
  p.refuel_rate_lbs_min = el.child_number_in_or("refuel-rate", "LBS/MIN", 6000.0);
}

}  // namespace sortie
