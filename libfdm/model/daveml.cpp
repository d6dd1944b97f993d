// DAVE-ML model: variables, the order of their definitions, units, loading.
#include "libfdm/model/daveml.h"

#include <algorithm>
#include <cctype>

#include "libfdm/model/daveml_internal.h"
#include "libfdm/parse/units.h"

namespace sortie {

namespace dml {

std::string local(const std::string& name) {
  const auto colon = name.find(':');
  return colon == std::string::npos ? name : name.substr(colon + 1);
}

std::vector<const Element*> element_children(const Element& el) {
  std::vector<const Element*> out;
  for (const auto& c : el.children) out.push_back(&c);
  return out;
}

std::size_t VarTable::require(const std::string& id, const Element& where) const {
  auto it = by_id.find(id);
  if (it == by_id.end()) where.fail("reference to undefined variable \"" + id + "\"");
  return it->second;
}

std::vector<double> number_list(const Element& el) {
  std::string t = el.text;
  std::replace(t.begin(), t.end(), ',', ' ');
  std::vector<double> out;
  std::size_t i = 0;
  while (i < t.size()) {
    while (i < t.size() && std::isspace(static_cast<unsigned char>(t[i]))) ++i;
    std::size_t j = i;
    while (j < t.size() && !std::isspace(static_cast<unsigned char>(t[j]))) ++j;
    if (j == i) break;
    double x;
    if (!parse_double(std::string_view(t).substr(i, j - i), x))
      el.fail("<" + el.name + "> holds a non-number \"" + t.substr(i, j - i) + "\"");
    out.push_back(x);
    i = j;
  }
  return out;
}

}  // namespace dml

namespace {

using dml::local;

DmlVariable read_variable(const Element& el, PropertyRegistry& props, const std::string& prefix) {
  DmlVariable v;
  v.id = el.attr_or("varID", "");
  if (v.id.empty()) el.fail("<variableDef> needs a varID");
  v.name = el.attr_or("name", v.id);
  v.units = el.attr_or("units", "");
  v.initial = el.attr_number_or("initialValue", 0.0);
  v.min = el.attr_number_or("minValue", v.min);
  v.max = el.attr_number_or("maxValue", v.max);
  if (v.min > v.max) el.fail("minValue is larger than maxValue");
  v.loc = el.loc;
  for (const auto& c : el.children) {
    const std::string n = local(c.name);
    if (n == "isInput") v.is_input = true;
    if (n == "isOutput") v.is_output = true;
  }
  v.slot = props.define(prefix + "/" + v.id, kReadWrite, v.initial, el.loc);
  props.set_initial(v.slot, v.initial);
  return v;
}

// One definition of a variable: its Function and the variables it reads.
struct Definition {
  std::size_t var;
  Expr expr;
  std::vector<std::size_t> deps;
  SourceLoc loc;
};

// Depth-first topological order; a variable reached again while its own definition is being
// ordered is a cycle.
class Orderer {
 public:
  Orderer(const std::vector<DmlVariable>& vars, const std::vector<Definition>& defs)
      : vars_(vars), defs_(defs), def_of_(vars.size(), -1), mark_(vars.size(), 0) {
    for (std::size_t i = 0; i < defs.size(); ++i) def_of_[defs[i].var] = static_cast<int>(i);
  }
  std::vector<std::size_t> order() {
    for (std::size_t v = 0; v < vars_.size(); ++v) visit(v);
    return out_;
  }

 private:
  void visit(std::size_t v) {
    if (mark_[v] == 2 || def_of_[v] < 0) return;
    const Definition& d = defs_[static_cast<std::size_t>(def_of_[v])];
    if (mark_[v] == 1)
      throw LoadError(d.loc,
                      "variable \"" + vars_[v].id + "\" depends on itself (cyclic definition)");
    mark_[v] = 1;
    for (std::size_t dep : d.deps) visit(dep);
    mark_[v] = 2;
    out_.push_back(static_cast<std::size_t>(def_of_[v]));
  }

  const std::vector<DmlVariable>& vars_;
  const std::vector<Definition>& defs_;
  std::vector<int> def_of_;
  std::vector<int> mark_;
  std::vector<std::size_t> out_;
};

void define_once(DmlModel& m, std::size_t var, const Element& where) {
  if (m.vars[var].computed)
    where.fail("variable \"" + m.vars[var].id + "\" is defined twice (calculation or function)");
  if (m.vars[var].is_input)
    where.fail("variable \"" + m.vars[var].id + "\" is an input (isInput) and cannot be computed");
  m.vars[var].computed = true;
}

void collect_defs(const Element& root, dml::TableDefs& defs) {
  for (const auto& c : root.children) {
    const std::string n = local(c.name);
    auto put = [&](std::unordered_map<std::string, const Element*>& map, const char* key) {
      const std::string id = c.attr_or(key, "");
      if (id.empty()) c.fail("<" + n + "> needs a " + key);
      if (!map.emplace(id, &c).second)
        c.fail(std::string(key) + " \"" + id + "\" is defined twice");
    };
    if (n == "breakpointDef") put(defs.breakpoints, "bpID");
    if (n == "griddedTableDef") put(defs.gridded, "gtID");
    if (n == "ungriddedTableDef") put(defs.ungridded, "utID");
  }
}

const char* const kIgnoredTop[] = {"fileHeader", "breakpointDef", "griddedTableDef",
                                   "ungriddedTableDef", "checkData"};

}  // namespace

const DmlVariable* DmlModel::find(std::string_view id_or_name) const {
  for (const auto& v : vars)
    if (v.id == id_or_name) return &v;
  for (const auto& v : vars)
    if (v.name == id_or_name) return &v;
  return nullptr;
}

namespace {

// A <calculation>: the MathML under its <math>, limited by the variable's minValue/maxValue.
Definition calculation(const Element& var_el, const Element& calc, std::size_t vi, DmlModel& m,
                       const dml::VarTable& table) {
  const Element* math = nullptr;
  for (const auto& k : calc.children)
    if (local(k.name) == "math") math = &k;
  if (!math) calc.fail("<calculation> needs a <math> element");
  define_once(m, vi, var_el);
  Definition d{vi, {}, {}, var_el.loc};
  d.expr = dml::compile_mathml(*math, table, d.deps, m.vars[vi].min, m.vars[vi].max);
  return d;
}

Definition table_function(const Element& fn, DmlModel& m, const dml::VarTable& table,
                          const dml::TableDefs& tdefs) {
  dml::TableFunction tf = dml::compile_table_function(fn, table, tdefs);
  define_once(m, tf.output, fn);
  std::vector<PropId> keys;
  for (std::size_t in : tf.inputs) keys.push_back(m.vars[in].slot);
  const DmlVariable& out = m.vars[tf.output];
  return {tf.output, dml::table_expr(std::move(tf.table), keys, out.min, out.max), tf.inputs,
          fn.loc};
}

std::vector<Definition> definitions(const Element& root, DmlModel& m, const dml::VarTable& table) {
  dml::TableDefs tdefs;
  collect_defs(root, tdefs);
  std::vector<Definition> defs;
  std::size_t vi = 0;
  for (const auto& c : root.children) {
    const std::string n = local(c.name);
    if (n == "variableDef") {
      if (const Element* calc = c.child("calculation"))
        defs.push_back(calculation(c, *calc, vi, m, table));
      ++vi;
    } else if (n == "function") {
      defs.push_back(table_function(c, m, table, tdefs));
    } else if (std::none_of(std::begin(kIgnoredTop), std::end(kIgnoredTop),
                            [&](const char* k) { return n == k; })) {
      c.fail("unknown DAVE-ML element <" + c.name + ">");
    }
  }
  return defs;
}

}  // namespace

DmlModel compile_daveml(const Element& root, PropertyRegistry& props, const std::string& prefix) {
  if (local(root.name) != "DAVEfunc")
    root.fail("not a DAVE-ML file: the root element is <" + root.name + ">, not <DAVEfunc>");
  DmlModel m;
  m.file = root.loc.file;
  dml::VarTable table{m.vars, {}};
  for (const auto& c : root.children) {
    const std::string n = local(c.name);
    if (n == "fileHeader") m.title = c.attr_or("name", "");
    if (n != "variableDef") continue;
    DmlVariable v = read_variable(c, props, prefix);
    if (!table.by_id.emplace(v.id, m.vars.size()).second)
      c.fail("variable \"" + v.id + "\" is defined twice");
    m.vars.push_back(std::move(v));
  }
  const std::vector<Definition> defs = definitions(root, m, table);
  for (std::size_t i : Orderer(m.vars, defs).order()) {
    const Definition& d = defs[i];
    Function f;
    f.name = m.vars[d.var].id;
    f.output = m.vars[d.var].slot;
    f.loc = d.loc;
    f.expr = d.expr;
    m.program.push_back(std::move(f));
  }
  for (const auto& c : root.children)
    if (local(c.name) == "checkData") dml::parse_check_data(c, table, m);
  return m;
}

DmlModel load_daveml(const std::filesystem::path& file, PropertyRegistry& props,
                     const std::string& prefix) {
  const Element root = parse_xml_file(file);
  return compile_daveml(root, props, prefix);
}

namespace {

struct UnitAlias {
  std::string_view dml, jsb;
};

// DAVE-ML's unit spellings (S-119 annex: "ft_s", "slugft2", ...) for JSBSim's table.
constexpr UnitAlias kUnitAliases[] = {
    {"deg", "DEG"},
    {"rad", "RAD"},
    {"deg_s", "DEG/SEC"},
    {"rad_s", "RAD/SEC"},
    {"ft", "FT"},
    {"m", "M"},
    {"in", "IN"},
    {"km", "KM"},
    {"ft_s", "FT/SEC"},
    {"m_s", "M/SEC"},
    {"kt", "KTS"},
    {"kts", "KTS"},
    {"nmi_h", "KTS"},
    {"KEAS", "KTS"},
    {"KTAS", "KTS"},
    {"KCAS", "KTS"},
    {"lbf", "LBS"},
    {"lb", "LBS"},
    {"lbm", "LBS"},
    {"N", "N"},
    {"slug", "SLUG"},
    {"kg", "KG"},
    {"slugft2", "SLUG*FT2"},
    {"slug_ft2", "SLUG*FT2"},
    {"kgm2", "KG*M2"},
    {"ft2", "FT2"},
    {"m2", "M2"},
    {"ftlbf", "FT*LBS"},
    {"ft_lbf", "FT*LBS"},
    {"Nm", "N*M"},
    {"lbf_ft2", "PSF"},
    {"psf", "PSF"},
    {"Pa", "PA"},
    {"ft_s2", "FT/SEC2"},
};

std::string_view jsbsim_unit(std::string_view u) {
  for (const auto& a : kUnitAliases)
    if (a.dml == u) return a.jsb;
  return u;
}

}  // namespace

std::optional<double> daveml_unit_factor(std::string_view from, std::string_view to) {
  if (from == to) return 1.0;
  const std::string_view f = jsbsim_unit(from), t = jsbsim_unit(to);
  if (f == t) return 1.0;
  return unit_factor(f, t);
}

}  // namespace sortie
