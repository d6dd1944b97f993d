#include <cmath>

#include "libfdm/sim/propulsion_load.h"
#include "libfdm/sim/propulsion_parts.h"

namespace sortie {

namespace {

// A <tsfc>/<atsfc> element: a plain number, or a function (its first child element).
void read_number_or_function(ModelCompiler& mc, const Element* el, int n, double& value, Expr& fn,
                             bool& is_fn) {
  if (!el) return;
  double x;
  if (parse_double(el->text, x) && el->children.empty()) {
    value = x;
    return;
  }
  if (el->children.empty()) el->fail("<" + el->name + "> needs a number or a function");
  const std::string saved = mc.fc.index_substitution;
  mc.fc.index_substitution = std::to_string(n);
  fn = mc.fc.compile(el->children.front());
  mc.fc.index_substitution = saved;
  is_fn = true;
}

PropId function_output(const EngineModel& e, const std::string& name) {
  for (const auto& f : e.pre_functions)
    if (f.name == name) return f.output;
  return kNoProp;
}

void define_turbine(Model& m, TurbineModel& t, int n, const SourceLoc& loc) {
  const std::string b = indexed_name("propulsion/engine", n) + "/";
  auto def = [&](const char* name, std::uint8_t f, double init) {
    PropId id = m.props.define(b + name, f, 0.0, loc);
    m.props.set_initial(id, init);
    return id;
  };
  t.n1 = def("n1", kReadWrite, 0.0);
  t.n2 = def("n2", kReadWrite, 0.0);
  t.injection_cmd = def("injection_cmd", kReadWrite, 0.0);
  t.seized = def("seized", kReadWrite, 0.0);
  t.stalled = def("stalled", kReadWrite, 0.0);
  t.bleed_factor = def("bleed-factor", kReadWrite, t.bleed);
  t.max_n1_p = def("MaxN1", kReadWrite, t.max_n1);
  t.max_n2_p = def("MaxN2", kReadWrite, t.max_n2);
  t.inj_timer = def("InjectionTimer", kReadWrite, 0.0);
  t.inj_water = def("InjWaterNorm", kReadWrite, t.inj_water_norm0);
  t.inj_n1 = def("InjN1increment", kReadWrite, t.inj_n1_inc0);
  t.inj_n2 = def("InjN2increment", kReadWrite, t.inj_n2_inc0);
  t.atsfc_p = def("atsfc", kRead, t.atsfc);
  t.tsfc_p = def("tsfc", kRead, 0.0);
}

}  // namespace

void load_turbine(ModelCompiler& mc, const Element& el, int index, EngineModel& e) {
  TurbineModel& t = e.turbine;
  auto num = [&](const char* n, const char* unit, double& out) {
    out = el.child_number_in_or(n, unit, out);
  };
  num("milthrust", "LBS", t.mil_thrust);
  num("maxthrust", "LBS", t.max_thrust);
  num("bypassratio", "", t.bypass_ratio);
  num("bleed", "", t.bleed);
  num("ignitionn1", "", t.ignition_n1);
  num("ignitionn2", "", t.ignition_n2);
  num("idlen1", "", t.idle_n1);
  num("idlen2", "", t.idle_n2);
  num("maxn1", "", t.max_n1);
  num("maxn2", "", t.max_n2);
  num("n1spinup", "", t.n1_spinup);
  num("n2spinup", "", t.n2_spinup);
  num("n1startrate", "", t.n1_start_rate);
  num("n2startrate", "", t.n2_start_rate);
  num("n1spindown", "", t.n1_spindown);
  num("n2spindown", "", t.n2_spindown);
  t.augmented = static_cast<int>(el.child_number_in_or("augmented", "", 0.0));
  t.aug_method = static_cast<int>(el.child_number_in_or("augmethod", "", 0.0));
  t.injected = static_cast<int>(el.child_number_in_or("injected", "", 0.0));
  if (el.child("injection-time")) {
    t.injection_time = el.child("injection-time")->number();
    t.inj_water_norm0 = 1.0;
  }
  num("injection-N1-inc", "", t.inj_n1_inc0);
  num("injection-N2-inc", "", t.inj_n2_inc0);
  if (const Element* d = el.child("disable-windmill")) {
    const std::string s = d->trimmed_text();
    t.disable_windmill = s == "1" || s == "true";
  }
  const std::string b =
      "propulsion/engine" + std::string(index ? "[" + std::to_string(index) + "]" : "") + "/";
  t.idle_thrust = function_output(e, b + "IdleThrust");
  t.mil_thrust_fn = function_output(e, b + "MilThrust");
  t.aug_thrust = function_output(e, b + "AugThrust");
  t.injection_fn = function_output(e, b + "Injection");
  t.n1_spool_up = function_output(e, b + "N1SpoolUp");
  t.n1_spool_down = function_output(e, b + "N1SpoolDown");
  t.n2_spool_up = function_output(e, b + "N2SpoolUp");
  t.n2_spool_down = function_output(e, b + "N2SpoolDown");
  if (t.idle_thrust == kNoProp || t.mil_thrust_fn == kNoProp)
    el.fail("a turbine engine needs IdleThrust and MilThrust functions");
  if (t.augmented == 1 && t.aug_thrust == kNoProp)
    el.fail("an augmented turbine engine needs an AugThrust function");
  // An injected engine without an Injection function (GE-CF6-80C2-B1F) loads in JSBSim, which
  // only reads the function once water injection is commanded; there its thrust factor is 1.
  read_number_or_function(mc, el.child("tsfc"), index, t.tsfc, t.tsfc_fn, t.tsfc_is_fn);
  read_number_or_function(mc, el.child("atsfc"), index, t.atsfc, t.atsfc_fn, t.atsfc_is_fn);
  const double bpr = t.bypass_ratio;
  const double factors[4] = {1.0, 2.4, 1.0, 3.0};  // FGSpoolUp: N1 up, N1 down, N2 up, N2 down
  for (int i = 0; i < 4; ++i) t.spool_delay[i] = factors[i] * 90.0 / (bpr + 3.0);
  t.idle_ff = std::pow(t.mil_thrust, 0.2) * 107.0;
  define_turbine(mc.m, t, index, el.loc);
}

}  // namespace sortie
