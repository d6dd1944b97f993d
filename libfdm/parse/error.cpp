#include "libfdm/parse/error.h"

namespace sortie {

std::string format_location(const SourceLoc& loc) {
  if (loc.file.empty()) return {};
  return loc.file + ":" + std::to_string(loc.line);
}

static std::string compose(const SourceLoc& loc, const std::string& message) {
  auto where = format_location(loc);
  return where.empty() ? message : where + ": " + message;
}

LoadError::LoadError(SourceLoc loc, const std::string& message)
    : std::runtime_error(compose(loc, message)), loc_(std::move(loc)), message_(message) {}

}  // namespace sortie
