// The stateful components' parameters: filters, pid/integrator, actuator, sensor, and the
// geometric ones (angle, waypoint).
#include <cmath>
#include <numbers>

#include "libfdm/sim/fcs_load.h"

namespace sortie {

namespace {

constexpr double kDegToRad = 0.017453293;  // the constant FGAngles/FGWaypoint use

void need_input(const Element& el, const FcsComponent& c) {
  if (c.inputs.empty()) el.fail("<" + el.name + " name=\"" + c.name + "\"> needs an <input>");
}

std::string base_name(const FcsComponent& c) { return FcsLoader::property_name(c.name); }

double number_or(const Element& el, const char* child, double fallback) {
  const Element* e = el.child(child);
  return e ? e->number() : fallback;
}

}  // namespace

void FcsLoader::filter(const Element& el, FcsComponent& c) const {
  need_input(el, c);
  int needed = 1;
  if (c.kind == FcsKind::kLeadLag) needed = 4;
  if (c.kind == FcsKind::kSecondOrder) needed = 6;
  for (int i = 1; i <= 6; ++i) {
    const std::string tag = "c" + std::to_string(i);
    const Element* e = el.child(tag);
    if (!e) {
      if (i <= needed) el.fail("<" + el.name + "> needs <" + tag + ">");
      continue;
    }
    c.c[i] = value(*e);
    c.dynamic = c.dynamic || !c.c[i].is_constant();
  }
}

void FcsLoader::pid(const Element& el, FcsComponent& c, bool integrator) const {
  need_input(el, c);
  c.standard = el.attr_or("type", "") == "standard";
  c.c[0] = c.c[1] = c.c[2] = FcsValue{};
  if (const Element* kp = el.child("kp")) c.c[0] = value(*kp);
  const Element* ki = el.child(integrator ? "c1" : "ki");
  if (integrator && !ki) el.fail("<integrator> needs <c1>");
  if (ki) {
    const std::string t = ki->attr_or("type", integrator ? "trap" : "");
    c.integrator = t == "rect"   ? PidIntegrator::kRect
                   : t == "trap" ? PidIntegrator::kTrap
                   : t == "ab3"  ? PidIntegrator::kAb3
                                 : PidIntegrator::kAb2;
    c.c[1] = value(*ki);
  }
  if (const Element* kd = el.child("kd")) c.c[2] = value(*kd);
  if (const Element* pv = el.child("pvdot")) {
    c.pvdot = value(*pv);
    c.has_pvdot = true;
  }
  if (const Element* tr = el.child("trigger")) {
    c.trigger = value(*tr);
    c.has_trigger = true;
  }
  c.init_value = m.props.define(base_name(c) + "/initial-integrator-value", kWrite, 0.0, el.loc);
  m.props.set_initial(c.init_value, std::nan(""));
}

void FcsLoader::actuator(const Element& el, FcsComponent& c) const {
  need_input(el, c);
  c.deadband_width = number_or(el, "deadband_width", 0.0);
  c.hysteresis_width = number_or(el, "hysteresis_width", 0.0);
  for (const Element* r : el.children_named("rate_limit")) {
    const FcsValue lim = value(*r);
    const std::string sense = r->attr_or("sense", "");
    const bool incr = !r->has_attr("sense") || sense.substr(0, 4) == "incr";
    const bool decr = !r->has_attr("sense") || sense.substr(0, 4) == "decr";
    if (!incr && !decr) r->fail("unknown <rate_limit sense=\"" + sense + "\"> (incr or decr)");
    if (incr) c.rate_incr = lim, c.has_rate_incr = true;
    if (decr) c.rate_decr = lim, c.has_rate_decr = true;
  }
  c.bias = number_or(el, "bias", 0.0);
  if (const Element* lag = el.child("lag")) {
    c.lag = value(*lag);
    c.has_lag = true;
  }
  const std::string b = base_name(c);
  c.fail_zero = m.props.define(b + "/malfunction/fail_zero", kReadWrite, 0.0, el.loc);
  c.fail_hardover = m.props.define(b + "/malfunction/fail_hardover", kReadWrite, 0.0, el.loc);
  c.fail_stuck = m.props.define(b + "/malfunction/fail_stuck", kReadWrite, 0.0, el.loc);
  c.saturated = m.props.define(b + "/saturated", kRead, 0.0, el.loc);
}

void FcsLoader::sensor(const Element& el, FcsComponent& c) const {
  need_input(el, c);
  if (const Element* q = el.child("quantization")) {
    c.bits = static_cast<int>(number_or(*q, "bits", 0.0));
    if (c.bits < 0 || c.bits > 30) q->fail("<bits> must be between 0 and 30");
    c.q_min = number_or(*q, "min", 0.0);
    c.q_max = number_or(*q, "max", 0.0);
    c.granularity = (c.q_max - c.q_min) / static_cast<double>(1 << c.bits);
    const std::string qn = q->attr_or("name", "");
    if (!qn.empty() && qn.find('/') == std::string::npos)
      c.quantized = m.props.define(property_name(qn), kRead, 0.0, q->loc);
  }
  c.bias = number_or(el, "bias", 0.0);
  c.gain_num = number_or(el, "gain", 0.0);
  c.drift_rate = number_or(el, "drift_rate", 0.0);
  c.sensor_lag = number_or(el, "lag", 0.0);
  if (const Element* n = el.child("noise")) {
    c.noise = n->number();
    const std::string var = n->attr_or("variation", "PERCENT");
    const std::string dist = n->attr_or("distribution", "UNIFORM");
    if (var != "PERCENT" && var != "ABSOLUTE")
      n->fail("unknown noise variation=\"" + var + "\" (PERCENT or ABSOLUTE)");
    if (dist != "UNIFORM" && dist != "GAUSSIAN")
      n->fail("unknown noise distribution=\"" + dist + "\" (UNIFORM or GAUSSIAN)");
    c.noise_percent = var == "PERCENT";
    c.noise_gaussian = dist == "GAUSSIAN";
  }
  const std::string b = base_name(c);
  c.fail_low = m.props.define(b + "/malfunction/fail_low", kReadWrite, 0.0, el.loc);
  c.fail_high = m.props.define(b + "/malfunction/fail_high", kReadWrite, 0.0, el.loc);
  c.fail_stuck = m.props.define(b + "/malfunction/fail_stuck", kReadWrite, 0.0, el.loc);
  c.random_seed = m.props.define(b + "/randomseed", kReadWrite, 0.0, el.loc);
  c.rng = m.systems.sensor_count++;
}

void FcsLoader::angle(const Element& el, FcsComponent& c) const {
  auto angle_in = [&](const char* tag, FcsValue& v, double& unit) {
    const Element* e = el.child(tag);
    if (!e) el.fail("<angle> needs <" + std::string(tag) + ">");
    v = value(*e);
    unit = e->attr_or("unit", "") == "DEG" ? kDegToRad : 1.0;
  };
  angle_in("target_angle", c.a2, c.u2);
  angle_in("source_angle", c.a1, c.u1);
  const std::string unit = el.attr_or("unit", "RAD");
  if (unit != "DEG" && unit != "RAD") el.fail("unknown unit=\"" + unit + "\" (DEG or RAD)");
  c.out_scale = unit == "DEG" ? 180.0 / std::numbers::pi : 1.0;
}

void FcsLoader::waypoint(const Element& el, FcsComponent& c) const {
  auto coord = [&](const char* tag, FcsValue& v, double& unit) {
    const Element* e = el.child(tag);
    if (!e) el.fail("<" + el.name + "> needs <" + std::string(tag) + ">");
    v = value(*e);
    unit = e->attr_or("unit", "") == "DEG" ? kDegToRad : 1.0;
  };
  coord("target_latitude", c.a1, c.u1);
  coord("target_longitude", c.a2, c.u2);
  coord("source_latitude", c.a3, c.u3);
  coord("source_longitude", c.a4, c.u4);
  const bool heading = c.kind == FcsKind::kWaypointHeading;
  const std::string unit = el.attr_or("unit", heading ? "RAD" : "FT");
  if (heading && unit != "DEG" && unit != "RAD")
    el.fail("unknown unit=\"" + unit + "\" in <waypoint_heading> (DEG or RAD)");
  if (!heading && unit != "FT" && unit != "M")
    el.fail("unknown unit=\"" + unit + "\" in <waypoint_distance> (FT or M)");
  c.out_scale = unit == "DEG" ? 180.0 / std::numbers::pi : (unit == "M" ? 0.3048 : 1.0);
}

}  // namespace sortie
