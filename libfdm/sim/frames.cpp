#include "libfdm/sim/frames.h"

#include <cmath>
#include <numbers>

namespace sortie {

Eigen::Matrix3d quat_to_matrix(const Eigen::Vector4d& q) {
  const double q0 = q[0], q1 = q[1], q2 = q[2], q3 = q[3];
  const double q0q0 = q0 * q0, q1q1 = q1 * q1, q2q2 = q2 * q2, q3q3 = q3 * q3;
  const double q0q1 = q0 * q1, q0q2 = q0 * q2, q0q3 = q0 * q3;
  const double q1q2 = q1 * q2, q1q3 = q1 * q3, q2q3 = q2 * q3;
  Eigen::Matrix3d T;
  // One row of the matrix a line.
  // clang-format off
  T << q0q0 + q1q1 - q2q2 - q3q3, 2.0 * (q1q2 + q0q3), 2.0 * (q1q3 - q0q2),
      2.0 * (q1q2 - q0q3), q0q0 - q1q1 + q2q2 - q3q3, 2.0 * (q2q3 + q0q1),
      2.0 * (q1q3 + q0q2), 2.0 * (q2q3 - q0q1), q0q0 - q1q1 - q2q2 + q3q3;
  // clang-format on
  return T;
}

// Shepperd's method: pick the largest of the four squared components for accuracy.
Eigen::Vector4d matrix_to_quat(const Eigen::Matrix3d& T) {
  const double tr = T(0, 0) + T(1, 1) + T(2, 2);
  const double c[4] = {tr, T(0, 0), T(1, 1), T(2, 2)};
  int k = 0;
  for (int i = 1; i < 4; ++i)
    if (c[i] > c[k]) k = i;
  Eigen::Vector4d q;
  double s;
  switch (k) {
    case 0:
      s = std::sqrt(1.0 + tr);
      q << 0.5 * s, 0.5 * (T(1, 2) - T(2, 1)) / s, 0.5 * (T(2, 0) - T(0, 2)) / s,
          0.5 * (T(0, 1) - T(1, 0)) / s;
      break;
    case 1:
      s = std::sqrt(1.0 + T(0, 0) - T(1, 1) - T(2, 2));
      q << 0.5 * (T(1, 2) - T(2, 1)) / s, 0.5 * s, 0.5 * (T(0, 1) + T(1, 0)) / s,
          0.5 * (T(0, 2) + T(2, 0)) / s;
      break;
    case 2:
      s = std::sqrt(1.0 + T(1, 1) - T(0, 0) - T(2, 2));
      q << 0.5 * (T(2, 0) - T(0, 2)) / s, 0.5 * (T(1, 0) + T(0, 1)) / s, 0.5 * s,
          0.5 * (T(1, 2) + T(2, 1)) / s;
      break;
    default:
      s = std::sqrt(1.0 + T(2, 2) - T(0, 0) - T(1, 1));
      q << 0.5 * (T(0, 1) - T(1, 0)) / s, 0.5 * (T(2, 0) + T(0, 2)) / s,
          0.5 * (T(2, 1) + T(1, 2)) / s, 0.5 * s;
      break;
  }
  if (q[0] < 0.0) q = -q;
  return q;
}

Eigen::Vector4d euler_to_quat(double phi, double theta, double psi) {
  const double cph = std::cos(0.5 * phi), sph = std::sin(0.5 * phi);
  const double cth = std::cos(0.5 * theta), sth = std::sin(0.5 * theta);
  const double cps = std::cos(0.5 * psi), sps = std::sin(0.5 * psi);
  Eigen::Vector4d q;
  q << cph * cth * cps + sph * sth * sps, sph * cth * cps - cph * sth * sps,
      cph * sth * cps + sph * cth * sps, cph * cth * sps - sph * sth * cps;
  return q.normalized();
}

Eigen::Vector3d matrix_to_euler(const Eigen::Matrix3d& T) {
  double theta, phi, psi;
  const double s = -T(0, 2);
  if (s >= 1.0 || s <= -1.0) {  // gimbal lock: put all the yaw into roll
    theta = s >= 1.0 ? 0.5 * std::numbers::pi : -0.5 * std::numbers::pi;
    phi = std::atan(-T(2, 1) / T(1, 1));
    psi = 0.0;
  } else {
    theta = std::asin(s);
    phi = std::atan2(T(1, 2), T(2, 2));
    psi = std::atan2(T(0, 1), T(0, 0));
    if (psi < 0.0) psi += 2.0 * std::numbers::pi;
  }
  return {phi, theta, psi};
}

Eigen::Vector4d quat_derivative(const Eigen::Vector4d& q, const Eigen::Vector3d& w) {
  return {-0.5 * (q[1] * w[0] + q[2] * w[1] + q[3] * w[2]),
          0.5 * (q[0] * w[0] - q[3] * w[1] + q[2] * w[2]),
          0.5 * (q[3] * w[0] + q[0] * w[1] - q[1] * w[2]),
          0.5 * (-q[2] * w[0] + q[1] * w[1] + q[0] * w[2])};
}

}  // namespace sortie
