#pragma once
// Ground friction resolution (JSBSim's FGAccelerations::CalculateFrictionForces): the friction
// multipliers registered by run_ground are solved so that the contact points stop sliding
// relative to the ground within one step, each bounded by its friction limit (projected
// Gauss-Seidel, Catto 2005).
#include <Eigen/Dense>

#include "libfdm/sim/ground_model.h"

namespace sortie {

struct FrictionInputs {
  double mass = 0.0;                 // [slug]
  Eigen::Matrix3d Jinv;              // inverse inertia [1/(slug*ft^2)]
  Eigen::Vector3d uvw, pqr;          // body velocity [ft/s] and rates [rad/s] relative to Earth
  Eigen::Vector3d uvw_dot, pqr_dot;  // accelerations before friction
};

// Solves gs.multipliers in place (and keeps them for the next frame when gs.keep_multipliers);
// returns the friction force [lbf] and moment about the CG [lbf*ft], body frame.
void resolve_friction(const FrictionInputs& in, GroundState& gs, Eigen::Vector3d& force,
                      Eigen::Vector3d& moment);

}  // namespace sortie
