// DAVE-ML <function> elements: breakpoints, gridded and ungridded tables, axis attributes.
#include <algorithm>
#include <numeric>

#include "libfdm/model/daveml_internal.h"

namespace sortie::dml {

namespace {

const Element* child_local(const Element& el, std::string_view name) {
  for (const auto& c : el.children)
    if (local(c.name) == name) return &c;
  return nullptr;
}

std::vector<const Element*> children_local(const Element& el, std::string_view name) {
  std::vector<const Element*> out;
  for (const auto& c : el.children)
    if (local(c.name) == name) out.push_back(&c);
  return out;
}

// interpolate=, extrapolate=, min=, max= of an <independentVarRef> or <independentVarPts>.
DmlAxis read_axis(const Element& ref) {
  DmlAxis ax;
  const std::string in = ref.attr_or("interpolate", "linear");
  if (in == "linear")
    ax.interp = DmlInterp::kLinear;
  else if (in == "floor")
    ax.interp = DmlInterp::kFloor;
  else if (in == "ceiling")
    ax.interp = DmlInterp::kCeiling;
  else if (in == "discrete")
    ax.interp = DmlInterp::kDiscrete;
  else if (in == "quadraticSpline" || in == "cubicSpline")
    ref.fail("interpolate=\"" + in + "\" is not supported (linear, floor, ceiling, discrete)");
  else
    ref.fail("unknown interpolate=\"" + in + "\" (linear, floor, ceiling, discrete)");
  const std::string ex = ref.attr_or("extrapolate", "neither");
  if (ex != "neither" && ex != "min" && ex != "max" && ex != "both")
    ref.fail("unknown extrapolate=\"" + ex + "\" (neither, min, max, both)");
  ax.extrap_lo = ex == "min" || ex == "both";
  ax.extrap_hi = ex == "max" || ex == "both";
  ax.min = ref.attr_number_or("min", ax.min);
  ax.max = ref.attr_number_or("max", ax.max);
  if (ax.min > ax.max) ref.fail("min= is larger than max=");
  return ax;
}

void check_increasing(const std::vector<double>& bp, const Element& where) {
  if (bp.empty()) where.fail("<" + where.name + "> holds no breakpoints");
  for (std::size_t i = 1; i < bp.size(); ++i)
    if (!(bp[i] > bp[i - 1])) where.fail("breakpoints must increase strictly");
}

std::size_t product_of_sizes(const DmlTable& t) {
  std::size_t n = 1;
  for (const auto& a : t.axes) n *= a.bp.size();
  return n;
}

void check_size(const DmlTable& t, const Element& data, const std::string& what) {
  const std::size_t want = product_of_sizes(t);
  if (t.values.size() == want) return;
  std::string dims;
  for (const auto& a : t.axes) dims += (dims.empty() ? "" : " x ") + std::to_string(a.bp.size());
  data.fail(what + " holds " + std::to_string(t.values.size()) +
            " values but its breakpoints need " + dims + " = " + std::to_string(want));
}

void fill_gridded(DmlTable& t, const Element& gt, const TableDefs& defs) {
  const Element* refs = child_local(gt, "breakpointRefs");
  if (!refs) gt.fail("<griddedTableDef> needs <breakpointRefs>");
  auto bprefs = children_local(*refs, "bpRef");
  if (bprefs.size() != t.axes.size())
    refs->fail("the table has " + std::to_string(bprefs.size()) +
               " breakpoint sets but its function " + std::to_string(t.axes.size()) +
               " independent variables");
  for (std::size_t k = 0; k < bprefs.size(); ++k) {
    const std::string id = bprefs[k]->attr_or("bpID", "");
    auto it = defs.breakpoints.find(id);
    if (it == defs.breakpoints.end())
      bprefs[k]->fail("reference to undefined breakpointDef \"" + id + "\"");
    const Element* vals = child_local(*it->second, "bpVals");
    if (!vals) it->second->fail("<breakpointDef> needs <bpVals>");
    t.axes[k].bp = number_list(*vals);
    check_increasing(t.axes[k].bp, *vals);
  }
  const Element* data = child_local(gt, "dataTable");
  if (!data) gt.fail("<griddedTableDef> needs <dataTable>");
  t.values = number_list(*data);
  check_size(t, *data, "<dataTable>");
}

// Scattered points; one axis becomes a sorted gridded table.
void fill_ungridded(DmlTable& t, const Element& ut) {
  const std::size_t n = t.axes.size();
  std::vector<std::vector<double>> pts;
  for (const Element* dp : children_local(ut, "dataPoint")) {
    auto x = number_list(*dp);
    if (x.size() != n + 1)
      dp->fail("<dataPoint> holds " + std::to_string(x.size()) + " numbers; the function has " +
               std::to_string(n) + " independent variables, so it needs " + std::to_string(n + 1));
    pts.push_back(std::move(x));
  }
  if (pts.empty()) ut.fail("<ungriddedTableDef> holds no <dataPoint>");
  if (n == 1) {
    std::sort(pts.begin(), pts.end());
    for (const auto& p : pts) {
      t.axes[0].bp.push_back(p[0]);
      t.values.push_back(p[1]);
    }
    check_increasing(t.axes[0].bp, ut);
    return;
  }
  t.gridded = false;
  t.lo.assign(n, 1e300);
  std::vector<double> hi(n, -1e300);
  for (const auto& p : pts) {
    for (std::size_t d = 0; d < n; ++d) {
      t.points.push_back(p[d]);
      t.lo[d] = std::min(t.lo[d], p[d]);
      hi[d] = std::max(hi[d], p[d]);
    }
    t.values.push_back(p[n]);
  }
  for (std::size_t d = 0; d < n; ++d) t.span.push_back(hi[d] - t.lo[d]);
}

const Element& table_of(const Element& defn, const TableDefs& defs, bool& gridded) {
  for (const auto& c : defn.children) {
    const std::string n = local(c.name);
    gridded = n == "griddedTableDef" || n == "griddedTableRef";
    if (n == "griddedTableDef" || n == "ungriddedTableDef") return c;
    if (n == "griddedTableRef" || n == "ungriddedTableRef") {
      const char* key = gridded ? "gtID" : "utID";
      const auto& map = gridded ? defs.gridded : defs.ungridded;
      const std::string id = c.attr_or(key, "");
      auto it = map.find(id);
      if (it == map.end())
        c.fail("reference to undefined " + n.substr(0, n.size() - 3) + "Def \"" + id + "\"");
      return *it->second;
    }
    if (n != "description" && n != "provenance" && n != "provenanceRef")
      c.fail("unknown DAVE-ML element <" + c.name + "> in <functionDefn>");
  }
  defn.fail("<functionDefn> holds no table");
}

// <function> with <independentVarPts>/<dependentVarPts> (the simple form).
TableFunction simple_function(const Element& fn, const VarTable& vars) {
  TableFunction tf;
  for (const Element* iv : children_local(fn, "independentVarPts")) {
    tf.inputs.push_back(vars.require(iv->attr_or("varID", ""), *iv));
    DmlAxis ax = read_axis(*iv);
    ax.bp = number_list(*iv);
    check_increasing(ax.bp, *iv);
    tf.table.axes.push_back(std::move(ax));
  }
  const Element* dep = child_local(fn, "dependentVarPts");
  if (!dep) fn.fail("<function> with <independentVarPts> needs <dependentVarPts>");
  tf.output = vars.require(dep->attr_or("varID", ""), *dep);
  tf.table.values = number_list(*dep);
  check_size(tf.table, *dep, "<dependentVarPts>");
  return tf;
}

}  // namespace

TableFunction compile_table_function(const Element& fn, const VarTable& vars,
                                     const TableDefs& defs) {
  if (child_local(fn, "independentVarPts")) return simple_function(fn, vars);
  TableFunction tf;
  for (const Element* iv : children_local(fn, "independentVarRef")) {
    tf.inputs.push_back(vars.require(iv->attr_or("varID", ""), *iv));
    tf.table.axes.push_back(read_axis(*iv));
  }
  if (tf.inputs.empty()) fn.fail("<function> has no <independentVarRef> or <independentVarPts>");
  if (tf.inputs.size() > kDmlMaxDims)
    fn.fail("<function> has more than " + std::to_string(kDmlMaxDims) + " independent variables");
  const Element* dep = child_local(fn, "dependentVarRef");
  if (!dep) fn.fail("<function> needs a <dependentVarRef>");
  tf.output = vars.require(dep->attr_or("varID", ""), *dep);
  const Element* defn = child_local(fn, "functionDefn");
  if (!defn) fn.fail("<function> needs a <functionDefn>");
  bool gridded = true;
  const Element& t = table_of(*defn, defs, gridded);
  if (gridded)
    fill_gridded(tf.table, t, defs);
  else
    fill_ungridded(tf.table, t);
  return tf;
}

}  // namespace sortie::dml
