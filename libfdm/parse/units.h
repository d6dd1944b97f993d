#pragma once
// Unit conversion for unit= attributes. The factors are JSBSim's own pairwise table (so that an
// aircraft file converts to the same internal value in both programs), held as a constant array;
// converting from a unit to itself is always allowed.
#include <optional>
#include <string_view>

#include "libfdm/parse/error.h"

namespace sortie {

// Factor f such that value_in_from * f = value_in_to, or nullopt if the pair is not known.
std::optional<double> unit_factor(std::string_view from, std::string_view to);

// Converts or throws LoadError("unknown unit"/"cannot convert") located at `where`.
double convert_units(double value, std::string_view from, std::string_view to,
                     const SourceLoc& where);

// True when `unit` appears anywhere in the table.
bool is_known_unit(std::string_view unit);

}  // namespace sortie
