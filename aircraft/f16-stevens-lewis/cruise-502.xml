<?xml version="1.0"?>
<!-- Stevens & Lewis' nominal condition: 502 ft/s at sea level (flat Earth, no gear). -->
<initialize name="cruise-502">
  <latitude unit="DEG"> 0.0 </latitude>
  <longitude unit="DEG"> 0.0 </longitude>
  <altitude unit="FT"> 0.0 </altitude>
  <vt unit="FT/SEC"> 502.0 </vt>
  <psi unit="DEG"> 0.0 </psi>
</initialize>
