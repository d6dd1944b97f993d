#pragma once
// Winds, gusts and turbulence: the compiled part (WindsModel, in Model) and what they change
// during a run (WindsState, in State).
#include <vector>

#include "libfdm/model/function.h"

namespace sortie {

struct WindsModel {};

struct WindsState {};

}  // namespace sortie
