#pragma once
// Flight control, autopilot and <system> components: the compiled part (SystemsModel, in Model)
// and what they change during a run (SystemsState, in State).
#include <vector>

#include "libfdm/model/function.h"

namespace sortie {

// A <flight_control>/<system> fcs_function component (the only component built so far).
struct FcsFunction {
  std::string name;
  PropId out = kNoProp;         // the component's own property
  std::vector<PropId> outputs;  // <output> targets
  Expr expr;
  Expr clip_min, clip_max;
  bool clip = false;
};

struct SystemsModel {
  std::vector<FcsFunction> fcs;  // in execution order
};

struct SystemsState {};

}  // namespace sortie
