#include <algorithm>
#include <cmath>
#include <string>

#include "libfdm/sim/fcs_linear.h"
#include "libfdm/sim/fcs_run.h"
#include "libfdm/sim/stages.h"

namespace sortie {

namespace {

// FGFCS::Run's "safe mode": engine positions follow their commands unless a component
// overrides them later in the frame.
void engine_positions(const SystemsModel& sm, double* v) {
  auto follow = [v](PropId pos, PropId cmd) {
    if (pos != kNoProp && cmd != kNoProp) v[pos] = v[cmd];
  };
  for (const auto& e : sm.engines) {
    follow(e.throttle_pos, e.throttle_cmd);
    follow(e.mixture_pos, e.mixture_cmd);
    follow(e.advance_pos, e.advance_cmd);
    follow(e.feather_pos, e.feather_cmd);
  }
}

// When the propulsion loader defined the per-engine controls itself rather than through
// add_engine_controls(), find them by name (load time only).
void find_engine_controls(Model& m) {
  if (!m.systems.engines.empty()) return;
  for (int n = 0; n < 64; ++n) {
    const std::string idx = n == 0 ? "" : "[" + std::to_string(n) + "]";
    auto get = [&](const char* base) {
      auto id = m.props.find(std::string(base) + idx);
      return id ? *id : kNoProp;
    };
    EngineControls e{get("fcs/throttle-cmd-norm"), get("fcs/throttle-pos-norm"),
                     get("fcs/mixture-cmd-norm"),  get("fcs/mixture-pos-norm"),
                     get("fcs/advance-cmd-norm"),  get("fcs/advance-pos-norm"),
                     get("fcs/feather-cmd-norm"),  get("fcs/feather-pos-norm")};
    if (e.throttle_cmd == kNoProp) break;
    m.systems.engines.push_back(e);
  }
}

RngStream sensor_stream(double seed, std::uint64_t run, const std::string& name) {
  return RngStream{stream_key(static_cast<std::uint64_t>(static_cast<long long>(seed)), run, name),
                   0};
}

// A sensor's randomseed property was written: the sensor draws from its own new stream.
void rekey_sensor(const FcsComponent& c, const double* v, SystemsState& ss) {
  const double seed = v[c.random_seed];
  if (seed == ss.seed_seen[c.rng]) return;
  ss.seed_seen[c.rng] = seed;
  ss.rng[c.rng] = sensor_stream(seed, ss.keyed_run, c.name);
}

// A campaign set State::stream_run for a new run: every sensor restarts its stream for it.
void rekey_run(const SystemsModel& sm, State& s) {
  SystemsState& ss = s.systems;
  ss.keyed_run = s.stream_run;
  for (const auto& c : sm.components)
    if (c.random_seed != kNoProp) {
      ss.seed_seen[c.rng] = s.v[c.random_seed];
      ss.rng[c.rng] = sensor_stream(s.v[c.random_seed], s.stream_run, c.name);
    }
}

// A sensor with its own random stream (the noisy kinds that keep state).
bool is_sensor(const FcsComponent& c) {
  return c.kind >= FcsKind::kSensor && c.kind <= FcsKind::kMagnetometer && c.nx != 0;
}

// `f` carries the fields common to all components of this evaluation; the component's own
// state pointers and stream are set here.
void run_one(const FcsComponent& c, State& s, Discrete mode, FcsFrame& f) {
  SystemsState& ss = s.systems;
  f.rng = &s.rng;
  const std::uint32_t n = c.nx;
  f.x = ss.x.data() + c.xs;
  f.buf = f.x + n;
  if (is_sensor(c)) {
    if (mode != Discrete::kHold) rekey_sensor(c, f.v, ss);
    f.rng = &ss.rng[c.rng];
  }
  if (mode != Discrete::kHold) return run_component(c, f);
  double scratch[8];
  std::copy(f.x, f.x + n, scratch);
  f.x = scratch;
  RngStream rng_copy = *f.rng;
  f.rng = &rng_copy;
  if (!ss.linear) return run_component(c, f);
  f.lin = true;
  f.cx = ss.cx.data() + c.cxs;
  f.cxdot = ss.cxdot.data() + c.cxs;
  run_component_linear(c, f);
}

}  // namespace

void run_systems(const Model& m, State& s, Discrete mode) {
  const SystemsModel& sm = m.systems;
  SystemsState& ss = s.systems;
  double* v = s.v.data();
  const double dt = s.integration_suspended ? 0.0 : s.dt;
  const bool trim = mode == Discrete::kSteady;
  // The continuous-time form (linearization) runs every channel: execrate is a sampling rate.
  const bool every = trim || (mode == Discrete::kHold && ss.linear);
  engine_positions(sm, v);
  if (ss.keyed_run != s.stream_run && mode != Discrete::kHold) rekey_run(sm, s);
  double* const x0 = ss.x.data();
  FcsFrame f;
  f.v = v;
  f.mode = mode;
  f.sm = &sm;
  f.m = &m;
  f.st = &s;
  f.memo = &ss.memo;
  for (std::size_t i = 0; i < sm.channels.size(); ++i) {
    const FcsChannel& ch = sm.channels[i];
    if (ch.execute != kNoProp && v[ch.execute] == 0.0) continue;
    int& count = ss.exec_count[i];
    if (dt != 0.0 && mode == Discrete::kAdvance) {
      if (count >= ch.rate) count = 0;
      ++count;
    }
    if (!every && count < ch.rate) continue;
    if (sm.channel_dt != kNoProp) v[sm.channel_dt] = dt * ch.rate;
    const FcsComponent* c = sm.components.data() + ch.first;
    const FcsComponent* const end = c + ch.count;
    if (mode == Discrete::kHold) {
      for (; c != end; ++c) run_one(*c, s, mode, f);
      continue;
    }
    for (; c != end; ++c) {  // run_one outside kHold, with the loop's invariants hoisted
      f.x = x0 + c->xs;
      f.buf = f.x + c->nx;
      f.rng = &s.rng;
      if (is_sensor(*c)) {
        rekey_sensor(*c, v, ss);
        f.rng = &ss.rng[c->rng];
      }
      run_component(*c, f);
    }
  }
  if (sm.channel_dt != kNoProp) v[sm.channel_dt] = dt;
}

void init_systems(Model& m, State& s) {
  find_engine_controls(m);
  SystemsModel& sm = m.systems;
  std::uint32_t size = 0, continuous = 0;
  for (auto& c : sm.components) {
    c.cxs = continuous;
    c.ncx = fcs_continuous_size(c);
    continuous += c.ncx;
    c.dt = s.dt * c.rate;
    if (c.delay_is_time && c.delay_time > 0.0)
      c.delay = c.dt > 0.0 ? static_cast<int>(static_cast<unsigned>(c.delay_time / c.dt)) : 0;
    c.xs = size;
    c.nx = fcs_state_size(c.kind);
    const bool single =
        c.outputs.size() == 1 && c.outputs[0].twin == kNoProp && c.outputs[0].mag == kNoProp;
    c.single_output = single ? c.outputs[0].id : kNoProp;
    size += c.nx + (c.delay > 0 ? 1 + static_cast<std::uint32_t>(c.delay) : 0);
  }
  sm.state_size = size;
  sm.continuous_size = continuous;
  SystemsState& ss = s.systems;
  ss.x.assign(size, 0.0);
  ss.exec_count.assign(sm.channels.size(), 0);
  ss.rng.assign(sm.sensor_count, RngStream{});
  ss.seed_seen.assign(sm.sensor_count, std::nan(""));
  const double seed = m.s.sim_randomseed != kNoProp ? s.v[m.s.sim_randomseed] : 0.0;
  for (const auto& c : sm.components) {
    if (c.random_seed == kNoProp) continue;
    s.v[c.random_seed] = seed;
    ss.seed_seen[c.rng] = seed;
    ss.rng[c.rng] = sensor_stream(seed, ss.keyed_run, c.name);
  }
  reset_systems(m, s);
  // A switch with a delay starts its buffer at a numeric default (FGSwitch's constructor).
  for (const auto& c : sm.components) {
    if (c.kind != FcsKind::kSwitch || c.delay <= 0 || c.tests.empty()) continue;
    const auto& d = c.tests.front();
    if (!d.is_default || !d.value.is_constant()) continue;
    double* samples = ss.x.data() + c.xs + 1;
    std::fill(samples, samples + c.delay - 1, d.value.value);
  }
}

void reset_systems(const Model& m, State& s) {
  const SystemsModel& sm = m.systems;
  SystemsState& ss = s.systems;
  double* v = s.v.data();
  for (const auto& e : sm.engines)
    for (PropId p : {e.throttle_cmd, e.throttle_pos, e.mixture_cmd, e.mixture_pos, e.advance_pos,
                     e.feather_pos})
      if (p != kNoProp) v[p] = 0.0;
  for (PropId p : sm.reset_props) v[p] = 0.0;
  for (const auto& c : sm.components) {
    double* x = ss.x.data() + c.xs;
    const std::uint32_t n = fcs_state_size(c.kind);
    double* buf = x + n;
    if (c.delay > 0) std::fill(buf, buf + 1 + c.delay, 0.0);
    switch (c.kind) {
      case FcsKind::kLag:
      case FcsKind::kLeadLag:
      case FcsKind::kWashout:
      case FcsKind::kSecondOrder:
        x[0] = 1.0;  // Initialize
        x[1] = 0.0;  // Input (the other past values are overwritten on the first run)
        break;
      case FcsKind::kPid:
        x[0] = x[1] = x[2] = 0.0;
        break;
      case FcsKind::kActuator:
        std::fill(x, x + 5, 0.0);  // JSBSim keeps `initialized`
        break;
      case FcsKind::kSensor:
        x[0] = x[1] = x[4] = 0.0;  // drift and the quantized count survive a reset
        break;
      default:
        break;
    }
  }
  for (std::size_t i = 0; i < sm.channels.size(); ++i) ss.exec_count[i] = sm.channels[i].rate;
}

}  // namespace sortie
