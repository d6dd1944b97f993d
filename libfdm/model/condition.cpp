// JSBSim's FGCondition: <test>/<condition> elements holding one "lhs OP rhs" per line and nested
// groups of the same element name, combined with logic="AND" (default) or "OR".
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "libfdm/model/function.h"

namespace sortie {

enum class Cmp : std::uint8_t { kEq, kNe, kLt, kLe, kGt, kGe };

struct Condition::Node {
  bool group = false;
  bool is_or = false;       // group: OR instead of AND
  std::uint32_t nargs = 0;  // group: children
  std::uint32_t size = 1;   // nodes in this subtree, itself included
  Cmp cmp = Cmp::kEq;
  PropId lhs = kNoProp;
  double lhs_sign = 1.0;
  PropId rhs = kNoProp;  // kNoProp: compare with rhs_value
  double rhs_sign = 1.0;
  double rhs_value = 0.0;
};

namespace {

using Nodes = std::vector<Condition::Node>;

// Without a branch on the comparison (its kind varies from leaf to leaf, which the branch
// predictor misses): bit 0 a < b, bit 1 a == b, bit 2 a > b (none when unordered); each kind
// passes on some of them, and != is the negation of ==.
bool eval_leaf(const Condition::Node& n, const double* v) {
  const double a = n.lhs_sign * v[n.lhs];
  const double b = n.rhs == kNoProp ? n.rhs_value : n.rhs_sign * v[n.rhs];
  // Indexed by Cmp: kEq, kNe, kLt, kLe, kGt, kGe.
  static constexpr unsigned kPass[] = {2u, 2u, 1u, 3u, 4u, 6u};
  static constexpr unsigned kNegate[] = {0u, 1u, 0u, 0u, 0u, 0u};
  const unsigned order = static_cast<unsigned>(a < b) | static_cast<unsigned>(a == b) << 1 |
                         static_cast<unsigned>(a > b) << 2;
  const auto k = static_cast<std::size_t>(n.cmp);
  return ((order & kPass[k]) != 0u) != (kNegate[k] != 0u);
}

// A group at `g` (its children follow it). Leaves are tested in the loop; only nested groups
// recurse.
bool eval_group(const Condition::Node* g, const double* v) {
  const Condition::Node* child = g + 1;
  for (std::uint32_t k = 0; k < g->nargs; ++k, child += child->size) {
    const bool pass = child->group ? eval_group(child, v) : eval_leaf(*child, v);
    if (pass == g->is_or) return pass;
  }
  return !g->is_or;
}

bool parse_cmp(std::string_view op, Cmp& out) {
  struct Spelling {
    std::string_view a, b, c;
    Cmp cmp;
  };
  constexpr Spelling kSpellings[] = {
      {"==", "eq", "EQ", Cmp::kEq}, {"!=", "ne", "NE", Cmp::kNe}, {"<", "lt", "LT", Cmp::kLt},
      {"<=", "le", "LE", Cmp::kLe}, {">", "gt", "GT", Cmp::kGt},  {">=", "ge", "GE", Cmp::kGe},
  };
  for (const auto& s : kSpellings)
    if (op == s.a || op == s.b || op == s.c) {
      out = s.cmp;
      return true;
    }
  return false;
}

std::vector<std::string> tokens(std::string_view line) {
  std::vector<std::string> out;
  std::size_t i = 0;
  auto ws = [](char c) { return c == ' ' || c == '\t' || c == '\r'; };
  while (i < line.size()) {
    while (i < line.size() && ws(line[i])) ++i;
    std::size_t b = i;
    while (i < line.size() && !ws(line[i])) ++i;
    if (i > b) out.emplace_back(line.substr(b, i - b));
  }
  return out;
}

// A property operand with JSBSim's optional leading '-'.
PropId operand(std::string name, double& sign, PropertyRegistry& props, const SourceLoc& loc) {
  sign = 1.0;
  if (name.size() > 1 && name[0] == '-') {
    sign = -1.0;
    name.erase(0, 1);
  }
  return props.reference(name, loc);
}

Condition::Node leaf(std::string_view line, const SourceLoc& loc, PropertyRegistry& props) {
  auto t = tokens(line);
  Condition::Node n;
  if (t.size() != 3)
    throw LoadError(loc, "condition \"" + std::string(line) +
                             "\" does not parse: expected \"property OP value\", found " +
                             std::to_string(t.size()) + " words");
  if (!parse_cmp(t[1], n.cmp))
    throw LoadError(loc,
                    "condition \"" + std::string(line) + "\": unknown comparison \"" + t[1] + "\"");
  n.lhs = operand(t[0], n.lhs_sign, props, loc);
  if (!parse_double(t[2], n.rhs_value)) n.rhs = operand(t[2], n.rhs_sign, props, loc);
  return n;
}

void compile_group(const Element& el, PropertyRegistry& props, Nodes& out) {
  std::uint32_t at = static_cast<std::uint32_t>(out.size());
  Condition::Node g;
  g.group = true;
  std::string logic = el.attr_or("logic", "AND");
  if (logic != "AND" && logic != "OR") el.fail("unknown logic=\"" + logic + "\" (AND or OR)");
  g.is_or = logic == "OR";
  out.push_back(g);
  std::string_view text = el.text;
  int line = el.loc.line;
  for (std::size_t pos = 0; pos <= text.size(); ++line) {
    auto nl = text.find('\n', pos);
    auto piece = text.substr(pos, nl == std::string_view::npos ? text.size() - pos : nl - pos);
    if (!tokens(piece).empty()) {
      auto b = piece.find_first_not_of(" \t"), e = piece.find_last_not_of(" \t\r");
      out.push_back(leaf(piece.substr(b, e - b + 1), {el.loc.file, line}, props));
      ++out[at].nargs;
    }
    if (nl == std::string_view::npos) break;
    pos = nl + 1;
  }
  for (const auto& c : el.children) {
    if (c.name != el.name) c.fail("unexpected <" + c.name + "> inside <" + el.name + ">");
    compile_group(c, props, out);
    ++out[at].nargs;
  }
  out[at].size = static_cast<std::uint32_t>(out.size()) - at;
}

}  // namespace

Condition::Condition(std::shared_ptr<const std::vector<Node>> nodes) : nodes_(std::move(nodes)) {}

bool Condition::eval(const double* v) const {
  if (!nodes_ || nodes_->empty()) return true;
  const Node* root = nodes_->data();
  return root->group ? eval_group(root, v) : eval_leaf(*root, v);
}

Condition compile_condition(const Element& el, PropertyRegistry& props) {
  auto nodes = std::make_shared<Nodes>();
  compile_group(el, props, *nodes);
  // AND or OR of a single test is that test: evaluate it without the group around it.
  while (nodes->size() > 1 && (*nodes)[0].group && (*nodes)[0].nargs == 1)
    nodes->erase(nodes->begin());
  return Condition(std::shared_ptr<const Nodes>(std::move(nodes)));
}

}  // namespace sortie
