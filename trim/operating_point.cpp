// The operating point <-> EOM state map: air-relative speed and angles, Euler attitude and rates
// over the local NED frame, altitude above the ellipsoid (latitude and longitude kept).
#include <cmath>

#include "libfdm/model/geodesy.h"
#include "libfdm/sim/frames.h"
#include "trim/trim.h"

namespace sortie::trim {

using Eigen::Matrix3d;
using Eigen::Vector3d;

OperatingPoint operating_point_of(const Model& m, const State& s) {
  const CoreSlots& k = m.s;
  const auto& v = s.v;
  OperatingPoint op;
  op.vt_fps = v[k.vt];
  op.alpha = v[k.alpha];
  op.beta = v[k.beta];
  op.phi = v[k.phi];
  op.theta = v[k.theta];
  op.psi = v[k.psi];
  op.phidot = v[k.phidot];
  op.thetadot = v[k.thetadot];
  op.psidot = v[k.psidot];
  op.h_sl_ft = v[k.h_sl];
  return op;
}

void apply_operating_point(const Model& m, const OperatingPoint& op, State& s) {
  const CoreSlots& k = m.s;
  const Vector3d omega(0.0, 0.0, m.planet.rotation_rad_s);
  const Matrix3d Ti2ec = eci_to_ecef(s.x.epa);
  // position/h-sl-ft is the height above the ellipsoid along the geodetic normal.
  Geodetic g = ecef_to_geodetic(Ti2ec * s.x.r_eci, m.planet);
  g.h_ft = op.h_sl_ft;
  const Vector3d r_ecef = geodetic_to_ecef(g, m.planet);
  s.x.r_eci = Ti2ec.transpose() * r_ecef;
  const Matrix3d Tec2l = ned_to_ecef(r_ecef, m.planet).transpose();
  const Matrix3d Tl2b = quat_to_matrix(euler_to_quat(op.phi, op.theta, op.psi));
  const Matrix3d Ti2b = Tl2b * (Tec2l * Ti2ec);
  s.x.q_i2b = matrix_to_quat(Ti2b);
  const double ca = std::cos(op.alpha), sa = std::sin(op.alpha);
  const double cb = std::cos(op.beta), sb = std::sin(op.beta);
  const Vector3d wind(s.v[k.wind_north], s.v[k.wind_east], s.v[k.wind_down]);
  const Vector3d uvw = op.vt_fps * Vector3d(ca * cb, sb, sa * cb) + Tl2b * wind;
  s.x.v_eci = Ti2b.transpose() * uvw + omega.cross(s.x.r_eci);
  // Euler rates to body rates (3-2-1).
  const double sphi = std::sin(op.phi), cphi = std::cos(op.phi);
  const double sth = std::sin(op.theta), cth = std::cos(op.theta);
  const Vector3d pqr(op.phidot - op.psidot * sth, op.thetadot * cphi + op.psidot * sphi * cth,
                     -op.thetadot * sphi + op.psidot * cphi * cth);
  s.x.w_bi = pqr + Ti2b * omega;
}

}  // namespace sortie::trim
