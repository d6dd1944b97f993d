<?xml version="1.0"?>
<!-- Atmos_09: sea level, V_NED = (0, 1000, -1000) ft/s, heading 90 deg, zero rate relative to Earth. -->
<initialize name="NESC Atmos_09" version="2.0">
  <position frame="ECEF">
    <latitude unit="DEG"> 0.0 </latitude>
    <longitude unit="DEG"> 0.0 </longitude>
    <altitudeMSL unit="FT"> 0.0 </altitudeMSL>
  </position>
  <orientation unit="DEG" frame="LOCAL">
    <roll> 0.0 </roll>
    <pitch> 0.0 </pitch>
    <yaw> 90.0 </yaw>
  </orientation>
  <velocity unit="FT/SEC" frame="LOCAL">
    <x> 0.0 </x>
    <y> 1000.0 </y>
    <z> -1000.0 </z>
  </velocity>
  <attitude_rate unit="DEG/SEC" frame="BODY">
    <x> 0.0 </x>
    <y> 0.0 </y>
    <z> 0.0 </z>
  </attitude_rate>
</initialize>
