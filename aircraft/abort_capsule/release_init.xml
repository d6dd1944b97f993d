<?xml version="1.0"?>
<!-- Nominal release after an ascent abort off Cape Canaveral: 30,000 ft, 850 ft/s, climbing at
     35 deg, heading 90 (down range east). A study disperses these. -->
<initialize name="release_init">
  <latitude unit="DEG"> 28.60 </latitude>
  <longitude unit="DEG"> -80.40 </longitude>
  <altitude unit="FT"> 30000.0 </altitude>
  <vt unit="FT/SEC"> 850.0 </vt>
  <gamma unit="DEG"> 35.0 </gamma>
  <theta unit="DEG"> 35.0 </theta>
  <psi unit="DEG"> 90.0 </psi>
  <alpha unit="DEG"> 0.0 </alpha>
</initialize>
