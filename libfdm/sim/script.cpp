#include "libfdm/sim/script.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <sstream>
#include <string_view>

namespace sortie {
namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

// JSBSim reads names and descriptions as the element's first non-blank data line, trimmed.
std::string first_line(const std::string& text) {
  std::size_t pos = 0;
  while (pos <= text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    std::string_view line(text.data() + pos, end - pos);
    auto b = line.find_first_not_of(" \t\r");
    if (b != std::string_view::npos) {
      auto e = line.find_last_not_of(" \t\r");
      return std::string(line.substr(b, e - b + 1));
    }
    pos = end + 1;
  }
  return {};
}

// An attribute that is absent or empty counts as absent, as in JSBSim.
const std::string* nonempty_attr(const Element& el, std::string_view key) {
  const auto* a = el.attr(key);
  return (a && !a->empty()) ? a : nullptr;
}

// JSBSim matches type= and action= by case-insensitive substring; we refuse anything else.
SetType parse_type(const Element& set_el) {
  const auto* a = nonempty_attr(set_el, "type");
  if (!a) return SetType::kValue;
  auto t = lower(*a);
  if (t.find("delta") != std::string::npos) return SetType::kDelta;
  if (t.find("bool") != std::string::npos) return SetType::kBool;
  if (t.find("value") != std::string::npos) return SetType::kValue;
  set_el.fail("unknown set type \"" + *a + "\" (expected FG_VALUE, FG_DELTA or FG_BOOL)");
}

SetAction parse_action(const Element& set_el) {
  const auto* a = nonempty_attr(set_el, "action");
  if (!a) return SetAction::kStep;
  auto t = lower(*a);
  if (t.find("ramp") != std::string::npos) return SetAction::kRamp;
  if (t.find("step") != std::string::npos) return SetAction::kStep;
  if (t.find("exp") != std::string::npos) return SetAction::kExp;
  set_el.fail("unknown set action \"" + *a + "\" (expected FG_STEP, FG_RAMP or FG_EXP)");
}

ScriptSet parse_set(const Element& set_el, FunctionCompiler& fc) {
  ScriptSet s;
  s.loc = set_el.loc;
  const auto* name = nonempty_attr(set_el, "name");
  if (!name) set_el.fail("<set> needs a name= attribute");
  s.name = PropertyRegistry::canonical(*name);
  s.target = fc.props.reference(*name, set_el.loc);
  if (nonempty_attr(set_el, "value")) {
    s.value = set_el.attr_number("value");
  } else if (const auto* f = set_el.child("function")) {
    s.has_function = true;
    s.function = fc.compile(*f);
  } else {
    set_el.fail("<set name=\"" + s.name + "\"> needs value= or a <function>");
  }
  s.type = parse_type(set_el);
  s.action = parse_action(set_el);
  if (nonempty_attr(set_el, "tc")) s.tc = set_el.attr_number("tc");
  // A ramp or approach with tc <= 0 divides by zero at the trigger (JSBSim writes NaN).
  if (s.action != SetAction::kStep && !(s.tc > 0.0))
    set_el.fail("tc=\"" + *set_el.attr("tc") + "\" must be > 0 for a ramp or exponential set");
  return s;
}

void parse_notify(const Element& notify_el, ScriptEvent& ev, ScriptSpec& spec,
                  FunctionCompiler& fc) {
  ev.notify = true;
  ev.notify_kml = notify_el.attr_or("format", "") == "kml";
  if (const auto* d = notify_el.child("description")) ev.description = first_line(d->text);
  for (const auto* p : notify_el.children_named("property")) {
    auto prop_name = first_line(p->text);
    if (prop_name.empty()) p->fail("<property> in <notify> needs a property name");
    NotifyItem item;
    PropId id = fc.props.reference(prop_name, p->loc);
    if (const auto* apply = nonempty_attr(*p, "apply"))
      item.value = fc.apply_template(*apply, id, p->loc);
    else
      item.value = Expr::property(id);
    const auto* caption = nonempty_attr(*p, "caption");
    item.caption = caption ? *caption : prop_name;
    ev.notify_items.push_back(std::move(item));
  }
  if (ev.notify_kml && spec.kml_lon == kNoProp) {
    spec.kml_lon = fc.props.reference("position/long-gc-deg", notify_el.loc);
    spec.kml_lat = fc.props.reference("position/lat-geod-deg", notify_el.loc);
    spec.kml_alt = fc.props.reference("position/h-sl-meters", notify_el.loc);
  }
}

ScriptEvent parse_event(const Element& ev_el, ScriptSpec& spec, FunctionCompiler& fc) {
  ScriptEvent ev;
  ev.loc = ev_el.loc;
  ev.name = ev_el.attr_or("name", "");
  ev.persistent = ev_el.attr_or("persistent", "") == "true";
  ev.continuous = ev_el.attr_or("continuous", "") == "true";
  const auto* cond = ev_el.child("condition");
  if (!cond) ev_el.fail("no <condition> in script event \"" + ev.name + "\"");
  ev.condition = compile_condition(*cond, fc.props);
  if (const auto* d = ev_el.child("delay")) ev.delay = d->number();
  if (const auto* n = ev_el.child("notify")) parse_notify(*n, ev, spec, fc);
  ev.first_set = spec.sets.size();
  for (const auto* s : ev_el.children_named("set")) spec.sets.push_back(parse_set(*s, fc));
  ev.set_count = spec.sets.size() - ev.first_set;
  return ev;
}

// Local properties: create them, or override the value of an existing one (JSBSim's
// FGPropertyReader with override on).
void parse_locals(const Element& run_el, ScriptSpec& spec, PropertyRegistry& props) {
  for (const auto* p : run_el.children_named("property")) {
    auto prop_name = first_line(p->text);
    if (prop_name.empty()) p->fail("<property> in <run> needs a property name");
    LocalProperty lp;
    if (nonempty_attr(*p, "value")) lp.value = p->attr_number("value");
    lp.persistent = p->attr_or("persistent", "") == "true";
    lp.id = props.define(prop_name, kReadWrite, lp.value, p->loc);
    props.set_initial(lp.id, lp.value);
    if (lp.persistent) props.set_persistent(lp.id);
    spec.locals.push_back(lp);
  }
}

void parse_use_and_run(const Element& root, const Element& run_el, ScriptSpec& spec) {
  const auto* use = root.child("use");
  if (!use) root.fail("no <use> element in the script");
  spec.aircraft = use->attr_or("aircraft", "");
  if (spec.aircraft.empty()) use->fail("<use> must name the aircraft (aircraft=)");
  spec.initialize = use->attr_or("initialize", "");
  spec.start_time = run_el.attr_number_or("start", 0.0);
  if (!run_el.has_attr("end"))
    run_el.fail("an end time for the script must be given in <run end=...>");
  spec.end_time = run_el.attr_number("end");
  spec.dt = run_el.attr_number("dt");
  if (!(spec.dt > 0.0)) run_el.fail("<run dt=> must be > 0");
}

}  // namespace

ScriptSpec parse_script(const Element& runscript_el, FunctionCompiler& fc) {
  if (runscript_el.name != "runscript") runscript_el.fail("not a script file (no <runscript>)");
  ScriptSpec spec;
  spec.loc = runscript_el.loc;
  spec.name = runscript_el.attr_or("name", "");
  if (const auto* d = runscript_el.child("description")) spec.description = d->trimmed_text();
  const auto* run_el = runscript_el.child("run");
  if (!run_el) runscript_el.fail("no <run> element in the script");
  parse_use_and_run(runscript_el, *run_el, spec);
  spec.outputs = runscript_el.children_named("output");
  spec.inputs = runscript_el.children_named("input");
  parse_locals(*run_el, spec, fc.props);
  for (const auto* e : run_el->children_named("event"))
    spec.events.push_back(parse_event(*e, spec, fc));
  spec.terminate = fc.props.reference("simulation/terminate", run_el->loc);
  return spec;
}

ScriptState initial_script_state(const ScriptSpec& spec) {
  ScriptState st;
  st.events.resize(spec.events.size());
  st.sets.resize(spec.sets.size());
  for (std::size_t i = 0; i < spec.sets.size(); ++i) st.sets[i].value = spec.sets[i].value;
  return st;
}

double script_end_threshold(const ScriptSpec& spec, double dt) { return spec.end_time + 0.99 * dt; }

namespace {

void write_prop(PropId id, double value, double* v, const ScriptHooks& hooks) {
  if (hooks.write)
    hooks.write(id, value);
  else
    v[id] = value;
}

// The event has just triggered: capture each set's start and target values.
void arm_sets(const ScriptSpec& spec, ScriptState& state, std::size_t e, double sim_time,
              const double* v, RngStream& rng) {
  const auto& ev = spec.events[e];
  for (std::size_t s = ev.first_set; s < ev.first_set + ev.set_count; ++s) {
    const auto& set = spec.sets[s];
    auto& ss = state.sets[s];
    ss.original = v[set.target];
    if (set.has_function) ss.value = set.function.eval(v, rng);
    ss.target = set.type == SetType::kDelta ? ss.original + ss.value : ss.value;
    state.events[e].start_time = sim_time + ev.delay;
    ss.span = ss.target - ss.original;
    ss.transiting = true;
  }
}

// The value a transiting set writes this frame (JSBSim's RunScript action switch).
double set_value_now(const ScriptSpec& spec, ScriptState& state, std::size_t e, std::size_t s,
                     double sim_time, const double* v, RngStream& rng) {
  const auto& ev = spec.events[e];
  const auto& set = spec.sets[s];
  auto& ss = state.sets[s];
  double elapsed = sim_time - state.events[e].start_time;  // [s]
  switch (set.action) {
    case SetAction::kRamp:
      if (elapsed <= set.tc) return elapsed / set.tc * ss.span + ss.original;
      if (!ev.continuous) ss.transiting = false;
      return ss.target;
    case SetAction::kStep:
      if (!ev.continuous) {
        ss.transiting = false;
        return ss.target;
      }
      return set.has_function ? set.function.eval(v, rng) : ss.target;
    case SetAction::kExp:
      return (1.0 - std::exp(-elapsed / set.tc)) * ss.span + ss.original;
  }
  return ss.target;
}

// One event of one frame. State is re-read by index after every write: a write may reset the
// script (simulation/reset) while we are here, as in JSBSim.
void run_event(const ScriptSpec& spec, ScriptState& state, std::size_t e, double sim_time,
               double* v, RngStream& rng, const ScriptHooks& hooks) {
  const auto& ev = spec.events[e];
  if (ev.condition.eval(v)) {
    if (!state.events[e].triggered) arm_sets(spec, state, e, sim_time, v, rng);
    state.events[e].triggered = true;
  } else if (ev.persistent || ev.continuous) {
    state.events[e].triggered = false;
    state.events[e].notified = false;
  }
  if (!(sim_time >= state.events[e].start_time && state.events[e].triggered)) return;
  for (std::size_t s = ev.first_set; s < ev.first_set + ev.set_count; ++s) {
    if (!state.sets[s].transiting) continue;
    double value = set_value_now(spec, state, e, s, sim_time, v, rng);
    write_prop(spec.sets[s].target, value, v, hooks);
  }
  if (ev.notify && !state.events[e].notified) {
    if (hooks.print) hooks.print(notify_text(spec, e, sim_time, v, rng));
    state.events[e].notified = true;
  }
}

}  // namespace

bool run_script(const ScriptSpec& spec, ScriptState& state, double sim_time, double dt, double* v,
                RngStream& rng, const ScriptHooks& hooks) {
  if (sim_time > script_end_threshold(spec, dt)) return true;
  for (std::size_t e = 0; e < spec.events.size(); ++e)
    run_event(spec, state, e, sim_time, v, rng, hooks);
  return spec.terminate != kNoProp && v[spec.terminate] != 0.0;
}

void apply_local_properties(const ScriptSpec& spec, double* v, const ScriptHooks& hooks) {
  for (const auto& lp : spec.locals) write_prop(lp.id, lp.value, v, hooks);
}

double reset_script(const ScriptSpec& spec, ScriptState& state, double* v,
                    const ScriptHooks& hooks) {
  for (const auto& lp : spec.locals)
    if (!lp.persistent) write_prop(lp.id, lp.value, v, hooks);
  for (auto& es : state.events) {
    es.triggered = false;
    es.notified = false;
    es.start_time = 0.0;
  }
  return spec.start_time;
}

namespace {

void kml_header(std::ostringstream& o, const ScriptEvent& ev, std::size_t index, double t) {
  o << "\n<Placemark>\n";
  o << "  <name> " << t << " seconds </name>\n";
  o << "  <description>\n";
  o << "  <![CDATA[\n";
  o << "  <b>" << ev.name << " (Event " << index << ") executed at time: " << t << "</b><br/>\n";
}

void kml_trailer(std::ostringstream& o, const ScriptSpec& spec, const double* v) {
  o << "  ]]>\n";
  o << "  </description>\n";
  o << "  <Point>\n";
  o << "    <altitudeMode> absolute </altitudeMode>\n";
  o << "    <extrude> 1 </extrude>\n";
  o << "    <coordinates>" << v[spec.kml_lon] << "," << v[spec.kml_lat] << "," << v[spec.kml_alt]
    << "</coordinates>\n";
  o << "  </Point>\n";
  o << "</Placemark>\n";
}

}  // namespace

// Numbers as std::cout prints them by default (6 significant digits, %g style), like JSBSim.
std::string notify_text(const ScriptSpec& spec, std::size_t index, double sim_time, const double* v,
                        RngStream& rng) {
  const auto& ev = spec.events[index];
  std::ostringstream o;
  if (ev.notify_kml)
    kml_header(o, ev, index, sim_time);
  else
    o << "\n" << ev.name << " (Event " << index << ") executed at time: " << sim_time << "\n";
  if (!ev.description.empty()) o << "    " << ev.description << "\n";
  for (const auto& item : ev.notify_items) {
    o << "    " << item.caption << " = " << item.value.eval(v, rng);
    if (ev.notify_kml) o << " <br/>";
    o << "\n";
  }
  if (ev.notify_kml) kml_trailer(o, spec, v);
  o << "\n";
  return o.str();
}

}  // namespace sortie
