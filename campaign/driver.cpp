#include "campaign/driver.h"

#include <hdf5.h>
#include <omp.h>
#include <openssl/opensslv.h>
#include <unistd.h>

#include <Eigen/Core>
#include <atomic>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <iostream>
#include <sstream>

#include "campaign/driver_impl.h"

namespace sortie::campaign {

namespace fs = std::filesystem;

Progress::Progress(int total, bool enabled)
    : total_(total), enabled_(enabled && isatty(2)), start_(Clock::now()), last_(start_) {}

void Progress::update(int status) {
  ++done_;
  if (status != kOk) ++failed_;
  const auto now = Clock::now();
  if (!enabled_ || (now - last_ < std::chrono::milliseconds(200) && done_ < total_)) return;
  last_ = now;
  const double s = std::chrono::duration<double>(now - start_).count();
  const double rate = s > 0.0 ? done_ / s : 0.0;
  const double eta = rate > 0.0 ? (total_ - done_) / rate : 0.0;
  std::fprintf(stderr, "\r%d/%d runs, %d failed, %.1f runs/s, ETA %.0f s   ", done_, total_,
               failed_, rate, eta);
  std::fflush(stderr);
}

void Progress::finish() {
  if (enabled_) std::fprintf(stderr, "\n");
}

std::string file_sha256(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return "";
  std::vector<char> buf(1 << 20);
  Sha256 h;
  while (in) {
    in.read(buf.data(), static_cast<std::streamsize>(buf.size()));
    h.update(buf.data(), static_cast<std::size_t>(in.gcount()));
  }
  return h.hex();
}

CampaignSpec load_spec(const CampaignOptions& o) {
  CampaignSpec spec = parse_campaign_file(o.file);
  if (o.root) spec.root = *o.root;
  if (o.runs) spec.runs = *o.runs;
  return spec;
}

std::vector<double> all_values(const Worker& w, int runs) {
  const Sampler s = w.make_sampler();
  const std::size_t n = w.parameters().size();
  std::vector<double> values(static_cast<std::size_t>(runs) * n);
  for (int k = 0; k < runs; ++k) {
    const std::vector<double> v = w.values_from_sample(s.sample(k));
    std::copy(v.begin(), v.end(), values.begin() + static_cast<std::ptrdiff_t>(k * n));
  }
  return values;
}

namespace {

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char b[32];
  std::strftime(b, sizeof b, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return b;
}

std::string libraries() {
  unsigned maj, min, rel;
  H5get_libversion(&maj, &min, &rel);
  std::ostringstream s;
  s << "hdf5 " << maj << "." << min << "." << rel << "; " << OPENSSL_VERSION_TEXT << "; eigen "
    << EIGEN_WORLD_VERSION << "." << EIGEN_MAJOR_VERSION << "." << EIGEN_MINOR_VERSION
    << "; openmp " << _OPENMP << "; " << mpi_library_version();
  return s.str();
}

ArchiveHeader make_header(const CampaignOptions& o, const CampaignSpec& spec, const Worker& w,
                          const std::vector<double>& values) {
  ArchiveHeader h;
  h.provenance = o.provenance;
  char host[256] = {0};
  gethostname(host, sizeof host - 1);
  h.provenance.emplace_back("compiler", SORTIE_CXX_COMPILER);
  h.provenance.emplace_back("flags", SORTIE_CXX_FLAGS);
  h.provenance.emplace_back("libraries", libraries());
  h.provenance.emplace_back("host", host);
  h.provenance.emplace_back("start_time", utc_now());
  h.provenance.emplace_back("end_time", "");
  h.provenance.emplace_back("executable_sha256", file_sha256("/proc/self/exe"));
  const fs::path root = fs::weakly_canonical(spec.root);
  for (const auto& p : w.input_files()) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream ss;
    ss << in.rdbuf();
    InputFile f;
    f.role = h.inputs.empty() ? "campaign" : "model";
    f.path = h.inputs.empty() ? p.filename().string() : fs::relative(p, root).string();
    f.text = ss.str();
    f.sha256 = sha256_hex(f.text);
    h.inputs.push_back(f);
  }
  h.campaign_text = spec.text;
  h.name = spec.name;
  h.sampler = to_string(spec.sampler);
  h.seed = spec.seed;
  h.runs = spec.runs;
  for (const auto& p : w.parameters()) {
    h.param_names.push_back(p.name);
    h.param_units.push_back(p.unit);
    h.param_origins.push_back(p.origin);
  }
  h.samples = values;
  h.metric_names = w.metric_names();
  h.metric_units = w.metric_units();
  h.channel_names = w.channel_names();
  h.trim = w.trim_layout();
  return h;
}

void run_openmp(const CampaignSpec& spec, int jobs, Worker& first,
                const std::vector<double>& values, const std::vector<int>& pending,
                ArchiveWriter& writer, Progress& progress) {
  const std::size_t n = first.parameters().size();
  std::atomic<std::size_t> next{0};
  std::string error;
  jobs = std::max(1, std::min<int>(jobs, static_cast<int>(pending.size())));
#pragma omp parallel num_threads(jobs)
  {
    std::optional<Worker> own;
    Worker* w = &first;
    if (omp_get_thread_num() != 0) {
      try {
        own.emplace(spec);
        w = &*own;
      } catch (const std::exception& e) {
#pragma omp critical(campaign_archive)
        error = e.what();
        w = nullptr;
      }
    }
    for (; w;) {
      const std::size_t i = next++;
      if (i >= pending.size()) break;
      const int k = pending[i];
      const std::vector<double> v(values.begin() + static_cast<std::ptrdiff_t>(k * n),
                                  values.begin() + static_cast<std::ptrdiff_t>((k + 1) * n));
      const RunResult r = w->run(k, v);
#pragma omp critical(campaign_archive)
      {
        writer.write_run(k, r);
        progress.update(r.status);
      }
    }
  }
  if (!error.empty() && next < pending.size()) throw std::runtime_error(error);
}

}  // namespace

CampaignSummary run_campaign(const CampaignOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  const bool mpi = launched_by_mpi();
  const MpiContext ctx = mpi ? mpi_init() : MpiContext{};
  CampaignSummary sum;
  sum.is_writer = ctx.rank == 0;
  std::optional<Worker> worker;
  std::optional<ArchiveWriter> writer;
  std::vector<int> pending;
  CampaignSpec spec;
  std::string failure;
  try {
    spec = load_spec(o);
    if (!o.resume.empty()) spec.runs = read_archive(o.resume).runs;
    worker.emplace(spec);
    sum.archive = !o.resume.empty()   ? o.resume
                  : !o.output.empty() ? o.output
                                      : fs::path(spec.name + ".h5");
  } catch (const std::exception& e) {
    if (!mpi) throw;
    failure = e.what();
  }
  if (mpi) mpi_abort_if_failed(failure.empty(), failure);
  const std::vector<double> values = all_values(*worker, spec.runs);
  if (ctx.rank == 0) {
    if (!o.resume.empty()) {
      writer.emplace(ArchiveWriter::open(o.resume));
      const ArchiveContents c = read_archive(o.resume);
      if (c.campaign_text != spec.text)
        throw LoadError({o.file.string(), 0},
                        "--resume: the archive holds a different campaign definition");
      if (c.samples != values)
        throw LoadError({o.file.string(), 0}, "--resume: samples differ from the archive's");
      const std::vector<int> st = writer->statuses();
      for (int k = 0; k < spec.runs; ++k)
        if (st[k] == kPending) pending.push_back(k);
    } else {
      writer.emplace(ArchiveWriter::create(sum.archive, make_header(o, spec, *worker, values)));
      for (int k = 0; k < spec.runs; ++k) pending.push_back(k);
    }
  }
  Progress progress(static_cast<int>(pending.size()), o.progress);
  if (mpi) {
    mpi_run(ctx, *worker, values, static_cast<int>(worker->parameters().size()), pending,
            [&](int k, const RunResult& r) {
              writer->write_run(k, r);
              progress.update(r.status);
            });
  } else {
    run_openmp(spec, o.jobs, *worker, values, pending, *writer, progress);
  }
  progress.finish();
  if (ctx.rank == 0) {
    writer->set_provenance("end_time", utc_now());
    writer->set_provenance(
        o.resume.empty() ? "execution" : "resume_execution",
        mpi ? "mpi ranks " + std::to_string(ctx.size) : "openmp threads " + std::to_string(o.jobs));
  }
  if (mpi) mpi_finalize();
  sum.runs = spec.runs;
  sum.done_now = progress.done();
  sum.failed = progress.failed();
  sum.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return sum;
}

}  // namespace sortie::campaign
