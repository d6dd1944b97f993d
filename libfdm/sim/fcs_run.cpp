#include "libfdm/sim/fcs_run.h"

#include <algorithm>
#include <cfloat>
#include <cmath>

namespace sortie {

namespace {

double constrain(double lo, double x, double hi) { return x < lo ? lo : (x > hi ? hi : x); }

bool equal_to_roundoff(double a, double b) {
  return std::fabs(a - b) <= 2.0 * DBL_EPSILON * std::max(std::fabs(a), std::fabs(b));
}

double gain_output(const FcsComponent& c, const double* v, double in) {
  const double g = c.gain.get(v);
  if (c.kind == FcsKind::kPureGain) return g * in;
  if (c.kind == FcsKind::kScheduledGain) {
    RngStream unused;
    return g * c.expr.eval(v, unused) * in;
  }
  double out;
  if (c.zero_centered) {
    if (in == 0.0)
      out = 0.0;
    else if (in > 0)
      out = (in / c.in_max) * c.out_max;
    else
      out = (in / c.in_min) * c.out_min;
  } else {
    out = c.out_min + ((in - c.in_min) / (c.in_max - c.in_min)) * (c.out_max - c.out_min);
  }
  return out * g;
}

double switch_output(const FcsComponent& c, const double* v) {
  double default_output = 0.0;
  for (const auto& t : c.tests) {
    if (t.is_default)
      default_output = t.value.get(v);
    else if (t.condition.eval(v))
      return t.value.get(v);
  }
  return default_output;
}

// FGKinemat: move the output towards the input through the detents at their rates.
double kinematic_output(const FcsComponent& c, const FcsFrame& f) {
  const double* v = f.v;
  const auto& det = c.detents;
  const std::size_t n = det.size();
  double in = c.inputs[0].get(v);
  if (c.scale) in *= det.back();
  double out = v[c.outputs[0].id];
  in = constrain(det.front(), in, det.back());
  if (f.trim() || f.linear()) return in;  // linear: a small step arrives at once
  if (f.hold()) return out;
  double dt0 = c.dt;
  while (dt0 > 0.0 && !equal_to_roundoff(in, out)) {
    std::size_t ind = 1;
    while (ind < n - 1 && (in < out ? det[ind] < out : det[ind] <= out)) ++ind;
    if (c.times[ind] <= 0.0) return in;
    const double rate = (det[ind] - det[ind - 1]) / c.times[ind];
    const double this_in = constrain(det[ind - 1], in, det[ind]);
    double this_dt = std::fabs((this_in - out) / rate);
    if (dt0 < this_dt) {
      this_dt = dt0;
      out += out < in ? this_dt * rate : -this_dt * rate;
    } else {
      out = this_in;
    }
    dt0 -= this_dt;
  }
  return out;
}

double deadband_output(const FcsComponent& c, const double* v) {
  const double in = c.inputs[0].get(v);
  const double half = 0.5 * c.c[0].get(v);
  if (in < -half) return (in + half) * c.gain_num;
  if (in > half) return (in - half) * c.gain_num;
  return 0.0;
}

double summer_output(const FcsComponent& c, const double* v) {
  double out = 0.0;
  for (const auto& in : c.inputs) out += in.get(v);
  return out + c.bias;
}

double function_output(const FcsComponent& c, FcsFrame& f) {
  double out = c.expr.eval(f.v, *f.rng);
  if (!c.inputs.empty()) out *= c.inputs[0].get(f.v);
  return out;
}

double switch_delayed(const FcsComponent& c, FcsFrame& f) {
  const double out = switch_output(c, f.v);
  return c.delay ? fcs_delay(c, f, out) : out;
}

}  // namespace

std::uint32_t fcs_state_size(FcsKind kind) {
  switch (kind) {
    case FcsKind::kPid:
      return 3;
    case FcsKind::kLag:
    case FcsKind::kLeadLag:
    case FcsKind::kWashout:
    case FcsKind::kSecondOrder:
    case FcsKind::kActuator:
    case FcsKind::kLinearActuator:
      return 6;
    case FcsKind::kSensor:
    case FcsKind::kAccelerometer:
    case FcsKind::kGyro:
    case FcsKind::kMagnetometer:
      return 5;
    default:
      return 0;
  }
}

double fcs_delay(const FcsComponent& c, FcsFrame& f, double out) {
  if (f.linear()) return out;  // the linear model drops the delay (docs/linearize.md)
  double* samples = f.buf + 1;
  const int n = c.delay;
  if (f.trim()) {
    std::fill(samples, samples + n, out);
    return out;
  }
  auto index = static_cast<int>(f.buf[0]);
  if (f.hold()) return n == 1 ? out : samples[(index + 1) % n];
  samples[index] = out;
  index = index == n - 1 ? 0 : index + 1;
  f.buf[0] = index;
  return samples[index];
}

double fcs_clip_range(const FcsComponent& c, const double* v, double out) {
  const double lo = c.clip_min.get(v), hi = c.clip_max.get(v);
  const double range = hi - lo;
  if (range < 0.0) return out;  // JSBSim ignores (and reports) a max below the min
  if (c.cyclic && range != 0.0) {
    double r = std::fmod(out - lo, range) + lo;
    if (r < lo) r += range;
    return r;
  }
  return constrain(lo, out, hi);
}

namespace {

// The stateless kinds: output, Clip(), SetOutput(). Each is its own function so that
// run_component is a bare dispatch (tail calls, no frame of its own).
template <double (*Output)(const FcsComponent&, FcsFrame&)>
[[gnu::noinline]] void run_stateless(const FcsComponent& c, FcsFrame& f) {
  fcs_set_output(c, f.v, fcs_clip(c, f.v, Output(c, f)));
}

double summer_f(const FcsComponent& c, FcsFrame& f) { return summer_output(c, f.v); }
double gain_f(const FcsComponent& c, FcsFrame& f) {
  return gain_output(c, f.v, c.inputs[0].get(f.v));
}
double kinematic_f(const FcsComponent& c, FcsFrame& f) { return kinematic_output(c, f); }
double deadband_f(const FcsComponent& c, FcsFrame& f) { return deadband_output(c, f.v); }
double angle_f(const FcsComponent& c, FcsFrame& f) { return angle_output(c, f.v, f.memo); }
double waypoint_f(const FcsComponent& c, FcsFrame& f) {
  return waypoint_output(c, *f.sm, f.v, f.memo);
}
double zero_f(const FcsComponent&, FcsFrame&) { return 0.0; }

}  // namespace

void run_component(const FcsComponent& c, FcsFrame& f) {
  switch (c.kind) {
    case FcsKind::kLag:
    case FcsKind::kLeadLag:
    case FcsKind::kWashout:
    case FcsKind::kSecondOrder:
      return run_filter(c, f);
    case FcsKind::kPid:
      return run_pid(c, f);
    case FcsKind::kActuator:
      return run_actuator(c, f);
    case FcsKind::kSensor:
      return run_sensor(c, f, c.inputs[0].get(f.v));
    case FcsKind::kAccelerometer:
    case FcsKind::kGyro:
    case FcsKind::kMagnetometer:
      return run_sensor(c, f, inertial_sensor_input(c, f));
    case FcsKind::kDistributor:
      return run_distributor(c, f);
    case FcsKind::kLinearActuator:
      return run_linear_actuator(c, f);
    case FcsKind::kSummer:
      return run_stateless<summer_f>(c, f);
    case FcsKind::kPureGain:
    case FcsKind::kScheduledGain:
    case FcsKind::kAeroScale:
      return run_stateless<gain_f>(c, f);
    case FcsKind::kSwitch:
      return run_stateless<switch_delayed>(c, f);
    case FcsKind::kKinematic:
      return run_stateless<kinematic_f>(c, f);
    case FcsKind::kDeadband:
      return run_stateless<deadband_f>(c, f);
    case FcsKind::kFunction:
      return run_stateless<function_output>(c, f);
    case FcsKind::kAngle:
      return run_stateless<angle_f>(c, f);
    case FcsKind::kWaypointHeading:
    case FcsKind::kWaypointDistance:
      return run_stateless<waypoint_f>(c, f);
    default:
      return run_stateless<zero_f>(c, f);
  }
}

}  // namespace sortie
