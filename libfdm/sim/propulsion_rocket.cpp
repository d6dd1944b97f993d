// JSBSim's FGRocket: a solid motor follows its thrust table against the propellant burnt; a
// liquid engine's thrust is Isp times the propellant flow of the previous frame, and it burns
// fuel and oxidizer in its mixture ratio at the throttle setting.
#include <cmath>
#include <numbers>

#include "libfdm/sim/propulsion_load.h"
#include "libfdm/sim/propulsion_parts.h"

namespace sortie {

void rocket_calculate(const EngineModel& e, EngineState& s, const EngineInputs& in) {
  const RocketModel& r = e.rocket;
  s.propellant_flow_rate = (s.fuel_expended + s.oxidizer_expended) / in.dt;
  s.total_propellant += s.fuel_expended + s.oxidizer_expended;
  if (r.isp_is_fn) s.isp = r.isp_fn.eval(in.v, *in.rng);
  if (r.solid) {
    // Lit when the throttle reaches 1; then it burns regardless of the throttle.
    if ((in.throttle == 1 || s.burn_time > 0.0) && !s.starved) {
      s.vac_thrust = r.thrust_table.lookup(s.total_propellant) * (r.thrust_variation + 1) *
                     (r.total_isp_variation + 1);
      if (s.burn_time <= r.buildup_time && r.buildup_time > 0.0)
        s.vac_thrust *= std::sin((s.burn_time / r.buildup_time) * std::numbers::pi / 2.0);
      s.burn_time += in.dt;
    } else {
      s.vac_thrust = 0.0;
    }
  } else if (in.throttle < e.min_throttle || s.starved) {
    s.pct_power = 0.0;
    s.flameout = true;
    s.vac_thrust = 0.0;
  } else {
    s.pct_power = in.throttle;
    s.flameout = false;
    s.vac_thrust = s.isp * s.propellant_flow_rate;
  }
  s.impulse += thruster_calculate(e.thruster, s.thruster, in, s.vac_thrust) * in.dt;
  s.vac_impulse += s.vac_thrust * in.dt;
}

double rocket_fuel_need(const EngineModel& e, EngineState& s, const EngineInputs& in) {
  const RocketModel& r = e.rocket;
  if (r.solid) {
    s.fuel_flow_rate = s.vac_thrust / s.isp / (1 + r.total_isp_variation);
  } else {
    s.fuel_flow_rate = r.prop_flow_max / (1 + s.mixture_ratio) * s.pct_power;
  }
  s.fuel_expended = s.fuel_flow_rate * in.dt;
  return s.fuel_expended;
}

double rocket_oxidizer_need(const EngineModel& e, EngineState& s, const EngineInputs& in) {
  const RocketModel& r = e.rocket;
  s.oxidizer_flow_rate = r.prop_flow_max * s.mixture_ratio / (1 + s.mixture_ratio) * s.pct_power;
  s.oxidizer_expended = s.oxidizer_flow_rate * in.dt;
  return s.oxidizer_expended;
}

void rocket_reset(const EngineModel& e, EngineState& s) {
  s.isp = e.rocket.isp;
  s.mixture_ratio = e.rocket.mixture_ratio;
}

void rocket_publish(const EngineModel& e, const EngineState& s, double* v) {
  const RocketModel& r = e.rocket;
  v[r.total_impulse] = s.impulse;
  v[r.total_vac_impulse] = s.vac_impulse;
  v[r.vac_thrust] = s.vac_thrust;
  v[r.oxi_flow] = s.oxidizer_flow_rate;
  v[r.mixture_ratio_p] = s.mixture_ratio;
  v[r.isp_p] = s.isp;
}

void rocket_pull(const EngineModel& e, EngineState& s, const double* v) {
  s.mixture_ratio = v[e.rocket.mixture_ratio_p];
  s.isp = v[e.rocket.isp_p];
}

void load_rocket(ModelCompiler& mc, const Element& el, int index, EngineModel& e) {
  RocketModel& r = e.rocket;
  const std::string b = indexed_name("propulsion/engine", index) + "/";
  auto def = [&](const char* name, std::uint8_t f) {
    return mc.m.props.define(b + name, f, 0.0, el.loc);
  };
  // FGRocket binds these before it reads its thrust table, so a solid motor has them too.
  r.total_impulse = def("total-impulse", kRead);
  r.total_vac_impulse = def("total-vac-impulse", kRead);
  r.vac_thrust = def("vacuum-thrust_lbs", kRead);
  r.oxi_flow = def("oxi-flow-rate-pps", kRead);
  r.mixture_ratio_p = def("mixture-ratio", kReadWrite);
  r.isp_p = def("isp", kReadWrite);
  const Element* isp = el.child("isp");
  if (!isp) el.fail("a rocket engine needs <isp>");
  if (const Element* f = isp->child("function")) {
    const std::string saved = mc.fc.index_substitution;
    mc.fc.index_substitution = std::to_string(index);
    r.isp_fn = mc.fc.compile(*f);
    mc.fc.index_substitution = saved;
    r.isp_is_fn = true;
  } else {
    r.isp = isp->number();
  }
  r.buildup_time = el.child_number_in_or("builduptime", "", 0.0);
  e.max_throttle = el.child_number_in_or("maxthrottle", "", 1.0);
  e.min_throttle = el.child_number_in_or("minthrottle", "", 0.0);
  if (el.child("slfuelflowmax")) {
    r.sl_fuel_flow_max = el.child_number_in_or("slfuelflowmax", "LBS/SEC", 0.0);
    r.sl_oxi_flow_max = el.child_number_in_or("sloxiflowmax", "LBS/SEC", 0.0);
    r.prop_flow_max = r.sl_oxi_flow_max + r.sl_fuel_flow_max;
    r.mixture_ratio = r.sl_oxi_flow_max / r.sl_fuel_flow_max;
  } else if (el.child("propflowmax")) {
    r.prop_flow_max = el.child_number_in_or("propflowmax", "LBS/SEC", 0.0);
    r.mixture_ratio = el.child_number_in_or("mixtureratio", "", 0.0);
  }
  if (const Element* t = el.child("thrust_table")) {
    r.thrust_table = compile_internal_table(*t);
    r.solid = true;
    if (const Element* var = el.child("variation")) {
      r.thrust_variation = var->child_number_in_or("thrust", "", 0.0);
      r.total_isp_variation = var->child_number_in_or("total_isp", "", 0.0);
    }
  }
  mc.m.props.set_initial(r.isp_p, r.isp);
  mc.m.props.set_initial(r.mixture_ratio_p, r.mixture_ratio);
}

}  // namespace sortie
