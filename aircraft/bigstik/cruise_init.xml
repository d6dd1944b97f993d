<?xml version="1.0"?>
<!-- Straight and level at 98 ft/s (30 m/s, the neutral-elevator trim speed of the published
     pitch derivatives, see bigstik.xml), 500 ft above a sea-level field. alpha is the hand trim
     (CL 0.114 with 0.75 lb of fuel: alpha 1.54 deg, elevator -7.5 deg); a study trims from here. -->
<initialize name="cruise_init">
  <vt unit="FT/SEC"> 98.0 </vt>
  <latitude unit="DEG"> 37.0 </latitude>
  <longitude unit="DEG"> -122.0 </longitude>
  <psi unit="DEG"> 0.0 </psi>
  <altitude unit="FT"> 500.0 </altitude>
  <alpha unit="DEG"> 1.54 </alpha>
  <gamma unit="DEG"> 0.0 </gamma>
  <running> -1 </running>
</initialize>
