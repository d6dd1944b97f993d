#include <algorithm>
#include <cmath>

#include "libfdm/sim/fcs_run.h"
#include "libfdm/sim/stages.h"

namespace sortie {

namespace {

// FGFCS::Run's "safe mode": engine positions follow their commands unless a component
// overrides them later in the frame.
void engine_positions(const SystemsModel& sm, double* v) {
  for (const auto& e : sm.engines) {
    v[e.throttle_pos] = v[e.throttle_cmd];
    v[e.mixture_pos] = v[e.mixture_cmd];
    v[e.advance_pos] = v[e.advance_cmd];
    v[e.feather_pos] = v[e.feather_cmd];
  }
}

// A sensor's randomseed property was written: the sensor draws from its own new stream.
void rekey_sensor(const FcsComponent& c, const double* v, SystemsState& ss) {
  const double seed = v[c.random_seed];
  if (seed == ss.seed_seen[c.rng]) return;
  ss.seed_seen[c.rng] = seed;
  ss.rng[c.rng] =
      RngStream{stream_key(static_cast<std::uint64_t>(static_cast<long long>(seed)), 0, c.name), 0};
}

void run_one(const Model& m, const FcsComponent& c, State& s, Discrete mode) {
  SystemsState& ss = s.systems;
  FcsFrame f;
  f.v = s.v.data();
  f.mode = mode;
  f.sm = &m.systems;
  f.m = &m;
  f.st = &s;
  f.rng = &s.rng;
  const std::uint32_t n = fcs_state_size(c.kind);
  double scratch[8];
  f.x = ss.x.data() + c.xs;
  f.buf = f.x + n;
  RngStream rng_copy;
  if (n != 0 && c.kind >= FcsKind::kSensor && c.kind <= FcsKind::kMagnetometer) {
    if (mode != Discrete::kHold) rekey_sensor(c, f.v, ss);
    f.rng = &ss.rng[c.rng];
  }
  if (mode == Discrete::kHold) {
    std::copy(f.x, f.x + n, scratch);
    f.x = scratch;
    rng_copy = *f.rng;
    f.rng = &rng_copy;
  }
  run_component(c, f);
}

}  // namespace

void run_systems(const Model& m, State& s, Discrete mode) {
  const SystemsModel& sm = m.systems;
  SystemsState& ss = s.systems;
  double* v = s.v.data();
  const double dt = s.integration_suspended ? 0.0 : s.dt;
  const bool trim = mode == Discrete::kSteady;
  engine_positions(sm, v);
  for (std::size_t i = 0; i < sm.channels.size(); ++i) {
    const FcsChannel& ch = sm.channels[i];
    if (ch.execute != kNoProp && v[ch.execute] == 0.0) continue;
    int& count = ss.exec_count[i];
    if (dt != 0.0 && mode == Discrete::kAdvance) {
      if (count >= ch.rate) count = 0;
      ++count;
    }
    if (!trim && count < ch.rate) continue;
    if (sm.channel_dt != kNoProp) v[sm.channel_dt] = dt * ch.rate;
    for (std::uint32_t k = ch.first; k < ch.first + ch.count; ++k)
      run_one(m, sm.components[k], s, mode);
  }
  if (sm.channel_dt != kNoProp) v[sm.channel_dt] = dt;
}

void init_systems(Model& m, State& s) {
  SystemsModel& sm = m.systems;
  std::uint32_t size = 0;
  for (auto& c : sm.components) {
    c.dt = s.dt * c.rate;
    if (c.delay_is_time && c.delay_time > 0.0)
      c.delay = c.dt > 0.0 ? static_cast<int>(static_cast<unsigned>(c.delay_time / c.dt)) : 0;
    c.xs = size;
    size += fcs_state_size(c.kind) + (c.delay > 0 ? 1 + static_cast<std::uint32_t>(c.delay) : 0);
  }
  sm.state_size = size;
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
    ss.rng[c.rng] = RngStream{
        stream_key(static_cast<std::uint64_t>(static_cast<long long>(seed)), 0, c.name), 0};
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
      v[p] = 0.0;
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
