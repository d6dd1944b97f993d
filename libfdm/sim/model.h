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
#include "libfdm/sim/ground_model.h"
#include "libfdm/sim/propulsion_model.h"
#include "libfdm/sim/slots.h"
#include "libfdm/sim/systems_model.h"
#include "libfdm/sim/winds_model.h"

namespace sortie {

struct PointMass {
  std::string name;
  PropId weight = kNoProp;                            // [lbs], writable
  PropId x = kNoProp, y = kNoProp, z = kNoProp;       // structural location [in], writable
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  // own inertia [slug*ft^2]
  // A <form> shape's own inertia per pound of its (writable) weight [slug*ft^2/lbs]: JSBSim
  // recomputes the shape inertia whenever the weight is set.
  Eigen::Matrix3d inertia_per_lb = Eigen::Matrix3d::Zero();
};

struct MassBalance {
  double empty_weight_lbs = 0.0;
  Eigen::Vector3d cg_empty_in = Eigen::Vector3d::Zero();  // structural frame [in]
  Eigen::Matrix3d J_empty = Eigen::Matrix3d::Zero();      // about the empty CG [slug*ft^2]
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
  std::vector<Function> force[3];        // native force axes, summed
  std::vector<Function> moment[3];       // native moment axes, summed
  std::vector<Function> functions;       // other named functions in <aerodynamics>, run first
  std::vector<Function> force_at_cg[3];  // apply_at_cg="true": no moment transfer
  Expr rp_shift;                         // <aero_ref_pt_shift_x> [fraction of the chord]
  bool has_rp_shift = false;
  double hyst_min_rad = 0.0;  // <hysteresis_limits> (both zero: no hysteresis)
  double hyst_max_rad = 0.0;
};

enum class ForceFrame { kBody, kWind, kLocal, kInertial };

struct ExternalForce {
  std::string name;
  ForceFrame frame = ForceFrame::kBody;
  bool is_moment = false;
  Expr magnitude;                                            // [lbf] or [lbf*ft]
  PropId magnitude_out = kNoProp;                            // external_reactions/NAME/magnitude
  PropId dir_x = kNoProp, dir_y = kNoProp, dir_z = kNoProp;  // direction (writable)
  PropId loc_x = kNoProp, loc_y = kNoProp, loc_z = kNoProp;  // structural location [in]
};

struct Model {
  std::string name;  // fdm_config name=
  std::filesystem::path aircraft_file;
  PropertyRegistry props;
  CoreSlots s;
  Planet planet;
  MassBalance mass;
  Aerodynamics aero;
  std::vector<ExternalForce> external;
  std::vector<Function> system_functions;  // <function> at the top level or in systems
  // Named tables inside functions, as the read-only properties JSBSim binds (FGTable::bind):
  // written after each evaluation from that evaluation's inputs.
  std::vector<Function> named_tables;
  // Functions whose output is atmosphere/override/{temperature,pressure,density} [R, psf,
  // slug/ft^3]: run at the start of the atmosphere stage so the override applies to the same
  // evaluation (JSBSim reads such a property set by a function one frame late).
  struct AtmosphereOverride {
    enum Kind { kTemperature, kPressure, kDensity } kind;
    Function fn;
  };
  std::vector<AtmosphereOverride> atmosphere_functions;
  SystemsModel systems;  // FCS, autopilot and <system> channels
  PropulsionModel propulsion;
  GroundModel ground;
  WindsModel winds;
  std::vector<const char*> notes;  // load-time remarks printed by the CLI
};

}  // namespace sortie
