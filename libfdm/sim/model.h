#pragma once
// The compiled, constant model: everything read from the XML once. A run never changes it;
// everything that changes lives in State (state.h).
#include <Eigen/Dense>
#include <filesystem>
#include <string>
#include <vector>

#include "libfdm/model/function.h"
#include "libfdm/model/planet.h"
#include "libfdm/model/properties.h"
#include "libfdm/sim/slots.h"

namespace sortie {

struct PointMass {
  std::string name;
  PropId weight = kNoProp;      // [lbs], writable
  PropId x = kNoProp, y = kNoProp, z = kNoProp;  // structural location [in], writable
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  // own inertia [slug*ft^2]
};

struct MassBalance {
  double empty_weight_lbs = 0.0;
  Eigen::Vector3d cg_empty_in = Eigen::Vector3d::Zero();  // structural frame [in]
  Eigen::Matrix3d J_empty = Eigen::Matrix3d::Zero();     // about the empty CG [slug*ft^2]
  std::vector<PointMass> point_masses;
  // Hidden slots of dispersed empty-mass numbers (model/dispersion.h); kNoProp: the numbers
  // above hold. Inertias in file order ixx iyy izz ixy ixz iyz, with the file's sign convention.
  PropId empty_weight_slot = kNoProp;
  PropId cg_slot[3] = {kNoProp, kNoProp, kNoProp};
  PropId inertia_slot[6] = {kNoProp, kNoProp, kNoProp, kNoProp, kNoProp, kNoProp};
  bool negated_crossproduct = true;
};

enum class AeroAxes { kWind, kBodyXYZ, kBodyAxialNormal, kStability };
enum class MomentAxes { kBody, kStability, kWind };

struct Aerodynamics {
  AeroAxes force_axes = AeroAxes::kBodyXYZ;
  MomentAxes moment_axes = MomentAxes::kBody;
  std::vector<Function> force[3];   // native force axes, summed
  std::vector<Function> moment[3];  // native moment axes, summed
  std::vector<Function> functions;  // other named functions in <aerodynamics>, run first
  double alpha_max_rad = 0.0;       // JSBSim's hysteresis limits (only published)
  double alpha_min_rad = 0.0;
};

enum class ForceFrame { kBody, kWind, kLocal, kInertial };

struct ExternalForce {
  std::string name;
  ForceFrame frame = ForceFrame::kBody;
  bool is_moment = false;
  Expr magnitude;                                  // [lbf] or [lbf*ft]
  PropId magnitude_out = kNoProp;                  // external_reactions/NAME/magnitude
  PropId dir_x = kNoProp, dir_y = kNoProp, dir_z = kNoProp;   // direction (writable)
  PropId loc_x = kNoProp, loc_y = kNoProp, loc_z = kNoProp;   // structural location [in]
};

// A <flight_control>/<system> fcs_function component (the only component built so far).
struct FcsFunction {
  std::string name;
  PropId out = kNoProp;            // the component's own property
  std::vector<PropId> outputs;     // <output> targets
  Expr expr;
  Expr clip_min, clip_max;
  bool clip = false;
};

struct Model {
  std::string name;                         // fdm_config name=
  std::filesystem::path aircraft_file;
  PropertyRegistry props;
  CoreSlots s;
  Planet planet;
  MassBalance mass;
  Aerodynamics aero;
  std::vector<ExternalForce> external;
  std::vector<Function> system_functions;   // <function> at the top level or in systems
  std::vector<FcsFunction> fcs;             // in execution order
  std::vector<const char*> notes;           // load-time remarks printed by the CLI
  struct Contact {
    Eigen::Vector3d location_in;  // structural [in]
    SourceLoc loc;
  };
  std::vector<Contact> contacts;  // ground contact points (forces arrive with issue 3)
};

}  // namespace sortie
