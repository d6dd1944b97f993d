#include "libfdm/sim/fcs_linear.h"

#include <array>
#include <cmath>

namespace sortie {

namespace {

// Structurally non-zero: a property, or a non-zero constant.
bool nonzero(const FcsValue& x) { return !x.is_constant() || x.value != 0.0; }

bool is_filter(FcsKind k) {
  return k == FcsKind::kLag || k == FcsKind::kLeadLag || k == FcsKind::kWashout ||
         k == FcsKind::kSecondOrder;
}

bool is_sensor(FcsKind k) { return k >= FcsKind::kSensor && k <= FcsKind::kMagnetometer; }

// A filter's transfer function (n2 s^2 + n1 s + n0) / (d2 s^2 + d1 s + d0) of order `order` in
// observable canonical form: y = z1 + d u, z1' = -a1 z1 + z2 + b1 u, z2' = -a0 z1 + b0 u
// (order 2; order 1 without z2 and a1, b1). Order 0 (or a leading coefficient that is zero at
// run time) is the gain alone. Numerator terms above the order are dropped.
struct Realization {
  std::uint32_t order = 0;
  double d = 0, a1 = 0, a0 = 0, b1 = 0, b0 = 0, gain = 0;
};

Realization realize(const FcsComponent& c, const double* v) {
  auto k = [&](int i) { return c.c[i].get(v); };
  std::array<double, 6> t{};  // n2 n1 n0 d2 d1 d0
  switch (c.kind) {
    case FcsKind::kLag:
      t = {0, 0, k(1), 0, 1, k(1)};
      break;
    case FcsKind::kWashout:
      t = {0, 1, 0, 0, 1, k(1)};
      break;
    case FcsKind::kLeadLag:
      t = {0, k(1), k(2), 0, k(3), k(4)};
      break;
    default:
      t = {k(1), k(2), k(3), k(4), k(5), k(6)};
      break;
  }
  const auto [n2, n1, n0, d2, d1, d0] = t;
  Realization r;
  r.order = c.ncx;
  if (r.order == 2 && d2 != 0.0) {
    r.d = n2 / d2;
    r.a1 = d1 / d2;
    r.a0 = d0 / d2;
    r.b1 = n1 / d2 - r.d * r.a1;
    r.b0 = n0 / d2 - r.d * r.a0;
  } else if (r.order == 1 && d1 != 0.0) {
    r.d = n1 / d1;
    r.a0 = d0 / d1;
    r.b0 = n0 / d1 - r.d * r.a0;
  } else {
    r.order = 0;
    r.gain = d0 != 0.0 ? n0 / d0 : 0.0;
  }
  return r;
}

std::uint32_t filter_order(const FcsComponent& c) {
  switch (c.kind) {
    case FcsKind::kLag:
    case FcsKind::kWashout:
      return 1;
    case FcsKind::kLeadLag:
      return nonzero(c.c[3]) ? 1 : 0;
    default:
      return nonzero(c.c[4]) ? 2 : (nonzero(c.c[5]) ? 1 : 0);
  }
}

void zero_rates(const FcsComponent& c, FcsFrame& f) {
  for (std::uint32_t i = 0; i < c.ncx; ++i) f.cxdot[i] = 0.0;
}

void filter_linear(const FcsComponent& c, FcsFrame& f) {
  const double in = c.inputs[0].get(f.v);
  const Realization r = realize(c, f.v);
  double out;
  zero_rates(c, f);
  if (r.order == 2) {
    const double z1 = f.cx[0], z2 = f.cx[1];
    out = z1 + r.d * in;
    f.cxdot[0] = -r.a1 * z1 + z2 + r.b1 * in;
    f.cxdot[1] = -r.a0 * z1 + r.b0 * in;
  } else if (r.order == 1) {
    const double z = f.cx[0];
    out = z + r.d * in;
    f.cxdot[0] = -r.a0 * z + r.b0 * in;
  } else {
    out = r.gain * in;
  }
  fcs_set_output(c, f.v, fcs_clip(c, f.v, out));
}

void pid_linear(const FcsComponent& c, FcsFrame& f) {
  double* v = f.v;
  const double in = c.inputs[0].get(v);
  const double test = c.has_trigger ? c.trigger.get(v) : 0.0;
  double integral = c.ncx ? f.cx[0] : f.x[0];
  if (test < 0.0) integral = 0.0;
  if (c.ncx) f.cxdot[0] = std::fabs(test) < 0.000001 && test >= 0.0 ? c.c[1].get(v) * in : 0.0;
  const double dval = c.has_pvdot ? c.pvdot.get(v) : 0.0;
  const double kp = c.c[0].get(v), kd = c.c[2].get(v);
  const double out = c.standard ? kp * (in + integral + kd * dval) : kp * in + integral + kd * dval;
  fcs_set_output(c, v, fcs_clip(c, v, out));
}

void actuator_linear(const FcsComponent& c, FcsFrame& f) {
  double* v = f.v;
  const double* x = f.x;
  double in = c.inputs[0].get(v);
  if (v[c.fail_zero] != 0.0) in = 0.0;
  if (v[c.fail_hardover] != 0.0) in = in < 0.0 ? c.clip_min.get(v) : c.clip_max.get(v);
  double out = in;
  zero_rates(c, f);
  if (v[c.fail_stuck] != 0.0) {
    out = x[0];
  } else {
    if (c.ncx) {  // the lag; a rate limit is not reached by a small signal from rest
      f.cxdot[0] = c.lag.get(v) * (out - f.cx[0]);
      out = f.cx[0];
    }
    if (c.deadband_width != 0.0) {
      const double half = c.deadband_width / 2.0;
      out = out < -half ? out + half : (out > half ? out - half : 0.0);
    }
    if (c.hysteresis_width != 0.0 && x[5] != 0.0) {  // its memory x[1] held
      if (out > x[1])
        out = std::max(x[1], out - 0.5 * c.hysteresis_width);
      else if (out < x[1])
        out = std::min(x[1], out + 0.5 * c.hysteresis_width);
    }
    out += c.bias;
  }
  out = fcs_clip(c, v, out);
  if (c.clip) {
    const double hi = c.clip_max.get(v), lo = c.clip_min.get(v);
    v[c.saturated] = ((out >= hi && hi != 0) || (out <= lo && lo != 0)) ? 1.0 : 0.0;
  }
  fcs_set_output(c, v, out);
}

void sensor_linear(const FcsComponent& c, FcsFrame& f, double in) {
  double* v = f.v;
  double* x = f.x;
  zero_rates(c, f);
  if (v[c.fail_stuck] == 0.0) {
    double out = in;
    if (c.ncx) {
      f.cxdot[0] = c.sensor_lag * (in - f.cx[0]);
      out = f.cx[0];
    }
    out += x[2];  // the drift so far (no noise, no quantization)
    if (c.gain_num != 0.0) out *= c.gain_num;
    out += c.bias;
    if (v[c.fail_low] != 0.0) out = -HUGE_VAL;
    if (v[c.fail_high] != 0.0) out = HUGE_VAL;
    x[4] = fcs_clip(c, v, out);
  }
  if (c.quantized != kNoProp) v[c.quantized] = x[3];
  fcs_set_output(c, v, x[4]);
}

// The unit a property's name ends in (JSBSim's naming convention), "" when none.
std::string unit_of(const std::string& name) {
  static const std::pair<const char*, const char*> kSuffix[] = {
      {"-rad_sec", "rad/s"}, {"-deg_sec", "deg/s"}, {"-rps", "rad/s"}, {"-dps", "deg/s"},
      {"-rad", "rad"},       {"-deg", "deg"},       {"-fps", "ft/s"},  {"-ft", "ft"},
      {"-kts", "kt"},        {"-pct", "%"},         {"-lbs", "lbs"},   {"-psf", "psf"}};
  for (const auto& [suffix, unit] : kSuffix) {
    const std::string s = suffix;
    if (name.size() >= s.size() && name.compare(name.size() - s.size(), s.size(), s) == 0)
      return unit;
  }
  return "";
}

}  // namespace

std::uint32_t fcs_continuous_size(const FcsComponent& c) {
  if (is_filter(c.kind)) return filter_order(c);
  if (c.kind == FcsKind::kPid) return c.integrator != PidIntegrator::kNone ? 1 : 0;
  if (c.kind == FcsKind::kActuator) return c.has_lag ? 1 : 0;
  if (is_sensor(c.kind)) return c.sensor_lag != 0.0 ? 1 : 0;
  return 0;
}

void run_component_linear(const FcsComponent& c, FcsFrame& f) {
  if (is_filter(c.kind)) return filter_linear(c, f);
  switch (c.kind) {
    case FcsKind::kPid:
      return pid_linear(c, f);
    case FcsKind::kActuator:
      return actuator_linear(c, f);
    case FcsKind::kSensor:
      return sensor_linear(c, f, c.inputs[0].get(f.v));
    case FcsKind::kAccelerometer:
    case FcsKind::kGyro:
    case FcsKind::kMagnetometer:
      return sensor_linear(c, f, inertial_sensor_input(c, f));
    default:
      return run_component(c, f);  // kinematic and delays pass (f.linear()), the rest as kHold
  }
}

void fcs_continuous_from_discrete(const FcsComponent& c, const double* v, const double* x,
                                  double* cx) {
  if (c.ncx == 0) return;
  if (is_filter(c.kind)) {
    const Realization r = realize(c, v);
    cx[0] = 0.0;
    if (c.ncx == 2) cx[1] = 0.0;
    if (r.order == 0) return;
    if (x[0] != 0.0) {  // not run yet: the steady state for the current input
      const double u = c.inputs[0].get(v);
      cx[0] = r.a0 != 0.0 ? r.b0 * u / r.a0 : 0.0;
      if (r.order == 2) cx[1] = r.a1 * cx[0] - r.b1 * u;
      return;
    }
    const double u = x[2], y = x[4];
    cx[0] = y - r.d * u;
    if (r.order == 2) {
      const double z1dot = c.dt > 0.0 ? ((x[4] - x[5]) - r.d * (x[2] - x[3])) / c.dt : 0.0;
      cx[1] = z1dot + r.a1 * cx[0] - r.b1 * u;
    }
  } else if (c.kind == FcsKind::kPid) {
    cx[0] = std::isnan(v[c.init_value]) ? x[0] : v[c.init_value];
  } else if (c.kind == FcsKind::kActuator) {
    cx[0] = x[5] != 0.0 ? x[4] : c.inputs[0].get(v);
  } else {
    cx[0] = x[1];
  }
}

std::vector<FcsContinuousState> fcs_continuous_states(const Model& m, const State& s) {
  const SystemsModel& sm = m.systems;
  std::vector<FcsContinuousState> out;
  for (const FcsChannel& ch : sm.channels) {
    if (ch.execute != kNoProp && s.v[ch.execute] == 0.0) continue;
    for (std::uint32_t i = ch.first; i < ch.first + ch.count; ++i) {
      const FcsComponent& c = sm.components[i];
      if (c.ncx == 0) continue;
      std::string name = c.outputs.empty() ? c.name : m.props.info(c.outputs.back().id).name;
      std::string unit;
      for (const auto& t : c.outputs)
        if (unit.empty()) unit = unit_of(m.props.info(t.id).name);
      // An integrator's output is its integral; a PID's is not.
      const bool integral_only =
          c.kind == FcsKind::kPid && !nonzero(c.c[0]) && (!nonzero(c.c[2]) || !c.has_pvdot);
      if (c.kind == FcsKind::kPid && !integral_only) name += ":integral";
      out.push_back({name, unit, i, c.cxs});
      if (c.ncx == 2)
        out.push_back({name + ":x2", unit.empty() ? "1/s" : unit + "/s", i, c.cxs + 1});
    }
  }
  return out;
}

void fcs_enter_linear(const Model& m, State& s) {
  const SystemsModel& sm = m.systems;
  SystemsState& ss = s.systems;
  ss.cx.assign(sm.continuous_size, 0.0);
  ss.cxdot.assign(sm.continuous_size, 0.0);
  for (const auto& c : sm.components)
    fcs_continuous_from_discrete(c, s.v.data(), ss.x.data() + c.xs, ss.cx.data() + c.cxs);
  ss.linear = true;
}

}  // namespace sortie
