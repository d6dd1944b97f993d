// Components not built yet: refused with file, line and reason rather than flown wrongly.
#include "libfdm/sim/fcs_load.h"

namespace sortie {

void FcsLoader::distributor(const Element& el, FcsComponent&) const {
  el.fail("<distributor> is not supported yet");
}

void FcsLoader::linear_actuator(const Element& el, FcsComponent&) const {
  el.fail("<linear_actuator> is not supported yet");
}

void FcsLoader::inertial_sensor(const Element& el, FcsComponent&) const {
  el.fail("<" + el.name + "> is not supported yet");
}

}  // namespace sortie
