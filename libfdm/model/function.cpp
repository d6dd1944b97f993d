#include "libfdm/model/function.h"

#include <array>
#include <limits>
#include <string_view>

#include "libfdm/model/dispersion.h"
#include "libfdm/model/function_node.h"

namespace sortie {

namespace {

constexpr std::uint32_t kMany = std::numeric_limits<std::uint32_t>::max();

struct OpSpec {
  std::string_view name;
  Op op;
  std::uint32_t min_args;
  std::uint32_t max_args;
  bool odd = false;
};

// Argument counts as JSBSim's FGFunction checks them. The variadic arithmetic operations accept a
// single argument (JSBSim warns and passes it through).
constexpr OpSpec kOps[] = {
    {"product", Op::kProduct, 1, kMany},
    {"sum", Op::kSum, 1, kMany},
    {"avg", Op::kAvg, 1, kMany},
    {"difference", Op::kDifference, 1, kMany},
    {"min", Op::kMin, 1, kMany},
    {"max", Op::kMax, 1, kMany},
    {"quotient", Op::kQuotient, 2, 2},
    {"pow", Op::kPow, 2, 2},
    {"sqrt", Op::kSqrt, 1, 1},
    {"abs", Op::kAbs, 1, 1},
    {"sign", Op::kSign, 1, 1},
    {"floor", Op::kFloor, 1, 1},
    {"ceil", Op::kCeil, 1, 1},
    {"fmod", Op::kFmod, 2, 2},
    {"mod", Op::kMod, 2, 2},
    {"fraction", Op::kFraction, 1, 1},
    {"integer", Op::kInteger, 1, 1},
    {"roundmultiple", Op::kRoundMultiple, 1, 2},
    {"exp", Op::kExp, 1, 1},
    {"ln", Op::kLn, 1, 1},
    {"log2", Op::kLog2, 1, 1},
    {"log10", Op::kLog10, 1, 1},
    {"sin", Op::kSin, 1, 1},
    {"cos", Op::kCos, 1, 1},
    {"tan", Op::kTan, 1, 1},
    {"asin", Op::kAsin, 1, 1},
    {"acos", Op::kAcos, 1, 1},
    {"atan", Op::kAtan, 1, 1},
    {"atan2", Op::kAtan2, 2, 2},
    {"toradians", Op::kToRadians, 1, 1},
    {"todegrees", Op::kToDegrees, 1, 1},
    {"and", Op::kAnd, 2, kMany},
    {"or", Op::kOr, 2, kMany},
    {"not", Op::kNot, 1, 1},
    {"lt", Op::kLt, 2, 2},
    {"le", Op::kLe, 2, 2},
    {"gt", Op::kGt, 2, 2},
    {"ge", Op::kGe, 2, 2},
    {"eq", Op::kEq, 2, 2},
    {"nq", Op::kNe, 2, 2},
    {"ifthen", Op::kIfThen, 3, 3},
    {"switch", Op::kSwitch, 2, kMany},
    {"random", Op::kRandom, 0, 0},
    {"urandom", Op::kUrandom, 0, 0},
    {"interpolate1d", Op::kInterpolate1d, 5, kMany, true},
    {"rotation_alpha_local", Op::kRotAlphaLocal, 6, 6},
    {"rotation_beta_local", Op::kRotBetaLocal, 6, 6},
    {"rotation_gamma_local", Op::kRotGammaLocal, 6, 6},
    {"rotation_bf_to_wf", Op::kBfToWf, 7, 7},
    {"rotation_wf_to_bf", Op::kWfToBf, 7, 7},
};

const OpSpec* find_op(std::string_view name) {
  for (const auto& s : kOps)
    if (s.name == name) return &s;
  return nullptr;
}

bool is_variadic(Op op) {
  return op == Op::kProduct || op == Op::kSum || op == Op::kAvg || op == Op::kDifference ||
         op == Op::kMin || op == Op::kMax;
}

std::vector<const Element*> arguments(const Element& el) {
  std::vector<const Element*> out;
  for (const auto& c : el.children)
    if (c.name != "description") out.push_back(&c);
  return out;
}

std::string replace_hash(std::string s, const std::string& with) {
  for (auto p = s.find('#'); p != std::string::npos; p = s.find('#', p + with.size()))
    s.replace(p, 1, with);
  return s;
}

std::string count_text(std::uint32_t n) {
  return std::to_string(n) + (n == 1 ? " argument" : " arguments");
}

// Appends compiled subtrees to one program; `var` is the template argument while a template
// body is being compiled.
class Builder {
 public:
  explicit Builder(FunctionCompiler& fc) : fc_(fc), prog_(std::make_shared<ExprProgram>()) {}

  void argument(const Element& el);
  void table(const Element& el);
  void bind_named_table(const Element& el);
  void top_level(const Element& function_el);
  Expr finish() { return Expr(std::shared_ptr<const ExprProgram>(std::move(prog_))); }
  void set_var(PropId v) { var_ = v; }

 private:
  std::uint32_t here() const { return static_cast<std::uint32_t>(prog_->nodes.size()); }
  void push(Expr::Node n) { prog_->nodes.push_back(n); }
  void constant(double x) { push(Expr::Node{Op::kConst, 0, 1, -1, x, 0.0}); }
  void property(const Element& el);
  void property_ref(std::string name, const Element& el);
  void operation(const Element& el, const OpSpec& spec);
  void close(std::uint32_t at, std::uint32_t nargs);
  void index_args(std::uint32_t at);
  void fold(std::uint32_t at);
  std::string resolve_hash(const std::string& name, const Element& el) const;

  FunctionCompiler& fc_;
  std::shared_ptr<ExprProgram> prog_;
  PropId var_ = kNoProp;
};

void Builder::argument(const Element& el) {
  const std::string& op = el.name;
  if (op == "property" || op == "p") return property(el);
  if (op == "value" || op == "v") {
    // A dispersed constant reads its hidden slot (dispersion.h); otherwise it folds.
    const double x = el.number();
    const PropId slot = dispersed_slot(fc_.props, el, "function/" + op, x, "");
    if (slot == kNoProp) return constant(x);
    return push(Expr::Node{Op::kProp, 0, 1, slot, 0.0, 0.0});
  }
  if (op == "pi") return constant(3.14159265358979323846);
  if (op == "table" || op == "t") return table(el);
  const OpSpec* spec = find_op(op);
  if (!spec) el.fail("unknown function operation <" + op + ">");
  operation(el, *spec);
}

std::string Builder::resolve_hash(const std::string& name, const Element& el) const {
  if (name.find('#') == std::string::npos) return name;
  if (fc_.index_substitution.empty())
    el.fail("illegal use of '#' in \"" + name + "\" outside an indexed (engine, tank) file");
  return replace_hash(name, fc_.index_substitution);
}

void Builder::property(const Element& el) {
  std::string name = el.trimmed_text();
  if (name.empty()) el.fail("<" + el.name + "> holds no property name");
  if (const auto* tmpl = el.attr("apply")) {
    PropId arg = fc_.props.reference(resolve_hash(name, el), el.loc);
    auto it = fc_.templates.find(*tmpl);
    if (it == fc_.templates.end()) el.fail("no template function named \"" + *tmpl + "\"");
    PropId saved = var_;
    var_ = arg;
    top_level(*it->second);
    var_ = saved;
    return;
  }
  property_ref(std::move(name), el);
}

// A leading '-' negates the property, as JSBSim's FGPropertyValue allows.
void Builder::property_ref(std::string name, const Element& el) {
  bool negate = name.size() > 1 && name[0] == '-';
  if (negate) name.erase(0, 1);
  PropId id;
  if (var_ != kNoProp && name == "#")
    id = var_;
  else
    id = fc_.props.reference(resolve_hash(name, el), el.loc);
  push(Expr::Node{negate ? Op::kNegProp : Op::kProp, 0, 1, id, 0.0, 0.0});
}

void Builder::top_level(const Element& function_el) {
  auto args = arguments(function_el);
  if (args.size() != 1)
    function_el.fail("<function> needs exactly 1 argument, found " + std::to_string(args.size()));
  argument(*args[0]);
}

void Builder::operation(const Element& el, const OpSpec& spec) {
  auto args = arguments(el);
  auto n = static_cast<std::uint32_t>(args.size());
  if (n < spec.min_args || n > spec.max_args) {
    std::string want = spec.min_args == spec.max_args ? "exactly " + count_text(spec.min_args)
                       : spec.max_args == kMany       ? "at least " + count_text(spec.min_args)
                                                      : "1 or 2 arguments";
    el.fail("<" + el.name + "> needs " + want + ", found " + std::to_string(n));
  }
  if (spec.odd && n % 2 == 0) el.fail("<" + el.name + "> needs an odd number of arguments");
  std::uint32_t at = here();
  push(Expr::Node{spec.op, 0, 1, -1, 0.0, 0.0});
  if (spec.op == Op::kRandom) {
    prog_->nodes[at].c0 = el.attr_number_or("mean", 0.0);
    prog_->nodes[at].c1 = el.attr_number_or("stddev", 1.0);
  } else if (spec.op == Op::kUrandom) {
    double lo = el.attr_number_or("lower", -1.0), hi = el.attr_number_or("upper", 1.0);
    prog_->nodes[at].c0 = 0.5 * (hi - lo);
    prog_->nodes[at].c1 = 0.5 * (hi + lo);
  }
  for (const Element* a : args) argument(*a);
  if (is_variadic(spec.op) && n == 1) {
    prog_->nodes.erase(prog_->nodes.begin() + at);
    return;
  }
  close(at, n);
}

void Builder::close(std::uint32_t at, std::uint32_t nargs) {
  auto& node = prog_->nodes[at];
  node.nargs = nargs;
  node.size = here() - at;
  if (node.op == Op::kInterpolate1d) index_args(at);
  if (node.op != Op::kRandom && node.op != Op::kUrandom) fold(at);
}

// Argument positions relative to the node, so the subtree can later move as a block.
void Builder::index_args(std::uint32_t at) {
  auto& node = prog_->nodes[at];
  node.ref = static_cast<std::int32_t>(prog_->args.size());
  std::uint32_t child = at + 1;
  for (std::uint32_t k = 0; k < node.nargs; ++k) {
    prog_->args.push_back(child - at);
    child += prog_->nodes[child].size;
  }
}

// A node whose arguments are all constants becomes one constant (JSBSim does the same).
void Builder::fold(std::uint32_t at) {
  const auto& node = prog_->nodes[at];
  if (node.size != node.nargs + 1) return;
  for (std::uint32_t k = at + 1; k < here(); ++k)
    if (prog_->nodes[k].op != Op::kConst) return;
  RngStream unused;
  double x = eval_node(*prog_, at, nullptr, unused);
  prog_->nodes.resize(at);
  constant(x);
}

// JSBSim's FGTable::bind: a named table's value is the read-only property of that name ("#"
// becomes the engine index inside engines, where JSBSim refuses a name without "#").
void Builder::bind_named_table(const Element& el) {
  std::string name = el.attr_or("name", "");
  if (name.empty() || fc_.in_named_table) return;
  if (!fc_.index_substitution.empty()) {
    if (name.find('#') == std::string::npos) return;  // JSBSim refuses it; we leave it unbound
    name = replace_hash(name, fc_.index_substitution);
  }
  const bool taken = fc_.props.find(name).has_value();
  const PropId id = fc_.props.define(name, kRead, 0.0, el.loc);
  if (taken) return;  // someone else writes it
  fc_.in_named_table = true;
  Function f;
  f.name = PropertyRegistry::canonical(name);
  f.output = id;
  f.loc = el.loc;
  f.expr = fc_.compile(el);
  fc_.in_named_table = false;
  fc_.named_tables.push_back(std::move(f));
}

void Builder::table(const Element& el) {
  const std::string type = el.attr_or("type", "");
  if (type == "internal") el.fail("an internal table cannot be used as a function argument");
  if (!type.empty()) el.fail("unknown table type \"" + type + "\"");
  std::array<const Element*, 3> axes{nullptr, nullptr, nullptr};
  int dim = 0;
  for (const Element* iv : el.children_named("independentVar")) {
    std::string lookup = iv->attr_or("lookup", "row");
    int k = lookup == "row" ? 0 : lookup == "column" ? 1 : lookup == "table" ? 2 : -1;
    if (k < 0) iv->fail("independentVar lookup=\"" + lookup + "\" is not row, column or table");
    axes[static_cast<std::size_t>(k)] = iv;
    dim = std::max(dim, k + 1);
  }
  if (dim == 0) el.fail("<table> has no <independentVar>");
  if (el.children_named("tableData").size() > 1) dim = 3;
  static constexpr std::array<const char*, 3> kAxis{"row", "column", "table"};
  for (std::size_t k = 0; k < static_cast<std::size_t>(dim); ++k)
    if (!axes[k]) el.fail(std::string("<table> lacks the lookup=\"") + kAxis[k] + "\" axis");
  Table data = parse_table_body(el, dim);
  bind_named_table(el);
  std::uint32_t at = here();
  push(Expr::Node{Op::kTable, 0, 1, static_cast<std::int32_t>(prog_->tables.size()), 0.0, 0.0});
  prog_->tables.push_back(std::move(data));
  for (std::size_t k = 0; k < static_cast<std::size_t>(dim); ++k) {
    std::string name = axes[k]->trimmed_text();
    if (name.empty()) axes[k]->fail("<independentVar> holds no property name");
    property_ref(std::move(name), *axes[k]);
  }
  close(at, static_cast<std::uint32_t>(dim));
}

}  // namespace

void FunctionCompiler::add_template(const Element& function_el) {
  const auto* name = function_el.attr("name");
  if (!name || name->empty()) function_el.fail("a template <function> needs a name");
  templates[*name] = &function_el;
}

Expr FunctionCompiler::compile(const Element& el) {
  Builder b(*this);
  if (el.name == "function")
    b.top_level(el);
  else
    b.argument(el);
  return b.finish();
}

Function FunctionCompiler::compile_named(const Element& function_el,
                                         const std::string& name_prefix) {
  Function f;
  f.loc = function_el.loc;
  f.expr = compile(function_el);
  std::string name = function_el.attr_or("name", "");
  if (!name.empty()) {
    if (name.find('#') != std::string::npos) {
      if (index_substitution.empty())
        function_el.fail("illegal use of '#' in function name \"" + name + "\"");
      name = replace_hash(name, index_substitution);
    }
    if (!name_prefix.empty()) name = name_prefix + "/" + name;
    f.output = props.define(name, kRead, 0.0, function_el.loc);
    f.name = PropertyRegistry::canonical(name);
  }
  if (const auto* copy = function_el.attr("copyto")) {
    std::string target = *copy;
    if (target.find('#') != std::string::npos) {
      if (index_substitution.empty())
        function_el.fail("illegal use of '#' in copyto=\"" + target + "\"");
      target = replace_hash(target, index_substitution);
    }
    f.copy_to = props.reference(target, function_el.loc);
  }
  return f;
}

Expr FunctionCompiler::apply_template(const std::string& template_name, PropId arg,
                                      const SourceLoc& where) {
  auto it = templates.find(template_name);
  if (it == templates.end())
    throw LoadError(where, "no template function named \"" + template_name + "\"");
  Builder b(*this);
  b.set_var(arg);
  b.top_level(*it->second);
  return b.finish();
}

Expr compile_table(const Element& table_el, FunctionCompiler& fc) {
  Builder b(fc);
  b.table(table_el);
  return b.finish();
}

}  // namespace sortie
