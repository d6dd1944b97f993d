<?xml version="1.0"?>
<!--
  Tecnam P2006T elevator step (issue 6, study 2a), the published script: trim in cruise
  (aircraft/p2006t/cruise_init.xml, 145 KTAS at 7000 ft), then the elevator command ramps to
  -0.2 from 0.05 s (time constant 0.5 s) and back to -0.02 at 10.2 s.
  Run alone (from the repository root): sortie run, root ".", script this file.
-->
<runscript name="p2006t elevator step">
  <use aircraft="p2006t" initialize="cruise_init"/>
  <run start="0.0" end="30" dt="0.01">
    <event name="trim">
      <condition> simulation/sim-time-sec ge 0 </condition>
      <set name="gear/gear-cmd-norm" value="0"/>
      <set name="simulation/do_simple_trim" value="1"/>
    </event>
    <event name="elevator step">
      <condition> simulation/sim-time-sec ge 0.05 </condition>
      <set name="fcs/elevator-cmd-norm" value="-0.2" action="FG_RAMP" tc="0.5"/>
    </event>
    <event name="elevator back">
      <condition> simulation/sim-time-sec ge 10.2 </condition>
      <set name="fcs/elevator-cmd-norm" value="-0.02" action="FG_RAMP" tc="0.5"/>
    </event>
  </run>
</runscript>
