#include "libfdm/sim/output_groups.h"

#include <array>

namespace sortie {
namespace {

// JSBSim's FGJSBBase::radtodeg, written with the same digits so the products round alike.
constexpr double kR2D = 57.295779513082320876798154814105;

// FGOutputTextFile prints every group at precision 10 except where noted.
constexpr GroupColumn kAerosurfaces[] = {
    {"Aileron Command (norm)", "fcs/aileron-cmd-norm", 1.0, 10},
    {"Elevator Command (norm)", "fcs/elevator-cmd-norm", 1.0, 10},
    {"Rudder Command (norm)", "fcs/rudder-cmd-norm", 1.0, 10},
    {"Flap Command (norm)", "fcs/flap-cmd-norm", 1.0, 10},
    {"Left Aileron Position (deg)", "fcs/left-aileron-pos-rad", kR2D, 10},
    {"Right Aileron Position (deg)", "fcs/right-aileron-pos-rad", kR2D, 10},
    {"Elevator Position (deg)", "fcs/elevator-pos-rad", kR2D, 10},
    {"Rudder Position (deg)", "fcs/rudder-pos-rad", kR2D, 10},
    {"Flap Position (deg)", "fcs/flap-pos-rad", kR2D, 10},
};

constexpr GroupColumn kRates[] = {
    {"P (deg/s)", "velocities/p-rad_sec", kR2D, 10},
    {"Q (deg/s)", "velocities/q-rad_sec", kR2D, 10},
    {"R (deg/s)", "velocities/r-rad_sec", kR2D, 10},
    {"P dot (deg/s^2)", "accelerations/pdot-rad_sec2", kR2D, 10},
    {"Q dot (deg/s^2)", "accelerations/qdot-rad_sec2", kR2D, 10},
    {"R dot (deg/s^2)", "accelerations/rdot-rad_sec2", kR2D, 10},
    {"P_{inertial} (deg/s)", "velocities/pi-rad_sec", kR2D, 10},
    {"Q_{inertial} (deg/s)", "velocities/qi-rad_sec", kR2D, 10},
    {"R_{inertial} (deg/s)", "velocities/ri-rad_sec", kR2D, 10},
};

// JSBSim switches to precision 12 at V_{Total} and keeps it to the end of the group.
constexpr GroupColumn kVelocities[] = {
    {"q bar (psf)", "aero/qbar-psf", 1.0, 10},
    {"Reynolds Number", "aero/Re", 1.0, 10},
    {"V_{Total} (ft/s)", "velocities/vt-fps", 1.0, 12},
    {"V_{Inertial} (ft/s)", "velocities/eci-velocity-mag-fps", 1.0, 12},
    {"UBody", "velocities/u-fps", 1.0, 12},
    {"VBody", "velocities/v-fps", 1.0, 12},
    {"WBody", "velocities/w-fps", 1.0, 12},
    {"UdotBody", "accelerations/udot-ft_sec2", 1.0, 12},
    {"VdotBody", "accelerations/vdot-ft_sec2", 1.0, 12},
    {"WdotBody", "accelerations/wdot-ft_sec2", 1.0, 12},
    {"UdotBody_i", "accelerations/uidot-ft_sec2", 1.0, 12},
    {"VdotBody_i", "accelerations/vidot-ft_sec2", 1.0, 12},
    {"WdotBody_i", "accelerations/widot-ft_sec2", 1.0, 12},
    {"BodyAccel_X", "accelerations/body-accel-x-ft_sec2", 1.0, 12},
    {"BodyAccel_Y", "accelerations/body-accel-y-ft_sec2", 1.0, 12},
    {"BodyAccel_Z", "accelerations/body-accel-z-ft_sec2", 1.0, 12},
    {"Aero V_{X Body} (ft/s)", "velocities/u-aero-fps", 1.0, 12},
    {"Aero V_{Y Body} (ft/s)", "velocities/v-aero-fps", 1.0, 12},
    {"Aero V_{Z Body} (ft/s)", "velocities/w-aero-fps", 1.0, 12},
    {"V_{X_{inertial}} (ft/s)", "velocities/eci-x-fps", 1.0, 12},
    {"V_{Y_{inertial}} (ft/s)", "velocities/eci-y-fps", 1.0, 12},
    {"V_{Z_{inertial}} (ft/s)", "velocities/eci-z-fps", 1.0, 12},
    {"V_{X_{ecef}} (ft/s)", "velocities/ecef-x-fps", 1.0, 12},
    {"V_{Y_{ecef}} (ft/s)", "velocities/ecef-y-fps", 1.0, 12},
    {"V_{Z_{ecef}} (ft/s)", "velocities/ecef-z-fps", 1.0, 12},
    {"V_{North} (ft/s)", "velocities/v-north-fps", 1.0, 12},
    {"V_{East} (ft/s)", "velocities/v-east-fps", 1.0, 12},
    {"V_{Down} (ft/s)", "velocities/v-down-fps", 1.0, 12},
};

constexpr GroupColumn kForces[] = {
    {"F_{Drag} (lbs)", "forces/fwx-aero-lbs", 1.0, 10},
    {"F_{Side} (lbs)", "forces/fwy-aero-lbs", 1.0, 10},
    {"F_{Lift} (lbs)", "forces/fwz-aero-lbs", 1.0, 10},
    {"L/D", "forces/lod-norm", 1.0, 10},
    {"F_{Aero x} (lbs)", "forces/fbx-aero-lbs", 1.0, 10},
    {"F_{Aero y} (lbs)", "forces/fby-aero-lbs", 1.0, 10},
    {"F_{Aero z} (lbs)", "forces/fbz-aero-lbs", 1.0, 10},
    {"F_{Prop x} (lbs)", "forces/fbx-prop-lbs", 1.0, 10},
    {"F_{Prop y} (lbs)", "forces/fby-prop-lbs", 1.0, 10},
    {"F_{Prop z} (lbs)", "forces/fbz-prop-lbs", 1.0, 10},
    {"F_{Gear x} (lbs)", "forces/fbx-gear-lbs", 1.0, 10},
    {"F_{Gear y} (lbs)", "forces/fby-gear-lbs", 1.0, 10},
    {"F_{Gear z} (lbs)", "forces/fbz-gear-lbs", 1.0, 10},
    {"F_{Ext x} (lbs)", "forces/fbx-external-lbs", 1.0, 10},
    {"F_{Ext y} (lbs)", "forces/fby-external-lbs", 1.0, 10},
    {"F_{Ext z} (lbs)", "forces/fbz-external-lbs", 1.0, 10},
    {"F_{Buoyant x} (lbs)", "forces/fbx-buoyancy-lbs", 1.0, 10},
    {"F_{Buoyant y} (lbs)", "forces/fby-buoyancy-lbs", 1.0, 10},
    {"F_{Buoyant z} (lbs)", "forces/fbz-buoyancy-lbs", 1.0, 10},
    {"F_{Weight x} (lbs)", "forces/fbx-weight-lbs", 1.0, 10},
    {"F_{Weight y} (lbs)", "forces/fby-weight-lbs", 1.0, 10},
    {"F_{Weight z} (lbs)", "forces/fbz-weight-lbs", 1.0, 10},
    {"F_{Total x} (lbs)", "forces/fbx-total-lbs", 1.0, 10},
    {"F_{Total y} (lbs)", "forces/fby-total-lbs", 1.0, 10},
    {"F_{Total z} (lbs)", "forces/fbz-total-lbs", 1.0, 10},
};

constexpr GroupColumn kMoments[] = {
    {"L_{Aero} (ft-lbs)", "moments/l-aero-lbsft", 1.0, 10},
    {"M_{Aero} (ft-lbs)", "moments/m-aero-lbsft", 1.0, 10},
    {"N_{Aero} (ft-lbs)", "moments/n-aero-lbsft", 1.0, 10},
    {"L_{Aero MRC} (ft-lbs)", "moments/l-aero-mrc-lbsft", 1.0, 10},
    {"M_{Aero MRC} (ft-lbs)", "moments/m-aero-mrc-lbsft", 1.0, 10},
    {"N_{Aero MRC} (ft-lbs)", "moments/n-aero-mrc-lbsft", 1.0, 10},
    {"L_{Prop} (ft-lbs)", "moments/l-prop-lbsft", 1.0, 10},
    {"M_{Prop} (ft-lbs)", "moments/m-prop-lbsft", 1.0, 10},
    {"N_{Prop} (ft-lbs)", "moments/n-prop-lbsft", 1.0, 10},
    {"L_{Gear} (ft-lbs)", "moments/l-gear-lbsft", 1.0, 10},
    {"M_{Gear} (ft-lbs)", "moments/m-gear-lbsft", 1.0, 10},
    {"N_{Gear} (ft-lbs)", "moments/n-gear-lbsft", 1.0, 10},
    {"L_{ext} (ft-lbs)", "moments/l-external-lbsft", 1.0, 10},
    {"M_{ext} (ft-lbs)", "moments/m-external-lbsft", 1.0, 10},
    {"N_{ext} (ft-lbs)", "moments/n-external-lbsft", 1.0, 10},
    {"L_{Buoyant} (ft-lbs)", "moments/l-buoyancy-lbsft", 1.0, 10},
    {"M_{Buoyant} (ft-lbs)", "moments/m-buoyancy-lbsft", 1.0, 10},
    {"N_{Buoyant} (ft-lbs)", "moments/n-buoyancy-lbsft", 1.0, 10},
    {"L_{Total} (ft-lbs)", "moments/l-total-lbsft", 1.0, 10},
    {"M_{Total} (ft-lbs)", "moments/m-total-lbsft", 1.0, 10},
    {"N_{Total} (ft-lbs)", "moments/n-total-lbsft", 1.0, 10},
};

constexpr GroupColumn kAtmosphere[] = {
    {"Rho (slugs/ft^3)", "atmosphere/rho-slugs_ft3", 1.0, 10},
    {"Absolute Viscosity", "atmosphere/absolute-viscosity", 1.0, 10},
    {"Kinematic Viscosity", "atmosphere/kinematic-viscosity", 1.0, 10},
    {"Temperature (R)", "atmosphere/T-R", 1.0, 10},
    {"P_{SL} (psf)", "atmosphere/P-sl-psf", 1.0, 10},
    {"P_{Ambient} (psf)", "atmosphere/P-psf", 1.0, 10},
    {"Turbulence Magnitude (ft/sec)", "atmosphere/turb-magnitude-fps", 1.0, 10},
    {"Turbulence X Direction (deg)", "atmosphere/turb-direction", 1.0, 10},
    {"Wind V_{North} (ft/s)", "atmosphere/total-wind-north-fps", 1.0, 10},
    {"Wind V_{East} (ft/s)", "atmosphere/total-wind-east-fps", 1.0, 10},
    {"Wind V_{Down} (ft/s)", "atmosphere/total-wind-down-fps", 1.0, 10},
    {"Roll Turbulence (deg/sec)", "atmosphere/p-turb-rad_sec", kR2D, 10},
    {"Pitch Turbulence (deg/sec)", "atmosphere/q-turb-rad_sec", kR2D, 10},
    {"Yaw Turbulence (deg/sec)", "atmosphere/r-turb-rad_sec", kR2D, 10},
};

// JSBSim dumps its inertia matrix J row by row; the off-diagonal entries are J's own elements
// (JSBSim stores the products of inertia negated there), not the inertia/ixy-style properties.
constexpr GroupColumn kMassProps[] = {
    {"I_{xx}", "inertia/ixx-slugs_ft2", 1.0, 10},  {"I_{xy}", "inertia/j-xy-slugs_ft2", 1.0, 10},
    {"I_{xz}", "inertia/j-xz-slugs_ft2", 1.0, 10}, {"I_{yx}", "inertia/j-yx-slugs_ft2", 1.0, 10},
    {"I_{yy}", "inertia/iyy-slugs_ft2", 1.0, 10},  {"I_{yz}", "inertia/j-yz-slugs_ft2", 1.0, 10},
    {"I_{zx}", "inertia/j-zx-slugs_ft2", 1.0, 10}, {"I_{zy}", "inertia/j-zy-slugs_ft2", 1.0, 10},
    {"I_{zz}", "inertia/izz-slugs_ft2", 1.0, 10},  {"Mass", "inertia/mass-slugs", 1.0, 10},
    {"Weight", "inertia/weight-lbs", 1.0, 10},     {"X_{cg}", "inertia/cg-x-in", 1.0, 10},
    {"Y_{cg}", "inertia/cg-y-in", 1.0, 10},        {"Z_{cg}", "inertia/cg-z-in", 1.0, 10},
};

// Position is printed at precision 14, the ECI and ECEF coordinates at 18.
constexpr GroupColumn kPosition[] = {
    {"Altitude ASL (ft)", "position/h-sl-ft", 1.0, 14},
    {"Altitude AGL (ft)", "position/h-agl-ft", 1.0, 14},
    {"Phi (deg)", "attitude/phi-rad", kR2D, 14},
    {"Theta (deg)", "attitude/theta-rad", kR2D, 14},
    {"Psi (deg)", "attitude/psi-rad", kR2D, 14},
    {"Q(1)_{LOCAL}", "attitude/quat-local-1", 1.0, 14},
    {"Q(2)_{LOCAL}", "attitude/quat-local-2", 1.0, 14},
    {"Q(3)_{LOCAL}", "attitude/quat-local-3", 1.0, 14},
    {"Q(4)_{LOCAL}", "attitude/quat-local-4", 1.0, 14},
    {"Q(1)_{ECEF}", "attitude/quat-ecef-1", 1.0, 14},
    {"Q(2)_{ECEF}", "attitude/quat-ecef-2", 1.0, 14},
    {"Q(3)_{ECEF}", "attitude/quat-ecef-3", 1.0, 14},
    {"Q(4)_{ECEF}", "attitude/quat-ecef-4", 1.0, 14},
    {"Q(1)_{ECI}", "attitude/quat-eci-1", 1.0, 14},
    {"Q(2)_{ECI}", "attitude/quat-eci-2", 1.0, 14},
    {"Q(3)_{ECI}", "attitude/quat-eci-3", 1.0, 14},
    {"Q(4)_{ECI}", "attitude/quat-eci-4", 1.0, 14},
    {"Alpha (deg)", "aero/alpha-rad", kR2D, 14},
    {"Beta (deg)", "aero/beta-rad", kR2D, 14},
    {"Latitude (deg)", "position/lat-gc-deg", 1.0, 14},
    {"Latitude Geodetic (deg)", "position/lat-geod-deg", 1.0, 14},
    {"Longitude (deg)", "position/long-gc-deg", 1.0, 14},
    {"X_{ECI} (ft)", "position/eci-x-ft", 1.0, 18},
    {"Y_{ECI} (ft)", "position/eci-y-ft", 1.0, 18},
    {"Z_{ECI} (ft)", "position/eci-z-ft", 1.0, 18},
    {"X_{ECEF} (ft)", "position/ecef-x-ft", 1.0, 18},
    {"Y_{ECEF} (ft)", "position/ecef-y-ft", 1.0, 18},
    {"Z_{ECEF} (ft)", "position/ecef-z-ft", 1.0, 18},
    {"Earth Position Angle (deg)", "position/epa-rad", kR2D, 14},
    {"Distance AGL (ft)", "position/h-agl-ft", 1.0, 14},
    {"Terrain Elevation (ft)", "position/terrain-elevation-asl-ft", 1.0, 14},
};

constexpr std::array<OutputGroup, kOutputGroupCount> kOrder = {
    OutputGroup::kSimulation,   OutputGroup::kAerosurfaces, OutputGroup::kRates,
    OutputGroup::kVelocities,   OutputGroup::kForces,       OutputGroup::kMoments,
    OutputGroup::kAtmosphere,   OutputGroup::kMassProps,    OutputGroup::kPosition,
    OutputGroup::kCoefficients, OutputGroup::kFcs,          OutputGroup::kGroundReactions,
    OutputGroup::kPropulsion,
};

}  // namespace

std::span<const OutputGroup> output_groups_in_order() { return kOrder; }

std::string_view group_element_name(OutputGroup g) {
  switch (g) {
    case OutputGroup::kSimulation:
      return "simulation";
    case OutputGroup::kAerosurfaces:
      return "aerosurfaces";
    case OutputGroup::kRates:
      return "rates";
    case OutputGroup::kVelocities:
      return "velocities";
    case OutputGroup::kForces:
      return "forces";
    case OutputGroup::kMoments:
      return "moments";
    case OutputGroup::kAtmosphere:
      return "atmosphere";
    case OutputGroup::kMassProps:
      return "massprops";
    case OutputGroup::kPosition:
      return "position";
    case OutputGroup::kCoefficients:
      return "coefficients";
    case OutputGroup::kFcs:
      return "fcs";
    case OutputGroup::kGroundReactions:
      return "ground_reactions";
    case OutputGroup::kPropulsion:
      return "propulsion";
  }
  return "";
}

std::span<const GroupColumn> group_columns(OutputGroup g) {
  switch (g) {
    case OutputGroup::kAerosurfaces:
      return kAerosurfaces;
    case OutputGroup::kRates:
      return kRates;
    case OutputGroup::kVelocities:
      return kVelocities;
    case OutputGroup::kForces:
      return kForces;
    case OutputGroup::kMoments:
      return kMoments;
    case OutputGroup::kAtmosphere:
      return kAtmosphere;
    case OutputGroup::kMassProps:
      return kMassProps;
    case OutputGroup::kPosition:
      return kPosition;
    default:
      return {};
  }
}

bool group_is_vehicle_dependent(OutputGroup g) {
  return g == OutputGroup::kCoefficients || g == OutputGroup::kFcs ||
         g == OutputGroup::kGroundReactions || g == OutputGroup::kPropulsion;
}

int vehicle_group_default_precision(OutputGroup g) {
  switch (g) {
    case OutputGroup::kCoefficients:
      return 6;
    case OutputGroup::kFcs:
      return 9;
    default:
      return 6;
  }
}

}  // namespace sortie
