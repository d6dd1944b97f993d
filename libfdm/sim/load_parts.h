#pragma once
// The pieces of compile_model, one per top-level section of an aircraft file.
#include <filesystem>
#include <vector>

#include "libfdm/sim/load.h"

namespace sortie {

struct ModelCompiler {
  Model& m;
  const LoadPaths& paths;
  std::filesystem::path aircraft_dir;
  FunctionCompiler fc;
  std::vector<Element>& directives;
  std::vector<Element> included;  // documents pulled in with file=, kept alive while compiling

  void compile_document(const Element& root);
  // An element with file=: the element of the referenced document; otherwise `el` itself.
  const Element& resolve(const Element& el, const std::vector<std::filesystem::path>& extra);

  void metrics(const Element& el);
  void mass_balance(const Element& el);
  void aerodynamics(const Element& el);
  void external_reactions(const Element& el);
  void ground_reactions(const Element& el);
  void propulsion(const Element& el);
  void systems(const Element& el);
  void declare_properties(const Element& el);
};

// Helpers shared by the section compilers.
Eigen::Vector3d read_location(const Element& loc, const char* unit);

// <documentation> and <description>: free text JSBSim skips wherever a section allows it.
inline bool is_documentation(const Element& el) {
  return el.name == "documentation" || el.name == "description";
}
void set_initial(Model& m, PropId id, double value);

}  // namespace sortie
