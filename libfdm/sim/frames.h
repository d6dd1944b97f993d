#pragma once
// Rotation helpers in JSBSim's conventions: quaternions are scalar-first and represent the
// rotation from a reference frame to the body; T(q) is the matrix taking reference-frame
// components to body components.
#include <Eigen/Dense>

#include "libfdm/model/geodesy.h"  // eci_to_ecef

namespace sortie {

Eigen::Matrix3d quat_to_matrix(const Eigen::Vector4d& q);
Eigen::Vector4d matrix_to_quat(const Eigen::Matrix3d& T);
// Quaternion of a 3-2-1 (psi, theta, phi) rotation from the reference frame to the body.
Eigen::Vector4d euler_to_quat(double phi, double theta, double psi);
// Euler angles (phi, theta, psi) of a reference->body matrix; psi in [0, 2pi).
Eigen::Vector3d matrix_to_euler(const Eigen::Matrix3d& T);
// dq/dt for body rates w (relative to the quaternion's reference frame), in the body frame.
Eigen::Vector4d quat_derivative(const Eigen::Vector4d& q, const Eigen::Vector3d& w);

}  // namespace sortie
