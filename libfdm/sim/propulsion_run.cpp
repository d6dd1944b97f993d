#include "libfdm/sim/stages.h"

namespace sortie {

void run_propulsion(const Model& /*m*/, const Frames& /*f*/, State& /*s*/, Discrete /*mode*/,
                    Eigen::Vector3d& F, Eigen::Vector3d& M) {
  F.setZero();
  M.setZero();
}

}  // namespace sortie
