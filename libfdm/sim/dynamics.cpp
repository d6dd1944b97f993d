#include "libfdm/sim/dynamics.h"

#include <cmath>
#include <numbers>

#include "libfdm/model/geodesy.h"
#include "libfdm/model/gravity.h"
#include "libfdm/sim/derived.h"
#include "libfdm/sim/environment_stage.h"
#include "libfdm/sim/frames.h"
#include "libfdm/sim/ground_friction.h"
#include "libfdm/sim/mass_dispersion.h"
#include "libfdm/sim/propulsion_parts.h"
#include "libfdm/sim/propulsion_run.h"
#include "libfdm/sim/stages.h"
#include "libfdm/sim/winds.h"

namespace sortie {

namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;
constexpr double kSlugToLb = 32.174049;                         // JSBSim's slugtolb
constexpr double kFpsToKts = 1.0 / (1852.0 / (3600 * 0.3048));  // JSBSim's fpstokts

using Eigen::Matrix3d;
using Eigen::Vector3d;

Frames compute_frames(const Model& m, const State& s) {
  Frames f;
  f.omega = {0.0, 0.0, m.planet.rotation_rad_s};
  f.Ti2ec = eci_to_ecef(s.x.epa);
  f.Tec2i = f.Ti2ec.transpose();
  f.r_ecef = f.Ti2ec * s.x.r_eci;
  f.geo = ecef_to_geodetic(f.r_ecef, m.planet);
  f.Tl2ec = ned_to_ecef(f.geo);
  f.Tec2l = f.Tl2ec.transpose();
  f.Ti2b = quat_to_matrix(s.x.q_i2b);
  f.Tb2i = f.Ti2b.transpose();
  // As FGPropagate::UpdateBodyMatrices: Tec2b = Ti2b Tec2i, then Tl2b = Tec2b Tl2ec.
  f.Tec2b = f.Ti2b * f.Tec2i;
  f.Tb2ec = f.Tec2b.transpose();
  f.Tl2b = f.Tec2b * f.Tl2ec;
  f.Tb2l = f.Tl2b.transpose();
  f.uvw = f.Ti2b * (s.x.v_eci - f.omega.cross(s.x.r_eci));
  f.pqr = s.x.w_bi - f.Ti2b * f.omega;
  return f;
}

void publish_position(const Model& m, const Frames& f, State& s) {
  const CoreSlots& k = m.s;
  auto& v = s.v;
  const Geodetic& g = f.geo;
  const double lat_gc = geocentric_latitude(f.r_ecef);
  const double radius = f.r_ecef.norm();
  v[k.h_sl] = g.h_ft;
  v[k.h_sl_m] = g.h_ft * 0.3048;
  v[k.lat_gc_rad] = lat_gc;
  v[k.lat_gc_deg] = lat_gc * kRadToDeg;
  v[k.lon_rad] = g.lon_rad;
  v[k.lon_deg] = g.lon_rad * kRadToDeg;
  v[k.lat_geod_rad] = g.lat_rad;
  v[k.lat_geod_deg] = g.lat_rad * kRadToDeg;
  v[k.geod_alt_ft] = g.h_ft;
  v[k.geod_alt_km] = g.h_ft * 0.0003048;
  v[k.h_agl] = g.h_ft - v[k.terrain_elev];
  v[k.h_agl_km] = v[k.h_agl] * 0.0003048;
  v[k.radius] = radius;
  v[k.sl_radius] = sea_level_radius(g, m.planet);
  v[k.terrain_radius] = v[k.sl_radius] + v[k.terrain_elev];
  v[k.epa] = s.x.epa;
  set3(v, k.eci_x, k.eci_y, k.eci_z, s.x.r_eci);
  set3(v, k.ecef_x, k.ecef_y, k.ecef_z, f.r_ecef);
}

void publish_attitude_and_velocity(const Model& m, const Frames& f, State& s) {
  const CoreSlots& k = m.s;
  auto& v = s.v;
  const Vector3d euler = matrix_to_euler(f.Tl2b);
  v[k.phi] = v[k.roll] = euler[0];
  v[k.theta] = v[k.pitch] = euler[1];
  v[k.psi] = v[k.heading] = euler[2];
  v[k.phi_deg] = euler[0] * kRadToDeg;
  v[k.theta_deg] = euler[1] * kRadToDeg;
  v[k.psi_deg] = euler[2] * kRadToDeg;
  set3(v, k.u, k.v, k.w, f.uvw);
  set3(v, k.p, k.q, k.r, f.pqr);
  set3(v, k.pi, k.qi, k.ri, s.x.w_bi);
  const Vector3d ned = f.Tb2l * f.uvw;
  set3(v, k.v_north, k.v_east, k.v_down, ned);
  v[k.hdot] = -ned[2];
  v[k.ned_vmag] = ned.norm();
  set3(v, k.eci_vx, k.eci_vy, k.eci_vz, s.x.v_eci);
  v[k.eci_vmag] = s.x.v_eci.norm();
  set3(v, k.ecef_vx, k.ecef_vy, k.ecef_vz, f.Tb2ec * f.uvw);
  const Eigen::Vector4d ql = matrix_to_quat(f.Tl2b), qe = matrix_to_quat(f.Tec2b);
  for (int i = 0; i < 4; ++i) {
    v[k.q_eci1 + i] = s.x.q_i2b[i];
    v[k.q_loc1 + i] = ql[i];
    v[k.q_ecef1 + i] = qe[i];
  }
  const Vector3d vrp_body =
      structural_to_body(get3(v, k.vrp_x, k.vrp_y, k.vrp_z), get3(v, k.cg_x, k.cg_y, k.cg_z));
  const Vector3d r_vrp = f.r_ecef + f.Tl2ec * (f.Tb2l * vrp_body);
  v[k.vrp_lat] = geocentric_latitude(r_vrp) * kRadToDeg;
  v[k.vrp_lon] = std::atan2(r_vrp[1], r_vrp[0]) * kRadToDeg;
  v[k.vrp_radius] = r_vrp.norm();
}

// JSBSim's FGAuxiliary: air-relative velocity, angles, dynamic pressure, airspeeds, load factors.
void auxiliary(const Model& m, const Frames& f, State& s, Frames& out) {
  const CoreSlots& k = m.s;
  auto& v = s.v;
  // Sines and cosines of the Euler angles from the matrix they came from (matrix_to_euler):
  // theta = asin(-T02), phi = atan2(T12, T22).
  double cphi, sphi, cth, sth;
  const double t02 = f.Tl2b(0, 2), t12 = f.Tl2b(1, 2), t22 = f.Tl2b(2, 2);
  const double h12 = std::sqrt(t12 * t12 + t22 * t22);
  if (std::abs(t02) < 1.0 && h12 > 1e-6) {
    sth = -t02;
    cth = std::sqrt(1.0 - t02 * t02);
    cphi = t22 / h12;
    sphi = t12 / h12;
  } else {
    cphi = std::cos(v[k.phi]), sphi = std::sin(v[k.phi]);
    cth = std::cos(v[k.theta]), sth = std::sin(v[k.theta]);
  }
  v[k.thetadot] = f.pqr[1] * cphi - f.pqr[2] * sphi;
  if (cth != 0.0) {
    v[k.psidot] = (f.pqr[1] * sphi + f.pqr[2] * cphi) / cth;
    v[k.phidot] = f.pqr[0] + v[k.psidot] * sth;
  }
  const Vector3d wind = get3(v, k.total_wind_north, k.total_wind_east, k.total_wind_down);
  const Vector3d aero_uvw = f.uvw - f.Tl2b * wind;
  set3(v, k.p_aero, k.q_aero, k.r_aero, f.pqr - get3(v, k.p_turb, k.q_turb, k.r_turb));
  set3(v, k.u_aero, k.v_aero, k.w_aero, aero_uvw);
  // Accelerations of the previous evaluation, as JSBSim's auxiliary sees them.
  const Vector3d uvw_dot = get3(v, k.udot, k.vdot, k.wdot);
  const double u2 = aero_uvw[0] * aero_uvw[0], v2 = aero_uvw[1] * aero_uvw[1];
  const double w2 = aero_uvw[2] * aero_uvw[2];
  const double mUW = u2 + w2, vt2 = mUW + v2, vt = std::sqrt(vt2);
  double alpha = 0.0, beta = 0.0, adot = 0.0, bdot = 0.0;
  double ca = 1.0, sa = 0.0, cb = 1.0, sb = 0.0;  // of alpha and beta, from the components
  if (vt > 0.001) {
    const double uw = std::sqrt(mUW);
    beta = std::atan2(aero_uvw[1], uw);
    cb = uw / vt;
    sb = aero_uvw[1] / vt;
    if (mUW >= 1e-6) {
      alpha = std::atan2(aero_uvw[2], aero_uvw[0]);
      ca = aero_uvw[0] / uw;
      sa = aero_uvw[2] / uw;
      const double vtdot = aero_uvw.dot(uvw_dot) / vt;
      adot = (aero_uvw[0] * uvw_dot[2] - aero_uvw[2] * uvw_dot[0]) / mUW;
      bdot = (uvw_dot[1] * vt - aero_uvw[1] * vtdot) / (vt * std::sqrt(mUW));
    }
  }
  out.cos_alpha = ca;
  out.sin_alpha = sa;
  out.Tw2b << ca * cb, -ca * sb, -sa, sb, cb, 0.0, sa * cb, -sa * sb, ca;
  out.Tb2w = out.Tw2b.transpose();
  v[k.alpha] = alpha;
  v[k.beta] = beta;
  v[k.alpha_deg] = alpha * kRadToDeg;
  v[k.beta_deg] = beta * kRadToDeg;
  v[k.mag_beta] = std::abs(beta);
  v[k.mag_beta_deg] = std::abs(beta) * kRadToDeg;
  v[k.alphadot] = adot;
  v[k.betadot] = bdot;
  v[k.alphadot_deg] = adot * kRadToDeg;
  v[k.betadot_deg] = bdot * kRadToDeg;
  v[k.vt] = v[k.vtrue_fps] = vt;
  v[k.vtrue_kts] = vt * kFpsToKts;
  const double half_rho = 0.5 * v[k.rho];
  v[k.qbar] = half_rho * vt2;
  v[k.qbarUW] = half_rho * mUW;
  v[k.qbarUV] = half_rho * (u2 + v2);
  v[k.mach] = vt / v[k.a_fps];
  v[k.machU] = aero_uvw[0] / v[k.a_fps];
  v[k.Re] = vt * v[k.cbarw] / s.kinematic_viscosity;
  v[k.bi2vel] = vt > 0.0 ? v[k.bw] / (2.0 * vt) : 0.0;
  v[k.ci2vel] = vt > 0.0 ? v[k.cbarw] / (2.0 * vt) : 0.0;
  v[k.qbar_area] = v[k.qbar] * v[k.Sw];
  const Vector3d ned = get3(v, k.v_north, k.v_east, k.v_down);
  const double vg = std::sqrt(ned[0] * ned[0] + ned[1] * ned[1]);
  v[k.vg] = vg;
  double psigt = std::atan2(ned[1], ned[0]);
  if (psigt < 0.0) psigt += 2.0 * std::numbers::pi;
  v[k.psi_gt] = psigt;
  v[k.gamma] = std::atan2(-ned[2], vg);
  v[k.gamma_deg] = v[k.gamma] * kRadToDeg;
  publish_airspeeds(v[k.mach], v[k.P_psf], v[k.T_R], v[k.qbar], m.s, v);
  v[k.h_b_cg] = v[k.bw] > 0.0 ? v[k.h_agl] / v[k.bw] : 0.0;
  const Vector3d rp_body =
      structural_to_body(get3(v, k.rp_x, k.rp_y, k.rp_z), get3(v, k.cg_x, k.cg_y, k.cg_z));
  const Vector3d vmac = f.Tb2l * rp_body;
  v[k.h_b_mac] = v[k.bw] > 0.0 ? (v[k.h_agl] - vmac[2]) / v[k.bw] : 0.0;
  // Pilot accelerations: JSBSim's auxiliary runs before the forces, so it sees the body
  // acceleration and inertial angular acceleration of the previous evaluation.
  const double g0 = standard_gravity_fps2(m.planet);
  const Vector3d body_accel = get3(v, k.body_ax, k.body_ay, k.body_az);
  const Vector3d pqri_dot = get3(v, k.pidot, k.qidot, k.ridot);
  const Vector3d w = s.x.w_bi;
  const Vector3d eye =
      structural_to_body(get3(v, k.ep_x, k.ep_y, k.ep_z), get3(v, k.cg_x, k.cg_y, k.cg_z));
  const Vector3d a_pilot = body_accel + pqri_dot.cross(eye) + w.cross(w.cross(eye));
  set3(v, k.a_pilot_x, k.a_pilot_y, k.a_pilot_z, a_pilot);
  set3(v, k.n_pilot_x, k.n_pilot_y, k.n_pilot_z, a_pilot / g0);
}

// Weight, moment about the structural origin and the tanks' inertia (FGMassBalance::Run's sums).
struct MassTotals {
  EmptyMass e;
  double weight = 0.0;
  Vector3d moment = Vector3d::Zero();
  Matrix3d J_tanks = Matrix3d::Zero();
};

MassTotals mass_totals(const Model& m, State& s) {
  const CoreSlots& k = m.s;
  auto& v = s.v;
  const MassBalance& mb = m.mass;
  MassTotals t{empty_mass(mb, v.data())};  // dispersed numbers read their slots
  t.weight = t.e.weight_lbs;
  t.moment = t.e.weight_lbs * t.e.cg_in;
  for (const auto& pm : mb.point_masses) {
    t.weight += v[pm.weight];
    t.moment += v[pm.weight] * get3(v, pm.x, pm.y, pm.z);
  }
  // Tanks (FGPropulsion): their inertia about the CG of the previous evaluation, as JSBSim.
  if (!m.propulsion.tanks.empty()) {
    ensure_propulsion_state(m, s);
    double tank_weight = 0.0;
    Vector3d tank_moment = Vector3d::Zero();
    propulsion_tank_mass(m, s, get3(v, k.cg_x, k.cg_y, k.cg_z), tank_weight, tank_moment,
                         t.J_tanks);
    t.weight += tank_weight;
    t.moment += tank_moment;
  }
  return t;
}

void mass_properties(const Model& m, State& s, Matrix3d& J) {
  const CoreSlots& k = m.s;
  auto& v = s.v;
  const MassBalance& mb = m.mass;
  const MassTotals t = mass_totals(m, s);
  const EmptyMass& e = t.e;
  const double weight = t.weight;
  const Matrix3d& J_tanks = t.J_tanks;
  const Vector3d cg = t.moment / weight;
  auto parallel_axis = [&](double mass_slug, const Vector3d& r_in) {
    const Vector3d d = structural_to_body(r_in, cg);
    const Vector3d sd = mass_slug * d;
    Matrix3d I;
    I << sd[1] * d[1] + sd[2] * d[2], -sd[0] * d[1], -sd[0] * d[2], -sd[0] * d[1],
        sd[0] * d[0] + sd[2] * d[2], -sd[1] * d[2], -sd[0] * d[2], -sd[1] * d[2],
        sd[0] * d[0] + sd[1] * d[1];
    return I;
  };
  J = e.J + parallel_axis(e.weight_lbs / kSlugToLb, e.cg_in);
  for (const auto& pm : mb.point_masses)
    J += pm.inertia + v[pm.weight] * pm.inertia_per_lb +
         parallel_axis(v[pm.weight] / kSlugToLb, get3(v, pm.x, pm.y, pm.z));
  J += J_tanks;
  v[k.weight] = weight;
  v[k.mass] = weight / kSlugToLb;
  v[k.empty_weight] = e.weight_lbs;
  set3(v, k.cg_x, k.cg_y, k.cg_z, cg);
  v[k.ixx] = J(0, 0);
  v[k.iyy] = J(1, 1);
  v[k.izz] = J(2, 2);
  v[k.ixy] = -J(0, 1);
  v[k.ixz] = -J(0, 2);
  v[k.iyz] = -J(1, 2);
  v[k.j_xy] = J(0, 1);
  v[k.j_xz] = J(0, 2);
  v[k.j_yx] = J(1, 0);
  v[k.j_yz] = J(1, 2);
  v[k.j_zx] = J(2, 0);
  v[k.j_zy] = J(2, 1);
}

void run_functions(const std::vector<Function>& fs, State& s) {
  for (const auto& fn : fs)
    if (fn.output != kNoProp) s.v[fn.output] = fn.expr.eval(s.v.data(), s.rng);
}

double sum_functions(const std::vector<Function>& fs, State& s) {
  double total = 0.0;
  for (const auto& fn : fs) {
    const double x = fn.expr.eval(s.v.data(), s.rng);
    if (fn.output != kNoProp) s.v[fn.output] = x;
    total += x;
  }
  return total;
}

Matrix3d stability_to_body(double ca, double sa) {
  Matrix3d Ts2b;
  Ts2b << ca, 0.0, -sa, 0.0, 1.0, 0.0, sa, 0.0, ca;
  return Ts2b;
}

// Native force axes -> body frame (JSBSim's drag and lift are positive aft and up).
Vector3d native_to_body(AeroAxes axes, const Vector3d& n, const Frames& f, const Matrix3d& Ts2b) {
  switch (axes) {
    case AeroAxes::kBodyXYZ:
      return n;
    case AeroAxes::kWind:
      return f.Tw2b * Vector3d(-n[0], n[1], -n[2]);
    case AeroAxes::kBodyAxialNormal:
      return {-n[0], n[1], -n[2]};
    case AeroAxes::kStability:
      return Ts2b * Vector3d(-n[0], n[1], -n[2]);
  }
  return n;
}

// JSBSim's stall warning and hysteresis flags (the hysteresis flag keeps its value in between).
void stall_flags(const Model& m, std::vector<double>& v) {
  const CoreSlots& k = m.s;
  const double alpha = v[k.alpha], amax = v[k.alpha_max];
  if (amax != 0.0) v[k.stall_warn] = alpha > 0.85 * amax ? 10.0 * (alpha / amax - 0.85) : 0.0;
  const Aerodynamics& a = m.aero;
  if (a.hyst_max_rad != 0.0 && a.hyst_min_rad != 0.0) {
    if (alpha > a.hyst_max_rad)
      v[k.stall_hyst] = 1.0;
    else if (alpha < a.hyst_min_rad)
      v[k.stall_hyst] = 0.0;
  }
}

// JSBSim's FGAerodynamics: native axes -> body forces, moments about the CG.
void aerodynamics(const Model& m, const Frames& f, State& s, Vector3d& F, Vector3d& M) {
  const CoreSlots& k = m.s;
  auto& v = s.v;
  const Aerodynamics& a = m.aero;
  // cl-squared from the previous evaluation's lift, before the functions run (as JSBSim).
  if (v[k.qbar] > 1.0) {
    const double cl = v[k.fwz_aero] / (v[k.Sw] * v[k.qbar]);
    v[k.cl_squared] = cl * cl;
  }
  run_functions(a.functions, s);
  v[k.alpha_wing] = v[k.alpha] + v[k.iw_rad];
  stall_flags(m, v);
  const Matrix3d Ts2b = stability_to_body(f.cos_alpha, f.sin_alpha);
  Vector3d native, native_cg;
  for (int i = 0; i < 3; ++i) {
    native[i] = sum_functions(a.force[i], s);
    native_cg[i] = sum_functions(a.force_at_cg[i], s);
  }
  F = native_to_body(a.force_axes, native, f, Ts2b);
  Vector3d Mn;
  for (int i = 0; i < 3; ++i) Mn[i] = sum_functions(a.moment[i], s);
  Vector3d Mmrc = Mn;
  if (a.moment_axes == MomentAxes::kStability)
    Mmrc = Ts2b * Mn;
  else if (a.moment_axes == MomentAxes::kWind)
    Mmrc = f.Tw2b * Mn;
  Vector3d rp =
      structural_to_body(get3(v, k.rp_x, k.rp_y, k.rp_z), get3(v, k.cg_x, k.cg_y, k.cg_z));
  if (a.has_rp_shift) rp[0] += a.rp_shift.eval(v.data(), s.rng) * v[k.cbarw];  // aft shift [ft]
  M = Mmrc + rp.cross(F);
  F += native_to_body(a.force_axes, native_cg, f, Ts2b);
  Vector3d Fw = f.Tb2w * F;
  Fw[0] = -Fw[0];
  Fw[2] = -Fw[2];
  set3(v, k.l_mrc, k.m_mrc, k.n_mrc, Mmrc);
  set3(v, k.fbx_aero, k.fby_aero, k.fbz_aero, F);
  set3(v, k.fwx_aero, k.fwy_aero, k.fwz_aero, Fw);
  set3(v, k.l_aero, k.m_aero, k.n_aero, M);
  Vector3d Fs = Ts2b.transpose() * F;
  Fs[0] = -Fs[0];
  Fs[2] = -Fs[2];
  set3(v, k.fsx_aero, k.fsy_aero, k.fsz_aero, Fs);
  set3(v, k.roll_stab_aero, k.pitch_stab_aero, k.yaw_stab_aero, Ts2b.transpose() * M);
  set3(v, k.roll_wind_aero, k.pitch_wind_aero, k.yaw_wind_aero, f.Tb2w * M);
  if (std::abs(Fw[0]) > 0.0) v[k.lod] = std::abs(Fw[2] / Fw[0]);
}

void external_reactions(const Model& m, const Frames& f, State& s, Vector3d& F, Vector3d& M) {
  const CoreSlots& k = m.s;
  auto& v = s.v;
  F.setZero();
  M.setZero();
  const Vector3d cg = get3(v, k.cg_x, k.cg_y, k.cg_z);
  for (const auto& e : m.external) {
    const double mag = e.magnitude.eval(v.data(), s.rng);
    if (e.magnitude_out != kNoProp) v[e.magnitude_out] = mag;
    Vector3d dir = get3(v, e.dir_x, e.dir_y, e.dir_z);
    const double n = dir.norm();
    if (n > 0.0) dir /= n;
    Vector3d body = Vector3d::Zero();
    switch (e.frame) {
      case ForceFrame::kBody:
        body = mag * dir;
        break;
      case ForceFrame::kWind:
        body = f.Tw2b * (mag * dir);
        break;
      case ForceFrame::kLocal:
        body = f.Tl2b * (mag * dir);
        break;
      case ForceFrame::kInertial:
        body = f.Ti2b * (mag * dir);
        break;
    }
    if (e.is_moment) {
      M += body;
    } else {
      F += body;
      M += structural_to_body(get3(v, e.loc_x, e.loc_y, e.loc_z), cg).cross(body);
    }
  }
  set3(v, k.fbx_ext, k.fby_ext, k.fbz_ext, F);
  set3(v, k.l_ext, k.m_ext, k.n_ext, M);
}

// JSBSim's FGAccelerations, with the ground friction resolution.
void accelerations(const Model& m, const Frames& f, const Matrix3d& J, const Vector3d& F,
                   Vector3d Mo, const Vector3d& g_ecef, Discrete mode, State& s) {
  const CoreSlots& k = m.s;
  auto& v = s.v;
  const double mass = v[k.mass];
  const Vector3d w = s.x.w_bi;
  if (v[k.sim_grav_torque] != 0.0) {
    Vector3d R = f.Ti2b * s.x.r_eci;
    const double inv_r = 1.0 / R.norm();
    R *= inv_r;
    Mo += (3.0 * m.planet.gm_ft3_s2 * inv_r * inv_r * inv_r) * R.cross(J * R);
  }
  const Matrix3d Jinv = J.inverse();
  // forces/hold-down: the vehicle is held fixed to the Earth (JSBSim's FGAccelerations).
  const bool hold_down = v[k.hold_down] != 0.0;
  Vector3d pqri_dot = Jinv * (Mo - w.cross(J * w));
  Vector3d pqr_dot = pqri_dot + w.cross(f.Ti2b * f.omega);
  if (hold_down) {
    // pqr_dot = pqri_dot + w x (Ti2b omega) = 0 (the line above), as JSBSim's 0 - pqri x ...
    pqr_dot.setZero();
    pqri_dot = -w.cross(f.Ti2b * f.omega);
  }
  Vector3d body_accel = F / mass;
  if (hold_down && mode != Discrete::kSteady) body_accel.setZero();
  Vector3d uvw_dot = body_accel - (f.pqr + 2.0 * (f.Ti2b * f.omega)).cross(f.uvw);
  uvw_dot -= f.Ti2b * f.omega.cross(f.omega.cross(s.x.r_eci));
  uvw_dot += f.Tec2b * g_ecef;
  Vector3d uvwi_dot = f.Tb2i * (body_accel + f.Tec2b * g_ecef);
  if (hold_down) {
    uvw_dot.setZero();
    uvwi_dot = f.omega.cross(f.omega.cross(s.x.r_eci));
  } else {
    // Ground friction, resolved against the accelerations above (JSBSim's ResolveFrictionForces).
    const FrictionInputs fi{v[k.mass], Jinv, f.uvw, f.pqr, uvw_dot, pqr_dot};
    Vector3d Ff, Mf;
    resolve_friction(fi, s.ground, Ff, Mf);
    const Vector3d accel = Ff / v[k.mass], omegadot = Jinv * Mf;
    body_accel += accel;
    uvw_dot += accel;
    uvwi_dot += f.Tb2i * accel;
    pqr_dot += omegadot;
    pqri_dot += omegadot;
    set3(v, k.fbx_gear, k.fby_gear, k.fbz_gear, get3(v, k.fbx_gear, k.fby_gear, k.fbz_gear) + Ff);
    set3(v, k.l_gear, k.m_gear, k.n_gear, get3(v, k.l_gear, k.m_gear, k.n_gear) + Mf);
    set3(v, k.fbx_total, k.fby_total, k.fbz_total, F + Ff);
    set3(v, k.l_total, k.m_total, k.n_total, Mo + Mf);
  }
  set3(v, k.body_ax, k.body_ay, k.body_az, body_accel);
  set3(v, k.pidot, k.qidot, k.ridot, pqri_dot);
  set3(v, k.pdot, k.qdot, k.rdot, pqr_dot);
  set3(v, k.udot, k.vdot, k.wdot, uvw_dot);
  set3(v, k.uidot, k.vidot, k.widot, uvwi_dot);
  s.xdot.w_dot = pqri_dot;
  s.xdot.v_dot = uvwi_dot;
  s.xdot.r_dot = s.x.v_eci;
  s.xdot.q_dot = quat_derivative(s.x.q_i2b, s.x.w_bi);
  // Load factors from this evaluation's accelerations (trim targets read them).
  const Vector3d ncg = body_accel / standard_gravity_fps2(m.planet);
  v[k.Nx] = ncg[0];
  v[k.Ny] = ncg[1];
  v[k.Nz] = -ncg[2];
  v[k.load_factor] = mass != 0.0 ? v[k.fwz_aero] / (mass * kSlugToLb) : 0.0;
}

}  // namespace

void publish_kinematics(const Model& m, State& s) {
  const Frames f = compute_frames(m, s);
  publish_position(m, f, s);
  publish_attitude_and_velocity(m, f, s);
}

void follow_cg_on_ground(const Model& m, State& s) {
  const CoreSlots& k = m.s;
  const MassTotals t = mass_totals(m, s);
  const Vector3d cg = t.moment / t.weight;
  if (!s.last_cg_set) {
    s.last_cg_in = cg;
    s.last_cg_set = true;
    return;
  }
  const Vector3d d = cg - s.last_cg_in;
  s.last_cg_in = cg;
  if (s.v[k.gear_wow] == 0.0 && s.v[k.hold_down] == 0.0) return;
  // vDeltaXYZcgBody: the old CG from the new one, body axes [ft].
  const Vector3d delta(d[0] / 12.0, -d[1] / 12.0, d[2] / 12.0);
  s.x.r_eci -= quat_to_matrix(s.x.q_i2b).transpose() * delta;
}

void evaluate(const Model& m, State& s, Discrete mode) {
  const CoreSlots& k = m.s;
  auto& v = s.v;
  Frames f = compute_frames(m, s);
  publish_position(m, f, s);
  publish_attitude_and_velocity(m, f, s);
  publish_orbital_elements(m, s);
  publish_distance_from_start(m, f, s);
  const auto gmodel = static_cast<GravityModel>(static_cast<int>(v[k.sim_gravity_model]));
  const Vector3d g_ecef = gravitation_ecef(f.r_ecef, m.planet, gmodel);
  v[k.gravity] = g_ecef.norm();
  run_atmosphere(m, s);
  run_winds(m, f, s, mode);
  run_functions(m.system_functions, s);
  run_systems(m, s, mode);
  Matrix3d J;
  mass_properties(m, s, J);
  auxiliary(m, f, s, f);
  Vector3d Fp = Vector3d::Zero(), Mp = Vector3d::Zero();
  Vector3d Fa = Vector3d::Zero(), Ma = Vector3d::Zero();
  Vector3d Fg = Vector3d::Zero(), Mg = Vector3d::Zero();
  Vector3d Fe = Vector3d::Zero(), Me = Vector3d::Zero();
  run_propulsion(m, f, s, mode, Fp, Mp);
  aerodynamics(m, f, s, Fa, Ma);
  run_ground(m, f, s, mode, Fg, Mg);
  external_reactions(m, f, s, Fe, Me);
  const Vector3d F = Fp + Fa + Fg + Fe;
  const Vector3d M = Mp + Ma + Mg + Me;
  set3(v, k.fbx_total, k.fby_total, k.fbz_total, F);
  set3(v, k.l_total, k.m_total, k.n_total, M);
  set3(v, k.fbx_weight, k.fby_weight, k.fbz_weight, v[k.mass] * (f.Tec2b * g_ecef));
  accelerations(m, f, J, F, M, g_ecef, mode, s);
  run_functions(m.named_tables, s);
}

}  // namespace sortie
