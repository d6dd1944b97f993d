#pragma once
// Ground reactions (gear and structure contacts, JSBSim's FGGroundReactions/FGLGear): the
// compiled part (GroundModel, in Model) and what they change during a run (GroundState, in
// State). Units: locations [in] structural frame, forces [lbf], lengths [ft], speeds [ft/s].
#include <Eigen/Dense>
#include <cstdint>
#include <string>
#include <vector>

#include "libfdm/model/function.h"
#include "libfdm/model/table.h"

namespace sortie {

enum class ContactType { kBogey, kStructure };
enum class DampType { kLinear, kSquare };
enum class SteerType { kSteer, kFixed, kCaster };
// JSBSim's FGLGear::BrakeGroup as FGFCS fills it: NOSE and TAIL brake with the center pedal.
enum class BrakeGroup { kNone, kLeft, kRight, kCenter };

struct GroundModel {
  struct Contact {
    std::string name;
    ContactType type = ContactType::kBogey;
    Eigen::Matrix3d T_gear = Eigen::Matrix3d::Identity();  // <orientation> (BOGEY only)
    double k_spring = 0.0;                                 // [lbf/ft]
    double b_damp = 0.0;     // [lbf/(ft/s)] or [lbf/(ft/s)^2] (SQUARE)
    double b_rebound = 0.0;  // same, when the strut extends
    DampType damp = DampType::kLinear, damp_rebound = DampType::kLinear;
    bool has_strut_function = false;
    Expr strut_force;  // <strut_force><function> [lbf], replaces spring and damper
    bool has_cornering = false;
    Table cornering;  // CORNERING_COEFF: side friction coefficient vs slip [deg]
    double max_steer_deg = 0.0;
    SteerType steer = SteerType::kFixed;
    BrakeGroup brake = BrakeGroup::kNone;
    bool retractable = false;
    // Property slots (the writable ones hold the parameters JSBSim lets a user change).
    PropId agl = kNoProp, wow = kNoProp, x = kNoProp, y = kNoProp, z = kNoProp;
    PropId compression = kNoProp, compression_speed = kNoProp;
    PropId static_mu = kNoProp, dynamic_mu = kNoProp, rolling_mu = kNoProp;
    PropId slip_deg = kNoProp, wheel_speed = kNoProp, side_mu = kNoProp;
    PropId steering_deg = kNoProp, castered = kNoProp, pos_norm = kNoProp;
    PropId solid = kNoProp, bumpiness = kNoProp, max_force = kNoProp;
    PropId rolling_factor = kNoProp, static_factor = kNoProp;
    PropId steer_pos_deg = kNoProp;  // fcs/steer-pos-deg[n] (steerable and castered units)
    SourceLoc loc;
  };
  std::vector<Contact> contacts;
};

// One friction constraint (JSBSim's LagrangeMultiplier): a force along `jacobian` (body frame)
// applied at `lever_arm` (body frame, from the CG [ft]), bounded by [min, max] [lbf].
struct FrictionMultiplier {
  Eigen::Vector3d jacobian = Eigen::Vector3d::Zero();
  Eigen::Vector3d lever_arm = Eigen::Vector3d::Zero();
  double min = 0.0, max = 0.0, value = 0.0;
  int unit = 0;  // contact index
  int axis = 0;  // 0 roll, 1 side, 2 dynamic
};

struct GroundState {
  struct Unit {
    bool wow = false, last_wow = false;
    bool use_fcs_gear_pos = false;  // JSBSim latches gear/gear-pos-norm once it leaves 1
    double steer_rad = 0.0;
    double steer_published_deg = 0.0;  // fcs/steer-pos-deg[n] as last written by us
    double wheel_slip_deg = 0.0;
    double compression = 0.0, compression_speed = 0.0;         // [ft], [ft/s]
    Eigen::Vector3d wheel_velocity = Eigen::Vector3d::Zero();  // gear frame [ft/s]
    double lambda[3] = {0.0, 0.0, 0.0};  // friction multipliers kept frame to frame [lbf]
    // cos and sin of steer_rad for the bits of steer_rad they were computed from (most wheels
    // never steer; each touching wheel uses them twice a frame).
    std::uint64_t steer_bits = 0;
    bool steer_trig_valid = false;
    double steer_cos = 1.0, steer_sin = 0.0;
  };
  std::vector<Unit> units;
  double last_steer_cmd = 0.0;
  // Filled by run_ground and solved in accelerations() (scratch of one evaluation). Sized once
  // for every contact (two each), so that neither a step nor a copied State allocates.
  std::vector<FrictionMultiplier> multipliers;
  std::size_t multiplier_count = 0;  // the first multiplier_count are this evaluation's
  std::vector<double> matrix, rhs;
  bool keep_multipliers = false;  // the evaluation advances the state (Discrete::kAdvance)
  double friction_dt = 0.0;       // JSBSim's DeltaT*rate seen by the friction solver [s]
};

}  // namespace sortie
