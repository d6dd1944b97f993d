#include "libfdm/sim/ground_friction.h"

#include <algorithm>
#include <cmath>

namespace sortie {

namespace {

using Eigen::Vector3d;

// Jac * M^-1 * Jac^T for a single rigid body: a[i][j] = U_i . (U_j/m + (J^-1 (r_j x U_j)) x r_i).
void assemble(const FrictionInputs& in, GroundState& gs, std::size_t n) {
  auto& mult = gs.multipliers;
  auto& a = gs.matrix;
  a.resize(n * n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vector3d& Ui = mult[i].jacobian;
    const Vector3d v1 = Ui / in.mass;
    const Vector3d v2 = in.Jinv * mult[i].lever_arm.cross(Ui);
    for (std::size_t j = 0; j < i; ++j) a[i * n + j] = a[j * n + i];
    for (std::size_t j = i; j < n; ++j)
      a[i * n + j] = mult[j].jacobian.dot(v1 + v2.cross(mult[j].lever_arm));
  }
}

// Right-hand side: cancel the contact points' relative velocity within one step (or only the
// acceleration when dt is 0), every row scaled by its diagonal.
void right_hand_side(const FrictionInputs& in, GroundState& gs, std::size_t n) {
  Vector3d vdot = in.uvw_dot, wdot = in.pqr_dot;
  if (gs.friction_dt > 0.0) {
    vdot += in.uvw / gs.friction_dt;  // flat, fixed terrain: no terrain velocity
    wdot += in.pqr / gs.friction_dt;
  }
  gs.rhs.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double d = gs.matrix[i * n + i];
    const FrictionMultiplier& fm = gs.multipliers[i];
    gs.rhs[i] = -fm.jacobian.dot(vdot + wdot.cross(fm.lever_arm)) / d;
    for (std::size_t j = 0; j < n; ++j) gs.matrix[i * n + j] /= d;
  }
}

void gauss_seidel(GroundState& gs, std::size_t n) {
  auto& mult = gs.multipliers;
  for (int iter = 0; iter < 50; ++iter) {
    double norm = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      const double lambda0 = mult[i].value;
      double dlambda = gs.rhs[i];
      for (std::size_t j = 0; j < n; ++j) dlambda -= gs.matrix[i * n + j] * mult[j].value;
      mult[i].value = std::clamp(lambda0 + dlambda, mult[i].min, mult[i].max);
      norm += std::abs(mult[i].value - lambda0);
    }
    if (norm < 1e-5) break;
  }
}

}  // namespace

void resolve_friction(const FrictionInputs& in, GroundState& gs, Vector3d& force,
                      Vector3d& moment) {
  force.setZero();
  moment.setZero();
  const std::size_t n = gs.multipliers.size();
  if (n == 0) return;
  assemble(in, gs, n);
  right_hand_side(in, gs, n);
  gauss_seidel(gs, n);
  for (const FrictionMultiplier& fm : gs.multipliers) {
    const Vector3d F = fm.value * fm.jacobian;
    force += F;
    moment += fm.lever_arm.cross(F);
    if (gs.keep_multipliers) gs.units[fm.unit].lambda[fm.axis] = fm.value;
  }
}

}  // namespace sortie
