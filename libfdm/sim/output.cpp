#include "libfdm/sim/output.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <utility>

namespace sortie {
namespace {

std::string upper(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

std::string where(const SourceLoc& loc, const std::string& message) {
  return format_location(loc) + ": " + message;
}

void parse_type(const Element& el, OutputSpec& spec) {
  const std::string* type = el.attr("type");
  if (type == nullptr || type->empty())
    el.fail("<output> needs a type= attribute (CSV or TABULAR)");
  spec.type_name = upper(*type);
  if (spec.type_name == "CSV") {
    spec.type = OutputType::kCsv;
  } else if (spec.type_name == "TABULAR") {
    spec.type = OutputType::kTabular;
    spec.delimiter = "\t";
  } else if (spec.type_name == "SOCKET" || spec.type_name == "FLIGHTGEAR" ||
             spec.type_name == "TERMINAL" || spec.type_name == "NONE") {
    // JSBSim opens a network link for the first two and nothing for the others; we keep the
    // aircraft loadable and write nothing.
    spec.type = OutputType::kIgnored;
    spec.warnings.push_back(where(el.loc, "output type " + spec.type_name + " is ignored"));
  } else {
    el.fail("unknown output type \"" + *type +
            "\" (expected CSV, TABULAR, SOCKET, FLIGHTGEAR, TERMINAL or NONE)");
  }
}

void parse_name_and_rate(const Element& el, OutputSpec& spec) {
  spec.name = el.attr_or("name", "");
  if (spec.name.empty() && spec.type != OutputType::kIgnored) {
    el.fail("<output> needs a name= attribute (the file to write)");
  }
  spec.console = upper(spec.name) == "COUT";
  double hz = el.has_attr("rate") ? el.attr_number("rate") : 1.0;  // JSBSim's default
  if (std::isnan(hz)) el.fail("output rate= is not a number");
  spec.rate_hz = std::clamp(hz, 0.0, 1000.0);
}

// A group element's value: JSBSim only tests for "ON"; anything but ON/OFF is a typo here.
bool group_value(const Element& group_el) {
  const std::string value = group_el.trimmed_text();
  if (value == "ON") return true;
  if (value == "OFF") return false;
  group_el.fail("<" + group_el.name + "> must be ON or OFF, not \"" + value + "\"");
}

void parse_groups(const Element& el, OutputSpec& spec) {
  for (OutputGroup g : output_groups_in_order()) {
    const Element* group_el = el.child(group_element_name(g));
    if (g == OutputGroup::kCoefficients && group_el == nullptr) group_el = el.child("aerodynamics");
    if (group_el != nullptr && group_value(*group_el)) {
      spec.groups |= 1u << static_cast<int>(g);
    }
  }
}

bool known_child(const std::string& name) {
  if (name == "property" || name == "function" || name == "aerodynamics") return true;
  for (OutputGroup g : output_groups_in_order()) {
    if (group_element_name(g) == name) return true;
  }
  return false;
}

// Templates first (as JSBSim's PreLoad does), so an apply= may name a template defined anywhere
// in the element. Returns the <function> elements that are columns.
std::vector<const Element*> collect_functions(const Element& el, FunctionCompiler& fc,
                                              OutputSpec& spec) {
  std::vector<const Element*> columns;
  for (const Element& child : el.children) {
    if (!known_child(child.name)) {
      spec.warnings.push_back(where(child.loc, "<" + child.name + "> in <output> is ignored"));
    }
    if (child.name != "function") continue;
    const std::string type = child.attr_or("type", "");
    if (type == "template") {
      fc.add_template(child);
    } else if (type.empty() || type == "pre") {
      columns.push_back(&child);
    } else {
      spec.warnings.push_back(
          where(child.loc, "<function type=\"" + type + "\"> in <output> is not run"));
    }
  }
  return columns;
}

OutputColumn group_column(const GroupColumn& gc, const Element& group_el, PropertyRegistry& props,
                          UndefinedOutputProperty mode) {
  if (mode == UndefinedOutputProperty::kSkip) {
    // JSBSim prints groups from its model objects, which exist (and read zero) even when the
    // vehicle has no such part: a model without engines has no propulsion/ force properties.
    const auto id = props.find(gc.property);
    return OutputColumn{gc.caption, id ? Expr::property(*id) : Expr::constant(0.0), gc.scale,
                        gc.precision};
  }
  const PropId id = props.reference(gc.property, group_el.loc);
  return OutputColumn{gc.caption, Expr::property(id), gc.scale, gc.precision};
}

const std::vector<OutputColumn>* vehicle_columns(OutputGroup g, const VehicleOutputColumns& vc) {
  switch (g) {
    case OutputGroup::kCoefficients:
      return &vc.coefficients;
    case OutputGroup::kFcs:
      return &vc.fcs;
    case OutputGroup::kGroundReactions:
      return &vc.ground_reactions;
    case OutputGroup::kPropulsion:
      return &vc.propulsion;
    default:
      return nullptr;
  }
}

// JSBSim always ends the ground_reactions group with the six gear totals, printed at the
// precision the last gear's columns left the stream at.
constexpr GroupColumn kGearTotals[] = {
    {" Total Gear Force_X (lbs)", "forces/fbx-gear-lbs", 1.0, 6},
    {" Total Gear Force_Y (lbs)", "forces/fby-gear-lbs", 1.0, 6},
    {" Total Gear Force_Z (lbs)", "forces/fbz-gear-lbs", 1.0, 6},
    {" Total Gear Moment_L (ft-lbs)", "moments/l-gear-lbsft", 1.0, 6},
    {" Total Gear Moment_M (ft-lbs)", "moments/m-gear-lbsft", 1.0, 6},
    {" Total Gear Moment_N (ft-lbs)", "moments/n-gear-lbsft", 1.0, 6},
};

void add_vehicle_group(OutputGroup g, const Element& group_el, const OutputParseOptions& opt,
                       PropertyRegistry& props, OutputSpec& spec) {
  const VehicleOutputColumns* vc = opt.vehicle;
  if (vc == nullptr || !vc->provided) {
    spec.warnings.push_back(where(group_el.loc, "output group " +
                                                    std::string(group_element_name(g)) +
                                                    " is ON but the model supplies no columns"));
  }
  if (vc != nullptr) {
    const std::vector<OutputColumn>& cols = *vehicle_columns(g, *vc);
    spec.columns.insert(spec.columns.end(), cols.begin(), cols.end());
  }
  if (g != OutputGroup::kGroundReactions) return;
  for (const GroupColumn& gc : kGearTotals) {
    spec.columns.push_back(group_column(gc, group_el, props, opt.undefined));
    if (vc != nullptr) spec.columns.back().precision = vc->ground_totals_precision;
  }
}

void add_group_columns(const Element& el, const OutputParseOptions& opt, PropertyRegistry& props,
                       OutputSpec& spec) {
  for (OutputGroup g : output_groups_in_order()) {
    if (!spec.has(g)) continue;
    const Element* group_el = el.child(group_element_name(g));
    if (group_el == nullptr) group_el = el.child("aerodynamics");  // coefficients' alias
    if (group_is_vehicle_dependent(g)) {
      add_vehicle_group(g, *group_el, opt, props, spec);
      continue;
    }
    for (const GroupColumn& gc : group_columns(g)) {
      spec.columns.push_back(group_column(gc, *group_el, props, opt.undefined));
    }
  }
}

// A <property> column, or nothing when JSBSim would skip it (kSkip mode only).
bool add_property_column(const Element& prop_el, FunctionCompiler& fc,
                         const OutputParseOptions& opt, OutputSpec& spec) {
  const std::string name = prop_el.trimmed_text();
  if (name.empty()) prop_el.fail("empty <property> in <output>");
  PropertyRegistry& props = fc.props;
  PropId id = kNoProp;
  if (opt.undefined == UndefinedOutputProperty::kSkip) {
    const std::optional<PropId> found = props.find(name);
    if (!found || !props.info(*found).defined) {
      spec.warnings.push_back(where(prop_el.loc, "no property " + name + "; it is not logged"));
      return false;
    }
    id = *found;
  } else {
    id = props.reference(name, prop_el.loc);
  }
  OutputColumn col;
  col.caption = prop_el.attr_or("caption", "/fdm/jsbsim/" + PropertyRegistry::canonical(name));
  col.expr = Expr::property(id);
  if (const std::string* apply = prop_el.attr("apply")) {
    if (fc.templates.count(*apply) == 0) {
      if (opt.undefined == UndefinedOutputProperty::kReference) {
        prop_el.fail("apply=\"" + *apply + "\" names no template function");
      }
      spec.warnings.push_back(
          where(prop_el.loc, "no template " + *apply + "; " + name + " is not logged"));
      return false;
    }
    col.expr = fc.apply_template(*apply, id, prop_el.loc);
  }
  spec.columns.push_back(std::move(col));
  return true;
}

void add_function_column(const Element& fn_el, FunctionCompiler& fc, OutputSpec& spec) {
  OutputColumn col;
  if (fn_el.has_attr("name")) {
    Function f = fc.compile_named(fn_el);
    col.caption = fn_el.attr_or("name", "");
    col.expr = f.expr;
  } else {
    col.expr = fc.compile(fn_el);
  }
  spec.columns.push_back(std::move(col));
}

std::string indexed(const std::string& base, int index) {
  return index == 0 ? base : base + "[" + std::to_string(index) + "]";
}

void define_control_properties(const OutputParseOptions& opt, PropertyRegistry& props,
                               OutputSpec& spec) {
  const std::string base = indexed("simulation/output", opt.index);
  spec.enabled_prop = props.define(base + "/enabled", kReadWrite, 0.0, spec.loc);
  spec.rate_prop = props.define(base + "/log_rate_hz", kReadWrite, 0.0, spec.loc);
  props.set_initial(spec.enabled_prop, spec.rate_hz > 0.0 ? 1.0 : 0.0);
  props.set_initial(spec.rate_prop, spec.rate_hz);
}

std::filesystem::path find_file(const std::filesystem::path& file,
                                const std::vector<std::filesystem::path>& dirs) {
  if (file.is_absolute()) return std::filesystem::exists(file) ? file : std::filesystem::path{};
  for (const auto& dir : dirs) {
    if (std::filesystem::exists(dir / file)) return dir / file;
  }
  return {};
}

}  // namespace

OutputSpec parse_output(const Element& output_el, FunctionCompiler& fc,
                        const OutputParseOptions& options) {
  OutputSpec spec;
  spec.loc = output_el.loc;
  parse_type(output_el, spec);
  parse_name_and_rate(output_el, spec);
  parse_groups(output_el, spec);
  const std::vector<const Element*> functions = collect_functions(output_el, fc, spec);
  add_group_columns(output_el, options, fc.props, spec);
  for (const Element* prop_el : output_el.children_named("property")) {
    add_property_column(*prop_el, fc, options, spec);
  }
  for (const Element* fn_el : functions) add_function_column(*fn_el, fc, spec);
  define_control_properties(options, fc.props, spec);
  return spec;
}

Element merge_output_file(const Element& output_el,
                          const std::vector<std::filesystem::path>& search_dirs) {
  const std::string* file = output_el.attr("file");
  if (file == nullptr || file->empty()) return output_el;
  std::filesystem::path wanted(*file);
  if (!wanted.has_extension()) wanted += ".xml";
  const std::filesystem::path found = find_file(wanted, search_dirs);
  if (found.empty()) output_el.fail("output directive file \"" + *file + "\" not found");
  Element doc = parse_xml_file(found);
  if (doc.name != "output") doc.fail("expected <output> as the root, found <" + doc.name + ">");
  Element merged = output_el;
  for (const auto& [key, value] : doc.attrs) {
    if (!merged.has_attr(key)) merged.attrs.emplace_back(key, value);
  }
  for (Element& child : doc.children) merged.children.push_back(std::move(child));
  return merged;
}

std::string format_output_number(double value, int precision) {
  char buf[64];
  const int n = std::snprintf(buf, sizeof buf, "%.*g", precision, value);
  return std::string(buf, static_cast<std::size_t>(std::max(n, 0)));
}

void OutputWriter::FileCloser::operator()(std::FILE* f) const {
  if (f != nullptr) std::fclose(f);
}

OutputWriter::OutputWriter(const OutputSpec& spec, std::filesystem::path output_dir, double dt)
    : spec_(&spec),
      dir_(std::move(output_dir)),
      path_(dir_ / spec.name),
      dt_(dt),
      rate_seen_(spec.rate_hz) {
  set_rate_hz(spec.rate_hz);
}

OutputWriter::~OutputWriter() = default;
OutputWriter::OutputWriter(OutputWriter&&) noexcept = default;
OutputWriter& OutputWriter::operator=(OutputWriter&&) noexcept = default;

void OutputWriter::set_rate_hz(double hz) {
  hz = std::clamp(hz, 0.0, 1000.0);
  rate_enabled_ = hz > 0.0;
  if (!rate_enabled_ || !(dt_ > 0.0)) {
    rate_ = 1;
    return;
  }
  // JSBSim rounds to the nearest whole frame count (0 when hz > 2/dt: never due, as JSBSim).
  const double frames = 0.5 + 1.0 / (dt_ * hz);
  rate_ = frames >= 4294967295.0 ? 4294967295u : static_cast<unsigned>(frames);
}

double OutputWriter::rate_hz() const {
  if (!rate_enabled_) return 0.0;
  return 1.0 / (static_cast<double>(rate_) * dt_);
}

bool OutputWriter::open() {
  counter_ = 1;
  error_.clear();
  open_failed_ = false;
  if (!spec_->writes_file()) {
    if (spec_->console) emit(header_line() + "\n");
    return true;
  }
  file_.reset(std::fopen(path_.c_str(), "wb"));
  if (!file_) {
    error_ = "unable to open the output file " + path_.string() + "; output to it is disabled";
    open_failed_ = true;
    return false;
  }
  emit(header_line() + "\n");
  return true;
}

void OutputWriter::start_new_file() {
  const std::filesystem::path name(spec_->name);
  const std::string file = name.filename().string();
  const std::string::size_type dot = file.find_last_of('.');
  std::string n(1, '_');
  n += std::to_string(next_suffix_++);
  const std::string renamed =
      dot == std::string::npos ? file + n : file.substr(0, dot) + n + file.substr(dot);
  path_ = dir_ / name.parent_path() / renamed;
  close();
}

void OutputWriter::close() { file_.reset(); }

bool OutputWriter::tick() {
  if (rate_ == 1) return true;
  if (counter_ >= rate_) counter_ = 0;
  return counter_++ == 1;
}

bool OutputWriter::enabled(const double* v) {
  if (open_failed_ || !rate_enabled_) return false;
  return spec_->enabled_prop == kNoProp || v[spec_->enabled_prop] != 0.0;
}

bool OutputWriter::frame(double sim_time, const double* v, RngStream& rng) {
  if (spec_->rate_prop != kNoProp && v[spec_->rate_prop] != rate_seen_) {
    rate_seen_ = v[spec_->rate_prop];
    set_rate_hz(rate_seen_);
  }
  if (!tick() || !enabled(v)) return false;
  write_row(sim_time, v, rng);
  return true;
}

void OutputWriter::write_row(double sim_time, const double* v, RngStream& rng) {
  if (!file_ && !spec_->console) return;
  emit(row_line(sim_time, v, rng) + "\n");
}

void OutputWriter::emit(const std::string& line) {
  std::FILE* out = spec_->console ? stdout : file_.get();
  if (out != nullptr) std::fwrite(line.data(), 1, line.size(), out);
}

std::string OutputWriter::header_line() const {
  std::string line = "Time";
  for (const OutputColumn& col : spec_->columns) {
    line += spec_->delimiter;
    line += col.caption;
  }
  return line;
}

std::string OutputWriter::row_line(double sim_time, const double* v, RngStream& rng) const {
  std::string line = format_output_number(sim_time, 10);
  for (const OutputColumn& col : spec_->columns) {
    line += spec_->delimiter;
    line += format_output_number(col.expr.eval(v, rng) * col.scale, col.precision);
  }
  return line;
}

}  // namespace sortie
