<?xml version="1.0"?>
<!-- NESC sphere (cannonball_*.dml) with CD = 0, for Atmos_01 (gravitation only) -->
<fdm_config name="sphere_cd0" version="2.0" release="BETA">
  <fileheader>
    <author> Sortie </author>
    <description> NESC sphere (cannonball_*.dml) with CD = 0, for Atmos_01 (gravitation only) </description>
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
  <aerodynamics/>
</fdm_config>
