#pragma once
// JSBSim functions (<function>, and every operation element that can appear inside one),
// compiled once into a flat expression that reads property slots. Evaluation does no string
// work and allocates nothing.
//
// Run-time behaviour follows JSBSim's FGFunction/FGTable: quotient and fmod by zero give +inf,
// sqrt of a negative and ln/log2/log10 of a non-positive give -inf, tables clamp at their ends.
// Where JSBSim aborts at run time (a logical argument that is neither 0 nor 1, a switch index
// out of range, mod by zero, a rotation index not 1..3) the result is NaN, which the step
// reports as a non-finite state.
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "libfdm/model/properties.h"
#include "libfdm/model/random.h"
#include "libfdm/parse/element.h"

namespace sortie {

struct ExprProgram;  // function_node.h

// Opaque compiled expression. Cheap to copy (shared immutable nodes).
class Expr {
 public:
  Expr();  // the constant 0
  static Expr constant(double value);
  static Expr property(PropId id);

  // v: the property array (State::v); rng: the run's stream for random/urandom.
  double eval(const double* v, RngStream& rng) const;
  bool is_constant() const;
  double constant_value() const;  // only when is_constant()
  // True when evaluating draws from the random stream (random/urandom somewhere inside).
  bool uses_random() const;
  std::size_t node_count() const;

  struct Node;  // defined in function_node.h
  explicit Expr(std::shared_ptr<const std::vector<Node>> nodes);
  explicit Expr(std::shared_ptr<const ExprProgram> program);

 private:
  std::shared_ptr<const ExprProgram> prog_;
};

// A named or anonymous <function> with its optional output property.
struct Function {
  std::string name;          // the name= attribute after prefix/"#" handling (may be empty)
  PropId output = kNoProp;   // slot written with the value when the function is named
  PropId copy_to = kNoProp;  // copyto= attribute: a second slot JSBSim also writes
  SourceLoc loc;
  Expr expr;
};

// Compile context: where names resolve and where templates live. Templates are
// <function name=".." type="template"> whose "<property>#</property>" placeholder is replaced
// by the argument at the point of use (output <property apply="name">, or a <property
// apply="name"> inside another function).
struct FunctionCompiler {
  PropertyRegistry& props;
  // What JSBSim substitutes for "#" in property names inside engine/tank/etc. files (the engine
  // index, e.g. "0"); empty outside them, where a "#" is a load error.
  std::string index_substitution;
  std::map<std::string, const Element*> templates;
  // Named tables (<table name="..">, not internal) met so far: JSBSim binds each name as a
  // read-only property holding the table's value. Each entry writes that property; the model
  // runs them after every evaluation.
  std::vector<Function> named_tables{};
  bool in_named_table = false;  // compiling one of them (so it is not registered twice)

  // Record a <function type="template" name=".."> (the element must outlive the compiler).
  void add_template(const Element& function_el);

  // `el` is a <function> element (one operation child) or directly an operation element.
  Expr compile(const Element& el);
  // A <function name=...> element: defines the output property named by name= (read-only to
  // the outside, as JSBSim ties it) and returns the compiled function. A non-empty name_prefix
  // is prepended as "prefix/name", as JSBSim does for a non-numeric prefix.
  Function compile_named(const Element& function_el, const std::string& name_prefix = {});
  // Apply a template function to a property: the template's "#" becomes `arg`.
  Expr apply_template(const std::string& template_name, PropId arg, const SourceLoc& where);
};

// A <table> element (1-, 2- or 3-D, with <independentVar>) compiled alone (used by propulsion,
// ground reactions, etc.). For type="internal" tables use compile_internal_table (table.h).
Expr compile_table(const Element& table_el, FunctionCompiler& fc);

// Conditions as JSBSim writes them in scripts, switches and FCS tests:
//   <test logic="AND|OR"> lines "prop OP value|prop" ... nested <test> </test>
// with OP one of == eq EQ != ne NE < lt LT <= le LE > gt GT >= ge GE. Also the older
// <condition> element. logic defaults to AND; nested elements must carry the parent's name.
class Condition {
 public:
  Condition() = default;  // always true (an empty AND)
  bool eval(const double* v) const;
  struct Node;
  explicit Condition(std::shared_ptr<const std::vector<Node>> nodes);

 private:
  std::shared_ptr<const std::vector<Node>> nodes_;
};
Condition compile_condition(const Element& el, PropertyRegistry& props);

}  // namespace sortie
