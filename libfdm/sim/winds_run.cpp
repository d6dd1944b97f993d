#include <cmath>
#include <cstdint>
#include <numbers>

#include "libfdm/model/turbulence.h"
#include "libfdm/sim/winds.h"

namespace sortie {

namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr double kRadToDeg = 180.0 / std::numbers::pi;

// JSBSim's FGWinds::SetWindspeed: keeps the direction psiw, drops the vertical component;
// from still air the wind starts northward and psiw becomes 0.
void set_windspeed(const CoreSlots& k, std::vector<double>& v, WindsState& w, double speed) {
  const Vector3d wind = get3(v, k.wind_north, k.wind_east, k.wind_down);
  if (wind.norm() == 0.0) {
    w.psiw = 0.0;
    v[k.wind_north] = speed;
  } else {
    set3(v, k.wind_north, k.wind_east, k.wind_down,
         Vector3d(speed * std::cos(w.psiw), speed * std::sin(w.psiw), 0.0));
  }
}

// Writes to wind-mag-fps and psiw-rad act on the wind vector (JSBSim's setters). Both written
// in one frame: the speed is applied first, then the direction.
void apply_wind_setters(const CoreSlots& k, std::vector<double>& v, WindsState& w) {
  const bool new_mag = v[k.wind_mag] != w.wind_mag;
  const bool new_psi = v[k.psiw] != w.psiw;
  const double psi = v[k.psiw];
  if (new_mag) set_windspeed(k, v, w, v[k.wind_mag]);
  if (new_psi) {
    const double mag = get3(v, k.wind_north, k.wind_east, k.wind_down).norm();
    w.psiw = psi;
    set_windspeed(k, v, w, mag);
  }
}

std::uint64_t seed_bits(double seed) {
  if (!std::isfinite(seed)) return 0;
  return static_cast<std::uint64_t>(static_cast<std::int64_t>(seed));
}

// The turbulence stream follows the seed in effect: atmosphere/randomseed once it has been
// written (JSBSim then gives the winds their own generator), simulation/randomseed before.
void key_stream(const CoreSlots& k, std::vector<double>& v, WindsState& w, std::uint64_t run) {
  if (v[k.atm_randomseed] != w.seed_shown) w.own_seed = true;
  const double seed = w.own_seed ? v[k.atm_randomseed] : v[k.sim_randomseed];
  if (!w.keyed || seed != w.keyed_seed || run != w.keyed_run) {
    w.rng = RngStream{stream_key(seed_bits(seed), run, "atmosphere/turbulence"), 0};
    w.keyed = true;
    w.keyed_seed = seed;
    w.keyed_run = run;
  }
  v[k.atm_randomseed] = w.seed_shown = seed;
}

void set_turbulence(const CoreSlots& k, std::vector<double>& v, const Vector3d& ned,
                    const Vector3d& pqr) {
  set3(v, k.turb_north, k.turb_east, k.turb_down, ned);
  set3(v, k.p_turb, k.q_turb, k.r_turb, pqr);
}

// Milspec and Tustin (MIL-F-8785C Dryden). False when off (severity 0 or no airspeed).
bool dryden(const CoreSlots& k, const Frames& f, State& s, TurbType type, double dt) {
  auto& v = s.v;
  WindsState& w = s.winds;
  const int severity = static_cast<int>(v[k.milspec_severity]);
  v[k.milspec_severity] = severity;
  const double V = v[k.vt];
  if (severity == 0 || V == 0.0) {
    set_turbulence(k, v, Vector3d::Zero(), Vector3d::Zero());
    return false;
  }
  if (dt > 0.0) {
    const DrydenScales sc = dryden_scales(v[k.h_sl], severity, v[k.milspec_w20]);
    DrydenNoise nu;
    nu.u = w.rng.normal();
    nu.v = w.rng.normal();
    nu.w = w.rng.normal();
    nu.p = w.rng.normal();
    dryden_step(type, sc, V, v[k.bw], dt, nu, w.dryden);
  }
  // Rotated by the wind azimuth exactly as JSBSim does (its matrix is the transpose of a
  // rotation of the along-wind axis onto psiw; kept for parity).
  const DrydenFilter& d = w.dryden;
  const double c = std::cos(w.psiw), sn = std::sin(w.psiw);
  const Vector3d ned(c * d.u1 + sn * d.v1, -sn * d.u1 + c * d.v1, d.w1);
  const Vector3d pqr_local(c * d.p1 + sn * d.q1, -sn * d.p1 + c * d.q1, d.r1);
  set_turbulence(k, v, ned, f.Tl2b * pqr_local);
  return true;
}

// Culp's model. False when its gain is 0 (outputs then stay as they were).
bool culp(const CoreSlots& k, State& s) {
  auto& v = s.v;
  v[k.p_turb] = 0.0;  // JSBSim's wind_from_clockwise
  CulpInputs in;
  in.time = v[k.sim_time];
  in.gain = v[k.turb_gain];
  in.rate_hz = v[k.turb_rate];
  in.rhythmicity = v[k.turb_rhythmicity];
  in.h_agl_ft = v[k.h_agl];
  in.span_ft = v[k.bw];
  const auto out = culp_step(in, s.winds.culp, s.winds.rng);
  if (!out) return false;
  v[k.turb_gain] = in.gain;
  v[k.turb_rate] = in.rate_hz;
  v[k.turb_rhythmicity] = in.rhythmicity;
  set3(v, k.turb_north, k.turb_east, k.turb_down, Vector3d(out->north, out->east, out->down));
  v[k.p_turb] += out->p;
  return true;
}

void turbulence(const CoreSlots& k, const Frames& f, State& s, double dt) {
  auto& v = s.v;
  const int code = static_cast<int>(v[k.turb_type]);
  v[k.turb_type] = code;
  bool ran = true;
  switch (code) {
    case static_cast<int>(TurbType::kNone):
      set3(v, k.turb_north, k.turb_east, k.turb_down, Vector3d::Zero());
      return;
    case static_cast<int>(TurbType::kCulp):
      ran = culp(k, s);
      break;
    case static_cast<int>(TurbType::kMilspec):
      ran = dryden(k, f, s, TurbType::kMilspec, dt);
      break;
    case static_cast<int>(TurbType::kTustin):
      ran = dryden(k, f, s, TurbType::kTustin, dt);
      break;
    default:  // kStandard (and unknown codes): the user's turb-*-fps as written
      break;
  }
  if (ran) v[k.turb_dir] = std::atan2(v[k.turb_east], v[k.turb_north]) * kRadToDeg;
}

// The previous evaluation's wind-to-body matrix, from its alpha and beta.
Matrix3d previous_tw2b(const CoreSlots& k, const std::vector<double>& v) {
  const double ca = std::cos(v[k.alpha]), sa = std::sin(v[k.alpha]);
  const double cb = std::cos(v[k.beta]), sb = std::sin(v[k.beta]);
  Matrix3d t;
  t << ca * cb, -ca * sb, -sa, sb, cb, 0.0, sa * cb, -sa * sb, ca;
  return t;
}

// JSBSim's FGWinds::CosineGust: the direction is resolved into NED once, when the gust starts.
void cosine_gust(const CoreSlots& k, const Frames& f, std::vector<double>& v, WindsState& w,
                 double dt) {
  const double startup = v[k.gust_startup], steady = v[k.gust_steady], end = v[k.gust_end];
  const double factor = cosine_gust_factor(startup, steady, end, w.gust_elapsed);
  Vector3d dir = get3(v, k.gust_x, k.gust_y, k.gust_z);
  if (dir.norm() != 0.0) dir.normalize();
  if (w.gust_dir_ned.norm() == 0.0) {
    switch (static_cast<int>(v[k.gust_frame])) {
      case 1:  // body
        w.gust_dir_ned = f.Tb2l * dir;
        break;
      case 2:  // wind
        w.gust_dir_ned = f.Tb2l * (previous_tw2b(k, v) * dir);
        break;
      case 3:  // local (NED)
        w.gust_dir_ned = dir;
        break;
      default:
        break;
    }
  }
  w.cosine_gust_ned = factor * v[k.gust_magnitude] * w.gust_dir_ned;
  w.gust_elapsed += dt;
  if (w.gust_elapsed > startup + steady + end) {
    v[k.gust_start] = 0.0;
    w.gust_elapsed = 0.0;
    w.gust_dir_ned.setZero();
    w.cosine_gust_ned.setZero();
  }
}

}  // namespace

void set_winds_defaults(PropertyRegistry& props, const CoreSlots& k) {
  props.set_initial(k.turb_type, static_cast<double>(TurbType::kMilspec));
  props.set_initial(k.turb_gain, 1.0);
  props.set_initial(k.turb_rate, 10.0);
  props.set_initial(k.turb_rhythmicity, 0.1);
  props.set_initial(k.gust_startup, 2.0);
  props.set_initial(k.gust_steady, 4.0);
  props.set_initial(k.gust_end, 2.0);
  props.set_initial(k.gust_magnitude, 1.0);
  props.set_initial(k.gust_frame, 3.0);
}

void run_winds(const Model& m, const Frames& f, State& s, Discrete mode) {
  const CoreSlots& k = m.s;
  auto& v = s.v;
  WindsState& w = s.winds;
  apply_wind_setters(k, v, w);
  key_stream(k, v, w, s.stream_run);
  if (mode == Discrete::kAdvance) {
    const double dt = s.integration_suspended ? 0.0 : s.dt;
    turbulence(k, f, s, dt);
    if (v[k.gust_start] != 0.0) cosine_gust(k, f, v, w, dt);
  }
  const Vector3d wind = get3(v, k.wind_north, k.wind_east, k.wind_down);
  const Vector3d turb = get3(v, k.turb_north, k.turb_east, k.turb_down);
  const Vector3d total =
      wind + get3(v, k.gust_north, k.gust_east, k.gust_down) + w.cosine_gust_ned + turb;
  set3(v, k.total_wind_north, k.total_wind_east, k.total_wind_down, total);
  // psiw follows the wind only while it has a north component (as in JSBSim's Run).
  if (wind[0] != 0.0) w.psiw = std::atan2(wind[1], wind[0]);
  if (w.psiw < 0.0) w.psiw += kTwoPi;
  v[k.psiw] = w.psiw;
  v[k.wind_mag] = w.wind_mag = wind.norm();
  v[k.turb_mag] = turb.norm();
}

void reset_winds(const Model& m, State& s) {
  const CoreSlots& k = m.s;
  auto& v = s.v;
  WindsState& w = s.winds;
  w.psiw = 0.0;
  v[k.psiw] = 0.0;
  w.dryden = DrydenFilter{};
  w.gust_elapsed = 0.0;
  w.cosine_gust_ned.setZero();
  v[k.gust_start] = 0.0;
  set3(v, k.gust_north, k.gust_east, k.gust_down, Vector3d::Zero());
  set3(v, k.turb_north, k.turb_east, k.turb_down, Vector3d::Zero());
}

}  // namespace sortie
