#pragma once
// Engines, thrusters and tanks: the compiled part (PropulsionModel, in Model) and what they
// change during a run (PropulsionState, in State). Equations follow JSBSim's FGPropulsion,
// FGTank, FGEngine and its engine/thruster classes; units are JSBSim's internal ones unless a
// member's comment says otherwise.
#include <Eigen/Dense>
#include <cstdint>
#include <string>
#include <vector>

#include "libfdm/model/function.h"
#include "libfdm/model/random.h"
#include "libfdm/model/table.h"

namespace sortie {

enum class TankType { kFuel, kOxidizer };
enum class GrainType { kNone, kCylindrical, kEndBurning, kFunction };

struct TankModel {
  std::string name;
  TankType type = TankType::kFuel;
  GrainType grain = GrainType::kNone;
  Eigen::Vector3d xyz_in = Eigen::Vector3d::Zero();    // full-tank CG, structural [in]
  Eigen::Vector3d drain_in = Eigen::Vector3d::Zero();  // drain location [in]
  double radius_in = 0.0, inertia_factor = 1.0;
  double capacity_lbs = 0.00001, initial_contents_lbs = 0.0, unusable_gal = 0.0;
  double initial_temperature_c = -9999.0;  // -9999: no temperature model
  double initial_standpipe_lbs = 0.0;
  int initial_priority = 1;
  double density = 6.6;  // [lbs/gal]; grains: [slug/in^3]
  double length_in = 0.0, inner_radius_in = 0.0;
  double area = 1.0;            // JSBSim's heat-transfer area [ft^2]
  Expr ixx_fn, iyy_fn, izz_fn;  // FUNCTION grains [slug*ft^2] after ixx_unit
  double ixx_unit = 1.0, iyy_unit = 1.0, izz_unit = 1.0;
  PropId contents = kNoProp, unusable = kNoProp, pct_full = kNoProp, density_p = kNoProp;
  PropId priority = kNoProp, external_flow = kNoProp;
  PropId ixx = kNoProp, iyy = kNoProp, izz = kNoProp, x = kNoProp, y = kNoProp, z = kNoProp;
};

struct TankState {
  double contents = 0.0;     // [lbs]
  double temperature = 0.0;  // [degC], -9999 when not modelled
  double standpipe = 0.0;    // [lbs]
  int priority = 1;
  bool selected = true;
  double pct_full = 0.0;
  double ixx = 0.0, iyy = 0.0, izz = 0.0;  // own inertia [slug*ft^2]
  double inner_radius_in = 0.0, length_in = 0.0;
  // Values published last (a different value in State::v means someone wrote the property).
  double pub_contents = 0.0, pub_unusable = 0.0, pub_priority = 0.0;
};

enum class ThrusterType { kDirect, kPropeller, kNozzle };

struct ThrusterModel {
  ThrusterType type = ThrusterType::kDirect;
  std::string name;
  Eigen::Vector3d xyz_in = Eigen::Vector3d::Zero();  // reference location [in]
  Eigen::Vector3d orient = Eigen::Vector3d::Zero();  // roll, pitch, yaw [rad]
  bool pointing = false;                             // fixed <pointing> direction
  Eigen::Matrix3d pointing_T = Eigen::Matrix3d::Identity();
  // Propeller (FGPropeller).
  double ixx = 0.0, diameter = 0.0, gear_ratio = 1.0;
  double diameter5 = 0.0;  // diameter^5 (std::pow at load), in the power coefficient
  int blades = 0;
  double min_pitch = 0.0, max_pitch = 0.0, min_rpm = 0.0, max_rpm = 0.0, reverse_pitch = 0.0;
  int constant_speed = 0;
  double sense = 1.0, sense_multiplier = 1.0, p_factor = 0.0, ct_factor = 1.0, cp_factor = 1.0;
  Table c_thrust, c_power, ct_mach, cp_mach;
  bool has_ct_mach = false, has_cp_mach = false;
  // Nozzle (FGNozzle).
  double nozzle_area = 0.0;  // [ft^2]
  // Slots.
  PropId x_ref = kNoProp, y_ref = kNoProp, z_ref = kNoProp;
  PropId x_pos = kNoProp, y_pos = kNoProp, z_pos = kNoProp;
  PropId pitch_angle = kNoProp, yaw_angle = kNoProp, reverser = kNoProp;
  PropId engine_rpm = kNoProp, advance_ratio = kNoProp, blade_angle = kNoProp;
  PropId thrust_coeff = kNoProp, prop_rpm = kNoProp, tip_mach = kNoProp, cs_mode = kNoProp;
  PropId induced_vel = kNoProp, prop_power = kNoProp, prop_torque = kNoProp, sense_p = kNoProp;
};

struct ThrusterState {
  double thrust = 0.0;  // [lbf]
  double reverser_angle = 0.0;
  Eigen::Vector3d acting_in = Eigen::Vector3d::Zero();  // acting location [in]
  double pitch_angle = 0.0, yaw_angle = 0.0;            // orientation [rad] (settable)
  Eigen::Vector3d F_body = Eigen::Vector3d::Zero(), M_body = Eigen::Vector3d::Zero();
  Eigen::Vector3d Mn = Eigen::Vector3d::Zero();  // thruster's own moment (torque, gyroscopic)
  // Propeller.
  double rpm = 0.0, pitch = 0.0, J = 0.0, ct = 0.0, tip_mach = 0.0, vinduced = 0.0;
  double power_required = 0.0, torque = 0.0, advance = 0.0, sense = 1.0;
  int constant_speed = 0;
  bool feathered = false, reversed = false;
  double reverse_coef = 0.0;
  // thruster_transform's last matrix and the bit patterns of the angles it was made from: the
  // three trig pairs are computed again only when an angle changes (three uses per frame).
  Eigen::Matrix3d T = Eigen::Matrix3d::Identity();
  std::uint64_t T_pitch_bits = 0, T_yaw_bits = 0;
  bool T_valid = false;
};

enum class EngineType { kPiston, kTurbine, kTurboprop, kRocket, kElectric, kBrushlessDC };

struct PistonModel {
  double min_mp_inhg = 6.5, max_mp_inhg = 28.5, mp_lag = 1.0, displacement_in3 = 360.0;
  double max_hp = 200.0, static_friction_hp = 1.5, spark_fail_drop = 1.0, cycles = 4.0;
  double idle_rpm = 600.0, max_rpm = 2800.0, isfc = -1.0, volumetric_eff = 0.85;
  double compression_ratio = 8.5, bore_in = 5.125, stroke_in = 4.375, cylinders = 4.0;
  double cylinder_head_mass_kg = 2.0, z_airbox = -999.0, ram_air_factor = 1.0;
  double peak_piston_speed_fps = 100.0, fmep_dynamic = 18400.0, fmep_static = 46500.0;
  double cooling_factor = 0.5144444, starter_gain = 1.0, starter_torque = -1.0;
  double starter_rpm = -1.0;
  double design_oil_temp = 358.0, oil_viscosity_index = 0.25, oil_relief_psi = 60.0;
  double oil_rpm_max = 0.0;
  double displacement_si = 0.0, rated_piston_speed_fps = 0.0, z_throttle = 0.0;
  double min_map = 0.0, max_map = 0.0;
  Table combustion, mixture;
  // Supercharging.
  int boost_speeds = 0;
  bool boosted = false, boost_override = false, boost_manual = false, takeoff_boost = false;
  double boost_loss_factor = 0.0, boost_switch_hysteresis = 0.0;
  double boost_mul[3] = {1, 1, 1}, rated_map[3] = {100000, 100000, 100000};
  double rated_rpm[3] = {2500, 2500, 2500}, takeoff_map[3] = {100000, 100000, 100000};
  double boost_switch_pressure[2] = {0, 0};
  PropId power_hp = kNoProp, friction_hp = kNoProp, bsfc = kNoProp, starter_norm = kNoProp;
  PropId vol_eff = kNoProp, map_pa = kNoProp, map_inhg = kNoProp, airbox = kNoProp;
  PropId ram_air = kNoProp, cooling = kNoProp, boost_speed = kNoProp, cht = kNoProp;
  PropId oil_temp = kNoProp, oil_press = kNoProp, egt = kNoProp, afr = kNoProp;
  PropId boostloss_factor = kNoProp, boostloss_hp = kNoProp;
};

struct TurbineModel {
  double mil_thrust = 10000.0, max_thrust = 10000.0, bypass_ratio = 0.0, bleed = 0.0;
  double tsfc = 0.8, atsfc = 1.7;
  Expr tsfc_fn, atsfc_fn;
  bool tsfc_is_fn = false, atsfc_is_fn = false;
  double idle_n1 = 30.0, idle_n2 = 60.0, max_n1 = 100.0, max_n2 = 100.0;
  double n1_spinup = 1.0, n2_spinup = 3.0, ignition_n1 = 5.21, ignition_n2 = 25.18;
  double n1_start_rate = 1.4, n2_start_rate = 2.0, n1_spindown = 2.0, n2_spindown = 2.0;
  int augmented = 0, aug_method = 0, injected = 0;
  double injection_time = 30.0, inj_water_norm0 = 0.0, inj_n1_inc0 = 0.0, inj_n2_inc0 = 0.0;
  bool disable_windmill = false;
  double idle_ff = 0.0;  // [lbs/hr]
  // Function outputs (pre-functions of the engine), kNoProp when absent.
  PropId idle_thrust = kNoProp, mil_thrust_fn = kNoProp, aug_thrust = kNoProp;
  PropId injection_fn = kNoProp, n1_spool_up = kNoProp, n1_spool_down = kNoProp;
  PropId n2_spool_up = kNoProp, n2_spool_down = kNoProp;
  double spool_delay[4] = {0, 0, 0, 0};  // default FGSpoolUp factors: N1 up/down, N2 up/down
  PropId n1 = kNoProp, n2 = kNoProp, injection_cmd = kNoProp, seized = kNoProp;
  PropId stalled = kNoProp, bleed_factor = kNoProp, max_n1_p = kNoProp, max_n2_p = kNoProp;
  PropId inj_timer = kNoProp, inj_water = kNoProp, inj_n1 = kNoProp, inj_n2 = kNoProp;
  PropId atsfc_p = kNoProp, tsfc_p = kNoProp;
};

struct RocketModel {
  double isp = 0.0;
  Expr isp_fn;
  bool isp_is_fn = false;
  double buildup_time = 0.0, sl_fuel_flow_max = 0.0, sl_oxi_flow_max = 0.0;
  double prop_flow_max = 0.0, mixture_ratio = 0.0;  // [lbs/s], oxidizer/fuel
  Table thrust_table;  // solid motors: vacuum thrust [lbf] against propellant burnt [lbs]
  bool solid = false;
  double thrust_variation = 0.0, total_isp_variation = 0.0;
  PropId total_impulse = kNoProp, total_vac_impulse = kNoProp, vac_thrust = kNoProp;
  PropId oxi_flow = kNoProp, mixture_ratio_p = kNoProp, isp_p = kNoProp;
};

// FGElectric: shaft power = throttle x <power>.
struct ElectricModel {
  double power_watts = 745.7;  // [W]
  PropId power_hp = kNoProp;
};

// FGBrushLessDCMotor: the three-constant motor model (Kv, coil resistance, no-load current).
struct BldcModel {
  double max_volts = 0.0, kv = 0.0;                     // [V], [rpm/V]
  double coil_resistance = 0.0, no_load_current = 0.0;  // [ohm], [A]
  double deceleration_factor = 1.0;
  double torque_constant = 6.1217;  // JSBSim's: torque [lbf*ft] = current [A] x this / Kv
  double max_current = 0.0;         // [A] stall current at max_volts plus the no-load current
  PropId power_hp = kNoProp, current_a = kNoProp;
};

// FGTurboProp: N1 lags the throttle, power from the EnginePowerRPM_N1 map times EnginePowerVC.
struct TurbopropModel {
  double idle_n1 = 30.0, max_n1 = 100.0, beta_range_end = 0.0, reverse_max_power = 0.0;
  double max_power = 0.0, psfc = 0.0, idle_max_delay = 1.0, max_starting_time = 999999.0;
  double starter_n1 = 0.0, ielu_max_torque = -1.0, itt_delay = 0.05;  // [%], [lbf*ft], [s]
  Table power_rpm_n1, itt_n1, combustion_eff_n1;  // [hp] (rpm, N1); [degC] (N1, run); (N1)
  Expr power_vc;                                  // EnginePowerVC as a table (deprecated form) ...
  bool have_power_vc_table = false;
  PropId power_vc_fn = kNoProp;  // ... or as an engine function's output
  PropId n1 = kNoProp, reverser = kNoProp, power_hp = kNoProp, itt = kNoProp;
  PropId eng_temp = kNoProp, ielu = kNoProp, combustion_eff = kNoProp;
};

struct EngineModel {
  std::string name;
  EngineType type = EngineType::kPiston;
  SourceLoc loc;
  std::vector<int> feeds;  // tank indices
  double min_throttle = 0.0, max_throttle = 1.0;
  double sl_fuel_flow_max = 0.0;
  double fuel_density = 6.02;  // [lbs/gal]
  std::vector<Function> pre_functions, post_functions;
  PistonModel piston;
  TurbineModel turbine;
  RocketModel rocket;
  ElectricModel electric;
  BldcModel bldc;
  TurbopropModel turboprop;
  ThrusterModel thruster;
  PropId set_running = kNoProp, thrust = kNoProp, ff_pps = kNoProp, ff_gph = kNoProp;
  PropId fuel_used = kNoProp;
  PropId throttle_cmd = kNoProp, throttle_pos = kNoProp, mixture_cmd = kNoProp;
  PropId mixture_pos = kNoProp, advance_cmd = kNoProp, advance_pos = kNoProp;
  PropId feather_cmd = kNoProp, feather_pos = kNoProp;
};

enum class TurbinePhase { kOff, kRun, kSpinUp, kStart, kStall, kSeize, kTrim };

struct EngineState {
  bool running = false, starved = false, cranking = false, starter = false;
  bool fuel_freeze = false;
  double fuel_flow_rate = 0.0;  // [lbs/s]
  double fuel_expended = 0.0, fuel_used = 0.0, pct_power = 0.0;
  double fuel_flow_pph = 0.0, fuel_flow_gph = 0.0;
  double pub_running = 0.0;
  // Piston.
  int magnetos = 0, boost_speed = 0;
  double tmap = 0.0, map = 0.0, map_inhg = 0.0, hp = 0.0, ihp = 0.0, pmep = 0.0, fmep = 0.0;
  double rpm = 0.0, egt_k = 0.0, cht_k = 0.0, oil_temp_k = 0.0, oil_press_psi = 0.0;
  double m_dot_air = 0.0, m_dot_fuel = 0.0, v_dot_air = 0.0, equivalence_ratio = 0.0;
  double rho_air = 0.0, combustion_eff = 0.0, boost_loss_hp = 0.0;
  double friction_hp = 0.0, isfc = 0.0, starter_gain = 1.0, vol_eff = 0.0, z_airbox = 0.0;
  double ram_air_factor = 1.0, cooling_factor = 0.0;
  // Turbine.
  TurbinePhase phase = TurbinePhase::kOff;
  double n1 = 0.0, n2 = 0.0, n2norm = 0.0, n1_factor = 0.0, n2_factor = 0.0;
  double egt_c = 0.0, epr = 1.0, nozzle_pos = 1.0, inlet_pos = 1.0, corrected_tsfc = 0.0;
  double throttle = 0.0, augment_cmd = 0.0, bleed = 0.0, max_n1 = 100.0, max_n2 = 100.0;
  double inj_timer = 0.0, inj_water_norm = 0.0, inj_n1_inc = 0.0, inj_n2_inc = 0.0;
  bool cutoff = true, stalled = false, seized = false, augmentation = false, injection = false;
  double pub_cutoff = 1.0;
  // Rocket.
  double propellant_flow_rate = 0.0, total_propellant = 0.0, oxidizer_flow_rate = 0.0;
  double oxidizer_expended = 0.0, burn_time = 0.0, impulse = 0.0, vac_impulse = 0.0;
  double vac_thrust = 0.0, isp = 0.0, mixture_ratio = 0.0;
  bool flameout = false;
  // Brushless DC motor (hp is shared with the piston).
  double current = 0.0;  // [A]
  // Turboprop (n1, phase, cutoff, oil, combustion_eff shared with the turbine).
  double itt_c = 0.0, eng_temp_c = 0.0, old_throttle = 0.0, start_time = -1.0;
  bool reversed = false, ielu_intervent = false;
  ThrusterState thruster;
};

struct PropulsionModel {
  std::vector<TankModel> tanks;
  std::vector<EngineModel> engines;
  double dump_rate_lbs_min = 0.0, refuel_rate_lbs_min = 6000.0;
  bool have_piston = false, have_turbo = false;
  PropId set_running = kNoProp, starter_cmd = kNoProp, cutoff_cmd = kNoProp;
  PropId magneto_cmd = kNoProp, active_engine = kNoProp, total_fuel = kNoProp;
  PropId total_oxidizer = kNoProp, refuel = kNoProp, fuel_dump = kNoProp, fuel_freeze = kNoProp;
  PropId fbx = kNoProp, fby = kNoProp, fbz = kNoProp, l = kNoProp, m = kNoProp, n = kNoProp;
};

// What the engines read (JSBSim's FGEngine::Inputs), gathered once per evaluation.
struct EngineInputs {
  double pressure = 0.0, pressure_ratio = 0.0, temperature = 0.0;  // [psf], -, [R]
  double density_ratio = 0.0, density = 0.0, soundspeed = 0.0;     // -, [slug/ft3], [ft/s]
  double total_pressure = 0.0, vc_kts = 0.0, vt = 0.0, qbar = 0.0, tat_c = 0.0, h_agl = 0.0;
  double alpha = 0.0, beta = 0.0;
  Eigen::Vector3d aero_uvw = Eigen::Vector3d::Zero(), aero_pqr = Eigen::Vector3d::Zero();
  Eigen::Vector3d pqri = Eigen::Vector3d::Zero();
  Eigen::Vector3d cg_in = Eigen::Vector3d::Zero();  // current CG, structural [in]
  double dt = 0.0;         // this evaluation's time step [s] (0 when integration is suspended)
  bool trim = false;       // JSBSim's trim status: no fuel burnt
  bool suspended = false;  // dt is 0 because integration is suspended (JSBSim's dT == 0)
  bool steady = false;     // steady-state probe: lags (manifold pressure) at their end value
  double frame_dt = 0.0;   // the frame's step [s] even where dt is 0 (kHold evaluations)
  // Per-engine controls (JSBSim copies them from FGFCS each frame).
  double throttle = 0.0, mixture = 0.0, advance = 0.0;
  bool feather = false;
  // For engine functions (<tsfc> as a function, FUNCTION grains).
  const double* v = nullptr;
  RngStream* rng = nullptr;
};

struct PropulsionState {
  std::vector<TankState> tanks;
  std::vector<EngineState> engines;
  std::vector<EngineState> scratch;  // kHold: engine states saved and restored
  std::vector<EngineInputs> inputs;  // this evaluation's engine inputs (JSBSim's `in`)
  bool fuel_freeze = false;
  double pub_starter = 0.0, pub_cutoff = 0.0;
  bool initialised = false;
};

}  // namespace sortie
