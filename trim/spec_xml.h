#pragma once
// The <trim> element (in a standalone trim file, an initialization file or a script):
//
//   <trim mode="full" algorithm="slsqp" nlf="1.0" starts="6" max_seconds="5">
//     <vt unit="FT/SEC"> 502 </vt>  <altitude unit="FT"> 0 </altitude>
//     <psi unit="DEG"> 0 </psi>  <alpha|beta|phi|theta unit="DEG"> ... </...>  (fixed values)
//     <turn_rate unit="RAD/SEC"> 0.3 </turn_rate>  <pitch_rate/> <roll_rate/>  (Euler rates)
//     <variable name="fcs/throttle-cmd-norm" lower="0" upper="1" initial="0.5"/>
//     <target name="flight-path/gamma-rad" value="0" tolerance="1e-8"/>
//     <state value="propulsion/engine/power-pct" rate="propulsion/engine/power-rate-pct_sec"
//            lower="0" upper="110"/>
//     <remove name="fcs/rudder-cmd-norm"/>   (drop a variable or target of the mode)
//   </trim>
//
// mode (longitudinal, full, pullup, turn) starts from JSBSim's preset; the children add to or
// replace its variables and targets by name. Throws LoadError at the offending line.
#include "libfdm/parse/element.h"
#include "trim/trim.h"

namespace sortie::trim {

TrimSpec parse_trim_element(const Element& trim_el, const Model& m, const State& base);

}  // namespace sortie::trim
