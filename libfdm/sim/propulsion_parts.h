#pragma once
// The pieces of the propulsion stage (propulsion_run.cpp): tanks, engines and thrusters as
// JSBSim's FGTank, FGPiston, FGTurbine, FGPropeller and FGThruster compute them.
#include <Eigen/Dense>

#include "libfdm/model/random.h"
#include "libfdm/sim/propulsion_model.h"

namespace sortie {

struct Model;
struct State;

inline constexpr double kSlugToLbs = 32.174049;
inline constexpr double kHpToFtLbSec = 550.0;
inline constexpr double kPsfToPa = 47.88;
inline constexpr double kPsfToInHg = 0.014138;
inline constexpr double kInHgToPa = 3386.38;
// JSBSim's in3tom3 = inchtoft^3 / m3toft3 (1.6387064e-5, exact); the 1.638706e-5 of older
// releases made c1723's fuel flow 2.44e-7 low while cranking, and the power after start.
inline constexpr double kIn3ToM3 =
    (1.0 / 12.0) * (1.0 / 12.0) * (1.0 / 12.0) / (1.0 / (0.3048 * 0.3048 * 0.3048));
inline constexpr double kFtToM = 0.3048;

inline double rankine_to_kelvin(double r) { return r / 1.8; }
inline double kelvin_to_fahrenheit(double k) { return 1.8 * k - 459.4; }

TankState initial_tank_state(const TankModel& t);
// FGTank::CalculateInertias. `v` may be null for non-FUNCTION grains.
void tank_inertias(const TankModel& t, TankState& s, const double* v, RngStream& rng);
double tank_drain(const TankModel& t, TankState& s, double used, const double* v, RngStream& rng);
double tank_fill(const TankModel& t, TankState& s, double amount, const double* v, RngStream& rng);
void tank_set_contents(const TankModel& t, TankState& s, double amount, const double* v,
                       RngStream& rng);
inline double tank_unusable(const TankModel& t, const double* v) {
  return v[t.unusable] * t.density;
}

// Engines: compute thrust (into the thruster) from the state, advancing it by in.dt.
void piston_calculate(const EngineModel& e, EngineState& s, const EngineInputs& in, double* v);
double piston_fuel_need(const EngineModel& e, EngineState& s, const EngineInputs& in);
void piston_init_running(const EngineModel& e, EngineState& s, EngineInputs& in);
void piston_reset(const EngineModel& e, EngineState& s, const EngineInputs& in);
void piston_publish(const EngineModel& e, const EngineState& s, double* v);
void piston_pull(const EngineModel& e, EngineState& s, const double* v);
// Steady state at propeller RPM `prop_rpm`: the manifold settled, the propeller's power left
// over [ft*lbf/s] (zero at the steady RPM). Changes `s` as a step would, apart from the RPM and
// the temperatures; the caller passes a scratch copy.
double piston_steady_excess(const EngineModel& e, EngineState& s, const EngineInputs& in,
                            double prop_rpm);
// The steady RPM solved directly (propulsion_steady.cpp): `s` left settled at it. False (and `s`
// untouched) for other engines, a still or variable-pitch propeller, or no root found.
bool piston_steady_rpm(const EngineModel& e, EngineState& s, const EngineInputs& in);

void turbine_calculate(const EngineModel& e, EngineState& s, const EngineInputs& in, double* v);
double turbine_fuel_need(const EngineModel& e, EngineState& s, const EngineInputs& in);
void turbine_init_running(const EngineModel& e, EngineState& s, EngineInputs& in, double* v);
void turbine_reset(const EngineModel& e, EngineState& s, const EngineInputs& in, double* v);
void turbine_publish(const EngineModel& e, const EngineState& s, double* v);
void turbine_pull(const EngineModel& e, EngineState& s, const double* v);

void rocket_calculate(const EngineModel& e, EngineState& s, const EngineInputs& in);
double rocket_fuel_need(const EngineModel& e, EngineState& s, const EngineInputs& in);
double rocket_oxidizer_need(const EngineModel& e, EngineState& s, const EngineInputs& in);
void rocket_reset(const EngineModel& e, EngineState& s);
void rocket_publish(const EngineModel& e, const EngineState& s, double* v);
void rocket_pull(const EngineModel& e, EngineState& s, const double* v);

// Electric motors (propulsion_electric.cpp): no fuel, nothing to start.
void electric_calculate(const EngineModel& e, EngineState& s, const EngineInputs& in);
void bldc_calculate(const EngineModel& e, EngineState& s, const EngineInputs& in);
// FGBrushLessDCMotor's torque [lbf*ft] at propeller `rpm` when the propeller's torque of the
// step before was `q_required`, for a step `dt` [s]; `current` [A] (may be null) gets the
// current drawn.
double bldc_torque(const BldcModel& b, double rpm, double q_required, double ixx, double dt,
                   double throttle, double* current);
// The torque [lbf*ft] at which FGBrushLessDCMotor's torque recursion stands still at `rpm`:
// the torque whose current drops the whole voltage across the coil, capped by the motor's
// torque line; zero when the voltage does not drive the no-load current.
double bldc_steady_torque(const BldcModel& b, double rpm, double throttle);
void electric_publish(const EngineModel& e, const EngineState& s, double* v);

// Turboprop (propulsion_turboprop.cpp); its fuel need is the turbine's.
void turboprop_calculate(const EngineModel& e, EngineState& s, const EngineInputs& in);
void turboprop_reset(const EngineModel& e, EngineState& s, const EngineInputs& in);
void turboprop_init_running(const EngineModel& e, EngineState& s, const EngineInputs& in);
// A running turboprop (or one leaving the trim phase to run) put in its run phase with N1,
// ITT and oil temperature at their steady values for the throttle; false when it is not running.
bool turboprop_steady_n1(const EngineModel& e, EngineState& s, const EngineInputs& in);
void turboprop_publish(const EngineModel& e, const EngineState& s, double* v);
void turboprop_pull(const EngineModel& e, EngineState& s, const double* v);

// Thrusters: FGThruster/FGPropeller::Calculate for the power [ft*lbf/s] or thrust [lbf] the
// engine hands over; then the body forces and moments about the CG (FGForce).
double propeller_calculate(const ThrusterModel& t, ThrusterState& s, const EngineInputs& in,
                           double engine_power);
double thruster_calculate(const ThrusterModel& t, ThrusterState& s, const EngineInputs& in,
                          double value);
// The propeller's power left over [ft*lbf/s] at its current RPM for the engine power given (what
// FGPropeller::Calculate turns into an RPM change), without moving anything but J and tip Mach.
double propeller_excess_power(const ThrusterModel& t, ThrusterState& s, const EngineInputs& in,
                              double engine_power);
// True when the blade pitch cannot move by itself (fixed pitch, or no constant-speed governor).
bool propeller_pitch_fixed(const ThrusterModel& t, const ThrusterState& s);
void thruster_body_forces(const ThrusterModel& t, ThrusterState& s, const EngineInputs& in);
void thruster_reset(const ThrusterModel& t, ThrusterState& s);
void thruster_publish(const ThrusterModel& t, const ThrusterState& s, double* v);
void thruster_pull(const ThrusterModel& t, ThrusterState& s, const double* v);
inline double thruster_engine_rpm(const ThrusterModel& t, const ThrusterState& s) {
  return t.type == ThrusterType::kPropeller ? s.rpm * t.gear_ratio : 0.0;
}
inline void thruster_set_rpm(ThrusterState& s, double rpm) { s.rpm = rpm; }

// Mass of the tanks for FGMassBalance: weight [lbs], moment [lbs*in] and inertia about the
// given CG [slug*ft^2] (JSBSim uses the CG of the previous evaluation for the inertia).
void propulsion_tank_mass(const Model& m, State& s, const Eigen::Vector3d& cg_in, double& weight,
                          Eigen::Vector3d& moment, Eigen::Matrix3d& J);

}  // namespace sortie
