#pragma once
// The table a `sortie trim --sweep` produces and its two file formats (CSV, HDF5).
#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

namespace sortie::cli {

struct SweepTable {
  std::vector<std::string> parameters, variables, residuals;  // column names
  struct Row {
    std::vector<double> point, variables, residuals;  // in the order of the names
    bool converged = false;
    int iterations = 0;
    double seconds = 0.0;
    std::string reason;  // empty when converged
  };
  std::vector<Row> rows;
  std::string command_line;
};

// Header `<parameters>,converged,<variables>,residual:<residuals>,iterations,seconds,reason`;
// 12 significant digits; the reason in double quotes (its own quotes become ').
void write_sweep_csv(const SweepTable& t, std::ostream& out);
// Layout in docs/trim.md ("Sweep output as HDF5"). Throws std::runtime_error when HDF5 fails.
void write_sweep_h5(const SweepTable& t, const std::filesystem::path& file);
// Units of a sweep parameter, trim variable or trim target by name ("" when unknown).
std::string trim_name_units(const std::string& name);

}  // namespace sortie::cli
