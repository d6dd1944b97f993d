#pragma once
// Running a whole campaign: validation and samples up front, the runs on OpenMP threads or MPI
// ranks (launched by mpirun), the archive written by one writer as runs finish. Also replay and
// export of one run from an archive alone.
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace sortie::campaign {

struct CampaignOptions {
  std::filesystem::path file;
  int jobs = 1;                               // OpenMP threads (one worker each)
  std::optional<int> runs;                    // overrides <runs>
  std::optional<std::filesystem::path> root;  // overrides the campaign file's root
  std::filesystem::path output;  // default: "<campaign name>.h5" in the current directory
  std::filesystem::path resume;  // finish this archive instead of starting a new one
  std::vector<std::pair<std::string, std::string>> provenance;  // sortie_version, git_commit, ...
  bool progress = true;  // progress line on stderr when it is a terminal
};

struct CampaignSummary {
  std::filesystem::path archive;
  int runs = 0, done_now = 0, failed = 0;
  double seconds = 0.0;
  bool is_writer = true;  // false on MPI ranks other than 0
};

// Throws LoadError (file:line) before any run for a campaign that cannot apply.
CampaignSummary run_campaign(const CampaignOptions& o);

struct ReplayReport {
  bool identical = false;
  std::vector<std::string> differences;
  std::vector<std::string> warnings;
  int status = 0;
  std::string message;
};
// Rebuild run k from the archive alone (inputs written to a temporary directory), rerun it and
// compare every recorded value bit for bit. `exe_sha256` is the running executable's hash.
ReplayReport replay_run(const std::filesystem::path& archive, int k, const std::string& exe_sha256);

// Write a standalone deck for run k into `dir` (model files with run k's init-file values,
// run.sh with the `sortie run` command and its --property values, campaign_output.xml recording
// the campaign's channels). Returns the command line (relative to `dir`).
std::string export_run(const std::filesystem::path& archive, int k,
                       const std::filesystem::path& dir, const std::string& sortie_exe);

// SHA-256 of a file's bytes (the executable, for provenance).
std::string file_sha256(const std::filesystem::path& file);

}  // namespace sortie::campaign
