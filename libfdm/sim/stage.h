#pragma once
// What the stages of evaluate() share: the frame matrices computed once per evaluation, the
// evaluation mode for stateful components, and small helpers for property triples.
#include <Eigen/Dense>
#include <vector>

#include "libfdm/model/geodesy.h"
#include "libfdm/model/properties.h"

namespace sortie {

// How stateful components (filters, actuators, integrators, engines, gear, turbulence) treat
// their own state during one evaluation.
enum class Discrete {
  kAdvance,  // one frame (JSBSim's Run()): states step forward by their dt
  kHold,     // outputs from the current states, states unchanged (RK substeps, Jacobians)
  kSteady,   // trim: states take their steady state for the current inputs
};

// Frames that several stages share, computed once per evaluation.
struct Frames {
  Eigen::Matrix3d Ti2b, Tb2i, Tec2i, Ti2ec, Tl2ec, Tec2l, Tl2b, Tb2l, Tec2b, Tb2ec, Tw2b, Tb2w;
  Eigen::Vector3d r_ecef, uvw, pqr, omega;
  Geodetic geo;                             // of r_ecef
  double cos_alpha = 1.0, sin_alpha = 0.0;  // of aero/alpha-rad (set by the auxiliary stage)
};

inline void set3(std::vector<double>& v, PropId a, PropId b, PropId c, const Eigen::Vector3d& x) {
  v[a] = x[0];
  v[b] = x[1];
  v[c] = x[2];
}

inline Eigen::Vector3d get3(const std::vector<double>& v, PropId a, PropId b, PropId c) {
  return {v[a], v[b], v[c]};
}

// Structural [in] (x aft, y right, z up) to body [ft] relative to the CG.
inline Eigen::Vector3d structural_to_body(const Eigen::Vector3d& r_in,
                                          const Eigen::Vector3d& cg_in) {
  constexpr double kInchToFt = 1.0 / 12.0;
  return {-(r_in[0] - cg_in[0]) * kInchToFt, (r_in[1] - cg_in[1]) * kInchToFt,
          -(r_in[2] - cg_in[2]) * kInchToFt};
}

}  // namespace sortie
