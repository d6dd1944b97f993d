// Velocity, airspeed, angle and wind semantics of the initial conditions (JSBSim's
// FGInitialCondition, revision with the minimal state: ground velocity + airspeed vector).
#include "libfdm/sim/initial_conditions.h"

#include <cmath>

#include "libfdm/model/geodesy.h"
#include "libfdm/sim/initial_conditions_math.h"

namespace sortie {

using namespace ic_detail;

InitialConditions InitialConditions::at_rest(const Planet& planet) {
  InitialConditions ic;
  ic.planet = planet;
  ic.r_ecef_ft = geodetic_to_ecef(Geodetic{0.0, 0.0, 0.0}, planet);
  ic.q_local_to_body = quat_from_euler(0.0, 0.0, 0.0);
  return ic;
}

Eigen::Matrix3d InitialConditions::t_local_to_body() const {
  return quat_to_matrix(q_local_to_body);
}

Eigen::Vector3d InitialConditions::euler_rad() const {
  return euler_from_matrix(t_local_to_body());
}

Eigen::Vector3d InitialConditions::uvw_fps() const { return mul(t_local_to_body(), v_ned_fps); }

Eigen::Vector3d InitialConditions::airspeed_ned_fps() const {
  M3 tb2l = t_local_to_body().transpose();
  return mul(mul(tb2l, t_wind_to_body), V3(vt_fps, 0.0, 0.0));
}

Eigen::Vector3d InitialConditions::wind_ned_fps() const { return airspeed_ned_fps() - v_ned_fps; }

Eigen::Vector3d InitialConditions::wind_body_fps() const {
  V3 vt_body = mul(t_wind_to_body, V3(vt_fps, 0.0, 0.0));
  return vt_body - mul(t_local_to_body(), v_ned_fps);
}

double InitialConditions::wind_mag_fps() const { return mag2(wind_ned_fps(), 0, 1); }

double InitialConditions::wind_dir_deg() const {
  V3 w = wind_ned_fps();
  return w(1) == 0.0 ? 0.0 : std::atan2(w(1), w(0)) * kRadToDeg;
}

double InitialConditions::vg_fps() const { return mag2(v_ned_fps, 0, 1); }
double InitialConditions::roc_fps() const { return -airspeed_ned_fps()(2); }
double InitialConditions::gamma_rad() const {
  return vt_fps == 0.0 ? 0.0 : std::asin(roc_fps() / vt_fps);
}

namespace {

// alpha, beta and Tw2b from the airspeed vector in NED, vt already set (calcAeroAngles).
void calc_aero_angles(InitialConditions& ic, const V3& vt_ned) {
  V3 vb = mul(ic.t_local_to_body(), vt_ned);
  double ua = vb(0), va = vb(1), wa = vb(2);
  double uwa = std::sqrt(ua * ua + wa * wa);
  double ca = 1.0, cb = 1.0, sa = 0.0, sb = 0.0;
  ic.alpha_rad = ic.beta_rad = 0.0;
  if (wa != 0) ic.alpha_rad = std::atan2(wa, ua);
  if (va != 0) ic.beta_rad = std::atan2(va, uwa);
  if (uwa != 0) {
    ca = ua / uwa;
    sa = wa / uwa;
  }
  if (ic.vt_fps != 0) {
    cb = uwa / ic.vt_fps;
    sb = va / ic.vt_fps;
  }
  ic.t_wind_to_body = wind_to_body(ca, sa, cb, sb);
}

// Pitch (and sideslip, when rolled) that give angle of attack `alfa` while keeping the airspeed
// vector: JSBSim's calcThetaBeta. False when no pitch angle reaches that alpha.
bool calc_theta_beta(InitialConditions& ic, double alfa, const V3& vt_ned) {
  V3 e = ic.euler_rad();
  double ca = std::cos(alfa), sa = std::sin(alfa);
  double cpsi = std::cos(e(2)), spsi = std::sin(e(2));
  double cphi = std::cos(e(0)), sphi = std::sin(e(0));
  M3 tpsi = rows(cpsi, spsi, 0., -spsi, cpsi, 0., 0., 0., 1.);
  M3 tphi = rows(1., 0., 0., 0., cphi, sphi, 0., -sphi, cphi);
  M3 talpha = rows(ca, 0., sa, 0., 1., 0., -sa, 0., ca);

  V3 v0 = mul(tpsi, vt_ned);
  V3 n = mul(mul(talpha, tphi).transpose(), V3(0., 0., 1.));
  V3 y(0., 1., 0.);
  V3 u = y - dot(y, n) * n;
  V3 p = cross(y, n);
  if (dot(p, v0) < 0) p *= -1.0;
  p = normalized(p);
  u *= dot(v0, y) / dot(u, y);
  if (dot(v0, v0) < dot(u, u)) return false;

  V3 v1 = u + std::sqrt(dot(v0, v0) - dot(u, u)) * p;
  V3 v0xz = normalized(V3(v0(0), 0., v0(2)));
  V3 v1xz = normalized(V3(v1(0), 0., v1(2)));
  e(1) = std::asin(cross(v1xz, v0xz)(1));
  ic.q_local_to_body = quat_from_euler(e);

  V3 v2 = mul(mul(talpha, ic.t_local_to_body()), vt_ned);
  ic.alpha_rad = alfa;
  ic.beta_rad = std::atan2(v2(1), v2(0));
  double cb = 1.0, sb = 0.0;
  if (ic.vt_fps != 0.0) {
    cb = v2(0) / ic.vt_fps;
    sb = v2(1) / ic.vt_fps;
  }
  ic.t_wind_to_body = wind_to_body(ca, sa, cb, sb);
  return true;
}

}  // namespace

void ic_detail::set_airspeed_vector(InitialConditions& ic, const Eigen::Vector3d& vt_ned) {
  ic.vt_fps = mag(vt_ned);
  calc_aero_angles(ic, vt_ned);
}

void InitialConditions::set_vt_fps(double vtrue) {
  V3 vt_ned = airspeed_ned_fps();
  V3 wind = vt_ned - v_ned_fps;
  if (vt_fps > 0.1) {
    vt_ned *= vtrue / vt_fps;
  } else {
    M3 tb2l = t_local_to_body().transpose();
    vt_ned = mul(mul(tb2l, t_wind_to_body), V3(vtrue, 0., 0.));
  }
  vt_fps = vtrue;
  v_ned_fps = vt_ned - wind;
  calc_aero_angles(*this, vt_ned);
  last_speed = IcSpeedSet::kVt;
}

void InitialConditions::set_vt_kts(double vt) { set_vt_fps(vt * kKtsToFps); }

void InitialConditions::set_vg_fps(double vg) {
  V3 wind = airspeed_ned_fps() - v_ned_fps;
  V3 e = euler_rad();
  v_ned_fps = V3(vg * std::cos(e(2)), vg * std::sin(e(2)), 0.);
  V3 vt_ned = v_ned_fps + wind;
  vt_fps = mag(vt_ned);
  calc_aero_angles(*this, vt_ned);
  last_speed = IcSpeedSet::kVg;
}

void InitialConditions::set_vg_kts(double vg) { set_vg_fps(vg * kKtsToFps); }

bool InitialConditions::set_roc_fps(double hdot) {
  if (std::fabs(hdot) > vt_fps) return false;
  V3 vt_ned = airspeed_ned_fps();
  V3 wind = vt_ned - v_ned_fps;
  double hdot0 = -vt_ned(2);
  if (std::fabs(hdot0) < vt_fps) {
    double scale = std::sqrt((vt_fps * vt_fps - hdot * hdot) / (vt_fps * vt_fps - hdot0 * hdot0));
    vt_ned(0) *= scale;
    vt_ned(1) *= scale;
  }
  vt_ned(2) = -hdot;
  InitialConditions trial = *this;
  trial.v_ned_fps = vt_ned - wind;
  if (!calc_theta_beta(trial, alpha_rad, vt_ned)) return false;
  *this = trial;
  return true;
}

bool InitialConditions::set_roc_fpm(double roc) { return set_roc_fps(roc / 60.0); }
bool InitialConditions::set_gamma_rad(double g) { return set_roc_fps(vt_fps * std::sin(g)); }
bool InitialConditions::set_gamma_deg(double g) {
  return set_roc_fps(vt_fps * std::sin(g * kDegToRad));
}

bool InitialConditions::set_alpha_rad(double alfa) {
  return calc_theta_beta(*this, alfa, airspeed_ned_fps());
}
bool InitialConditions::set_alpha_deg(double a) { return set_alpha_rad(a * kDegToRad); }

void InitialConditions::set_beta_rad(double bta) {
  V3 vt_ned = airspeed_ned_fps();
  V3 e = euler_rad();
  beta_rad = bta;
  double ca = std::cos(alpha_rad), sa = std::sin(alpha_rad);
  double cb = std::cos(beta_rad), sb = std::sin(beta_rad);
  double cphi = std::cos(e(0)), sphi = std::sin(e(0));
  M3 tphi_inv = rows(1., 0., 0., 0., cphi, -sphi, 0., sphi, cphi);
  t_wind_to_body = wind_to_body(ca, sa, cb, sb);

  V3 vf = mul(mul(tphi_inv, t_wind_to_body), V3(vt_fps, 0., 0.));
  V3 v0xy(vt_ned(0), vt_ned(1), 0.);
  V3 v1xy(std::sqrt(v0xy(0) * v0xy(0) + v0xy(1) * v0xy(1) - vf(1) * vf(1)), vf(1), 0.);
  v0xy = normalized(v0xy);
  v1xy = normalized(v1xy);
  if (vf(0) < 0.) v0xy(0) *= -1.0;

  double spsi = cross(v1xy, v0xy)(2);
  double cpsi = dot(v0xy, v1xy);
  e(2) = std::atan2(spsi, cpsi);
  M3 tpsi = rows(cpsi, spsi, 0., -spsi, cpsi, 0., 0., 0., 1.);
  V3 v2xz = mul(tpsi, vt_ned);
  V3 vfxz = vf;
  v2xz(1) = vfxz(1) = 0.0;
  v2xz = normalized(v2xz);
  vfxz = normalized(vfxz);
  e(1) = -std::asin(cross(v2xz, vfxz)(1));
  q_local_to_body = quat_from_euler(e);
}

void InitialConditions::set_beta_deg(double b) { set_beta_rad(b * kDegToRad); }

void InitialConditions::set_euler_rad(int idx, double angle) {
  M3 tl2b = t_local_to_body();
  V3 vt_ned = airspeed_ned_fps();
  V3 wind = vt_ned - v_ned_fps;
  V3 uvw = mul(tl2b, v_ned_fps);
  V3 e = euler_from_matrix(tl2b);
  e(idx) = angle;
  q_local_to_body = quat_from_euler(e);
  if (last_speed != IcSpeedSet::kNed && last_speed != IcSpeedSet::kVg) {
    v_ned_fps = mul(t_local_to_body().transpose(), uvw);
    vt_ned = v_ned_fps + wind;
    vt_fps = mag(vt_ned);
  }
  calc_aero_angles(*this, vt_ned);
}

void InitialConditions::set_body_velocity_fps(int idx, double vel) {
  M3 tl2b = t_local_to_body();
  V3 vt_ned = airspeed_ned_fps();
  V3 uvw = mul(tl2b, v_ned_fps);
  V3 wind = vt_ned - v_ned_fps;
  uvw(idx) = vel;
  v_ned_fps = mul(tl2b.transpose(), uvw);
  vt_ned = v_ned_fps + wind;
  vt_fps = mag(vt_ned);
  calc_aero_angles(*this, vt_ned);
  last_speed = IcSpeedSet::kUvw;
}

void InitialConditions::set_ned_velocity_fps(int idx, double vel) {
  V3 wind = airspeed_ned_fps() - v_ned_fps;
  v_ned_fps(idx) = vel;
  V3 vt_ned = v_ned_fps + wind;
  vt_fps = mag(vt_ned);
  calc_aero_angles(*this, vt_ned);
  last_speed = IcSpeedSet::kNed;
}

}  // namespace sortie
