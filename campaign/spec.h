#pragma once
// A campaign file (campaigns/*.xml, schema in docs/campaign.md) parsed into a plain description.
// Names are checked against the model later (worker.h); everything here fails with file:line.
#include <Eigen/Dense>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "campaign/distributions.h"
#include "campaign/sampler.h"
#include "libfdm/parse/element.h"

namespace sortie::campaign {

enum class Reference { kAbsolute, kRelative, kOffset };

// A dispersion written in the campaign file, on a property (ic/* included).
struct DispersionSpec {
  std::string name;      // parameter name in the samples table (defaults to the property)
  std::string property;  // canonical property name
  std::string unit;      // unit of the values written (the property's own unit)
  Distribution dist;     // as written; completed with the nominal when it is known (worker)
  Reference reference = Reference::kAbsolute;
  bool mean_given = false;
  SourceLoc loc;
};

struct CorrelationSpec {
  std::vector<std::string> names;  // dispersion names
  Eigen::MatrixXd matrix;
  SourceLoc loc;
};

enum class MetricKind { kFinal, kMin, kMax, kAtEvent, kTimeOfEvent };

struct MetricSpec {
  std::string name;
  std::string unit;
  MetricKind kind = MetricKind::kFinal;
  const Element* value = nullptr;  // <property> or <function> element (points into `document`)
  const Element* event = nullptr;  // condition element for at/time of an event
  SourceLoc loc;
};

struct CriterionSpec {
  std::string name;
  bool always = false;  // true: must hold at every frame; false: at the end
  const Element* condition = nullptr;
  SourceLoc loc;
};

struct RecordSpec {
  double rate_hz = 0.0;  // 0: no time series
  std::vector<std::string> properties;
  std::vector<SourceLoc> locs;
};

// <trim mode="full" spec="FILE.xml" linearize="true"/>: a trim (and linear model) of each
// run's dispersed initial state, recorded in /trim and /linear. The flight is not changed.
struct TrimRequest {
  std::string mode = "full";        // sortie trim's --mode preset, when no spec file
  std::filesystem::path spec_file;  // a <trim> file, relative to the JSBSim root
  bool linearize = false;
  SourceLoc loc;
};

struct CampaignSpec {
  std::shared_ptr<Element> document;  // the parsed file (the specs point into it)
  std::string text;                   // the file verbatim
  std::filesystem::path file;
  std::string name;
  // What to fly: a script, or an aircraft with an init file and an end time.
  std::filesystem::path root;  // JSBSim root, relative paths resolved from the campaign file
  std::filesystem::path script;
  std::string aircraft, initfile;
  std::optional<double> end_time;  // [s]
  std::optional<double> dt;        // [s]
  int runs = 1;
  std::uint64_t seed = 0;
  SamplerKind sampler = SamplerKind::kRandom;
  bool model_dispersions = true;   // honour dispersion= attributes in the model files
  double wall_time_limit_s = 0.0;  // 0: none
  std::vector<DispersionSpec> dispersions;
  std::vector<CorrelationSpec> correlations;
  RecordSpec record;
  std::vector<MetricSpec> metrics;
  std::vector<CriterionSpec> criteria;
  std::vector<const Element*> stops;  // condition elements: the run ends (ok) when one holds
  std::optional<TrimRequest> trim;
};

// Parse a campaign file, or its text (replay: the text stored in the archive, with the root
// given). Throws LoadError with file:line.
CampaignSpec parse_campaign_file(const std::filesystem::path& file);
CampaignSpec parse_campaign_text(const std::string& text, const std::filesystem::path& file);

}  // namespace sortie::campaign
