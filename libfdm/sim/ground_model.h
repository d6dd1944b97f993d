#pragma once
// Ground reactions (gear and structure contacts): the compiled part (GroundModel, in Model)
// and what they change during a run (GroundState, in State).
#include <Eigen/Dense>
#include <vector>

#include "libfdm/model/function.h"

namespace sortie {

struct GroundModel {
  struct Contact {
    Eigen::Vector3d location_in;  // structural [in]
    SourceLoc loc;
  };
  std::vector<Contact> contacts;  // forces arrive with issue 3
};

struct GroundState {};

}  // namespace sortie
