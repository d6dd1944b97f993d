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
    <!-- Surface and power-lever positions the DAVE-ML models read; set by the script (open loop)
         or written by a control law. -->
    <!-- Defaults: the package README's level trim at 10,013 ft (elevator -3.2410 deg, 13.9019%). -->
    <property value="-3.2410"> fcs/f16/elevator-deg </property>
    <property value="0.0"> fcs/f16/aileron-deg </property>
    <property value="0.0"> fcs/f16/rudder-deg </property>
    <property value="13.9019"> fcs/f16/throttle-pct </property>
  </system>
  <aerodynamics>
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
