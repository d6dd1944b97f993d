<?xml version="1.0"?>
<!-- NESC brick with rate damping only (CD = 0), for Atmos_03 -->
<fdm_config name="brick_damped" version="2.0" release="BETA">
  <fileheader>
    <author> Sortie </author>
    <description> NESC brick with rate damping only (CD = 0), for Atmos_03 </description>
  </fileheader>
  <!-- NESC check-case planet (CASES.md): a = 6378137 m, 1/f = 298.257223563,
       GM = 3.986004418e14 m^3/s^2, J2 = 1.08262982e-3, omega = 7.292115e-5 rad/s; values in ft, rad/s. -->
  <planet name="NESC WGS-84 Earth">
    <equatorial_radius> 20925646.32546 </equatorial_radius>
    <semiminor_axis> 20855486.59529 </semiminor_axis>
    <rotation_rate> 7.292115E-05 </rotation_rate>
    <GM> 1.407644175720511E+16 </GM>
    <J2> 1.08262982E-03 </J2>
  </planet>
  <metrics>
    <wingarea unit="FT2"> 0.22222 </wingarea>
    <wingspan unit="FT"> 0.33333 </wingspan>
    <chord unit="FT"> 0.66667 </chord>
    <location name="AERORP" unit="IN"> <x> 0.0 </x> <y> 0.0 </y> <z> 0.0 </z> </location>
    <location name="EYEPOINT" unit="IN"> <x> 0.0 </x> <y> 0.0 </y> <z> 0.0 </z> </location>
    <location name="VRP" unit="IN"> <x> 0.0 </x> <y> 0.0 </y> <z> 0.0 </z> </location>
  </metrics>
  <mass_balance>
    <ixx unit="SLUG*FT2"> 0.00189422 </ixx>
    <iyy unit="SLUG*FT2"> 0.006211019 </iyy>
    <izz unit="SLUG*FT2"> 0.007194665 </izz>
    <ixy unit="SLUG*FT2"> 0.0 </ixy>
    <ixz unit="SLUG*FT2"> 0.0 </ixz>
    <iyz unit="SLUG*FT2"> 0.0 </iyz>
    <emptywt unit="SLUG"> 0.155404754 </emptywt>
    <location name="CG" unit="IN"> <x> 0.0 </x> <y> 0.0 </y> <z> 0.0 </z> </location>
  </mass_balance>
  <ground_reactions/>
  <aerodynamics>
    <!-- brick_aero.dml: Clp = Cmq = Cnr = -1 /rad on p b/2V, q c/2V, r b/2V (rates w.r.t. the air
         mass, JSBSim's p/q/r-aero); Clr = Cnp = 0; CD = 0 per the Atmos_03 definition. -->
    <axis name="ROLL">
      <function name="aero/moment/roll-damping">
        <description>Roll damping, Clp = -1 /rad</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>metrics/bw-ft</property>
          <property>aero/bi2vel</property>
          <property>velocities/p-aero-rad_sec</property>
          <value> -1.0 </value>
        </product>
      </function>
    </axis>
    <axis name="PITCH">
      <function name="aero/moment/pitch-damping">
        <description>Pitch damping, Cmq = -1 /rad</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>metrics/cbarw-ft</property>
          <property>aero/ci2vel</property>
          <property>velocities/q-aero-rad_sec</property>
          <value> -1.0 </value>
        </product>
      </function>
    </axis>
    <axis name="YAW">
      <function name="aero/moment/yaw-damping">
        <description>Yaw damping, Cnr = -1 /rad</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>metrics/bw-ft</property>
          <property>aero/bi2vel</property>
          <property>velocities/r-aero-rad_sec</property>
          <value> -1.0 </value>
        </product>
      </function>
    </axis>
  </aerodynamics>
</fdm_config>
