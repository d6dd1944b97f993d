#pragma once
// JSBSim functions (<function>, and every operation element that can appear inside one),
// compiled once into a flat expression that reads property slots. Evaluation does no string
// work and allocates nothing.
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "libfdm/model/properties.h"
#include "libfdm/model/random.h"
#include "libfdm/parse/element.h"

namespace sortie {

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

  struct Node;  // defined in function.cpp
  explicit Expr(std::shared_ptr<const std::vector<Node>> nodes);

 private:
  std::shared_ptr<const std::vector<Node>> nodes_;  // root is nodes_->back()
};

// A named or anonymous <function> with its optional output property.
struct Function {
  std::string name;        // the name= attribute (may be empty)
  PropId output = kNoProp; // slot written with the value when the function is named
  Expr expr;
};

// Compile context: where names resolve and where templates live. Templates are
// <function name=".." type="template"> whose "#" placeholder property is replaced by the
// argument at the point of use (apply= in outputs, or <function template=..>?).
struct FunctionCompiler {
  PropertyRegistry& props;
  // Property prefix JSBSim substitutes for "#" inside engine/tank files (e.g. engine index);
  // empty outside them.
  std::string index_substitution;
  std::map<std::string, const Element*> templates;

  // `el` is a <function> element (one operation child) or directly an operation element.
  Expr compile(const Element& el);
  // A <function name=...> element: defines the output property named by name= (read-only to
  // the outside, as JSBSim ties it) and returns the compiled function.
  Function compile_named(const Element& function_el, const std::string& name_prefix = {});
  // Apply a template function to a property: the template's "#" becomes `arg`.
  Expr apply_template(const std::string& template_name, PropId arg, const SourceLoc& where);
};

// A <table> element (1-, 2- or 3-D) compiled alone (used by propulsion, ground reactions, etc.).
Expr compile_table(const Element& table_el, FunctionCompiler& fc);

// Conditions as JSBSim writes them in scripts, switches and FCS tests:
//   <test logic="AND|OR"> lines "prop OP value|prop" ... nested <test> </test>
// with OP one of == eq != ne < lt <= le > gt >= ge. Also the older <condition> element.
class Condition {
 public:
  Condition() = default;
  bool eval(const double* v) const;
  struct Node;
  explicit Condition(std::shared_ptr<const std::vector<Node>> nodes);

 private:
  std::shared_ptr<const std::vector<Node>> nodes_;
};
Condition compile_condition(const Element& el, PropertyRegistry& props);

}  // namespace sortie
