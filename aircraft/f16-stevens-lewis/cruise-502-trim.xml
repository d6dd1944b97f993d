<?xml version="1.0"?>
<!-- The nominal condition trimmed at start (the initialization file <trim>). -->
<initialize name="cruise-502-trim">
  <latitude unit="DEG"> 0.0 </latitude>
  <longitude unit="DEG"> 0.0 </longitude>
  <altitude unit="FT"> 0.0 </altitude>
  <vt unit="FT/SEC"> 502.0 </vt>
  <psi unit="DEG"> 0.0 </psi>
  <trim> longitudinal </trim>
</initialize>
