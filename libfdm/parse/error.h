#pragma once
// Load-time errors: every bad input (malformed XML, unknown property, bad unit, impossible
// value) is reported as a LoadError carrying the file and line it came from. Nothing inside a
// running step throws; see sim/status.h for the run-time channel.
#include <stdexcept>
#include <string>

namespace sortie {

struct SourceLoc {
  std::string file;  // path as given to the loader
  int line = 0;      // 1-based; 0 when unknown (command line, generated)
};

class LoadError : public std::runtime_error {
 public:
  LoadError(SourceLoc loc, const std::string& message);
  const SourceLoc& where() const { return loc_; }
  const std::string& message() const { return message_; }

 private:
  SourceLoc loc_;
  std::string message_;
};

// "file:line: message" (or just "message" when the location is empty).
std::string format_location(const SourceLoc& loc);

}  // namespace sortie
