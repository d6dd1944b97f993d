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
      <!-- Cruise settings: propellers governed at 5800 engine rpm (fcs/advance-cmd-norm 1:
           2388 propeller rpm, 2.43:1; at 5500 rpm full throttle at 7000 ft gives 74 hp, just
           short of the 145 kt cruise), as the performance checks; the trim started from 0.8
           throttle on both engines: below about half throttle the piston model's power
           falls faster than the propeller's, and a trim started at idle can stop there
           with the two throttles apart. -->
      <set name="fcs/advance-cmd-norm" value="1"/>
      <set name="fcs/advance-cmd-norm[1]" value="1"/>
      <set name="fcs/throttle-cmd-norm" value="0.8"/>
      <set name="fcs/throttle-cmd-norm[1]" value="0.8"/>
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
