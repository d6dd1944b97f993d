<?xml version="1.0"?>
<!--
  Giant Big Stik open-loop aileron roll (issue 6, study 1): the published validation manoeuvre.
  Trimmed straight and level at 98 ft/s, 500 ft (aircraft/bigstik/cruise_init.xml); ailerons
  to full deflection (stick full right) at 5 s, back to neutral at 6.5 s; then the wings
  leveller (ap/roll-hold, ours) brings the wings level so that the recovery can be timed.
  Run alone (from the repository root): sortie run, root ".", script this file.
-->
<runscript name="bigstik aileron roll">
  <use aircraft="bigstik" initialize="cruise_init"/>
  <run start="0.0" end="15" dt="0.005">
    <!-- Wind, written to the atmosphere before the trim (a value given to atmosphere/wind-*
         before the initial conditions is reset by them). -->
    <property value="0"> study/wind-north-fps </property>
    <property value="0"> study/wind-east-fps </property>
    <property value="0"> study/h0-ft </property>
    <event name="trim">
      <condition> simulation/sim-time-sec ge 0 </condition>
      <set name="atmosphere/wind-north-fps"> <function> <p> study/wind-north-fps </p> </function> </set>
      <set name="atmosphere/wind-east-fps"> <function> <p> study/wind-east-fps </p> </function> </set>
      <!-- The trim starts from the current controls: from near cruise power. At low
           throttle the G-26A's model runs at part power with the propeller windmilling, and
           the thrust falls with throttle below about 0.6, so a trim started at idle would
           end there. -->
      <set name="fcs/throttle-cmd-norm" value="0.8"/>
      <set name="simulation/do_simple_trim" value="1"/>
    </event>
    <event name="start altitude">
      <condition> simulation/sim-time-sec ge 0 </condition>
      <set name="study/h0-ft"> <function> <p> position/h-sl-ft </p> </function> </set>
    </event>
    <event name="full aileron">
      <condition> simulation/sim-time-sec ge 5.0 </condition>
      <set name="fcs/aileron-cmd-norm" value="1.0"/>
    </event>
    <event name="ailerons neutral">
      <condition> simulation/sim-time-sec ge 6.5 </condition>
      <set name="fcs/aileron-cmd-norm" value="0.0"/>
      <set name="ap/roll-hold" value="1"/>
    </event>
  </run>
</runscript>
