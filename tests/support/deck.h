#pragma once
// Running `sortie run` on a JSBSim-style deck in a temporary root (symlinks to the read-only
// reference folders) and comparing its CSV outputs with what the JSBSim executable wrote.
#include <filesystem>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "tests/support/csv.h"
#include "tests/support/reference.h"

namespace sortie::test {

// Single-quoted for /bin/sh.
std::string quoted(const std::filesystem::path& p);
// "exit 3", or "exit 139 = signal 11" for a crash.
std::string exit_text(int code);
std::string tail(const std::string& s, std::size_t n = 3000);

struct Deck {
  std::string name;
  // (link name in the run root, target) pairs: the run root mirrors a JSBSim root.
  std::vector<std::pair<std::string, std::filesystem::path>> links;
  std::string args;  // sortie run arguments besides --root
  // (file the run writes relative to the root, JSBSim's file) pairs.
  std::vector<std::pair<std::string, std::filesystem::path>> outputs;
};

struct DeckRun {
  CommandResult result;
  std::filesystem::path root;
  std::string command;
};

// Runs a deck from a fresh temp dir that mirrors the JSBSim root through symlinks and is also
// the working directory, so outputs land there and ../shared/reference is never written.
DeckRun run_deck(const Deck& d);

// The whole JSBSim reference root linked folder by folder.
std::vector<std::pair<std::string, std::filesystem::path>> jsbsim_root_links();

// How far a column may be from JSBSim's.
struct Tolerance {
  double range_fraction = 0.0;      // of the column's range in JSBSim's output
  double magnitude_fraction = 0.0;  // of its largest magnitude (the larger of the two applies)
  bool noise_floor = true;          // absolute floors for physically-zero columns (by unit)
  double abs_floor_deg = 0.0;       // further absolute floors for angle [deg] and
  double abs_floor_rad_s = 0.0;     // angular-rate [rad/s] columns
  double t_max = std::numeric_limits<double>::infinity();  // compare records up to this time
  // Reference records sharing their time with another are not frames (JSBSim writes one per
  // evaluation of its linearization): dropped before comparing.
  bool drop_repeated_times = false;
};

// Header, record count, times and every column within tolerance (EXPECTs, named by `label`).
void compare_outputs(const std::string& label, const Table& out, const Table& ref,
                     const Tolerance& tol);

// Run and compare every output; removes the temp root when everything passed.
void check_parity(const Deck& d, const Tolerance& tol);

}  // namespace sortie::test
