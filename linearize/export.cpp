// Exports of a state space: JSON, MATLAB .mat (matio), JSBSim's Scicoslab .sce.
#include <matio.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "linearize/linearize.h"

namespace sortie::lin {

namespace {

std::string jstr(const std::string& s) {
  std::string o = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') o += '\\';
    o += c;
  }
  return o + "\"";
}

std::string jnum(double x) {
  if (!std::isfinite(x)) return "null";
  char b[32];
  std::snprintf(b, sizeof b, "%.17g", x);
  return b;
}

std::string jlist(const std::vector<std::string>& v) {
  std::string o = "[";
  for (std::size_t i = 0; i < v.size(); ++i) o += (i ? ", " : "") + jstr(v[i]);
  return o + "]";
}

std::string jmatrix(const Eigen::MatrixXd& M) {
  std::string o = "[";
  for (long r = 0; r < M.rows(); ++r) {
    o += r ? ", [" : "[";
    for (long c = 0; c < M.cols(); ++c) o += (c ? ", " : "") + jnum(M(r, c));
    o += "]";
  }
  return o + "]";
}

std::string jvector(const Eigen::VectorXd& v) {
  std::string o = "[";
  for (long i = 0; i < v.size(); ++i) o += (i ? ", " : "") + jnum(v[i]);
  return o + "]";
}

}  // namespace

std::string to_json(const StateSpace& ss, const std::vector<Mode>& ms) {
  std::ostringstream o;
  o << "{\"name\": " << jstr(ss.name) << ", \"states\": " << jlist(ss.states)
    << ", \"inputs\": " << jlist(ss.inputs) << ", \"outputs\": " << jlist(ss.outputs)
    << ", \"units\": {\"states\": " << jlist(ss.state_units)
    << ", \"inputs\": " << jlist(ss.input_units) << ", \"outputs\": " << jlist(ss.output_units)
    << "}"
    << ", \"x0\": " << jvector(ss.x0) << ", \"u0\": " << jvector(ss.u0)
    << ", \"A\": " << jmatrix(ss.A) << ", \"B\": " << jmatrix(ss.B) << ", \"C\": " << jmatrix(ss.C)
    << ", \"D\": " << jmatrix(ss.D) << ", \"modes\": [";
  for (std::size_t i = 0; i < ms.size(); ++i) {
    const Mode& m = ms[i];
    o << (i ? ", " : "") << "{\"name\": " << jstr(m.name)
      << ", \"real\": " << jnum(m.eigenvalue.real()) << ", \"imag\": " << jnum(m.eigenvalue.imag())
      << ", \"natural_frequency\": " << jnum(m.natural_frequency)
      << ", \"damping\": " << jnum(m.damping) << ", \"period\": " << jnum(m.period) << ", \""
      << (m.unstable ? "time_to_double" : "time_to_half") << "\": " << jnum(m.time_to_half) << "}";
  }
  o << "]}";
  return o.str();
}

namespace {

struct MatCloser {
  void operator()(mat_t* f) const { Mat_Close(f); }
};

void mat_matrix(mat_t* f, const char* name, const Eigen::MatrixXd& M) {
  size_t dims[2] = {static_cast<size_t>(M.rows()), static_cast<size_t>(M.cols())};
  Eigen::MatrixXd colmajor = M;  // Eigen's default storage is column-major, as MATLAB's
  matvar_t* v = Mat_VarCreate(name, MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims, colmajor.data(), 0);
  if (!v) throw std::runtime_error(std::string("matio: cannot create ") + name);
  Mat_VarWrite(f, v, MAT_COMPRESSION_NONE);
  Mat_VarFree(v);
}

void mat_names(mat_t* f, const char* name, const std::vector<std::string>& names) {
  // A cell array of character rows.
  size_t dims[2] = {names.size(), 1};
  matvar_t* cell = Mat_VarCreate(name, MAT_C_CELL, MAT_T_CELL, 2, dims, nullptr, 0);
  for (std::size_t i = 0; i < names.size(); ++i) {
    size_t sd[2] = {1, names[i].size()};
    matvar_t* s = Mat_VarCreate(nullptr, MAT_C_CHAR, MAT_T_UTF8, 2, sd,
                                const_cast<char*>(names[i].data()), 0);
    Mat_VarSetCell(cell, static_cast<int>(i), s);
  }
  Mat_VarWrite(f, cell, MAT_COMPRESSION_NONE);
  Mat_VarFree(cell);
}

}  // namespace

void write_mat(const StateSpace& ss, const std::vector<Mode>& ms,
               const std::filesystem::path& file) {
  std::unique_ptr<mat_t, MatCloser> f(Mat_CreateVer(file.c_str(), nullptr, MAT_FT_MAT5));
  if (!f) throw std::runtime_error("cannot create " + file.string());
  mat_matrix(f.get(), "A", ss.A);
  mat_matrix(f.get(), "B", ss.B);
  mat_matrix(f.get(), "C", ss.C);
  mat_matrix(f.get(), "D", ss.D);
  mat_matrix(f.get(), "x0", ss.x0);
  mat_matrix(f.get(), "u0", ss.u0);
  Eigen::MatrixXd ev(static_cast<long>(ms.size()), 4);
  for (std::size_t i = 0; i < ms.size(); ++i)
    ev.row(static_cast<long>(i)) << ms[i].eigenvalue.real(), ms[i].eigenvalue.imag(),
        ms[i].natural_frequency, ms[i].damping;
  mat_matrix(f.get(), "modes", ev);
  mat_names(f.get(), "states", ss.states);
  mat_names(f.get(), "inputs", ss.inputs);
  mat_names(f.get(), "outputs", ss.outputs);
  mat_names(f.get(), "state_units", ss.state_units);
  std::vector<std::string> names;
  for (const auto& m : ms) names.push_back(m.name);
  mat_names(f.get(), "mode_names", names);
}

namespace {

void sce_rows(std::ostream& o, const Eigen::MatrixXd& M, const char* end) {
  char b[32];
  for (long r = 0; r < M.rows(); ++r) {
    o << (r == 0 ? "[" : " ");
    for (long c = 0; c < M.cols(); ++c) {
      std::snprintf(b, sizeof b, "%19.10e", M(r, c));
      o << (c ? ", " : "") << b;
    }
    o << (r + 1 == M.rows() ? end : ";\n");
  }
}

}  // namespace

void write_sce(const StateSpace& ss, const std::filesystem::path& file, bool names) {
  std::ofstream o(file);
  if (!o) throw std::runtime_error("cannot write " + file.string());
  auto list = [&](const char* what, const std::vector<std::string>& n,
                  const std::vector<std::string>& u) {
    for (std::size_t i = 0; i < n.size(); ++i)
      o << "// " << what << "(" << i + 1 << ") " << n[i]
        << (i < u.size() && !u[i].empty() ? " [" + u[i] + "]" : "") << "\n";
  };
  if (names) {
    list("x", ss.states, ss.state_units);
    list("u", ss.inputs, ss.input_units);
    list("y", ss.outputs, ss.output_units);
  }
  o << ss.name << ".x0=..\n";
  sce_rows(o, ss.x0, "];\n");
  o << ss.name << ".u0=..\n";
  sce_rows(o, ss.u0, "];\n");
  o << ss.name << ".sys = syslin('c',..\n";
  sce_rows(o, ss.A, "],..\n");
  sce_rows(o, ss.B, "],..\n");
  sce_rows(o, ss.C, "],..\n");
  sce_rows(o, ss.D, "]);\n");
  o << ss.name << ".tfm = ss2tf(" << ss.name << ".sys);\n\n";
}

}  // namespace sortie::lin
