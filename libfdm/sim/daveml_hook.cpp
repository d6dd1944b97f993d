#include "libfdm/sim/daveml_hook.h"

#include <algorithm>
#include <cstdio>

#include "libfdm/parse/units.h"

namespace sortie {

namespace fs = std::filesystem;

namespace {

fs::path resolve_dml(const Element& el, const fs::path& aircraft_dir) {
  const std::string* file = el.attr("file");
  if (!file || file->empty()) el.fail("<daveml> needs a file= attribute");
  const fs::path here = fs::path(el.loc.file).parent_path();
  for (const fs::path& dir : {here, aircraft_dir}) {
    const fs::path p = dir / *file;
    if (fs::exists(p)) return p;
  }
  el.fail("DAVE-ML file \"" + *file + "\" not found next to " + el.loc.file + " or in " +
          aircraft_dir.string());
}

const DmlVariable& mapped_var(const Element& map, const DmlModel& m) {
  std::string name = map.attr_or("var", map.attr_or("varID", ""));
  if (name.empty()) map.fail("<" + map.name + "> needs var= (a varID or an AIAA name)");
  const DmlVariable* v = m.find(name);
  if (!v) map.fail("\"" + name + "\" is not a variable of " + m.file);
  return *v;
}

// Factor from the mapping's unit= to the variable's units (or back when `to_property`).
double mapping_factor(const Element& map, const DmlVariable& v, bool to_property) {
  const std::string* unit = map.attr("unit");
  if (!unit || v.units.empty()) return 1.0;
  auto f = to_property ? daveml_unit_factor(v.units, *unit) : daveml_unit_factor(*unit, v.units);
  if (!f)
    map.fail("cannot convert between unit=\"" + *unit + "\" and the variable's units \"" + v.units +
             "\"");
  return *f;
}

std::string default_prefix(const Element& el, const fs::path& file) {
  return el.attr_or("prefix", "daveml/" + file.stem().string());
}

}  // namespace

void append_daveml(const Element& el, const fs::path& aircraft_dir, PropertyRegistry& props,
                   std::vector<Function>& out) {
  const fs::path file = resolve_dml(el, aircraft_dir);
  DmlModel m = load_daveml(file, props, default_prefix(el, file));
  std::vector<Function> outputs;
  for (const auto& c : el.children) {
    if (c.name != "input" && c.name != "output")
      c.fail("unknown element <" + c.name + "> in <daveml>");
    const DmlVariable& v = mapped_var(c, m);
    Function f;
    f.name = v.id;
    f.loc = c.loc;
    if (c.name == "input") {
      if (v.computed)
        c.fail("\"" + v.id + "\" is computed by the DAVE-ML model and cannot be an input");
      if (c.has_attr("value")) {
        props.set_initial(v.slot, std::clamp(c.attr_number("value"), v.min, v.max));
        continue;
      }
      const std::string prop = c.attr_or("property", "");
      if (prop.empty()) c.fail("<input> needs property= or value=");
      f.output = v.slot;
      f.expr =
          scaled_property(props.reference(prop, c.loc), mapping_factor(c, v, false), v.min, v.max);
      out.push_back(std::move(f));
    } else {
      const std::string prop = c.attr_or("property", "");
      if (prop.empty()) c.fail("<output> needs property=");
      f.output = props.define(prop, kReadWrite, 0.0, c.loc);
      f.expr = scaled_property(v.slot, mapping_factor(c, v, true));
      outputs.push_back(std::move(f));
    }
  }
  out.insert(out.end(), m.program.begin(), m.program.end());
  out.insert(out.end(), outputs.begin(), outputs.end());
}

namespace {

Element entry(const std::string& name, double value, const char* unit, const SourceLoc& loc) {
  Element e;
  e.name = name;
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", value);
  e.text = buf;
  e.attrs.emplace_back("unit", unit);
  e.loc = loc;
  return e;
}

// <location name="CG"> from the CM offset relative to the AERORP (body axes, ft).
Element cg_location(const Eigen::Vector3d& rp_in, const Eigen::Vector3d& off_ft,
                    const SourceLoc& at) {
  Element loc;
  loc.name = "location";
  loc.loc = at;
  loc.attrs = {{"name", "CG"}, {"unit", "IN"}};
  const Eigen::Vector3d cg(rp_in[0] - 12.0 * off_ft[0], rp_in[1] + 12.0 * off_ft[1],
                           rp_in[2] - 12.0 * off_ft[2]);
  for (int i = 0; i < 3; ++i) {
    loc.children.push_back(entry(std::string(1, char('x' + i)), cg[i], "IN", at));
    loc.children.back().attrs.clear();
  }
  return loc;
}

// Evaluate the model once with its fixed inputs; entries for <mass_balance> go to `mb`.
void expand_one(const Element& el, const fs::path& aircraft_dir, const Eigen::Vector3d& rp,
                Element& mb) {
  const fs::path file = resolve_dml(el, aircraft_dir);
  PropertyRegistry props;
  DmlModel m = load_daveml(file, props, "daveml");
  std::vector<std::pair<const Element*, const DmlVariable*>> outs;
  for (const auto& c : el.children) {
    if (c.name != "input" && c.name != "output")
      c.fail("unknown element <" + c.name + "> in <daveml>");
    const DmlVariable& v = mapped_var(c, m);
    if (c.name == "output") {
      outs.emplace_back(&c, &v);
      continue;
    }
    if (!c.has_attr("value"))
      c.fail("in <mass_balance> a DAVE-ML <input> needs value= (it is evaluated once)");
    props.set_initial(v.slot, std::clamp(c.attr_number("value"), v.min, v.max));
  }
  std::vector<double> v = props.initial_values();
  RngStream rng;
  for (const auto& f : m.program)
    v[static_cast<std::size_t>(f.output)] = f.expr.eval(v.data(), rng);
  Eigen::Vector3d cg_off = Eigen::Vector3d::Zero();
  bool have_cg = false;
  for (auto [c, var] : outs) {
    const std::string what = c->attr_or("element", "");
    double x = v[static_cast<std::size_t>(var->slot)];
    auto convert = [&](const char* to) {
      auto f = daveml_unit_factor(var->units.empty() ? to : var->units, to);
      if (!f) c->fail("cannot convert \"" + var->id + "\" from \"" + var->units + "\" to " + to);
      return x * *f;
    };
    if (what == "ixx" || what == "iyy" || what == "izz" || what == "ixy" || what == "ixz" ||
        what == "iyz") {
      mb.children.push_back(entry(what, convert("SLUG*FT2"), "SLUG*FT2", c->loc));
    } else if (what == "emptywt") {
      mb.children.push_back(entry(what, convert("LBS"), "LBS", c->loc));
    } else if (what == "cg-offset-x" || what == "cg-offset-y" || what == "cg-offset-z") {
      cg_off[what.back() - 'x'] = convert("FT");
      have_cg = true;
    } else {
      c->fail("unknown element=\"" + what + "\" (ixx iyy izz ixy ixz iyz emptywt cg-offset-x/y/z)");
    }
  }
  if (have_cg) mb.children.push_back(cg_location(rp, cg_off, el.loc));
}

}  // namespace

Element expand_daveml_mass_balance(const Element& mass_balance, const fs::path& aircraft_dir,
                                   const Eigen::Vector3d& aerorp_in) {
  Element mb = mass_balance;
  mb.children.clear();
  for (const auto& c : mass_balance.children) {
    if (c.name == "daveml")
      expand_one(c, aircraft_dir, aerorp_in, mb);
    else
      mb.children.push_back(c);
  }
  bool has_attr = false;
  for (auto& [k, val] : mb.attrs)
    if (k == "negated_crossproduct_inertia") val = "false", has_attr = true;
  if (!has_attr) mb.attrs.emplace_back("negated_crossproduct_inertia", "false");
  return mb;
}

}  // namespace sortie
