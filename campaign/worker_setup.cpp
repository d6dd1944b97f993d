#include <cmath>
#include <cstdio>
#include <map>

#include "campaign/worker_impl.h"
#include "trim/script_hook.h"

namespace sortie::campaign {

namespace fs = std::filesystem;

namespace {

std::string where(const SourceLoc& loc) { return loc.file + ":" + std::to_string(loc.line); }

std::string canonical_file(const std::string& f) {
  return f.empty() ? f : fs::weakly_canonical(f).string();
}

Distribution jsbsim_distribution(const std::string& type, double nominal, double D) {
  Distribution d;
  d.mean = nominal;
  d.sigma = D;
  if (type == "gaussian") {
    d.kind = DistKind::kNormal;
  } else if (type == "gaussiansigned") {
    d.kind = DistKind::kGaussianSigned;
  } else if (type == "uniform") {
    d.kind = DistKind::kUniform;
    d.lo = nominal - D;
    d.hi = nominal + D;
  } else {
    d.kind = DistKind::kUniformSigned;
  }
  return d;
}

// A number of the init file with dispersion=: found by its line, re-read per run (worker.cpp).
void add_init_parameter(Worker::Impl& w, const fs::path& init_file, const FoundDispersion& f) {
  if (!w.init_el) w.init_el = parse_xml_file(init_file);
  // Find the element by line in the parsed init file.
  std::vector<std::size_t> path;
  std::function<bool(const Element&)> find = [&](const Element& e) {
    if (e.loc.line == f.loc.line && e.name == f.element) return true;
    for (std::size_t i = 0; i < e.children.size(); ++i) {
      path.push_back(i);
      if (find(e.children[i])) return true;
      path.pop_back();
    }
    return false;
  };
  if (!find(*w.init_el)) throw LoadError(f.loc, "dispersed element not found");
  const Element* e = &*w.init_el;
  for (std::size_t i : path) e = &e->children[i];
  double nominal = 0.0;
  if (!parse_double(e->trimmed_text(), nominal)) e->fail("a dispersed value must be a number");
  const double D = e->attr_number("dispersion");
  if (!(D >= 0.0)) e->fail("dispersion= must not be negative");
  const std::string type = e->attr_or("type", "gaussian");
  if (type != "gaussian" && type != "uniform" && type != "gaussiansigned" &&
      type != "uniformsigned")
    e->fail("unknown dispersion type \"" + type + "\"");
  Parameter p;
  p.name = "initialize/" + e->name + "@" + fs::path(f.loc.file).filename().string() + ":" +
           std::to_string(f.loc.line);
  p.unit = e->attr_or("unit", "");
  p.origin = where(f.loc);
  p.nominal = nominal;
  p.dist = jsbsim_distribution(type, nominal, D);
  p.target = Parameter::Target::kIcElement;
  p.slot = static_cast<int>(w.ic_sites.size());
  w.ic_sites.push_back({path, f.loc});
  w.params.push_back(p);
}

// Model-file dispersions: the ones the model compiled into slots, then the init file's.
void model_parameters(Worker::Impl& w, const fs::path& init_file) {
  std::map<std::pair<std::string, int>, const Dispersible*> consumed;
  for (const auto& d : w.sim.model().props.dispersibles()) {
    consumed[{canonical_file(d.origin.file), d.origin.line}] = &d;
    Parameter p;
    p.name = d.element + "@" + fs::path(d.origin.file).filename().string() + ":" +
             std::to_string(d.origin.line);
    p.unit = d.unit;
    p.origin = where({canonical_file(d.origin.file), d.origin.line});
    p.nominal = d.nominal;
    p.dist = jsbsim_distribution(d.type, d.nominal, d.dispersion);
    p.slot = d.slot;
    w.params.push_back(p);
  }
  for (const auto& file : w.inputs) {
    if (file == w.inputs.front()) continue;  // the campaign file itself
    for (const auto& f : find_dispersion_attributes(file)) {
      if (consumed.count({canonical_file(f.loc.file), f.loc.line})) continue;
      if (file != init_file)
        throw LoadError(f.loc, "dispersion= on <" + f.element +
                                   "> cannot be applied yet (supported: function <value>, "
                                   "<mass_balance> numbers, point masses, initial conditions)");
      add_init_parameter(w, init_file, f);
    }
  }
}

void complete_distribution(Parameter& p, const DispersionSpec& d) {
  p.dist = d.dist;
  p.reference = d.reference;
  if (d.mean_given) return;
  const double centre = d.reference == Reference::kAbsolute   ? p.nominal
                        : d.reference == Reference::kRelative ? 1.0
                                                              : 0.0;
  p.dist.mean =
      d.dist.kind == DistKind::kLogNormal && d.reference == Reference::kOffset ? 1.0 : centre;
}

void campaign_parameters(Worker::Impl& w) {
  const Model& m = w.sim.model();
  std::map<std::string, int> index;
  for (const auto& d : w.spec.dispersions) {
    auto id = m.props.find(d.property);
    if (!id) throw LoadError(d.loc, "unknown property \"" + d.property + "\"");
    if (!(m.props.info(*id).flags & kWrite))
      throw LoadError(d.loc, "property \"" + d.property + "\" is read-only");
    Parameter p;
    p.name = d.name;
    p.unit = d.unit;
    p.origin = where(d.loc);
    p.nominal = w.initial.state.v[static_cast<std::size_t>(*id)];
    p.slot = *id;
    complete_distribution(p, d);
    if (p.dist.kind == DistKind::kLogNormal && !(p.dist.mean > 0.0))
      throw LoadError(
          d.loc, "lognormal needs a positive median (nominal " + std::to_string(p.nominal) + ")");
    index[d.name] = static_cast<int>(w.params.size());
    w.params.push_back(p);
  }
  for (const auto& c : w.spec.correlations) {
    CorrelatedGroup g;
    std::string why;
    if (!correlation_cholesky(c.matrix, g.L, why)) throw LoadError(c.loc, why);
    for (const auto& n : c.names) {
      const int i = index.at(n);
      if (w.params[i].group >= 0)
        throw LoadError(c.loc, "\"" + n + "\" is in two correlation groups");
      w.params[i].group = static_cast<int>(w.groups.size());
      g.members.push_back(i);
    }
    w.groups.push_back(g);
  }
}

}  // namespace

Simulation load_simulation(const CampaignSpec& spec) {
  RunOptions o;
  o.root = spec.root;
  o.script = spec.script;
  o.aircraft = spec.aircraft;
  o.initfile = spec.initfile;
  o.end_time = spec.end_time;
  o.dt = spec.dt;
  o.outputs = false;
  Simulation sim = Simulation::load(o);
  sim.on_trim = trim::trim_simulation;  // the script's do_simple_trim, as `sortie run` does
  return sim;
}

void setup_parameters(Worker::Impl& w) {
  fs::path init_file;
  w.inputs = find_input_files(w.spec, &init_file);
  if (w.spec.model_dispersions) model_parameters(w, init_file);
  campaign_parameters(w);
  if (w.spec.sampler == SamplerKind::kSobol &&
      static_cast<int>(w.params.size()) > kSobolMaxDimensions)
    throw LoadError(w.spec.document->loc, "the sobol sampler supports up to " +
                                              std::to_string(kSobolMaxDimensions) +
                                              " dispersed parameters, this campaign has " +
                                              std::to_string(w.params.size()));
}

}  // namespace sortie::campaign
