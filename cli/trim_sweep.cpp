// Writers of a trim sweep table: CSV (one line per point) and HDF5 (one dataset per column).
#include "cli/trim_sweep.h"

#include <hdf5.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <stdexcept>
#include <utility>

#include "campaign/hdf5_util.h"
#include "sortie_version.h"

namespace sortie::cli {

namespace h5 = campaign::h5;

std::string trim_name_units(const std::string& name) {
  static constexpr std::array<std::pair<const char*, const char*>, 13> exact = {{
      {"vt", "ft/s"},
      {"altitude", "ft"},
      {"alpha", "rad"},
      {"beta", "rad"},
      {"phi", "rad"},
      {"theta", "rad"},
      {"psi", "rad"},
      {"udot", "ft/s^2"},
      {"vdot", "ft/s^2"},
      {"wdot", "ft/s^2"},
      {"pdot", "rad/s^2"},
      {"qdot", "rad/s^2"},
      {"rdot", "rad/s^2"},
  }};
  for (const auto& [n, u] : exact)
    if (name == n) return u;
  // JSBSim's property naming convention: the unit is the last '-' suffix.
  static constexpr std::array<std::pair<const char*, const char*>, 14> suffix = {{
      {"-rad", "rad"},
      {"-deg", "deg"},
      {"-ft", "ft"},
      {"-fps", "ft/s"},
      {"-rad_sec", "rad/s"},
      {"-deg_sec", "deg/s"},
      {"-kts", "kt"},
      {"-psf", "lbf/ft^2"},
      {"-lbs", "lbf"},
      {"-slugs", "slug"},
      {"-norm", "1"},
      {"-sec", "s"},
      {"-rpm", "rpm"},
      {"-fps2", "ft/s^2"},
  }};
  for (const auto& [s, u] : suffix) {
    const std::string sx = s;
    if (name.size() > sx.size() && name.compare(name.size() - sx.size(), sx.size(), sx) == 0)
      return u;
  }
  return "";
}

void write_sweep_csv(const SweepTable& t, std::ostream& out) {
  out.precision(12);
  for (const auto& n : t.parameters) out << n << ",";
  out << "converged";
  for (const auto& n : t.variables) out << "," << n;
  for (const auto& n : t.residuals) out << ",residual:" << n;
  out << ",iterations,seconds,reason\n";
  for (const auto& r : t.rows) {
    for (double x : r.point) out << x << ",";
    out << (r.converged ? 1 : 0);
    for (double x : r.variables) out << "," << x;
    for (double x : r.residuals) out << "," << x;
    std::string reason = r.reason;
    std::replace(reason.begin(), reason.end(), '"', '\'');
    out << "," << r.iterations << "," << r.seconds << ",\"" << reason << "\"\n";
  }
}

namespace {

// One float64[points] dataset per name under /<group> (a property path makes nested groups),
// and the names in column order in /<list>.
template <class Get>
void write_columns(hid_t file, const char* group, const char* list,
                   const std::vector<std::string>& names, const SweepTable& t, Get get) {
  h5::Handle g = h5::group(file, group, true);
  h5::write_strings(file, list, names);
  for (std::size_t c = 0; c < names.size(); ++c) {
    std::vector<double> col;
    for (const auto& r : t.rows) col.push_back(get(r)[c]);
    const std::string& path = names[c];
    h5::make_parents(g, path);
    h5::write_array(g, path.c_str(), H5T_NATIVE_DOUBLE, col.data(), col.size(), 0, false);
    h5::Handle d = h5::object(g, path.c_str());
    h5::attr_string(d, "name", names[c]);
    const std::string u = trim_name_units(names[c]);
    if (!u.empty()) h5::attr_string(d, "units", u);
  }
}

}  // namespace

void write_sweep_h5(const SweepTable& t, const std::filesystem::path& file) {
  h5::Handle f(h5::check(H5Fcreate(file.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT),
                         ("H5Fcreate " + file.string()).c_str()),
               H5Fclose);
  h5::attr_string(f, "sortie_version", SORTIE_VERSION);
  h5::attr_string(f, "git_commit", SORTIE_GIT_COMMIT);
  h5::attr_string(f, "command_line", t.command_line);
  h5::attr_u64(f, "points", t.rows.size());
  write_columns(
      f, "parameters", "parameter_names", t.parameters, t,
      [](const SweepTable::Row& r) -> auto& { return r.point; });
  write_columns(
      f, "variables", "variable_names", t.variables, t,
      [](const SweepTable::Row& r) -> auto& { return r.variables; });
  write_columns(
      f, "residuals", "residual_names", t.residuals, t,
      [](const SweepTable::Row& r) -> auto& { return r.residuals; });
  const hsize_t n = t.rows.size();
  std::vector<std::uint8_t> ok;
  std::vector<std::int32_t> iterations;
  std::vector<double> seconds;
  std::vector<std::string> reason;
  for (const auto& r : t.rows) {
    ok.push_back(r.converged ? 1 : 0);
    iterations.push_back(r.iterations);
    seconds.push_back(r.seconds);
    reason.push_back(r.reason);
  }
  h5::write_array(f, "converged", H5T_NATIVE_UINT8, ok.data(), n, 0, false);
  h5::write_array(f, "iterations", H5T_NATIVE_INT32, iterations.data(), n, 0, false);
  h5::write_array(f, "seconds", H5T_NATIVE_DOUBLE, seconds.data(), n, 0, false);
  h5::attr_string(h5::object(f, "seconds"), "units", "s");
  h5::write_strings(f, "reason", reason);
}

}  // namespace sortie::cli
