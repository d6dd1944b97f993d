// HDF5 export of a state space and its modes (layout in docs/trim.md, "Linear model as HDF5").
#include <hdf5.h>

#include <cstdint>
#include <limits>

#include "campaign/hdf5_util.h"
#include "linearize/linearize.h"

namespace sortie::lin {

namespace {

namespace h5 = campaign::h5;

void matrix(hid_t f, const char* name, const Eigen::MatrixXd& M) {
  const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> r = M;
  const hsize_t rows = static_cast<hsize_t>(M.rows()), cols = static_cast<hsize_t>(M.cols());
  // A 2-D dataset even when a dimension is 0 (no inputs, no outputs).
  const hsize_t d[2] = {rows, cols};
  h5::Handle sp(h5::check(H5Screate_simple(2, d, nullptr), name), H5Sclose);
  h5::Handle ds(
      h5::check(H5Dcreate2(f, name, H5T_IEEE_F64LE, sp, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                name),
      H5Dclose);
  if (rows && cols && H5Dwrite(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, r.data()) < 0)
    throw std::runtime_error(std::string("HDF5: writing ") + name + " failed");
}

void vector(hid_t f, const char* name, const Eigen::VectorXd& v) {
  h5::write_array(f, name, H5T_NATIVE_DOUBLE, v.data(), static_cast<hsize_t>(v.size()), 0, false);
}

void column(hid_t g, const char* name, const std::vector<double>& v, const char* units) {
  h5::write_array(g, name, H5T_NATIVE_DOUBLE, v.data(), v.size(), 0, false);
  if (*units) h5::attr_string(h5::object(g, name), "units", units);
}

void write_modes(hid_t f, const std::vector<Mode>& ms) {
  h5::Handle g = h5::group(f, "modes", true);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> re, im, wn, zeta, period, half, dbl;
  std::vector<std::uint8_t> unstable;
  std::vector<std::string> names;
  for (const Mode& m : ms) {
    re.push_back(m.eigenvalue.real());
    im.push_back(m.eigenvalue.imag());
    wn.push_back(m.natural_frequency);
    zeta.push_back(m.damping);
    period.push_back(m.period);
    half.push_back(m.unstable ? nan : m.time_to_half);
    dbl.push_back(m.unstable ? m.time_to_half : nan);
    unstable.push_back(m.unstable ? 1 : 0);
    names.push_back(m.name);
  }
  column(g, "real", re, "1/s");
  column(g, "imag", im, "rad/s");
  column(g, "natural_frequency", wn, "rad/s");
  column(g, "damping", zeta, "1");
  column(g, "period", period, "s");
  column(g, "time_to_half", half, "s");
  column(g, "time_to_double", dbl, "s");
  h5::write_array(g, "unstable", H5T_NATIVE_UINT8, unstable.data(), unstable.size(), 0, false);
  h5::write_strings(g, "name", names);
}

}  // namespace

void write_h5(const StateSpace& ss, const std::vector<Mode>& ms, const std::filesystem::path& file,
              const std::vector<std::pair<std::string, std::string>>& attributes) {
  h5::Handle f(h5::check(H5Fcreate(file.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT),
                         ("H5Fcreate " + file.string()).c_str()),
               H5Fclose);
  h5::attr_string(f, "name", ss.name);
  for (const auto& [k, v] : attributes) h5::attr_string(f, k.c_str(), v);
  matrix(f, "A", ss.A);
  matrix(f, "B", ss.B);
  matrix(f, "C", ss.C);
  matrix(f, "D", ss.D);
  h5::write_strings(f, "states", ss.states);
  h5::write_strings(f, "inputs", ss.inputs);
  h5::write_strings(f, "outputs", ss.outputs);
  h5::write_strings(f, "state_units", ss.state_units);
  h5::write_strings(f, "input_units", ss.input_units);
  h5::write_strings(f, "output_units", ss.output_units);
  vector(f, "x0", ss.x0);
  vector(f, "u0", ss.u0);
  vector(f, "y0", ss.y0);
  write_modes(f, ms);
}

}  // namespace sortie::lin
