#pragma once
// Everything a run changes, in one copyable value: reset-and-rerun is "copy the initial State".
#include <Eigen/Dense>
#include <array>
#include <vector>

#include "libfdm/model/atmosphere.h"
#include "libfdm/model/random.h"
#include "libfdm/sim/cvode.h"
#include "libfdm/sim/ground_model.h"
#include "libfdm/sim/propulsion_model.h"
#include "libfdm/sim/systems_model.h"
#include "libfdm/sim/winds_model.h"

namespace sortie {

// The integrated state, as JSBSim's FGPropagate holds it.
struct EomState {
  Eigen::Vector3d r_eci = Eigen::Vector3d::Zero();  // inertial position [ft]
  Eigen::Vector3d v_eci = Eigen::Vector3d::Zero();  // inertial velocity, ECI frame [ft/s]
  Eigen::Vector4d q_i2b{1.0, 0.0, 0.0, 0.0};        // ECI -> body quaternion (scalar first)
  Eigen::Vector3d w_bi = Eigen::Vector3d::Zero();   // body rates wrt inertial, body frame [rad/s]
  double epa = 0.0;                                 // Earth position angle [rad]
};

// Time derivative of the integrated state (what the pure derivative function returns).
struct EomDerivative {
  Eigen::Vector4d q_dot = Eigen::Vector4d::Zero();  // [1/s]
  Eigen::Vector3d w_dot = Eigen::Vector3d::Zero();  // [rad/s^2]
  Eigen::Vector3d r_dot = Eigen::Vector3d::Zero();  // [ft/s] (= v_eci)
  Eigen::Vector3d v_dot = Eigen::Vector3d::Zero();  // [ft/s^2]
};

// Past derivatives of the multistep integrators, newest first (JSBSim keeps five).
struct IntegratorHistory {
  std::array<EomDerivative, 5> past;
};

// Where the run started (JSBSim's IC latitude and longitude, on the reference ellipsoid).
struct StartPoint {
  double lon_rad = 0.0;
  double lat_geod_rad = 0.0;
  Eigen::Vector3d r_ecef_ft = Eigen::Vector3d::Zero();  // at zero height above the ellipsoid
  double cos_lat = 1.0;                                 // cos(lat_geod_rad)
  Eigen::Matrix3d Tec2l = Eigen::Matrix3d::Identity();  // ECEF -> NED at the start
};

struct State {
  std::vector<double> v;  // every property value, indexed by PropId
  EomState x;
  EomDerivative xdot;  // derivative at the current x (computed by evaluate())
  IntegratorHistory history;
  double t = 0.0;   // [s]
  double dt = 0.0;  // [s]
  long frame = 0;
  bool integration_suspended = false;
  RngStream rng;
  // The run the named streams (turbulence, sensor noise) are keyed with, beside their seed
  // property: 0 outside a campaign, run_seed(campaign seed, run index) inside one, so that each
  // run draws its own noise whatever simulation/randomseed says.
  std::uint64_t stream_run = 0;
  StartPoint start;
  CvodeScratch cvode;  // solver memory for integrator 11 (not copied)
  // The subsystems' own run state (filter and actuator states, engine spool, gear, turbulence).
  SystemsState systems;
  PropulsionState propulsion;
  GroundState ground;
  WindsState winds;
  // Derived caches that still belong to the run (rebuilt when their inputs change).
  AtmosphereConfig atmosphere = make_atmosphere_config();
  double kinematic_viscosity = 0.0;  // [ft^2/s], for aero/Re
  double vapor_mass_fraction = 0.0;  // [kg/kg], carried step to step as JSBSim does
  // The CG of the last frame (FGMassBalance's vLastXYZcg) [in], unset until the first frame.
  Eigen::Vector3d last_cg_in = Eigen::Vector3d::Zero();
  bool last_cg_set = false;
};

}  // namespace sortie
