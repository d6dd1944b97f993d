#pragma once
// JSBSim run scripts (<runscript>): parsed once into a const ScriptSpec, run one frame at a time
// against a copyable ScriptState, with JSBSim's FGScript semantics (when an event fires, how
// step / ramp / exponential sets evolve, when notify text is printed, when the script ends).
//
// Frame protocol (JSBSim's FGFDMExec::Run): advance sim time by dt (and write
// simulation/sim-time-sec), call run_script(), then run the models (output last). Do not call
// it while integration is suspended (RunIC, trim). When it returns true, still run the models
// for this frame, then stop.
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "libfdm/model/function.h"
#include "libfdm/model/properties.h"
#include "libfdm/model/random.h"
#include "libfdm/parse/element.h"

namespace sortie {

enum class SetAction { kStep, kRamp, kExp };
enum class SetType { kValue, kDelta, kBool };

// One <set> of an event.
struct ScriptSet {
  PropId target = kNoProp;
  std::string name;  // canonical property name, for messages
  SetType type = SetType::kValue;
  SetAction action = SetAction::kStep;
  double value = 0.0;  // value= (property units); unused when has_function
  bool has_function = false;
  Expr function;    // <function> child, evaluated when the event triggers
  double tc = 1.0;  // [s] ramp duration or exponential time constant
  SourceLoc loc;
};

// One line of a <notify>: "caption = value".
struct NotifyItem {
  std::string caption;  // caption= or the property name as written
  Expr value;           // the property, or a template applied to it (apply=)
};

struct ScriptEvent {
  std::string name;
  bool persistent = false;  // re-arms when the condition goes false
  bool continuous = false;  // re-arms too, and keeps applying its sets while true
  Condition condition;
  double delay = 0.0;  // [s] between trigger and action
  bool notify = false;
  bool notify_kml = false;
  std::string description;  // <notify><description>
  std::vector<NotifyItem> notify_items;
  std::size_t first_set = 0;  // range into ScriptSpec::sets
  std::size_t set_count = 0;
  SourceLoc loc;
};

// <property value=".." persistent=".."> declared in <run>.
struct LocalProperty {
  PropId id = kNoProp;
  double value = 0.0;  // initial value, restored on reset unless persistent
  bool persistent = false;
};

struct ScriptSpec {
  std::string name;         // runscript name=
  std::string description;  // runscript <description>
  std::string aircraft;     // <use aircraft=>
  std::string initialize;   // <use initialize=> (may be empty: the caller may override it)
  double start_time = 0.0;  // [s] <run start=>; sim time starts (and restarts) here
  double end_time = 0.0;    // [s] <run end=>
  double dt = 0.0;          // [s] <run dt=>; the caller may override it
  std::vector<LocalProperty> locals;
  std::vector<ScriptEvent> events;
  std::vector<ScriptSet> sets;
  std::vector<const Element*> outputs;  // <output> children of <runscript>, for the output module
  std::vector<const Element*> inputs;   // <input> children of <runscript>
  PropId terminate = kNoProp;           // simulation/terminate
  PropId kml_lon = kNoProp;             // position/long-gc-deg   (only with a KML notify)
  PropId kml_lat = kNoProp;             // position/lat-geod-deg
  PropId kml_alt = kNoProp;             // position/h-sl-meters
  SourceLoc loc;
};

// Parse a <runscript> element. Names resolve through fc.props (sets and notify properties by
// reference(): call props.finalize() afterwards, which fails on names nobody defined). Local
// properties are defined (or overridden) in the registry with their value as initial value and
// marked persistent when asked. The returned spec points into `runscript_el` (outputs, inputs),
// which must outlive it. Throws LoadError with file:line on bad input.
ScriptSpec parse_script(const Element& runscript_el, FunctionCompiler& fc);

struct ScriptSetState {
  double original = 0.0;  // property value when the event triggered
  double target = 0.0;    // value reached at the end of the transition
  double span = 0.0;      // target - original
  double value = 0.0;     // value= or the function's value at the trigger
  bool transiting = false;
};

struct ScriptEventState {
  bool triggered = false;
  bool notified = false;
  double start_time = 0.0;  // [s] trigger time + delay (left alone by events without sets)
};

// Everything a script run changes; copy it to fork or rerun.
struct ScriptState {
  std::vector<ScriptEventState> events;  // parallel to ScriptSpec::events
  std::vector<ScriptSetState> sets;      // parallel to ScriptSpec::sets
};

ScriptState initial_script_state(const ScriptSpec& spec);

struct ScriptHooks {
  // Called for every property write the script makes (sets, local properties on reset). The
  // simulation routes writes that need more than a slot write (simulation/reset,
  // simulation/do_simple_trim, position/h-sl-ft, ...) and writes the slot for the rest. It may
  // call reset_script() on the very state being run (JSBSim resets inside the set). When
  // empty, v[id] = value.
  std::function<void(PropId, double)> write;
  // Receives notify text exactly as JSBSim prints it to stdout (leading and trailing newline
  // included). When empty, notifications are dropped.
  std::function<void(const std::string&)> print;
};

// sim_time past this ends the script: end + 0.99 dt, so that the end time itself is executed.
double script_end_threshold(const ScriptSpec& spec, double dt);

// One frame of JSBSim's FGScript::RunScript at `sim_time` [s] (already advanced by dt [s]).
// Returns true when the script asks to end: sim_time past the end threshold (no event is
// evaluated then), or simulation/terminate non-zero after this frame's sets.
bool run_script(const ScriptSpec& spec, ScriptState& state, double sim_time, double dt, double* v,
                RngStream& rng, const ScriptHooks& hooks);

// Write the local properties' values (JSBSim does it when it loads the script, after the
// initial conditions are read). Call once on the initial property array.
void apply_local_properties(const ScriptSpec& spec, double* v, const ScriptHooks& hooks);

// JSBSim's FGScript::ResetEvents, part of a simulation/reset: non-persistent local properties
// go back to their declared values, every event is disarmed (triggered, notified, start time),
// set transitions are left as they are. Returns the time the simulation restarts at
// (spec.start_time); the caller sets its sim time to it.
double reset_script(const ScriptSpec& spec, ScriptState& state, double* v,
                    const ScriptHooks& hooks);

// The text JSBSim prints when event `index` notifies at `sim_time` [s].
std::string notify_text(const ScriptSpec& spec, std::size_t index, double sim_time, const double* v,
                        RngStream& rng);

}  // namespace sortie
