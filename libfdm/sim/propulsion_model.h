#pragma once
// Engines, thrusters and tanks: the compiled part (PropulsionModel, in Model) and what they
// change during a run (PropulsionState, in State).
#include <vector>

#include "libfdm/model/function.h"

namespace sortie {

struct PropulsionModel {};

struct PropulsionState {};

}  // namespace sortie
