#pragma once
// The empty mass as the mass stage reads it: the compiled numbers, or the hidden slots of the
// dispersed ones (model/dispersion.h).
#include <Eigen/Dense>

#include "libfdm/sim/model.h"

namespace sortie {

// The empty inertia matrix from the six numbers as written (ixx iyy izz ixy ixz iyz), with
// JSBSim's sign convention (negated_crossproduct_inertia, default true).
Eigen::Matrix3d empty_inertia(const double* I, bool negated_crossproduct);

struct EmptyMass {
  double weight_lbs;
  Eigen::Vector3d cg_in;  // structural frame [in]
  Eigen::Matrix3d J;      // about the empty CG [slug*ft^2]
};
EmptyMass empty_mass(const MassBalance& mb, const double* v);

}  // namespace sortie
