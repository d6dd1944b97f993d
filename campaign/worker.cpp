#include "campaign/worker.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "campaign/worker_impl.h"
#include "libfdm/model/random.h"
#include "libfdm/sim/initial_conditions.h"

namespace sortie::campaign {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Compile against a copy of the registry; a name the model does not define fails at its line.
struct NameChecker {
  PropertyRegistry reg;
  std::size_t size;
  explicit NameChecker(const PropertyRegistry& r) : reg(r), size(r.size()) {}
  Expr value(const Element& el) {
    if (el.name == "property") {
      auto id = reg.find(PropertyRegistry::canonical(el.trimmed_text()));
      if (!id) el.fail("unknown property \"" + el.trimmed_text() + "\"");
      return Expr::property(*id);
    }
    FunctionCompiler fc{reg, {}, {}};
    Expr e = fc.compile(el);
    check();
    return e;
  }
  Condition condition(const Element& el) {
    Condition c = compile_condition(el, reg);
    check();
    return c;
  }
  void check() {
    if (reg.size() != size) {
      const PropertyInfo& p = reg.info(static_cast<PropId>(reg.size() - 1));
      throw LoadError(p.origin, "unknown property \"" + p.name + "\"");
    }
  }
};

PropId find(const Model& m, const char* name) { return m.props.find(name).value_or(kNoProp); }

}  // namespace

void setup_recording(Worker::Impl& w) {
  const Model& m = w.sim.model();
  NameChecker nc(m.props);
  for (std::size_t i = 0; i < w.spec.record.properties.size(); ++i) {
    auto id = m.props.find(w.spec.record.properties[i]);
    if (!id)
      throw LoadError(w.spec.record.locs[i],
                      "unknown property \"" + w.spec.record.properties[i] + "\"");
    w.channels.push_back(Expr::property(*id));
    w.channel_names.push_back(w.spec.record.properties[i]);
  }
  if (w.spec.record.rate_hz > 0.0) {
    const double dt = w.initial.state.dt;
    w.record_stride =
        std::max(1, static_cast<int>(std::lround(1.0 / (w.spec.record.rate_hz * dt))));
  }
  for (const auto& ms : w.spec.metrics) {
    CompiledMetric cm{ms.kind, ms.value ? nc.value(*ms.value) : Expr(), std::nullopt};
    if (ms.event) cm.event = nc.condition(*ms.event);
    w.metrics.push_back(cm);
    w.metric_names.push_back(ms.name);
    w.metric_units.push_back(ms.kind == MetricKind::kTimeOfEvent ? "s" : ms.unit);
  }
  for (const auto& c : w.spec.criteria) {
    (c.always ? w.criteria_always : w.criteria_end).push_back(nc.condition(*c.condition));
    (c.always ? w.criteria_always_names : w.criteria_end_names).push_back(c.name);
  }
  for (const Element* s : w.spec.stops) w.stops.push_back(nc.condition(*s));
  w.mass = find(m, "inertia/mass-slugs");
  w.ixx = find(m, "inertia/ixx-slugs_ft2");
  w.iyy = find(m, "inertia/iyy-slugs_ft2");
  w.izz = find(m, "inertia/izz-slugs_ft2");
  w.ixy = find(m, "inertia/ixy-slugs_ft2");
  w.ixz = find(m, "inertia/ixz-slugs_ft2");
  w.iyz = find(m, "inertia/iyz-slugs_ft2");
}

Worker::Worker(const CampaignSpec& spec) : impl_(std::make_unique<Impl>(spec)) {
  Impl& w = *impl_;
  w.initial = w.sim.snapshot();
  setup_parameters(w);
  setup_recording(w);
  setup_trim(w);
}

Worker::~Worker() = default;
Worker::Worker(Worker&&) noexcept = default;

const std::vector<Parameter>& Worker::parameters() const { return impl_->params; }
const std::vector<std::string>& Worker::channel_names() const { return impl_->channel_names; }
const std::vector<std::string>& Worker::metric_names() const { return impl_->metric_names; }
const std::vector<std::string>& Worker::metric_units() const { return impl_->metric_units; }
const TrimLayout& Worker::trim_layout() const { return impl_->trim; }
const std::vector<std::filesystem::path>& Worker::input_files() const { return impl_->inputs; }

Sampler Worker::make_sampler() const {
  std::vector<Distribution> d;
  for (const auto& p : impl_->params) d.push_back(p.dist);
  return Sampler(impl_->spec.sampler, impl_->spec.seed, impl_->spec.runs, d, impl_->groups);
}

std::vector<double> Worker::values_from_sample(const std::vector<double>& drawn) const {
  std::vector<double> v(drawn.size());
  for (std::size_t i = 0; i < drawn.size(); ++i) {
    const Parameter& p = impl_->params[i];
    v[i] = p.reference == Reference::kRelative ? p.nominal * drawn[i]
           : p.reference == Reference::kOffset ? p.nominal + drawn[i]
                                               : drawn[i];
  }
  return v;
}

std::string Worker::property_name(int slot) const {
  return impl_->sim.model().props.info(static_cast<PropId>(slot)).name;
}

std::uint64_t run_seed(std::uint64_t campaign_seed, int index) {
  return stream_key(campaign_seed, static_cast<std::uint64_t>(index), "fdm");
}

namespace {

struct Recorder {
  const Worker::Impl& w;
  RunResult& r;
  std::vector<double> acc;  // running min/max/event values
  std::vector<char> event_seen;
  void start() {
    acc.assign(w.metrics.size(), kNaN);
    event_seen.assign(w.metrics.size(), 0);
  }
  void frame(const State& s, long frame, RngStream& rng) {
    const double* v = s.v.data();
    if (w.record_stride > 0 && frame % w.record_stride == 0) {
      r.series.push_back(s.t);
      for (const auto& c : w.channels) r.series.push_back(c.eval(v, rng));
      ++r.frames;
    }
    for (std::size_t i = 0; i < w.metrics.size(); ++i) {
      const CompiledMetric& m = w.metrics[i];
      switch (m.kind) {
        case MetricKind::kFinal:
          break;
        case MetricKind::kMin:
        case MetricKind::kMax: {
          const double x = m.value.eval(v, rng);
          if (std::isnan(acc[i]) || (m.kind == MetricKind::kMin ? x < acc[i] : x > acc[i]))
            acc[i] = x;
          break;
        }
        case MetricKind::kAtEvent:
        case MetricKind::kTimeOfEvent:
          if (!event_seen[i] && m.event->eval(v)) {
            event_seen[i] = 1;
            acc[i] = m.kind == MetricKind::kTimeOfEvent ? s.t : m.value.eval(v, rng);
          }
          break;
      }
    }
  }
  void finish(const State& s, RngStream& rng) {
    for (std::size_t i = 0; i < w.metrics.size(); ++i)
      if (w.metrics[i].kind == MetricKind::kFinal)
        acc[i] = w.metrics[i].value.eval(s.v.data(), rng);
    r.metrics = acc;
  }
};

// Mass and inertia a run cannot fly with (a dispersion drove them to zero or below).
std::string bad_mass(const Worker::Impl& w, const State& s) {
  if (w.mass == kNoProp) return {};
  const auto& v = s.v;
  if (!(v[w.mass] > 0.0)) return "mass is not positive (" + std::to_string(v[w.mass]) + " slug)";
  Eigen::Matrix3d J;
  J << v[w.ixx], -v[w.ixy], -v[w.ixz], -v[w.ixy], v[w.iyy], -v[w.iyz], -v[w.ixz], -v[w.iyz],
      v[w.izz];
  Eigen::LLT<Eigen::Matrix3d> llt(J);
  if (!J.allFinite() || llt.info() != Eigen::Success || !(llt.matrixL()(2, 2) > 0.0))
    return "inertia tensor is not positive definite (ixx " + std::to_string(v[w.ixx]) + ", iyy " +
           std::to_string(v[w.iyy]) + ", izz " + std::to_string(v[w.izz]) + " slug*ft^2)";
  return {};
}

void apply_values(Worker::Impl& w, const std::vector<double>& values) {
  if (!w.ic_sites.empty()) {
    Element init = *w.init_el;
    for (std::size_t i = 0; i < w.params.size(); ++i) {
      const Parameter& p = w.params[i];
      if (p.target != Parameter::Target::kIcElement) continue;
      Element* e = &init;
      for (std::size_t k : w.ic_sites[p.slot].path) e = &e->children[k];
      char buf[40];
      std::snprintf(buf, sizeof buf, "%.17g", values[i]);
      e->text = buf;
    }
    w.sim.set_initial_conditions(parse_initial_conditions(init, w.sim.ic_environment()));
  }
  for (std::size_t i = 0; i < w.params.size(); ++i)
    if (w.params[i].target == Parameter::Target::kProperty)
      w.sim.set_property(w.params[i].slot, values[i]);
}

int code_of(RunStatus s) {
  switch (s) {
    case RunStatus::kFinished:
    case RunStatus::kTerminated:
      return kOk;
    case RunStatus::kNonFinite:
      return kNonFinite;
    case RunStatus::kUnsupported:
      return kError;
  }
  return kError;
}

}  // namespace

RunResult Worker::run(int index, const std::vector<double>& values) {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  Impl& w = *impl_;
  RunResult r;
  r.seed = run_seed(w.spec.seed, index);
  Recorder rec{w, r, {}, {}};
  rec.start();
  auto finish = [&](int status, std::string msg) {
    r.status = status;
    r.message = std::move(msg);
    rec.finish(w.sim.state(), w.sim.state().rng);
    r.wall_s = std::chrono::duration<double>(Clock::now() - t0).count();
    return r;
  };
  try {
    w.sim.restore(w.initial);
    w.sim.state().rng = RngStream{r.seed, 0};
    w.sim.state().stream_run = r.seed;  // turbulence and sensor noise: this run's own streams
    apply_values(w, values);
    w.sim.run_ic();
    State& s = w.sim.state();
    if (std::string why = bad_mass(w, s); !why.empty())
      return finish(kError, "invalid mass properties at t = 0: " + why);
    if (!(s.x.r_eci.allFinite() && s.x.v_eci.allFinite() && s.x.q_i2b.allFinite() &&
          s.x.w_bi.allFinite()))
      return finish(kNonFinite, "initial state is non-finite");
    record_trim(w, s, r);
    long frame = 0;
    rec.frame(s, frame, s.rng);
    bool going = true;
    while (going) {
      going = w.sim.step();
      ++frame;
      rec.frame(s, frame, s.rng);
      for (std::size_t i = 0; i < w.criteria_always.size(); ++i)
        if (!w.criteria_always[i].eval(s.v.data()))
          return finish(kCriterionFailed, "criterion \"" + w.criteria_always_names[i] +
                                              "\" failed at t = " + std::to_string(s.t) + " s");
      for (const auto& c : w.stops)
        if (c.eval(s.v.data())) going = false;
      if (w.spec.wall_time_limit_s > 0.0 && (frame & 63) == 0 &&
          std::chrono::duration<double>(Clock::now() - t0).count() > w.spec.wall_time_limit_s)
        return finish(kTimeout, "wall-time limit of " + std::to_string(w.spec.wall_time_limit_s) +
                                    " s reached at t = " + std::to_string(s.t) + " s");
    }
    // A failed do_simple_trim terminates the script (as in JSBSim); the run did not fly.
    // Its metrics are absent (NaN), not the values of the untrimmed first frame.
    if (w.sim.status_message().rfind("trim failed", 0) == 0) {
      RunResult out = finish(kError, w.sim.status_message());
      std::fill(out.metrics.begin(), out.metrics.end(), kNaN);
      return out;
    }
    const int code = code_of(w.sim.last_status());
    if (code != kOk) return finish(code, w.sim.status_message());
    for (std::size_t i = 0; i < w.criteria_end.size(); ++i)
      if (!w.criteria_end[i].eval(s.v.data()))
        return finish(kCriterionFailed, "criterion \"" + w.criteria_end_names[i] +
                                            "\" failed at the end (t = " + std::to_string(s.t) +
                                            " s)");
    return finish(kOk, "");
  } catch (const std::exception& e) {
    return finish(kError, std::string("exception: ") + e.what());
  }
}

}  // namespace sortie::campaign
