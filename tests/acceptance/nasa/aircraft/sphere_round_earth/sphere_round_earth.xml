<?xml version="1.0"?>
<!-- NESC sphere, CD = 0.1, over a round non-rotating Earth, for Atmos_04 -->
<fdm_config name="sphere_round_earth" version="2.0" release="BETA">
  <fileheader>
    <author> Sortie </author>
    <description> NESC sphere, CD = 0.1, over a round non-rotating Earth, for Atmos_04 </description>
  </fileheader>
  <!-- NESC Atmos_04: spherical, non-rotating Earth, R = 20,902,255.199 ft, J2 = 0, 1/R^2 gravitation.
       GM = 1.40764426563e16 ft^3/s^2 reproduces the t=0 gravity of SIM 04, 05 and 06
       (32.1263120705 ft/s^2 at 30,000 ft, agreeing to 1e-11). The script selects
       simulation/gravity-model = 0 (JSBSim's standard, GM/r^2 radial). -->
  <planet name="NESC round non-rotating Earth">
    <equatorial_radius> 20902255.199 </equatorial_radius>
    <semiminor_axis> 20902255.199 </semiminor_axis>
    <rotation_rate> 0.0 </rotation_rate>
    <GM> 1.40764426563E+16 </GM>
    <J2> 0.0 </J2>
  </planet>
  <metrics>
    <wingarea unit="FT2"> 0.1963495 </wingarea>
    <wingspan unit="FT"> 0.5 </wingspan>
    <chord unit="FT"> 0.5 </chord>
    <location name="AERORP" unit="IN"> <x> 0.0 </x> <y> 0.0 </y> <z> 0.0 </z> </location>
    <location name="EYEPOINT" unit="IN"> <x> 0.0 </x> <y> 0.0 </y> <z> 0.0 </z> </location>
    <location name="VRP" unit="IN"> <x> 0.0 </x> <y> 0.0 </y> <z> 0.0 </z> </location>
  </metrics>
  <mass_balance>
    <ixx unit="SLUG*FT2"> 3.6 </ixx>
    <iyy unit="SLUG*FT2"> 3.6 </iyy>
    <izz unit="SLUG*FT2"> 3.6 </izz>
    <ixy unit="SLUG*FT2"> 0.0 </ixy>
    <ixz unit="SLUG*FT2"> 0.0 </ixz>
    <iyz unit="SLUG*FT2"> 0.0 </iyz>
    <emptywt unit="SLUG"> 1.0 </emptywt>
    <location name="CG" unit="IN"> <x> 0.0 </x> <y> 0.0 </y> <z> 0.0 </z> </location>
  </mass_balance>
  <ground_reactions/>
  <aerodynamics>
    <axis name="DRAG">
      <function name="aero/force/drag">
        <description>Drag, CD = 0.1 on S (cannonball_aero.dml), along the air-relative velocity</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <value> 0.1 </value>
        </product>
      </function>
    </axis>
  </aerodynamics>
</fdm_config>
