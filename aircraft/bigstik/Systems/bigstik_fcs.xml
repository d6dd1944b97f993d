<?xml version="1.0"?>
<!--
  Giant Big Stik flight controls (ours): stick and pedal commands in [-1, 1] plus trim, scaled to
  surface angles and driven through servo actuators.
  Throws: aileron +/-25 deg, elevator +/-25 deg, rudder +/-30 deg (the kit manual's high rates
  are of this size). Servos: standard R/C servos move 60 deg in 0.15-0.2 s with no load; on the
  surface, through the linkage, we take 5 rad/s and a 30 ms first-order lag (lag 33 /s).
  The dispersion factors of bigstik.xml live here so that a study can write them.
-->
<system name="bigstik-fcs">
  <property value="1.0"> aero/dispersion/CL </property>
  <property value="1.0"> aero/dispersion/CD </property>
  <property value="1.0"> aero/dispersion/CY </property>
  <property value="1.0"> aero/dispersion/Cl-p </property>
  <property value="1.0"> aero/dispersion/Cl-da </property>
  <property value="1.0"> aero/dispersion/Cm-alpha </property>
  <property value="1.0"> aero/dispersion/Cm-de </property>
  <property value="1.0"> aero/dispersion/Cm-q </property>
  <property value="1.0"> aero/dispersion/Cn-beta </property>
  <property value="0.15"> aero/bigstik/Cm0 </property>
  <!-- JSBSim has per-side aileron positions only; one symmetric aileron angle is ours. -->
  <property> fcs/aileron-pos-rad </property>

  <channel name="Pitch">
    <summer name="fcs/pitch-trim-sum">
      <input> fcs/elevator-cmd-norm </input>
      <input> fcs/pitch-trim-cmd-norm </input>
      <clipto> <min> -1 </min> <max> 1 </max> </clipto>
    </summer>
    <aerosurface_scale name="fcs/elevator-control">
      <input> fcs/pitch-trim-sum </input>
      <range> <min> -0.4363 </min> <max> 0.4363 </max> </range>
    </aerosurface_scale>
    <actuator name="fcs/elevator-actuator">
      <input> fcs/elevator-control </input>
      <lag> 33 </lag>
      <rate_limit> 5.0 </rate_limit>
      <clipto> <min> -0.4363 </min> <max> 0.4363 </max> </clipto>
      <output> fcs/elevator-pos-rad </output>
    </actuator>
  </channel>

  <!-- Wings leveller (ours), for studies that measure recovery: engaged by ap/roll-hold (0/1),
       aileron command -0.4 phi - 0.05 p [rad, rad/s], limited to half stick. With the published
       roll damping (roll-mode time constant 0.03 s at 98 ft/s) and aileron power this returns
       the wings level with a time constant near 0.5 s. -->
  <property value="0"> ap/roll-hold </property>
  <channel name="Wings leveller">
    <fcs_function name="ap/roll-hold-aileron-cmd">
      <function>
        <product>
          <property> ap/roll-hold </property>
          <sum>
            <product> <value> -0.4 </value> <property> attitude/phi-rad </property> </product>
            <product> <value> -0.05 </value> <property> velocities/p-rad_sec </property> </product>
          </sum>
        </product>
      </function>
      <clipto> <min> -0.5 </min> <max> 0.5 </max> </clipto>
    </fcs_function>
  </channel>

  <!-- Roll angle turned through since release (body roll rate integrated), so a study can
       report rolls past 180 deg, which attitude/phi-deg wraps. -->
  <channel name="Instrumentation">
    <integrator name="systems/roll-angle-integrated-rad">
      <input> velocities/p-rad_sec </input>
      <c1> 1.0 </c1>
    </integrator>
  </channel>

  <channel name="Roll">
    <summer name="fcs/roll-trim-sum">
      <input> fcs/aileron-cmd-norm </input>
      <input> fcs/roll-trim-cmd-norm </input>
      <input> ap/roll-hold-aileron-cmd </input>
      <clipto> <min> -1 </min> <max> 1 </max> </clipto>
    </summer>
    <aerosurface_scale name="fcs/aileron-control">
      <input> fcs/roll-trim-sum </input>
      <range> <min> -0.4363 </min> <max> 0.4363 </max> </range>
    </aerosurface_scale>
    <actuator name="fcs/aileron-actuator">
      <input> fcs/aileron-control </input>
      <lag> 33 </lag>
      <rate_limit> 5.0 </rate_limit>
      <clipto> <min> -0.4363 </min> <max> 0.4363 </max> </clipto>
      <output> fcs/aileron-pos-rad </output>
    </actuator>
  </channel>

  <channel name="Yaw">
    <summer name="fcs/yaw-trim-sum">
      <input> fcs/rudder-cmd-norm </input>
      <input> fcs/yaw-trim-cmd-norm </input>
      <clipto> <min> -1 </min> <max> 1 </max> </clipto>
    </summer>
    <aerosurface_scale name="fcs/rudder-control">
      <input> fcs/yaw-trim-sum </input>
      <range> <min> -0.5236 </min> <max> 0.5236 </max> </range>
    </aerosurface_scale>
    <actuator name="fcs/rudder-actuator">
      <input> fcs/rudder-control </input>
      <lag> 33 </lag>
      <rate_limit> 5.0 </rate_limit>
      <clipto> <min> -0.5236 </min> <max> 0.5236 </max> </clipto>
      <output> fcs/rudder-pos-rad </output>
    </actuator>
  </channel>
</system>
