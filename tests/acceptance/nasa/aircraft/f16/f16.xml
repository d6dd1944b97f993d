<?xml version="1.0"?>
<!-- NESC F-16 (NASA/TM-2015-218675 Atmos_11/13) assembled from NASA's DAVE-ML models
     (../shared/reference/nasa/models/F16_package/F16_S119_source). The .dml files are not in the
     repository: put them (or links to them) next to this file; the acceptance test links them.
     Structural frame: the aero moment reference centre (35% MAC) is the origin. The CG comes from
     F16_inertia.dml at 25% MAC (1.132 ft ahead of the MRC), and the aero and thrust moments,
     given about the MRC, are moved to the CG by the usual r x F of AERORP and the thrust location. -->
<fdm_config name="f16" version="2.0" release="BETA">
  <fileheader>
    <author> Sortie </author>
    <description> NESC F-16 from the NASA DAVE-ML package (aero, prop, inertia) </description>
  </fileheader>
  <planet name="NESC WGS-84 Earth">
    <equatorial_radius> 20925646.32546 </equatorial_radius>
    <semiminor_axis> 20855486.59529 </semiminor_axis>
    <rotation_rate> 7.292115E-05 </rotation_rate>
    <GM> 1.407644175720511E+16 </GM>
    <J2> 1.08262982E-03 </J2>
  </planet>
  <metrics>
    <wingarea unit="FT2"> 300.0 </wingarea>
    <wingspan unit="FT"> 30.0 </wingspan>
    <chord unit="FT"> 11.32 </chord>
    <location name="AERORP" unit="IN"> <x> 0.0 </x> <y> 0.0 </y> <z> 0.0 </z> </location>
    <location name="EYEPOINT" unit="IN"> <x> 0.0 </x> <y> 0.0 </y> <z> 0.0 </z> </location>
    <location name="VRP" unit="IN"> <x> 0.0 </x> <y> 0.0 </y> <z> 0.0 </z> </location>
  </metrics>
  <mass_balance>
    <daveml file="F16_inertia.dml">
      <input var="vrsPositionOfCM" value="25.0"/>
      <output var="bodyMomentOfInertia_Roll" element="ixx"/>
      <output var="bodyMomentOfInertia_Pitch" element="iyy"/>
      <output var="bodyMomentOfInertia_Yaw" element="izz"/>
      <output var="bodyProductOfInertia_ZX" element="ixz"/>
      <output var="bodyProductOfInertia_XY" element="ixy"/>
      <output var="bodyProductOfInertia_YZ" element="iyz"/>
      <output var="totalMass" element="emptywt"/>
      <output var="bodyPositionOfCmWrtMrc_X" element="cg-offset-x"/>
      <output var="bodyPositionOfCmWrtMrc_Y" element="cg-offset-y"/>
      <output var="bodyPositionOfCmWrtMrc_Z" element="cg-offset-z"/>
    </daveml>
  </mass_balance>
  <system name="f16-controls">
    <!-- F16_control.dml (SAS and autopilot) drives the surfaces and the power lever. With the SAS
         and the autopilot off it passes the trimmed controls through: elevator = -25 long-trim
         deg, power lever = 100 throttle-trim %. Defaults: the package README's trim at 10,013 ft
         (stick 12.96% aft -> elevator -3.24 deg, throttle 13.9019%). -->
    <property value="0.1296382327486013"> fcs/f16/long-trim </property>
    <property value="0.1390191130965607"> fcs/f16/throttle-trim </property>
    <property value="0"> fcs/f16/sas-on </property>
    <property value="0"> fcs/f16/ap-on </property>
    <property value="10013.0"> fcs/f16/altitude-cmd-ft </property>
    <property value="287.8088596053291"> fcs/f16/keas-cmd </property>
    <property value="45.0"> fcs/f16/course-cmd-deg </property>
  </system>
  <aerodynamics>
    <!-- F16_control.dml is evaluated here, before the aero model, rather than in the system: it
         is a static law (no states), so it must see this evaluation's air data (alpha, KEAS);
         in a system it would see the previous evaluation's, a 1 ms delay that leaves 1e-3
         residuals in the engaged trim. -->
    <!-- The control law's Euler angles are relative to the geodetic horizon, as ours (and JSBSim
         1.3's) are: the correction below, kept for decks on a geocentric frame, is zero. -->
    <function name="fcs/f16/delta-lat-deg">
      <value>0.0</value>
    </function>
    <function name="fcs/f16/theta-geod-deg">
      <sum> <property>attitude/theta-deg</property>
            <product> <property>fcs/f16/delta-lat-deg</property> <cos><property>attitude/psi-rad</property></cos> </product> </sum>
    </function>
    <function name="fcs/f16/phi-geod-deg">
      <sum> <property>attitude/phi-deg</property>
            <product> <property>fcs/f16/delta-lat-deg</property> <sin><property>attitude/psi-rad</property></sin> </product> </sum>
    </function>
    <function name="fcs/f16/psi-geod-deg">
      <sum> <property>attitude/psi-deg</property>
            <product> <property>fcs/f16/delta-lat-deg</property> <sin><property>attitude/psi-rad</property></sin>
                      <tan><property>attitude/theta-rad</property></tan> </product> </sum>
    </function>
    <daveml file="F16_control.dml" prefix="daveml/control">
      <input var="stabilityAugmentationOn_disc" property="fcs/f16/sas-on"/>
      <input var="autopilotOn_disc" property="fcs/f16/ap-on"/>
      <input var="trimmedPilotControl_throttle" property="fcs/f16/throttle-trim"/>
      <input var="trimmedPilotControl_long" property="fcs/f16/long-trim"/>
      <input var="equivalentAirspeedCommand" property="fcs/f16/keas-cmd" unit="KTS"/>
      <input var="altitudeMslCommand" property="fcs/f16/altitude-cmd-ft" unit="FT"/>
      <input var="trueBaseCourseCommand" property="fcs/f16/course-cmd-deg" unit="DEG"/>
      <input var="lateralDeviationError" value="0"/>
      <input var="altitudeMsl" property="position/h-sl-ft" unit="FT"/>
      <input var="equivalentAirspeed" property="velocities/ve-kts" unit="KTS"/>
      <input var="angleOfAttack" property="aero/alpha-deg" unit="DEG"/>
      <input var="angleOfSideslip" property="aero/beta-deg" unit="DEG"/>
      <input var="eulerAngle_Roll" property="fcs/f16/phi-geod-deg" unit="DEG"/>
      <input var="eulerAngle_Pitch" property="fcs/f16/theta-geod-deg" unit="DEG"/>
      <input var="eulerAngle_Yaw" property="fcs/f16/psi-geod-deg" unit="DEG"/>
      <input var="bodyAngularRate_Roll" property="velocities/p-rad_sec" unit="RAD/SEC"/>
      <input var="bodyAngularRate_Pitch" property="velocities/q-rad_sec" unit="RAD/SEC"/>
      <input var="bodyAngularRate_Yaw" property="velocities/r-rad_sec" unit="RAD/SEC"/>
      <output var="elevatorDeflection" property="fcs/f16/elevator-deg"/>
      <output var="aileronDeflection" property="fcs/f16/aileron-deg"/>
      <output var="rudderDeflection" property="fcs/f16/rudder-deg"/>
      <output var="powerLeverAngle" property="fcs/f16/throttle-pct"/>
    </daveml>
    <daveml file="F16_aero.dml" prefix="daveml/aero">
      <input var="trueAirspeed" property="velocities/vt-fps" unit="FT/SEC"/>
      <input var="angleOfAttack" property="aero/alpha-deg" unit="DEG"/>
      <input var="angleOfSideslip" property="aero/beta-deg" unit="DEG"/>
      <input var="bodyAngularRate_Roll" property="velocities/p-aero-rad_sec" unit="RAD/SEC"/>
      <input var="bodyAngularRate_Pitch" property="velocities/q-aero-rad_sec" unit="RAD/SEC"/>
      <input var="bodyAngularRate_Yaw" property="velocities/r-aero-rad_sec" unit="RAD/SEC"/>
      <input var="elevatorDeflection" property="fcs/f16/elevator-deg" unit="DEG"/>
      <input var="aileronDeflection" property="fcs/f16/aileron-deg" unit="DEG"/>
      <input var="rudderDeflection" property="fcs/f16/rudder-deg" unit="DEG"/>
      <output var="aeroBodyForceCoefficient_X" property="aero/coefficient/CX"/>
      <output var="aeroBodyForceCoefficient_Y" property="aero/coefficient/CY"/>
      <output var="aeroBodyForceCoefficient_Z" property="aero/coefficient/CZ"/>
      <output var="aeroBodyMomentCoefficient_Roll" property="aero/coefficient/Cl"/>
      <output var="aeroBodyMomentCoefficient_Pitch" property="aero/coefficient/Cm"/>
      <output var="aeroBodyMomentCoefficient_Yaw" property="aero/coefficient/Cn"/>
    </daveml>
    <!-- Thrust, evaluated here because it needs this evaluation's Mach number. -->
    <daveml file="F16_prop.dml" prefix="daveml/prop">
      <input var="powerLeverAngle" property="fcs/f16/throttle-pct"/>
      <input var="altitudeMSL" property="position/h-sl-ft" unit="FT"/>
      <input var="mach" property="velocities/mach"/>
      <output var="thrustBodyForce_X" property="propulsion/f16/thrust-x-lbs" unit="LBS"/>
      <output var="thrustBodyForce_Y" property="propulsion/f16/thrust-y-lbs" unit="LBS"/>
      <output var="thrustBodyForce_Z" property="propulsion/f16/thrust-z-lbs" unit="LBS"/>
      <output var="thrustBodyMoment_Roll" property="propulsion/f16/thrust-l-lbsft" unit="FT*LBS"/>
      <output var="thrustBodyMoment_Pitch" property="propulsion/f16/thrust-m-lbsft" unit="FT*LBS"/>
      <output var="thrustBodyMoment_Yaw" property="propulsion/f16/thrust-n-lbsft" unit="FT*LBS"/>
    </daveml>
    <axis name="X">
      <function name="aero/force/X">
        <product> <property>aero/qbar-psf</property> <property>metrics/Sw-sqft</property>
                  <property>aero/coefficient/CX</property> </product>
      </function>
    </axis>
    <axis name="Y">
      <function name="aero/force/Y">
        <product> <property>aero/qbar-psf</property> <property>metrics/Sw-sqft</property>
                  <property>aero/coefficient/CY</property> </product>
      </function>
    </axis>
    <axis name="Z">
      <function name="aero/force/Z">
        <product> <property>aero/qbar-psf</property> <property>metrics/Sw-sqft</property>
                  <property>aero/coefficient/CZ</property> </product>
      </function>
    </axis>
    <axis name="ROLL">
      <function name="aero/moment/L">
        <product> <property>aero/qbar-psf</property> <property>metrics/Sw-sqft</property>
                  <property>metrics/bw-ft</property> <property>aero/coefficient/Cl</property> </product>
      </function>
    </axis>
    <axis name="PITCH">
      <function name="aero/moment/M">
        <product> <property>aero/qbar-psf</property> <property>metrics/Sw-sqft</property>
                  <property>metrics/cbarw-ft</property> <property>aero/coefficient/Cm</property> </product>
      </function>
    </axis>
    <axis name="YAW">
      <function name="aero/moment/N">
        <product> <property>aero/qbar-psf</property> <property>metrics/Sw-sqft</property>
                  <property>metrics/bw-ft</property> <property>aero/coefficient/Cn</property> </product>
      </function>
    </axis>
  </aerodynamics>
  <external_reactions>
    <!-- F16_prop.dml's thrust acts at the moment reference centre (its moments about it are 0). -->
    <!-- The Y force and the roll and yaw moments of F16_prop.dml are identically 0. -->
    <force name="thrust-x" frame="BODY">
      <function> <property>propulsion/f16/thrust-x-lbs</property> </function>
      <location unit="IN"> <x> 0.0 </x> <y> 0.0 </y> <z> 0.0 </z> </location>
      <direction> <x> 1.0 </x> <y> 0.0 </y> <z> 0.0 </z> </direction>
    </force>
    <force name="thrust-z" frame="BODY">
      <function> <property>propulsion/f16/thrust-z-lbs</property> </function>
      <location unit="IN"> <x> 0.0 </x> <y> 0.0 </y> <z> 0.0 </z> </location>
      <direction> <x> 0.0 </x> <y> 0.0 </y> <z> 1.0 </z> </direction>
    </force>
    <moment name="thrust-m" frame="BODY">
      <function> <property>propulsion/f16/thrust-m-lbsft</property> </function>
      <direction> <x> 0.0 </x> <y> 1.0 </y> <z> 0.0 </z> </direction>
    </moment>
  </external_reactions>
</fdm_config>
