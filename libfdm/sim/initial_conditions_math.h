#pragma once
// Small vector, matrix and quaternion operations for the initial conditions, evaluated in the
// order JSBSim's FGColumnVector3 / FGMatrix33 / FGQuaternion evaluate them (left-to-right sums,
// scaling by a reciprocal), so that initial states agree with JSBSim to round-off. Internal to
// libfdm/sim/initial_conditions*.cpp.
#include <Eigen/Dense>
#include <cmath>
#include <numbers>

namespace sortie {
struct InitialConditions;
}

namespace sortie::ic_detail {

using V3 = Eigen::Vector3d;
using M3 = Eigen::Matrix3d;
using Q4 = Eigen::Vector4d;

inline constexpr double kPi = std::numbers::pi;
inline constexpr double kDegToRad = kPi / 180.0;
inline constexpr double kRadToDeg = 180.0 / kPi;
inline constexpr double kKtsToFps = 1852.0 / (3600 * 0.3048);
inline constexpr double kFpsToKts = 1.0 / kKtsToFps;

inline V3 mul(const M3& m, const V3& v) {
  V3 r;
  for (int i = 0; i < 3; ++i) r(i) = v(0) * m(i, 0) + v(1) * m(i, 1) + v(2) * m(i, 2);
  return r;
}

inline M3 mul(const M3& a, const M3& b) {
  M3 r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r(i, j) = a(i, 0) * b(0, j) + a(i, 1) * b(1, j) + a(i, 2) * b(2, j);
  return r;
}

inline M3 rows(double a11, double a12, double a13, double a21, double a22, double a23, double a31,
               double a32, double a33) {
  M3 m;
  m << a11, a12, a13, a21, a22, a23, a31, a32, a33;
  return m;
}

inline double dot(const V3& a, const V3& b) { return a(0) * b(0) + a(1) * b(1) + a(2) * b(2); }
inline V3 cross(const V3& a, const V3& b) {
  return {a(1) * b(2) - a(2) * b(1), a(2) * b(0) - a(0) * b(2), a(0) * b(1) - a(1) * b(0)};
}
inline double mag(const V3& v) { return std::sqrt(v(0) * v(0) + v(1) * v(1) + v(2) * v(2)); }
inline double mag2(const V3& v, int i, int j) { return std::sqrt(v(i) * v(i) + v(j) * v(j)); }
inline V3 normalized(const V3& v) {
  double m = mag(v);
  return m != 0.0 ? V3(v * (1.0 / m)) : v;
}

inline Q4 quat_normalized(const Q4& q) {
  double n = std::sqrt(q(0) * q(0) + q(1) * q(1) + q(2) * q(2) + q(3) * q(3));
  if (n == 0.0 || std::fabs(n - 1.0) < 1e-10) return q;
  double r = 1.0 / n;
  return q * r;
}

// 3-2-1 Euler angles (reference -> body) to quaternion.
inline Q4 quat_from_euler(double phi, double tht, double psi) {
  double st = std::sin(0.5 * tht), ss = std::sin(0.5 * psi), sp = std::sin(0.5 * phi);
  double ct = std::cos(0.5 * tht), cs = std::cos(0.5 * psi), cp = std::cos(0.5 * phi);
  double cpct = cp * ct, cpst = cp * st, spst = sp * st, spct = sp * ct;
  return quat_normalized(Q4(cpct * cs + spst * ss, spct * cs - cpst * ss, cpst * cs + spct * ss,
                            cpct * ss - spst * cs));
}
inline Q4 quat_from_euler(const V3& e) { return quat_from_euler(e(0), e(1), e(2)); }

// Quaternion whose transform matrix is m (JSBSim's FGQuaternion(const FGMatrix33&)).
inline Q4 quat_from_matrix(const M3& m) {
  double q0 = 0.5 * std::sqrt(1.0 + m(0, 0) + m(1, 1) + m(2, 2));
  double t = 0.25 / q0;
  return quat_normalized(
      Q4(q0, t * (m(1, 2) - m(2, 1)), t * (m(2, 0) - m(0, 2)), t * (m(0, 1) - m(1, 0))));
}

inline Q4 quat_mul(const Q4& a, const Q4& b) {
  return {a(0) * b(0) - a(1) * b(1) - a(2) * b(2) - a(3) * b(3),
          a(0) * b(1) + a(1) * b(0) + a(2) * b(3) - a(3) * b(2),
          a(0) * b(2) - a(1) * b(3) + a(2) * b(0) + a(3) * b(1),
          a(0) * b(3) + a(1) * b(2) - a(2) * b(1) + a(3) * b(0)};
}

// Transform matrix reference -> body of a quaternion (Stevens & Lewis 1.3-32).
inline M3 quat_to_matrix(const Q4& q) {
  double q0q0 = q(0) * q(0), q1q1 = q(1) * q(1), q2q2 = q(2) * q(2), q3q3 = q(3) * q(3);
  double q0q1 = q(0) * q(1), q0q2 = q(0) * q(2), q0q3 = q(0) * q(3);
  double q1q2 = q(1) * q(2), q1q3 = q(1) * q(3), q2q3 = q(2) * q(3);
  return rows(q0q0 + q1q1 - q2q2 - q3q3, 2.0 * (q1q2 + q0q3), 2.0 * (q1q3 - q0q2),
              2.0 * (q1q2 - q0q3), q0q0 - q1q1 + q2q2 - q3q3, 2.0 * (q2q3 + q0q1),
              2.0 * (q1q3 + q0q2), 2.0 * (q2q3 - q0q1), q0q0 - q1q1 - q2q2 + q3q3);
}

// Euler angles of a transform matrix, psi in [0, 2pi).
inline V3 euler_from_matrix(const M3& t) {
  V3 e;
  e(0) = t(2, 2) == 0.0 ? 0.5 * kPi : std::atan2(t(1, 2), t(2, 2));
  if (t(0, 2) < -1.0)
    e(1) = 0.5 * kPi;
  else if (1.0 < t(0, 2))
    e(1) = -0.5 * kPi;
  else
    e(1) = std::asin(-t(0, 2));
  if (t(0, 0) == 0.0) {
    e(2) = 0.5 * kPi;
  } else {
    double psi = std::atan2(t(0, 1), t(0, 0));
    e(2) = psi < 0.0 ? psi + 2 * kPi : psi;
  }
  return e;
}

// JSBSim's Tw2b from the cosines and sines of alpha and beta.
inline M3 wind_to_body(double ca, double sa, double cb, double sb) {
  return rows(ca * cb, -ca * sb, -sa, sb, cb, 0.0, sa * cb, -sa * sb, ca);
}

// vt = |vt_ned| and alpha, beta, Tw2b from the airspeed vector (JSBSim's calcAeroAngles).
void set_airspeed_vector(InitialConditions& ic, const Eigen::Vector3d& vt_ned);

}  // namespace sortie::ic_detail
