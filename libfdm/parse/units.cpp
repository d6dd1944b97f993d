#include "libfdm/parse/units.h"

#include <array>
#include <numbers>
#include <string>

namespace sortie {

namespace {

struct UnitPair {
  std::string_view from;
  std::string_view to;
  double factor;  // from * factor = to
};

constexpr double kMtoFt = 3.2808399;
constexpr double kCmToFt = 0.032808399;
constexpr double kKmToFt = 3280.8399;
constexpr double kFtToIn = 12.0;
constexpr double kM3toFt3 = 35.3146667;
constexpr double kLtrToIn3 = 61.0237441;
constexpr double kGalToFt3 = 0.133681;
constexpr double kLbsToKg = 0.45359237;
constexpr double kSlugToKg = 14.59390;
constexpr double kRadToDeg = 180.0 / std::numbers::pi;
constexpr double kKtsToFps = 1.6878098571;
constexpr double kLbsFt2ToNm2 = 14.5939 / (1.0 / kMtoFt);

// Each forward entry is followed by its inverse computed as 1/factor, as JSBSim does.
// The macro confuses clang-format 14 (it reads the products as pointer declarations).
// clang-format off
#define SORTIE_PAIR(a, b, f) UnitPair{a, b, (f)}, UnitPair{b, a, 1.0 / (f)}
constexpr std::array kUnitTable = {
    // Length
    SORTIE_PAIR("M", "FT", kMtoFt),
    SORTIE_PAIR("CM", "FT", kCmToFt),
    SORTIE_PAIR("KM", "FT", kKmToFt),
    SORTIE_PAIR("FT", "IN", kFtToIn),
    UnitPair{"IN", "M", (1.0 / kFtToIn) * (1.0 / kMtoFt)},
    UnitPair{"M", "IN", kMtoFt * kFtToIn},
    // Area
    SORTIE_PAIR("M2", "FT2", kMtoFt * kMtoFt),
    SORTIE_PAIR("CM2", "FT2", kCmToFt * kCmToFt),
    SORTIE_PAIR("M2", "IN2", (kMtoFt * kFtToIn) * (kMtoFt * kFtToIn)),
    SORTIE_PAIR("FT2", "IN2", 144.0),
    // Volume
    SORTIE_PAIR("IN3", "CC", 16.387064),
    SORTIE_PAIR("FT3", "IN3", 1728.0),
    SORTIE_PAIR("M3", "FT3", kM3toFt3),
    SORTIE_PAIR("LTR", "IN3", kLtrToIn3),
    SORTIE_PAIR("GAL", "FT3", kGalToFt3),
    UnitPair{"IN3", "GAL", (1.0 / 1728.0) * (1.0 / kGalToFt3)},
    UnitPair{"LTR", "GAL", kLtrToIn3 * ((1.0 / 1728.0) * (1.0 / kGalToFt3))},
    UnitPair{"M3", "GAL", 1000. * (kLtrToIn3 * ((1.0 / 1728.0) * (1.0 / kGalToFt3)))},
    UnitPair{"CC", "GAL", (1.0 / 16.387064) * ((1.0 / 1728.0) * (1.0 / kGalToFt3))},
    // Mass and weight
    SORTIE_PAIR("LBS", "KG", kLbsToKg),
    SORTIE_PAIR("SLUG", "KG", kSlugToKg),
    SORTIE_PAIR("SLUG", "LBS", 32.174049),  // JSBSim's slugtolb
    // Moments of inertia
    SORTIE_PAIR("SLUG*FT2", "KG*M2", 1.35594),
    // Angles and rates
    SORTIE_PAIR("RAD", "DEG", kRadToDeg),
    SORTIE_PAIR("RAD/SEC", "DEG/SEC", kRadToDeg),
    // Spring and damping
    SORTIE_PAIR("LBS/FT", "N/M", 14.5939),
    SORTIE_PAIR("LBS/FT/SEC", "N/M/SEC", 14.5939),
    SORTIE_PAIR("LBS/FT2/SEC2", "N/M2/SEC2", 47.880259),
    // Power, force
    SORTIE_PAIR("WATTS", "HP", 0.001341022),
    SORTIE_PAIR("N", "LBS", 0.22482),
    // Velocity
    SORTIE_PAIR("KTS", "FT/SEC", kKtsToFps),
    UnitPair{"M/S", "KTS", kMtoFt / kKtsToFps},
    SORTIE_PAIR("M/S", "FT/S", kMtoFt),
    SORTIE_PAIR("M/SEC", "FT/SEC", kMtoFt),
    SORTIE_PAIR("KM/SEC", "FT/SEC", kKmToFt),
    // Torque
    SORTIE_PAIR("FT*LBS", "N*M", 1.35581795),
    // Valve coefficient
    SORTIE_PAIR("M4*SEC/KG", "FT4*SEC/SLUG", kMtoFt * kMtoFt * kMtoFt * kMtoFt / (1.0 / kSlugToKg)),
    // Pressure
    SORTIE_PAIR("INHG", "PSF", 70.7180803),
    SORTIE_PAIR("ATM", "INHG", 29.9246899),
    SORTIE_PAIR("PSI", "INHG", 2.03625437),
    SORTIE_PAIR("INHG", "PA", 3386.0),
    SORTIE_PAIR("LBS/FT2", "N/M2", kLbsFt2ToNm2),
    SORTIE_PAIR("LBS/FT2", "PA", kLbsFt2ToNm2),
    SORTIE_PAIR("PSF", "PA", kLbsFt2ToNm2),
    UnitPair{"PSF", "LBS/FT2", 1.0},
    UnitPair{"LBS/FT2", "PSF", 1.0},
    // Mass flow
    UnitPair{"KG/MIN", "LBS/MIN", 1.0 / kLbsToKg},
    UnitPair{"KG/SEC", "LBS/SEC", 1.0 / kLbsToKg},
    SORTIE_PAIR("N/SEC", "LBS/SEC", 0.224808943),
    // Fuel consumption, density
    SORTIE_PAIR("LBS/HP*HR", "KG/KW*HR", 0.6083),
    SORTIE_PAIR("KG/L", "LBS/GAL", 8.3454045),
    // Gravitational parameter
    SORTIE_PAIR("FT3/SEC2", "M3/SEC2", 1.0 / kM3toFt3),
    // Units that are only ever used as themselves
    UnitPair{"VOLTS", "VOLTS", 1.0},
    UnitPair{"OHMS", "OHMS", 1.0},
    UnitPair{"AMPERES", "AMPERES", 1.0},
    UnitPair{"LBS/SEC", "LBS/SEC", 1.0},
    UnitPair{"FT/SEC2", "FT/SEC2", 1.0},
    UnitPair{"K", "K", 1.0},
    UnitPair{"R", "R", 1.0},
    UnitPair{"DEGR", "DEGR", 1.0},
};
// clang-format on
#undef SORTIE_PAIR

}  // namespace

bool is_known_unit(std::string_view unit) {
  for (const auto& p : kUnitTable)
    if (p.from == unit || p.to == unit) return true;
  return false;
}

std::optional<double> unit_factor(std::string_view from, std::string_view to) {
  if (from == to) return is_known_unit(from) ? std::optional<double>(1.0) : std::nullopt;
  for (const auto& p : kUnitTable)
    if (p.from == from && p.to == to) return p.factor;
  return std::nullopt;
}

double convert_units(double value, std::string_view from, std::string_view to,
                     const SourceLoc& where) {
  if (!is_known_unit(from)) throw LoadError(where, "unknown unit \"" + std::string(from) + "\"");
  auto f = unit_factor(from, to);
  if (!f)
    throw LoadError(where,
                    "unit \"" + std::string(from) + "\" cannot be converted to " + std::string(to));
  return value * *f;
}

}  // namespace sortie
