// DAVE-ML <checkData>: static shots read at load time and run as a self-check.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "libfdm/model/daveml_internal.h"

namespace sortie {

namespace dml {

namespace {

const Element* child_local(const Element& el, std::string_view name) {
  for (const auto& c : el.children)
    if (local(c.name) == name) return &c;
  return nullptr;
}

// A <signal>: signalName (the variable's name=), signalID or varID, signalUnits, signalValue, tol.
DmlSignal read_signal(const Element& s, const VarTable& vars, const DmlModel& m) {
  DmlSignal out;
  out.loc = s.loc;
  const Element* name = child_local(s, "signalName");
  const Element* id = child_local(s, "signalID");
  if (!id) id = child_local(s, "varID");
  const DmlVariable* v = nullptr;
  if (id) {
    out.var = vars.require(id->trimmed_text(), *id);
    v = &m.vars[out.var];
  } else if (name) {
    const std::string n = name->trimmed_text();
    for (std::size_t i = 0; i < m.vars.size() && !v; ++i)
      if (m.vars[i].name == n) v = &m.vars[i], out.var = i;
    if (!v) name->fail("check signal names undefined variable \"" + n + "\"");
  } else {
    s.fail("<signal> needs a <signalName>, <signalID> or <varID>");
  }
  const Element* value = child_local(s, "signalValue");
  if (!value) s.fail("<signal> needs a <signalValue>");
  out.value = value->number();
  if (const Element* u = child_local(s, "signalUnits")) {
    const std::string units = u->trimmed_text();
    auto f = daveml_unit_factor(units, v->units);
    if (!f)
      u->fail("cannot convert signal units \"" + units + "\" to the variable's \"" + v->units +
              "\"");
    out.value *= *f;
  }
  if (const Element* tol = child_local(s, "tol")) {
    out.tol = tol->number();
    out.has_tol = true;
  }
  return out;
}

std::vector<DmlSignal> signals(const Element* group, const VarTable& vars, const DmlModel& m) {
  std::vector<DmlSignal> out;
  if (!group) return out;
  for (const auto& c : group->children)
    if (local(c.name) == "signal") out.push_back(read_signal(c, vars, m));
  return out;
}

}  // namespace

void parse_check_data(const Element& check, const VarTable& vars, DmlModel& m) {
  for (const auto& c : check.children) {
    const std::string n = local(c.name);
    if (n != "staticShot") continue;
    DmlShot shot;
    shot.name = c.attr_or("name", "shot " + std::to_string(m.shots.size() + 1));
    shot.loc = c.loc;
    shot.inputs = signals(child_local(c, "checkInputs"), vars, m);
    shot.outputs = signals(child_local(c, "checkOutputs"), vars, m);
    shot.internals = signals(child_local(c, "internalValues"), vars, m);
    for (const auto& s : shot.inputs)
      if (m.vars[s.var].computed)
        throw LoadError(s.loc,
                        "check input \"" + m.vars[s.var].name + "\" is computed by the model");
    m.shots.push_back(std::move(shot));
  }
}

}  // namespace dml

DmlCheckResult run_check_data(const DmlModel& m, const PropertyRegistry& props) {
  DmlCheckResult r;
  const std::vector<double> initial = props.initial_values();
  RngStream rng;
  char buf[512];
  for (const auto& shot : m.shots) {
    std::vector<double> v = initial;
    for (const auto& s : shot.inputs) {
      const DmlVariable& var = m.vars[s.var];
      v[static_cast<std::size_t>(var.slot)] = std::clamp(s.value, var.min, var.max);
    }
    for (const auto& f : m.program)
      v[static_cast<std::size_t>(f.output)] = f.expr.eval(v.data(), rng);
    std::vector<std::string> bad;
    for (const auto& s : shot.outputs) {
      const DmlVariable& var = m.vars[s.var];
      const double got = v[static_cast<std::size_t>(var.slot)];
      const double tol = s.has_tol ? s.tol : 1e-6 * std::max(1.0, std::fabs(s.value));
      ++r.outputs_checked;
      if (std::fabs(got - s.value) <= tol) continue;
      std::snprintf(
          buf, sizeof buf, "  %s:%d: %s = %.15g, expected %.15g (tolerance %g, off by %.3g)",
          s.loc.file.c_str(), s.loc.line, var.name.c_str(), got, s.value, tol, got - s.value);
      bad.emplace_back(buf);
    }
    // For a failing shot, the file's internal values show where the model first goes wrong.
    for (const auto& s : bad.empty() ? std::vector<DmlSignal>{} : shot.internals) {
      const DmlVariable& var = m.vars[s.var];
      const double got = v[static_cast<std::size_t>(var.slot)];
      if (std::fabs(got - s.value) <= 1e-6 * std::max(1.0, std::fabs(s.value))) continue;
      std::snprintf(buf, sizeof buf, "    internal %s = %.15g, the file lists %.15g",
                    var.id.c_str(), got, s.value);
      bad.emplace_back(buf);
    }
    ++r.shots;
    if (!bad.empty()) ++r.failed_shots;
    std::snprintf(buf, sizeof buf, "%s  %s (%zu outputs)", bad.empty() ? "pass" : "FAIL",
                  shot.name.c_str(), shot.outputs.size());
    r.lines.emplace_back(buf);
    r.lines.insert(r.lines.end(), bad.begin(), bad.end());
  }
  return r;
}

}  // namespace sortie
