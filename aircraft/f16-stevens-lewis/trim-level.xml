<?xml version="1.0"?>
<!-- Stevens & Lewis Table 3.6-3, level flight at 502 ft/s, sea level (CG from aero/xcg-norm):
     Use: sortie trim, with root "." aircraft "f16-stevens-lewis" and spec "aircraft/f16-stevens-lewis/trim-level.xml". -->
<trim algorithm="slsqp">
  <vt unit="FT/SEC"> 502.0 </vt>
  <altitude unit="FT"> 0.0 </altitude>
  <psi unit="RAD"> 0.0 </psi>
  <phi unit="RAD"> 0.0 </phi>
  <variable name="fcs/throttle-cmd-norm" lower="0.0" upper="1.2" initial="0.5"/>
  <variable name="fcs/elevator-cmd-norm" lower="-1.0" upper="1.0" initial="0.0"/>
  <variable name="fcs/aileron-cmd-norm" lower="-1.0" upper="1.0" initial="0.0"/>
  <variable name="fcs/rudder-cmd-norm" lower="-1.0" upper="1.0" initial="0.0"/>
  <variable name="alpha" lower="-0.17" upper="0.78" initial="0.05"/>
  <variable name="beta" lower="-0.5" upper="0.5" initial="0.0"/>
  <variable name="theta" lower="-1.5" upper="1.5" initial="0.05"/>
  <target name="udot" tolerance="1e-6"/> <target name="vdot" tolerance="1e-6"/>
  <target name="wdot" tolerance="1e-6"/> <target name="pdot" tolerance="1e-7"/>
  <target name="qdot" tolerance="1e-7"/> <target name="rdot" tolerance="1e-7"/>
  <target name="flight-path/gamma-rad" value="0.0" tolerance="1e-9"/>
</trim>
