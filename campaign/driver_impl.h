#pragma once
// Private to the campaign library: pieces shared by the OpenMP and MPI paths.
#include <chrono>
#include <functional>

#include "campaign/archive.h"
#include "campaign/driver.h"
#include "campaign/worker.h"

namespace sortie::campaign {

// Runs done, failures, runs per second and ETA on one self-overwriting line (TTY only).
class Progress {
 public:
  Progress(int total, bool enabled);
  void update(int status);
  void finish();
  int failed() const { return failed_; }
  int done() const { return done_; }

 private:
  using Clock = std::chrono::steady_clock;
  int total_, done_ = 0, failed_ = 0;
  bool enabled_;
  Clock::time_point start_, last_;
};

// The spec with the command-line overrides applied.
CampaignSpec load_spec(const CampaignOptions& o);
// Values of every run (runs x params), from the sampler.
std::vector<double> all_values(const Worker& w, int runs);

// MPI: true when this process was started by mpirun (Open MPI or PMI environment).
bool launched_by_mpi();
// The MPI campaign loop; `pending` are the run indices still to do (meaningful on rank 0).
// `write` is called on rank 0 for every finished run. Returns false on ranks != 0.
struct MpiContext {
  int rank = 0, size = 1;
};
MpiContext mpi_init();
void mpi_finalize();
void mpi_abort_if_failed(bool ok, const std::string& message);
void mpi_run(const MpiContext& ctx, Worker& w, const std::vector<double>& values, int nparams,
             const std::vector<int>& pending,
             const std::function<void(int, const RunResult&)>& write);
std::string mpi_library_version();

}  // namespace sortie::campaign
