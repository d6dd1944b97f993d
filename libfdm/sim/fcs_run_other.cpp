// The inertial sensors' measured quantity (FGAccelerometer, FGGyro, FGMagnetometer), the
// distributor and the linear actuator.
#include <cmath>

#include "libfdm/model/geodesy.h"
#include "libfdm/sim/fcs_run.h"

namespace sortie {

namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

Matrix3d sensor_frame(const FcsComponent& c) {
  Matrix3d t;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) t(i, j) = c.orient[i][j];
  return t;
}

// Centred-dipole geomagnetic field [nT] in the local NED frame (IGRF-13 epoch 2020 degree-1
// coefficients). JSBSim evaluates the full WMM for today's date; see the note in fcs_run.h.
Vector3d dipole_field_ned(const Vector3d& r_ecef, const Planet& p) {
  const double g10 = -29404.8, g11 = -1450.9, h11 = 4652.5;  // [nT]
  const double a = 6371200.0 / 0.3048;                       // IGRF reference radius [ft]
  const double r = r_ecef.norm();
  if (r <= 0.0) return Vector3d::Zero();
  const Vector3d rhat = r_ecef / r, g(g11, h11, g10);
  const Vector3d b_ecef = std::pow(a / r, 3) * (3.0 * g.dot(rhat) * rhat - g);
  return ned_to_ecef(r_ecef, p).transpose() * b_ecef;
}

Matrix3d local_to_body(double phi, double theta, double psi) {
  const double cf = std::cos(phi), sf = std::sin(phi), ct = std::cos(theta);
  const double st = std::sin(theta), cp = std::cos(psi), sp = std::sin(psi);
  Matrix3d t;
  t << ct * cp, ct * sp, -st, sf * st * cp - cf * sp, sf * st * sp + cf * cp, sf * ct,
      cf * st * cp + sf * sp, cf * st * sp - sf * cp, cf * ct;
  return t;
}

}  // namespace

double inertial_sensor_input(const FcsComponent& c, const FcsFrame& f) {
  const Model& m = *f.m;
  const CoreSlots& k = m.s;
  const double* v = f.v;
  const Vector3d pqri = f.st->x.w_bi;
  Vector3d meas;
  if (c.kind == FcsKind::kGyro) {
    meas = pqri;
  } else if (c.kind == FcsKind::kAccelerometer) {
    const Vector3d r =
        structural_to_body(Vector3d(c.location_in[0], c.location_in[1], c.location_in[2]),
                           Vector3d(v[k.cg_x], v[k.cg_y], v[k.cg_z]));
    const double mass = v[k.mass];
    Vector3d accel = Vector3d::Zero();
    if (mass > 0.0) accel = Vector3d(v[k.fbx_total], v[k.fby_total], v[k.fbz_total]) / mass;
    meas = accel + f.st->xdot.w_dot.cross(r) + pqri.cross(pqri.cross(r));
  } else {
    const Vector3d r_ecef(v[k.ecef_x], v[k.ecef_y], v[k.ecef_z]);
    meas = local_to_body(v[k.phi], v[k.theta], v[k.psi]) * dipole_field_ned(r_ecef, m.planet);
  }
  return (sensor_frame(c) * meas)[c.axis];
}

void run_distributor(const FcsComponent& c, FcsFrame& f) {
  if (f.hold()) return;  // it writes other properties; nothing to recompute in a hold
  bool completed = false;
  for (const auto& k : c.cases) {
    if (k.has_test && (!k.condition.eval(f.v) || (c.exclusive && completed))) continue;
    for (std::size_t i = 0; i < k.props.size(); ++i) f.v[k.props[i]] = k.values[i].get(f.v);
    if (k.has_test) completed = true;
  }
}

// x: [0] inputMem, [1] countSpin, [2] direction, [3] inputLast, [4] lag input, [5] lag output.
void run_linear_actuator(const FcsComponent& c, FcsFrame& f) {
  double* v = f.v;
  double* x = f.x;
  const bool set = !c.has_set || c.a1.get(v) >= 0.5;
  const bool reset = c.has_reset && c.a2.get(v) >= 0.5;
  double out;
  if (reset) {
    x[0] = x[1] = x[2] = x[3] = 0.0;
    out = 0.0;
  } else {
    if (set) {
      const double in = c.inputs[0].get(v) - x[3];
      const double delta = in - x[0];
      if (std::fabs(delta) >= c.lin_hysteresis) {
        int versus = 0;
        if (c.has_versus) {
          const double vs = c.a3.get(v);
          versus =
              c.a3.is_constant() ? static_cast<int>(vs) : (vs >= 0.5 ? 1 : (vs <= -0.5 ? -1 : 0));
        }
        const double step = c.module * c.lin_rate;
        if (std::fabs(delta) <= step) {
          if (delta > 0.0) x[2] = 1;
          if (delta < 0.0) x[2] = -1;
        }
        const int direction = static_cast<int>(x[2]);
        if (versus == 0 || versus == direction) {
          x[0] = in;
          if (direction != 0 && std::fabs(delta) >= step) {
            x[1] += direction;
            x[2] = 0;
          }
        } else if (direction != 0) {
          x[3] += delta;
        }
      }
    }
    const double bias = c.has_bias ? c.a4.get(v) : 0.0;
    out = c.lin_gain * (bias + x[0] + c.module * x[1]);
  }
  if (c.lin_lag > 0.0) {
    const double dt = c.dt, den = 2.0 + dt * c.lin_lag;
    const double y = dt * c.lin_lag / den * (out + x[4]) + x[5] * ((2.0 - dt * c.lin_lag) / den);
    x[4] = out;
    x[5] = out = y;
  }
  fcs_set_output(c, v, out);
}

}  // namespace sortie
