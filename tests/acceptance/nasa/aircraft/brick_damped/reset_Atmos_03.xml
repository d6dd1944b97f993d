<?xml version="1.0"?>
<!-- Atmos_03: as Atmos_02. Earth-relative body rates: inertial rates minus omega_E = 0.004178074132240 deg/s, which lies along
     body x (north) at lat 0 with zero Euler angles. -->
<initialize name="NESC Atmos_03" version="2.0">
  <position frame="ECEF">
    <latitude unit="DEG"> 0.0 </latitude>
    <longitude unit="DEG"> 0.0 </longitude>
    <altitudeMSL unit="FT"> 30000.0 </altitudeMSL>
  </position>
  <orientation unit="DEG" frame="LOCAL">
    <roll> 0.0 </roll>
    <pitch> 0.0 </pitch>
    <yaw> 0.0 </yaw>
  </orientation>
  <velocity unit="FT/SEC" frame="LOCAL">
    <x> 0.0 </x>
    <y> 0.0 </y>
    <z> 0.0 </z>
  </velocity>
  <attitude_rate unit="DEG/SEC" frame="BODY">
    <x> 9.995821925867759 </x>
    <y> 20.0 </y>
    <z> 30.0 </z>
  </attitude_rate>
</initialize>
