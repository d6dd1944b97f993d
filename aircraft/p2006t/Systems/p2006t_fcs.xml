<?xml version="1.0"?>
<!--
  P2006T flight controls (ours): mechanical controls, so command + trim scaled straight to the
  surface angle (no actuator). Throws: elevator -25/+20 deg (trailing edge up/down), ailerons
  +/-20 deg, rudder +/-25 deg; flaps 0-35 deg in about 10 s; gear transit 8 s.
  Also the tuning knobs of the drag polar and pitching moment (see p2006t.xml).
-->
<system name="p2006t-fcs">
  <!-- Re-tuned with trim against the certification figures at the published 95.3 hp (p2006t.xml,
       Drag): first estimate 0.0241 / 0.0473; 0.0255 / 0.047 with the isolated propeller;
       CD0 0.0235 and k 0.0438 with its installation loss (MTV-21-A-C-F.xml, ct_factor 0.92). -->
  <property value="0.0235"> aero/p2006t/CD0 </property>
  <property value="0.0438"> aero/p2006t/k </property>
  <property value="0.03"> aero/p2006t/Cm0 </property>
  <!-- JSBSim has per-side aileron positions only; one symmetric aileron angle is ours. -->
  <property> fcs/aileron-pos-rad </property>

  <!-- Altitude-compensating carburettors (Rotax 912: Bing constant-depression carburettors,
       no mixture lever): the mixture JSBSim's piston model sees is the command times the
       pressure ratio, which keeps the fuel-air ratio of a full-rich mixture (1.3 x
       stoichiometric at sea level) at every altitude. -->
  <channel name="Carburettors">
    <fcs_function name="fcs/carburettor-mixture-0">
      <function>
        <product>
          <property> fcs/mixture-cmd-norm </property>
          <property> atmosphere/P-psf </property>
          <value> 4.7254e-4 </value> <!-- 1 / 2116.22 psf -->
        </product>
      </function>
      <output> fcs/mixture-pos-norm </output>
    </fcs_function>
    <fcs_function name="fcs/carburettor-mixture-1">
      <function>
        <product>
          <property> fcs/mixture-cmd-norm[1] </property>
          <property> atmosphere/P-psf </property>
          <value> 4.7254e-4 </value>
        </product>
      </function>
      <output> fcs/mixture-pos-norm[1] </output>
    </fcs_function>
  </channel>

  <!-- Throttle levers held together (ours): with fcs/throttle-link-norm = 1 the right engine
       takes the left lever, so a symmetric trim has one throttle (trim-symmetric.xml) and
       cannot trade a throttle split against rudder and bank. 0 (default): independent. -->
  <property value="0"> fcs/throttle-link-norm </property>
  <channel name="Throttle link">
    <fcs_function name="fcs/throttle-linked-1">
      <function>
        <sum>
          <product>
            <property> fcs/throttle-link-norm </property>
            <property> fcs/throttle-cmd-norm </property>
          </product>
          <product>
            <difference> <value> 1 </value> <property> fcs/throttle-link-norm </property> </difference>
            <property> fcs/throttle-cmd-norm[1] </property>
          </product>
        </sum>
      </function>
      <output> fcs/throttle-pos-norm[1] </output>
    </fcs_function>
  </channel>

  <channel name="Pitch">
    <summer name="fcs/pitch-trim-sum">
      <input> fcs/elevator-cmd-norm </input>
      <input> fcs/pitch-trim-cmd-norm </input>
      <clipto> <min> -1 </min> <max> 1 </max> </clipto>
    </summer>
    <aerosurface_scale name="fcs/elevator-control">
      <input> fcs/pitch-trim-sum </input>
      <range> <min> -0.4363 </min> <max> 0.3491 </max> </range>
      <output> fcs/elevator-pos-rad </output>
    </aerosurface_scale>
  </channel>

  <channel name="Roll">
    <summer name="fcs/roll-trim-sum">
      <input> fcs/aileron-cmd-norm </input>
      <input> fcs/roll-trim-cmd-norm </input>
      <clipto> <min> -1 </min> <max> 1 </max> </clipto>
    </summer>
    <aerosurface_scale name="fcs/aileron-control">
      <input> fcs/roll-trim-sum </input>
      <range> <min> -0.3491 </min> <max> 0.3491 </max> </range>
      <output> fcs/aileron-pos-rad </output>
    </aerosurface_scale>
  </channel>

  <channel name="Yaw">
    <summer name="fcs/yaw-trim-sum">
      <input> fcs/rudder-cmd-norm </input>
      <input> fcs/yaw-trim-cmd-norm </input>
      <clipto> <min> -1 </min> <max> 1 </max> </clipto>
    </summer>
    <aerosurface_scale name="fcs/rudder-control">
      <input> fcs/yaw-trim-sum </input>
      <range> <min> -0.4363 </min> <max> 0.4363 </max> </range>
      <output> fcs/rudder-pos-rad </output>
    </aerosurface_scale>
  </channel>

  <channel name="Flaps">
    <kinematic name="fcs/flaps-control">
      <input> fcs/flap-cmd-norm </input>
      <traverse>
        <setting> <position> 0 </position> <time> 0 </time> </setting>
        <setting> <position> 15 </position> <time> 4 </time> </setting>
        <setting> <position> 35 </position> <time> 6 </time> </setting>
      </traverse>
      <output> fcs/flap-pos-deg </output>
    </kinematic>
  </channel>

  <channel name="Landing gear">
    <kinematic name="fcs/gear-control">
      <input> gear/gear-cmd-norm </input>
      <traverse>
        <setting> <position> 0 </position> <time> 0 </time> </setting>
        <setting> <position> 1 </position> <time> 8 </time> </setting>
      </traverse>
      <output> gear/gear-pos-norm </output>
    </kinematic>
  </channel>
</system>
