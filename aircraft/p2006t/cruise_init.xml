<?xml version="1.0"?>
<!-- Cruise at 75% power: 145 KTAS at 7000 ft (the certified figure), gear and flaps up.
     alpha is the hand trim (CL 0.284: alpha 0.4 deg with -1 deg elevator); a study trims. -->
<initialize name="cruise_init">
  <vt unit="KTS"> 145.0 </vt>
  <latitude unit="DEG"> 40.85 </latitude>
  <longitude unit="DEG"> 14.28 </longitude>
  <psi unit="DEG"> 90.0 </psi>
  <altitude unit="FT"> 7000.0 </altitude>
  <alpha unit="DEG"> 0.4 </alpha>
  <gamma unit="DEG"> 0.0 </gamma>
  <running> -1 </running>
</initialize>
