#include "campaign/spec.h"

#include <fstream>
#include <set>
#include <sstream>

#include "libfdm/model/properties.h"

namespace sortie::campaign {

namespace fs = std::filesystem;

namespace {

std::vector<std::string> words(const std::string& s) {
  std::istringstream in(s);
  std::vector<std::string> w;
  for (std::string x; in >> x;) w.push_back(x);
  return w;
}

std::vector<double> numbers_attr(const Element& el, const char* key) {
  std::vector<double> out;
  for (const auto& w : words(el.attr_or(key, ""))) {
    double x;
    if (!parse_double(w, x)) el.fail(std::string(key) + "= holds \"" + w + "\", not a number");
    out.push_back(x);
  }
  return out;
}

Distribution parse_distribution(const Element& el, bool& mean_given) {
  Distribution d;
  const std::string kind = el.attr_or("distribution", "normal");
  mean_given = el.has_attr("mean") || el.has_attr("median");
  d.mean = el.attr_number_or(el.has_attr("median") ? "median" : "mean", 0.0);
  d.sigma = el.attr_number_or("sigma", 0.0);
  d.lo = el.attr_number_or("min", 0.0);
  d.hi = el.attr_number_or("max", 0.0);
  if (kind == "normal" || kind == "gaussian") {
    d.kind = DistKind::kNormal;
  } else if (kind == "truncated_normal") {
    d.kind = DistKind::kTruncNormal;
    if (!el.has_attr("min") || !el.has_attr("max")) el.fail("truncated_normal needs min= and max=");
  } else if (kind == "uniform") {
    d.kind = DistKind::kUniform;
    if (!el.has_attr("min") || !el.has_attr("max")) el.fail("uniform needs min= and max=");
  } else if (kind == "lognormal") {
    d.kind = DistKind::kLogNormal;
  } else if (kind == "discrete") {
    d.kind = DistKind::kDiscrete;
    d.values = numbers_attr(el, "values");
    d.weights = numbers_attr(el, "weights");
    if (d.values.empty()) el.fail("discrete needs values=");
    if (d.weights.empty()) d.weights.assign(d.values.size(), 1.0);
    if (d.weights.size() != d.values.size()) el.fail("weights= and values= differ in length");
    double sum = 0.0;
    for (double w : d.weights) {
      if (!(w >= 0.0)) el.fail("weights must not be negative");
      sum += w;
    }
    if (!(sum > 0.0)) el.fail("weights sum to zero");
    for (double& w : d.weights) w /= sum;
  } else {
    el.fail("unknown distribution \"" + kind +
            "\" (normal, truncated_normal, uniform, lognormal, discrete)");
  }
  const bool needs_sigma = d.kind == DistKind::kNormal || d.kind == DistKind::kTruncNormal ||
                           d.kind == DistKind::kLogNormal;
  if (needs_sigma && !el.has_attr("sigma")) el.fail(kind + " needs sigma=");
  if (needs_sigma && !(d.sigma >= 0.0)) el.fail("sigma must not be negative");
  if ((d.kind == DistKind::kUniform || d.kind == DistKind::kTruncNormal) && !(d.lo <= d.hi))
    el.fail("min must not exceed max");
  if (d.kind == DistKind::kTruncNormal && !(d.sigma > 0.0))
    el.fail("truncated_normal needs sigma > 0");
  return d;
}

DispersionSpec parse_dispersion(const Element& el) {
  DispersionSpec s;
  s.loc = el.loc;
  s.property = PropertyRegistry::canonical(el.attr_or("property", ""));
  if (s.property.empty()) el.fail("<dispersion> needs property=");
  s.name = el.attr_or("name", s.property);
  s.unit = el.attr_or("unit", "");
  s.dist = parse_distribution(el, s.mean_given);
  const std::string ref = el.attr_or("reference", "absolute");
  if (ref == "absolute")
    s.reference = Reference::kAbsolute;
  else if (ref == "relative")
    s.reference = Reference::kRelative;
  else if (ref == "offset")
    s.reference = Reference::kOffset;
  else
    el.fail("reference= must be absolute, relative or offset");
  return s;
}

CorrelationSpec parse_correlation(const Element& el, const std::set<std::string>& known) {
  CorrelationSpec c;
  c.loc = el.loc;
  c.names = words(el.attr_or("names", ""));
  if (c.names.size() < 2) el.fail("<correlation> needs names= with at least two dispersions");
  for (const auto& n : c.names)
    if (!known.count(n)) el.fail("<correlation> names unknown dispersion \"" + n + "\"");
  const std::vector<double> x = el.numbers();
  const auto n = static_cast<Eigen::Index>(c.names.size());
  if (static_cast<Eigen::Index>(x.size()) != n * n)
    el.fail("<correlation> needs " + std::to_string(n * n) + " numbers (an n x n matrix), found " +
            std::to_string(x.size()));
  c.matrix.resize(n, n);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j) c.matrix(i, j) = x[static_cast<std::size_t>(i * n + j)];
  return c;
}

const Element* condition_child(const Element& el) {
  for (const auto& c : el.children)
    if (c.name == "test" || c.name == "condition") return &c;
  el.fail("<" + el.name + "> needs a <test> condition");
}

MetricSpec parse_metric(const Element& el) {
  MetricSpec m;
  m.loc = el.loc;
  m.name = el.attr_or("name", "");
  if (m.name.empty()) el.fail("<metric> needs name=");
  m.unit = el.attr_or("unit", "");
  const std::string kind = el.attr_or("kind", "final");
  if (kind == "final")
    m.kind = MetricKind::kFinal;
  else if (kind == "min")
    m.kind = MetricKind::kMin;
  else if (kind == "max")
    m.kind = MetricKind::kMax;
  else if (kind == "at_event")
    m.kind = MetricKind::kAtEvent;
  else if (kind == "time_of_event")
    m.kind = MetricKind::kTimeOfEvent;
  else
    el.fail("kind= must be final, min, max, at_event or time_of_event");
  m.value = el.child("property") ? el.child("property") : el.child("function");
  if (!m.value && m.kind != MetricKind::kTimeOfEvent)
    el.fail("<metric> needs a <property> or a <function>");
  if (m.kind == MetricKind::kAtEvent || m.kind == MetricKind::kTimeOfEvent) {
    const Element* ev = el.child("event");
    if (!ev) el.fail("kind=\"" + kind + "\" needs an <event> with a <test>");
    m.event = condition_child(*ev);
  }
  return m;
}

void parse_target(const Element& root, CampaignSpec& s) {
  const fs::path base = s.file.parent_path();
  if (const Element* sc = root.child("script")) {
    s.root = base / sc->attr_or("root", ".");
    s.script = sc->attr_or("file", "");
    if (s.script.empty()) sc->fail("<script> needs file=");
    if (sc->has_attr("end_time")) s.end_time = sc->attr_number("end_time");
    if (sc->has_attr("dt")) s.dt = sc->attr_number("dt");
  } else if (const Element* ac = root.child("aircraft")) {
    s.root = base / ac->attr_or("root", ".");
    s.aircraft = ac->attr_or("name", "");
    s.initfile = ac->attr_or("initialize", "");
    if (s.aircraft.empty()) ac->fail("<aircraft> needs name=");
    if (!ac->has_attr("end_time")) ac->fail("<aircraft> needs end_time=");
    s.end_time = ac->attr_number("end_time");
    if (ac->has_attr("dt")) s.dt = ac->attr_number("dt");
  } else {
    root.fail("<campaign> needs <script file=...> or <aircraft name=... end_time=...>");
  }
}

void parse_settings(const Element& root, CampaignSpec& s) {
  if (const Element* e = root.child("runs")) {
    const double n = e->number();
    if (!(n >= 1.0) || n != static_cast<int>(n)) e->fail("<runs> must be a positive integer");
    s.runs = static_cast<int>(n);
  }
  if (const Element* e = root.child("seed")) {
    const std::string t = e->trimmed_text();
    try {
      std::size_t used = 0;
      s.seed = std::stoull(t, &used, 0);
      if (used != t.size()) throw std::invalid_argument(t);
    } catch (const std::exception&) {
      e->fail("<seed> must be a non-negative integer");
    }
  }
  if (const Element* e = root.child("sampler")) {
    const std::string t = e->trimmed_text();
    if (t == "random")
      s.sampler = SamplerKind::kRandom;
    else if (t == "lhs")
      s.sampler = SamplerKind::kLhs;
    else if (t == "sobol")
      s.sampler = SamplerKind::kSobol;
    else
      e->fail("<sampler> must be random, lhs or sobol");
  }
  if (const Element* e = root.child("time_limit")) {
    s.wall_time_limit_s = e->number();  // [s]
    if (!(s.wall_time_limit_s > 0.0)) e->fail("<time_limit> must be positive");
  }
  if (const Element* e = root.child("model_dispersions")) {
    const std::string t = e->trimmed_text();
    if (t != "true" && t != "false") e->fail("<model_dispersions> must be true or false");
    s.model_dispersions = t == "true";
  }
}

void parse_body(const Element& root, CampaignSpec& s) {
  std::set<std::string> names;
  if (const Element* d = root.child("dispersions")) {
    for (const Element* e : d->children_named("dispersion")) {
      s.dispersions.push_back(parse_dispersion(*e));
      if (!names.insert(s.dispersions.back().name).second)
        e->fail("dispersion \"" + s.dispersions.back().name + "\" given twice");
    }
    for (const Element* e : d->children_named("correlation"))
      s.correlations.push_back(parse_correlation(*e, names));
  }
  if (const Element* r = root.child("record")) {
    s.record.rate_hz = r->attr_number_or("rate", 10.0);
    if (!(s.record.rate_hz > 0.0)) r->fail("rate= must be positive");
    for (const Element* p : r->children_named("property")) {
      s.record.properties.push_back(PropertyRegistry::canonical(p->trimmed_text()));
      s.record.locs.push_back(p->loc);
    }
  }
  if (const Element* m = root.child("metrics"))
    for (const Element* e : m->children_named("metric")) s.metrics.push_back(parse_metric(*e));
  if (const Element* c = root.child("criteria"))
    for (const Element* e : c->children_named("criterion")) {
      CriterionSpec cr;
      cr.loc = e->loc;
      cr.name = e->attr_or("name", "criterion " + std::to_string(s.criteria.size() + 1));
      const std::string when = e->attr_or("when", "end");
      if (when != "end" && when != "always") e->fail("when= must be end or always");
      cr.always = when == "always";
      cr.condition = condition_child(*e);
      s.criteria.push_back(cr);
    }
  for (const Element* e : root.children_named("stop")) s.stops.push_back(condition_child(*e));
  if (const Element* e = root.child("trim")) {
    TrimRequest t;
    t.loc = e->loc;
    t.mode = e->attr_or("mode", "full");
    t.spec_file = e->attr_or("spec", "");
    const std::string lin = e->attr_or("linearize", "false");
    if (lin != "true" && lin != "false") e->fail("linearize= must be true or false");
    t.linearize = lin == "true";
    s.trim = t;
  }
}

}  // namespace

CampaignSpec parse_campaign_text(const std::string& text, const fs::path& file) {
  CampaignSpec s;
  s.text = text;
  s.file = file;
  s.document = std::make_shared<Element>(parse_xml_string(text, file.string()));
  const Element& root = *s.document;
  if (root.name != "campaign") root.fail("<" + root.name + "> is not a <campaign>");
  s.name = root.attr_or("name", file.stem().string());
  parse_target(root, s);
  parse_settings(root, s);
  parse_body(root, s);
  return s;
}

CampaignSpec parse_campaign_file(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw LoadError({file.string(), 0}, "cannot read the campaign file");
  std::ostringstream ss;
  ss << in.rdbuf();
  return parse_campaign_text(ss.str(), file);
}

}  // namespace sortie::campaign
