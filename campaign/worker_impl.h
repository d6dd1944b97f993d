#pragma once
// Private to the campaign library: the compiled pieces of a worker.
#include <optional>

#include "campaign/worker.h"
#include "libfdm/model/function.h"
#include "libfdm/sim/simulation.h"

namespace sortie::campaign {

struct CompiledMetric {
  MetricKind kind;
  Expr value;
  std::optional<Condition> event;
};

// A number with dispersion= in the init file: where it is in the element tree.
struct IcElementSite {
  std::vector<std::size_t> path;  // child indices from the <initialize> root
  SourceLoc loc;
};

// worker_setup.cpp
Simulation load_simulation(const CampaignSpec& spec);

struct Worker::Impl {
  explicit Impl(const CampaignSpec& s) : spec(s), sim(load_simulation(s)) {}
  CampaignSpec spec;
  Simulation sim;
  Simulation::Snapshot initial;
  std::vector<Parameter> params;
  std::vector<CorrelatedGroup> groups;
  std::vector<std::string> channel_names, metric_names, metric_units;
  std::vector<Expr> channels;
  std::vector<CompiledMetric> metrics;
  std::vector<Condition> criteria_end, criteria_always;
  std::vector<std::string> criteria_end_names, criteria_always_names;
  std::vector<Condition> stops;
  std::vector<std::filesystem::path> inputs;
  std::optional<Element> init_el;  // the init file, when it carries dispersions
  std::vector<IcElementSite> ic_sites;
  TrimLayout trim;
  std::optional<Element> trim_el;  // the <trim> spec file, parsed once
  int record_stride = 0;           // frames between recorded rows; 0: no time series
  PropId mass = kNoProp, ixx = kNoProp, iyy = kNoProp, izz = kNoProp, ixy = kNoProp, ixz = kNoProp,
         iyz = kNoProp;
};

void setup_parameters(Worker::Impl& w);
// run_trim.cpp: the layout from a trim of the nominal initial state; per run, the trim (and
// linear model) of the run's evaluated initial state `s` into r. Never throws from record_trim.
void setup_trim(Worker::Impl& w);
void record_trim(Worker::Impl& w, const State& s, RunResult& r);
void setup_recording(Worker::Impl& w);
// inputs.cpp: every file the load read (campaign file first) and the dispersion= attributes
// found in them that the model did not consume (file:line, element name).
std::vector<std::filesystem::path> find_input_files(const CampaignSpec& spec,
                                                    std::filesystem::path* init_file);
struct FoundDispersion {
  SourceLoc loc;
  std::string element;
};
std::vector<FoundDispersion> find_dispersion_attributes(const std::filesystem::path& file);

}  // namespace sortie::campaign
