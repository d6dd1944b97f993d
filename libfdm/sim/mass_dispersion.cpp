#include "libfdm/sim/mass_dispersion.h"

namespace sortie {

Eigen::Matrix3d empty_inertia(const double* I, bool negated_crossproduct) {
  const double ixx = I[0], iyy = I[1], izz = I[2], ixy = I[3], ixz = I[4], iyz = I[5];
  Eigen::Matrix3d J;
  if (!negated_crossproduct)
    J << ixx, ixy, -ixz, ixy, iyy, iyz, -ixz, iyz, izz;
  else
    J << ixx, -ixy, ixz, -ixy, iyy, -iyz, ixz, -iyz, izz;
  return J;
}

EmptyMass empty_mass(const MassBalance& mb, const double* v) {
  EmptyMass e{mb.empty_weight_lbs, mb.cg_empty_in, mb.J_empty};
  if (mb.empty_weight_slot != kNoProp) e.weight_lbs = v[mb.empty_weight_slot];
  for (int i = 0; i < 3; ++i)
    if (mb.cg_slot[i] != kNoProp) e.cg_in[i] = v[mb.cg_slot[i]];
  bool any = false;
  for (PropId s : mb.inertia_slot) any = any || s != kNoProp;
  if (any) {
    // Recover the numbers as written from J_empty, replace the dispersed ones, rebuild.
    const double sgn = mb.negated_crossproduct ? -1.0 : 1.0;
    const Eigen::Matrix3d& J0 = mb.J_empty;
    double I[6] = {J0(0, 0), J0(1, 1), J0(2, 2), sgn * J0(0, 1), -sgn * J0(0, 2), sgn * J0(1, 2)};
    for (int i = 0; i < 6; ++i)
      if (mb.inertia_slot[i] != kNoProp) I[i] = v[mb.inertia_slot[i]];
    e.J = empty_inertia(I, mb.negated_crossproduct);
  }
  return e;
}

}  // namespace sortie
