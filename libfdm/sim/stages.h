#pragma once
// The vehicle stages of evaluate(), one per subsystem, in the order dynamics.cpp calls them.
#include <Eigen/Dense>

#include "libfdm/sim/model.h"
#include "libfdm/sim/stage.h"
#include "libfdm/sim/state.h"

namespace sortie {

// <flight_control>, <autopilot> and <system> channels (systems_run.cpp).
void run_systems(const Model& m, State& s, Discrete mode);

// Engines, thrusters and fuel (propulsion_run.cpp): forces [lbf] and moments about the CG
// [lbf*ft] in the body frame.
void run_propulsion(const Model& m, const Frames& f, State& s, Discrete mode, Eigen::Vector3d& F,
                    Eigen::Vector3d& M);

// Gear and contact forces (ground_run.cpp), body frame, moments about the CG.
void run_ground(const Model& m, const Frames& f, State& s, Discrete mode, Eigen::Vector3d& F,
                Eigen::Vector3d& M);

}  // namespace sortie
