#pragma once
// DAVE-ML (AIAA S-119) models compiled into the same form as JSBSim functions: every
// <variableDef> becomes a property slot "<prefix>/<varID>", every MathML <calculation> and every
// table <function> becomes a Function (function.h) writing that slot, and the Functions are put
// in dependency order so one pass over them evaluates the whole model.
//
// Supported: variableDef (isInput/isOutput, initialValue, units), MathML content markup
// (apply with plus minus times divide power abs sin cos tan arcsin arccos arctan exp ln log
// [logbase] root floor ceiling min max eq neq gt lt geq leq and or xor not; piecewise/piece/
// otherwise; ci, cn (also e-notation and rational, "a <sep/> b"), pi, exponentiale, true, false;
// csymbol atan2), breakpointDef,
// griddedTableDef/Ref, ungriddedTableDef/Ref, function with independentVarRef/dependentVarRef or
// independentVarPts/dependentVarPts, and checkData staticShot. Interpolation and extrapolation
// rules are in daveml_table.h. A piecewise with no true piece and no otherwise yields NaN
// (MathML leaves it undefined; NaN makes the step report it).
//
// Any error (unknown element, table size not matching its breakpoints, reference to an
// undefined variable, cyclic definitions) throws LoadError with the file and line.
#include <cmath>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "libfdm/model/function.h"

namespace sortie {

struct DmlVariable {
  std::string id;     // varID=
  std::string name;   // name= (the AIAA standard name when isStdAIAA)
  std::string units;  // units= as written in the file
  PropId slot = kNoProp;
  bool is_input = false;
  bool is_output = false;
  bool computed = false;  // has a calculation or is the dependent variable of a function
  double initial = 0.0;
  // minValue= / maxValue=: the variable is held within them (computed values and inputs alike).
  double min = -HUGE_VAL, max = HUGE_VAL;
  SourceLoc loc;
  bool limited() const { return min > -HUGE_VAL || max < HUGE_VAL; }
};

struct DmlSignal {
  std::size_t var = 0;  // index into DmlModel::vars
  double value = 0.0;   // in the variable's own units
  double tol = 0.0;
  bool has_tol = false;
  SourceLoc loc;
};

struct DmlShot {
  std::string name;
  SourceLoc loc;
  std::vector<DmlSignal> inputs, outputs, internals;
};

struct DmlModel {
  std::string file;
  std::string title;  // fileHeader name=
  std::vector<DmlVariable> vars;
  std::vector<Function> program;  // dependency order; each writes one variable's slot
  std::vector<DmlShot> shots;     // checkData static shots

  // By varID, then by name=; nullptr when neither matches.
  const DmlVariable* find(std::string_view id_or_name) const;
};

// Compile a parsed <DAVEfunc> element; variable slots are defined in `props` as prefix/varID.
DmlModel compile_daveml(const Element& root, PropertyRegistry& props, const std::string& prefix);
DmlModel load_daveml(const std::filesystem::path& file, PropertyRegistry& props,
                     const std::string& prefix);

// Factor f with value_in_from * f = value_in_to for DAVE-ML unit names (deg, rad, ft, ft_s,
// kts, lbf, slug, slugft2, ...) and JSBSim ones (DEG, FT/SEC, ...); nullopt when unknown.
// Identical strings always convert with factor 1.
std::optional<double> daveml_unit_factor(std::string_view from, std::string_view to);

// An expression reading `id` times `factor`, held within [lo, hi] (used to bind variables to
// aircraft properties).
Expr scaled_property(PropId id, double factor, double lo = -HUGE_VAL, double hi = HUGE_VAL);

// Run every static shot: start from the initial values, set the inputs, evaluate the program,
// compare each output with its tolerance (1e-6 * max(1, |expected|) when the file gives none).
struct DmlCheckResult {
  std::size_t shots = 0, failed_shots = 0, outputs_checked = 0;
  std::vector<std::string> lines;  // one per shot, then one per failing output
  bool ok() const { return failed_shots == 0; }
};
DmlCheckResult run_check_data(const DmlModel& m, const PropertyRegistry& props);

}  // namespace sortie
