<?xml version="1.0"?>
<!-- Atmos_11: 36.01916667 N, -75.67444444 E (geodetic), 10,013 ft, V_NED = (400, 400, 0) ft/s,
     heading 45 deg, wings level. Pitch 2.63872639635 deg is SIM 04's trimmed value at t = 0; the
     Earth-relative body rates of the NESC trim are 0 (SIM 04's inertial rates at t = 0 are
     omega_E expressed in body axes). -->
<initialize name="NESC Atmos_11" version="2.0">
  <position frame="ECEF">
    <latitude unit="DEG" type="geodetic"> 36.01916667 </latitude>
    <longitude unit="DEG"> -75.67444444 </longitude>
    <altitudeMSL unit="FT"> 10013.0 </altitudeMSL>
  </position>
  <orientation unit="DEG" frame="LOCAL">
    <roll> 0.0 </roll>
    <pitch> 2.63872639635 </pitch>
    <yaw> 45.0 </yaw>
  </orientation>
  <velocity unit="FT/SEC" frame="LOCAL">
    <x> 400.0 </x>
    <y> 400.0 </y>
    <z> 0.0 </z>
  </velocity>
  <attitude_rate unit="DEG/SEC" frame="BODY">
    <x> 0.0 </x>
    <y> 0.0 </y>
    <z> 0.0 </z>
  </attitude_rate>
</initialize>
