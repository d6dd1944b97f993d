#pragma once
// JSBSim lookup tables (<table>): 1-D, 2-D and 3-D data with JSBSim's interpolation and
// clamping. A Table holds only numbers; which properties feed its axes is the caller's business
// (function.cpp wires <independentVar>, propulsion calls lookup() on its internal tables).
#include <vector>

#include "libfdm/parse/element.h"

namespace sortie {

struct Table {
  int dim = 1;                      // 1, 2 or 3
  std::vector<double> rows;         // row breakpoints, strictly increasing
  std::vector<double> cols;         // column breakpoints (2-D); empty for 1-D
  std::vector<double> values;       // row-major rows.size() x max(cols.size(), 1)
  std::vector<double> breakpoints;  // 3-D: one per sub-table, strictly increasing
  std::vector<Table> sub;           // 3-D: the 2-D sub-tables

  // Linear interpolation, clamped at the ends exactly as JSBSim's FGTable::GetValue.
  double lookup(double row) const;
  double lookup(double row, double col) const;
  double lookup(double row, double col, double table) const;
  // Dispatch on dim with up to three keys (extra keys ignored).
  double lookup_dim(const double* keys) const;
};

// The numbers of a <tableData> element as a table of dimension `dim` (1 or 2). Throws LoadError
// at the offending line for non-numeric data, a row of the wrong length, or breakpoints that do
// not increase.
Table parse_table_data(const Element& table_data, int dim);

// A <table type="internal"> (propeller, turbine maps): no <independentVar>, the dimension is
// inferred from the data as JSBSim does (several <tableData> = 3-D; a second line one number
// longer than the first = 2-D; else 1-D).
Table compile_internal_table(const Element& table_el);

// The data part of any <table> whose axes are declared by <independentVar>: `dim` is the
// dimension those axes imply. 3-D tables need one <tableData breakPoint="..."> per sub-table.
Table parse_table_body(const Element& table_el, int dim);

}  // namespace sortie
