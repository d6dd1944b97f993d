// MathML content markup (the <calculation> of a DAVE-ML variableDef) compiled into an Expr.
#include <cmath>
#include <limits>
#include <string_view>

#include "libfdm/model/daveml_internal.h"
#include "libfdm/model/function_node.h"

namespace sortie::dml {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct MathOp {
  std::string_view name;
  Op op;
  std::size_t min_args, max_args;
};

constexpr std::size_t kMany = 1000000;

// MathML operator -> our operation. minus, log, root and xor are handled separately.
constexpr MathOp kMathOps[] = {
    {"plus", Op::kSum, 1, kMany},    {"times", Op::kProduct, 1, kMany},
    {"divide", Op::kQuotient, 2, 2}, {"power", Op::kPow, 2, 2},
    {"abs", Op::kAbs, 1, 1},         {"sin", Op::kSin, 1, 1},
    {"cos", Op::kCos, 1, 1},         {"tan", Op::kTan, 1, 1},
    {"arcsin", Op::kAsin, 1, 1},     {"arccos", Op::kAcos, 1, 1},
    {"arctan", Op::kAtan, 1, 1},     {"exp", Op::kExp, 1, 1},
    {"ln", Op::kLn, 1, 1},           {"floor", Op::kFloor, 1, 1},
    {"ceiling", Op::kCeil, 1, 1},    {"min", Op::kMin, 1, kMany},
    {"max", Op::kMax, 1, kMany},     {"eq", Op::kEq, 2, 2},
    {"neq", Op::kNe, 2, 2},          {"gt", Op::kGt, 2, 2},
    {"lt", Op::kLt, 2, 2},           {"geq", Op::kGe, 2, 2},
    {"leq", Op::kLe, 2, 2},          {"and", Op::kAnd, 1, kMany},
    {"or", Op::kOr, 1, kMany},       {"not", Op::kNot, 1, 1},
};

const MathOp* find_math_op(std::string_view name) {
  for (const auto& m : kMathOps)
    if (m.name == name) return &m;
  return nullptr;
}

class MathBuilder {
 public:
  MathBuilder(const VarTable& vars, std::vector<std::size_t>& deps)
      : vars_(vars), deps_(deps), p_(std::make_shared<ExprProgram>()) {}

  void expr(const Element& el);
  // Emit max(min(<body>, hi), lo), dropping the sides that are infinite.
  template <class Body>
  void limited(double lo, double hi, Body body) {
    std::uint32_t a = 0, b = 0;
    if (lo > -HUGE_VAL) a = open(Op::kMax);
    if (hi < HUGE_VAL) b = open(Op::kMin);
    body();
    if (hi < HUGE_VAL) {
      constant(hi);
      close(b, 2);
    }
    if (lo > -HUGE_VAL) {
      constant(lo);
      close(a, 2);
    }
  }
  std::shared_ptr<ExprProgram>& program() { return p_; }
  Expr finish() { return Expr(std::shared_ptr<const ExprProgram>(std::move(p_))); }

 private:
  std::uint32_t here() const { return static_cast<std::uint32_t>(p_->nodes.size()); }
  std::uint32_t open(Op op) {
    p_->nodes.push_back(Expr::Node{op, 0, 1, -1, 0.0, 0.0});
    return here() - 1;
  }
  void close(std::uint32_t at, std::size_t nargs) {
    p_->nodes[at].nargs = static_cast<std::uint32_t>(nargs);
    p_->nodes[at].size = here() - at;
  }
  void constant(double x) { p_->nodes.push_back(Expr::Node{Op::kConst, 0, 1, -1, x, 0.0}); }
  void ci(const Element& el);
  void cn(const Element& el);
  void apply(const Element& el);
  void special(const std::string& op, const Element& opel, const std::vector<const Element*>& args);
  void log_or_root(const std::string& op, const Element& opel,
                   const std::vector<const Element*>& args);
  void nary(Op op, const std::vector<const Element*>& args);
  void piecewise(const Element& el);
  void pieces(const std::vector<const Element*>& ps, std::size_t k, const Element* otherwise);

  const VarTable& vars_;
  std::vector<std::size_t>& deps_;
  std::shared_ptr<ExprProgram> p_;
};

void MathBuilder::expr(const Element& el) {
  const std::string n = local(el.name);
  if (n == "apply") return apply(el);
  if (n == "ci") return ci(el);
  if (n == "cn") return cn(el);
  if (n == "piecewise") return piecewise(el);
  if (n == "pi") return constant(3.14159265358979323846);
  if (n == "exponentiale") return constant(2.71828182845904523536);
  if (n == "true") return constant(1.0);
  if (n == "false") return constant(0.0);
  if (n == "notanumber") return constant(kNaN);
  if (n == "infinity") return constant(HUGE_VAL);
  el.fail("unknown MathML element <" + el.name + ">");
}

void MathBuilder::ci(const Element& el) {
  const std::size_t k = vars_.require(el.trimmed_text(), el);
  deps_.push_back(k);
  p_->nodes.push_back(Expr::Node{Op::kProp, 0, 1, vars_.vars[k].slot, 0.0, 0.0});
}

void MathBuilder::cn(const Element& el) {
  const std::string type = el.attr_or("type", "real");
  if (type == "e-notation" || type == "rational") {
    // "a <sep/> b": the element tree keeps only the text, so the parts must be blank-separated.
    const std::vector<double> ab = number_list(el);
    if (ab.size() != 2 || !el.child("sep"))
      el.fail("<cn type=\"" + type + "\"> needs \"a <sep/> b\" with blanks around <sep/>");
    return constant(type == "rational" ? ab[0] / ab[1] : ab[0] * std::pow(10.0, ab[1]));
  }
  if (type != "real" && type != "integer" && type != "double")
    el.fail("<cn type=\"" + type + "\"> is not supported (real, integer, e-notation, rational)");
  double x;
  if (!parse_double(el.text, x)) el.fail("<cn> holds no number: \"" + el.trimmed_text() + "\"");
  constant(x);
}

void MathBuilder::nary(Op op, const std::vector<const Element*>& args) {
  if (args.size() == 1)
    return expr(*args[0]);  // a one-argument sum/product/min/... is its argument
  const std::uint32_t at = open(op);
  for (const Element* a : args) expr(*a);
  close(at, args.size());
}

void MathBuilder::apply(const Element& el) {
  auto kids = element_children(el);
  if (kids.empty()) el.fail("<apply> has no operator");
  const Element& opel = *kids[0];
  std::vector<const Element*> args(kids.begin() + 1, kids.end());
  const std::string op = local(opel.name);
  // DAVE-ML files write <apply><piecewise>...</piecewise></apply>.
  if (op == "piecewise" && args.empty()) return piecewise(opel);
  if (const MathOp* m = find_math_op(op)) {
    if (args.size() < m->min_args || args.size() > m->max_args)
      opel.fail("<" + op + "> takes " +
                (m->min_args == m->max_args ? std::to_string(m->min_args)
                                            : "at least " + std::to_string(m->min_args)) +
                " argument(s), found " + std::to_string(args.size()));
    if (m->max_args == kMany) return nary(m->op, args);
    const std::uint32_t at = open(m->op);
    for (const Element* a : args) expr(*a);
    return close(at, args.size());
  }
  special(op, opel, args);
}

// Operators whose MathML form does not map one to one onto an operation.
void MathBuilder::special(const std::string& op, const Element& opel,
                          const std::vector<const Element*>& args) {
  auto want = [&](std::size_t lo, std::size_t hi) {
    if (args.size() < lo || args.size() > hi)
      opel.fail("<" + op + "> takes " + std::to_string(lo) +
                (hi > lo ? " or " + std::to_string(hi) : "") + " argument(s), found " +
                std::to_string(args.size()));
  };
  if (op == "minus") {
    want(1, 2);
    const std::uint32_t at = open(Op::kDifference);
    if (args.size() == 1) constant(0.0);
    for (const Element* a : args) expr(*a);
    return close(at, 2);
  }
  if (op == "xor") {
    want(2, 2);  // both arguments are logical (0 or 1): xor is "not equal"
    const std::uint32_t at = open(Op::kNe);
    for (const Element* a : args) expr(*a);
    return close(at, 2);
  }
  if (op == "log" || op == "root") return log_or_root(op, opel, args);
  if (op == "csymbol") {
    const std::string url = opel.attr_or("definitionURL", "");
    const std::string text = opel.trimmed_text();
    if (text != "atan2" && url.find("atan2") == std::string::npos)
      opel.fail("unknown csymbol \"" + text + "\" (" + url + "); only atan2 is defined");
    want(2, 2);
    const std::uint32_t at = open(Op::kAtan2);
    for (const Element* a : args) expr(*a);
    return close(at, 2);
  }
  opel.fail("unknown MathML element <" + opel.name + ">");
}

// log with an optional <logbase> (default 10), root with an optional <degree> (default 2).
void MathBuilder::log_or_root(const std::string& op, const Element& opel,
                              const std::vector<const Element*>& args) {
  // Optional qualifier first: <logbase> (default 10) or <degree> (default 2).
  const char* qual = op == "log" ? "logbase" : "degree";
  const Element* q = nullptr;
  std::vector<const Element*> rest;
  for (const Element* a : args) {
    if (local(a->name) == qual)
      q = a;
    else
      rest.push_back(a);
  }
  if (rest.size() != 1)
    opel.fail("<" + op + "> takes one argument, found " + std::to_string(rest.size()));
  auto qkids = q ? element_children(*q) : std::vector<const Element*>{};
  if (q && qkids.size() != 1) q->fail("<" + std::string(qual) + "> needs one expression");
  if (op == "log" && !q) {
    const std::uint32_t at = open(Op::kLog10);
    expr(*rest[0]);
    return close(at, 1);
  }
  if (op == "log") {  // log_b(x) = ln(x) / ln(b)
    const std::uint32_t at = open(Op::kQuotient);
    const std::uint32_t a1 = open(Op::kLn);
    expr(*rest[0]);
    close(a1, 1);
    const std::uint32_t a2 = open(Op::kLn);
    expr(*qkids[0]);
    close(a2, 1);
    return close(at, 2);
  }
  const std::uint32_t at = open(Op::kPow);  // root: x^(1/n)
  expr(*rest[0]);
  const std::uint32_t d = open(Op::kQuotient);
  constant(1.0);
  if (q)
    expr(*qkids[0]);
  else
    constant(2.0);
  close(d, 2);
  return close(at, 2);
}

void MathBuilder::piecewise(const Element& el) {
  std::vector<const Element*> ps;
  const Element* otherwise = nullptr;
  for (const Element* c : element_children(el)) {
    const std::string n = local(c->name);
    if (n == "piece") {
      if (element_children(*c).size() != 2) c->fail("<piece> needs a value and a condition");
      ps.push_back(c);
    } else if (n == "otherwise") {
      if (element_children(*c).size() != 1) c->fail("<otherwise> needs one expression");
      otherwise = c;
    } else {
      c->fail("unknown MathML element <" + c->name + "> in <piecewise>");
    }
  }
  if (ps.empty() && !otherwise) el.fail("<piecewise> has no <piece>");
  pieces(ps, 0, otherwise);
}

// piece k: if (condition) value else (the following pieces, then otherwise).
void MathBuilder::pieces(const std::vector<const Element*>& ps, std::size_t k,
                         const Element* otherwise) {
  if (k == ps.size()) {
    if (otherwise) return expr(*element_children(*otherwise)[0]);
    return constant(kNaN);
  }
  auto parts = element_children(*ps[k]);
  const std::uint32_t at = open(Op::kIfThen);
  expr(*parts[1]);
  expr(*parts[0]);
  pieces(ps, k + 1, otherwise);
  close(at, 3);
}

}  // namespace

Expr compile_mathml(const Element& math, const VarTable& vars, std::vector<std::size_t>& deps,
                    double lo, double hi) {
  auto kids = element_children(math);
  if (kids.size() != 1)
    math.fail("<" + math.name + "> needs exactly one expression, found " +
              std::to_string(kids.size()));
  MathBuilder b(vars, deps);
  b.limited(lo, hi, [&] { b.expr(*kids[0]); });
  return b.finish();
}

Expr table_expr(DmlTable table, const std::vector<PropId>& keys, double lo, double hi) {
  const std::vector<DmlVariable> none;
  const VarTable vt{none, {}};
  std::vector<std::size_t> deps;
  MathBuilder b(vt, deps);
  auto& p = b.program();
  b.limited(lo, hi, [&] {
    const auto n = static_cast<std::uint32_t>(keys.size());
    p->nodes.push_back(Expr::Node{Op::kDavemlTable, n, n + 1, 0, 0.0, 0.0});
    for (PropId k : keys) p->nodes.push_back(Expr::Node{Op::kProp, 0, 1, k, 0.0, 0.0});
  });
  p->dml_tables.push_back(std::move(table));
  return b.finish();
}

Expr scaled(PropId id, double factor, double lo, double hi) {
  const std::vector<DmlVariable> none;
  const VarTable vt{none, {}};
  std::vector<std::size_t> deps;
  MathBuilder b(vt, deps);
  auto& p = b.program();
  b.limited(lo, hi, [&] {
    if (factor != 1.0) {
      p->nodes.push_back(Expr::Node{Op::kProduct, 2, 3, -1, 0.0, 0.0});
      p->nodes.push_back(Expr::Node{Op::kConst, 0, 1, -1, factor, 0.0});
    }
    p->nodes.push_back(Expr::Node{Op::kProp, 0, 1, id, 0.0, 0.0});
  });
  return b.finish();
}

}  // namespace sortie::dml

namespace sortie {

Expr scaled_property(PropId id, double factor, double lo, double hi) {
  return dml::scaled(id, factor, lo, hi);
}

}  // namespace sortie
