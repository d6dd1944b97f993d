<?xml version="1.0"?>
<initialize name="ball launch" version="2.0">
  <position frame="ECEF">
    <latitude unit="DEG"> 37.0 </latitude>
    <longitude unit="DEG"> -122.0 </longitude>
    <altitudeMSL unit="FT" dispersion="50" type="gaussian"> 3000.0 </altitudeMSL>
  </position>
  <orientation unit="DEG" frame="LOCAL">
    <roll> 0.0 </roll>
    <pitch> 10.0 </pitch>
    <yaw> 0.0 </yaw>
  </orientation>
  <velocity unit="FT/SEC" frame="LOCAL">
    <x dispersion="20" type="uniform"> 300.0 </x>
    <y> 0.0 </y>
    <z> -50.0 </z>
  </velocity>
</initialize>
