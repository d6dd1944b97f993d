#pragma once
// A loaded run: the const Model, the parsed script and outputs, and the State that changes.
// This is JSBSim's executive loop (RunIC, then Run() per frame) without its god object: each
// frame calls the script, the integrator, the derivative function and the outputs in order.
#include <deque>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "libfdm/sim/initial_conditions.h"
#include "libfdm/sim/model.h"
#include "libfdm/sim/output.h"
#include "libfdm/sim/script.h"
#include "libfdm/sim/state.h"

namespace sortie {

struct RunOptions {
  std::filesystem::path root = ".";                  // --root
  std::filesystem::path script;                      // --script (relative to root)
  std::string aircraft;                              // --aircraft (when no script)
  std::string initfile;                              // --initfile (overrides the script's)
  std::vector<std::filesystem::path> logdirectives;  // --logdirectivefile (relative to root)
  std::filesystem::path output_dir;  // where outputs go; root when empty (as JSBSim)
  std::optional<double> end_time;    // --end-time [s]
  std::optional<double> dt;          // --simulation-rate (as dt) [s]
  std::vector<std::pair<std::string, double>> properties;  // --property=name=value
  bool outputs = true;  // false: parse output directives but write nothing
  // --run-seed: draw every random stream (random functions, turbulence, sensor noise) as run
  // with this seed of a campaign does (sortie export writes it), instead of a plain run's.
  std::optional<std::uint64_t> run_seed;
};

// Why a run stopped.
enum class RunStatus { kFinished, kTerminated, kNonFinite, kUnsupported };
const char* to_string(RunStatus s);

// JSBSim's FGPropagate::SetInitialState and FGWinds::SetWindNED: position, attitude, velocity,
// rates and wind of `s` from the initial conditions (the rest of `s` is left alone).
void apply_initial_conditions(const Model& m, const InitialConditions& ic, State& s);

class Simulation {
 public:
  static Simulation load(const RunOptions& options);  // throws LoadError

  // RunIC, then frames until the script (or end time) ends the run.
  RunStatus run();
  // One JSBSim Run() frame; false when the run should stop (see last_status()).
  bool step();
  void run_ic();

  const Model& model() const { return *model_; }
  const State& state() const { return state_; }
  State& state() { return state_; }
  RunStatus last_status() const { return status_; }
  const std::string& status_message() const { return message_; }
  const std::vector<std::string>& remarks() const { return remarks_; }
  std::function<void(const std::string&)> console;  // notify text and remarks
  // JSBSim's trim and linearization requests: a script writing simulation/do_simple_trim
  // (value = JSBSim's trim mode: 0 longitudinal, 1 full, 2 ground, 3 pullup, 4 custom, 5 turn)
  // or simulation/do_linearization, and an initialization file's <trim> (after run_ic in run()).
  // Set by the caller (libfdm knows nothing of trim/ or linearize/); unset, the writes are
  // only stored. A trim hook replaces state() and must leave it evaluated; it returns an empty
  // string on success, else the reason, and the run then stops (JSBSim aborts on a failed trim).
  std::function<std::string(Simulation&, int mode, double target_nlf)> on_trim;
  std::function<void(Simulation&, int mode)> on_linearize;
  const InitialConditions& initial_conditions() const { return ic_; }
  // The current state moved back to the initial conditions (position, attitude, velocity,
  // rates, winds) and evaluated without advancing anything: where JSBSim's trim starts, since
  // FGTrim works on a copy of the executive's initial condition, not on the current state.
  State initial_condition_state() const;

  // Reset-and-rerun (campaigns): everything a run changes, taken after load() and restored
  // before each run; outputs are left alone (load with outputs = false).
  struct Snapshot {
    State state;
    ScriptState script;
    InitialConditions ic;
  };
  Snapshot snapshot() const { return {state_, script_state_, ic_}; }
  void restore(const Snapshot& snap);
  // Write a property as a script set or --property does (ic/* also change the initial conditions).
  void set_property(PropId id, double value) { write_property(id, value); }
  const IcEnvironment& ic_environment() const { return ic_env_; }
  void set_initial_conditions(const InitialConditions& ic) { ic_ = ic; }
  double end_time() const { return end_time_; }

 private:
  void write_property(PropId id, double value);
  void reset(int mode);
  bool check_finite();

  std::shared_ptr<Model> model_;
  std::shared_ptr<std::deque<Element>> xml_;  // documents the specs point into (stable)
  std::optional<ScriptSpec> script_;
  ScriptState script_state_;
  std::vector<std::unique_ptr<OutputSpec>> output_specs_;
  std::vector<OutputWriter> writers_;
  IcEnvironment ic_env_;
  InitialConditions ic_;
  std::vector<int> ic_slot_;  // per PropId: IcProperty index or -1
  State state_;
  double end_time_ = 0.0;
  bool end_time_given_ = false;  // --end-time: also ends a script run (JSBSim's rule)
  bool ended_ = false;
  bool trim_failed_ = false;
  void request_trim(int mode);
  RunStatus status_ = RunStatus::kFinished;
  std::string message_;
  std::vector<std::string> remarks_;
};

}  // namespace sortie
