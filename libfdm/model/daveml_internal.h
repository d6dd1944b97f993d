#pragma once
// Shared between the DAVE-ML compiler files (daveml*.cpp); not part of the public interface.
#include <string>
#include <unordered_map>
#include <vector>

#include "libfdm/model/daveml.h"
#include "libfdm/model/daveml_table.h"

namespace sortie::dml {

// Element name without a namespace prefix ("mathml2:apply" -> "apply").
std::string local(const std::string& name);
// Children that are elements other than description/provenance-like documentation.
std::vector<const Element*> element_children(const Element& el);

struct VarTable {
  const std::vector<DmlVariable>& vars;
  std::unordered_map<std::string, std::size_t> by_id;
  // Index of the variable named by varID `id`, or a LoadError at `where`.
  std::size_t require(const std::string& id, const Element& where) const;
};

// Compile the expression inside <math>, held within [lo, hi]; appends the variables it reads
// to `deps`.
Expr compile_mathml(const Element& math, const VarTable& vars, std::vector<std::size_t>& deps,
                    double lo = -HUGE_VAL, double hi = HUGE_VAL);

// The table of a <function> element and the independent variables (in axis order) it reads.
struct TableFunction {
  DmlTable table;
  std::vector<std::size_t> inputs;
  std::size_t output = 0;
};
struct TableDefs {
  std::unordered_map<std::string, const Element*> breakpoints, gridded, ungridded;
};
TableFunction compile_table_function(const Element& fn, const VarTable& vars,
                                     const TableDefs& defs);
// Expression looking the table up with the input variables' slots as keys.
Expr table_expr(DmlTable table, const std::vector<PropId>& keys, double lo = -HUGE_VAL,
                double hi = HUGE_VAL);

Expr scaled(PropId id, double factor, double lo, double hi);

// Numbers separated by commas and/or white space.
std::vector<double> number_list(const Element& el);

void parse_check_data(const Element& check, const VarTable& vars, DmlModel& m);

}  // namespace sortie::dml
