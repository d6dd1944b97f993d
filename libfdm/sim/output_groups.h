#pragma once
// The output groups JSBSim knows (<simulation>ON</simulation>, <rates>ON</rates>, ...): for each,
// the exact header captions JSBSim writes, the property each column shows and how JSBSim prints
// it (FGOutputTextFile). Groups whose columns depend on the vehicle (coefficients, fcs,
// ground_reactions, propulsion) have no fixed table; the model supplies their columns.
#include <cstdint>
#include <span>
#include <string_view>

namespace sortie {

enum class OutputGroup : std::uint8_t {
  kSimulation,
  kAerosurfaces,
  kRates,
  kVelocities,
  kForces,
  kMoments,
  kAtmosphere,
  kMassProps,
  kPosition,
  kCoefficients,
  kFcs,
  kGroundReactions,
  kPropulsion,
};
inline constexpr int kOutputGroupCount = 13;

// One column of a fixed group: value = property * scale, printed with `precision` significant
// digits (std::ostream default float format, i.e. printf "%.*g").
struct GroupColumn {
  const char* caption;   // header text, exactly as JSBSim writes it
  const char* property;  // canonical property name the model must define
  double scale;          // 1, or JSBSim's radtodeg where it prints degrees of a radian property
  int precision;         // significant digits
};

// Groups in the order JSBSim writes them (header and rows).
std::span<const OutputGroup> output_groups_in_order();
// Element name in the directive ("massprops", "ground_reactions", ...).
std::string_view group_element_name(OutputGroup g);
// Fixed columns of a group; empty for simulation (JSBSim writes nothing for it) and for the
// vehicle-dependent groups.
std::span<const GroupColumn> group_columns(OutputGroup g);
// True for coefficients, fcs, ground_reactions and propulsion.
bool group_is_vehicle_dependent(OutputGroup g);
// Default precision JSBSim prints a vehicle-dependent group's values with (coefficients 6,
// fcs 9); ground reactions and propulsion mix precisions per column.
int vehicle_group_default_precision(OutputGroup g);

}  // namespace sortie
