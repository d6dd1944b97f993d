<?xml version="1.0"?>
<!-- cruise_init with the right engine (engine[1]) not started: one engine out. <running> 0
     starts engine[0] only (JSBSim's FGInitialCondition); a set-running=0 written before the
     initial conditions would be undone by <running> -1, as in JSBSim. Used with
     fcs/feather-cmd-norm[1]=1 and aircraft/p2006t/trim-oei.xml. -->
<initialize name="cruise_oei_init">
  <vt unit="KTS"> 145.0 </vt>
  <latitude unit="DEG"> 40.85 </latitude>
  <longitude unit="DEG"> 14.28 </longitude>
  <psi unit="DEG"> 90.0 </psi>
  <altitude unit="FT"> 7000.0 </altitude>
  <alpha unit="DEG"> 0.4 </alpha>
  <gamma unit="DEG"> 0.0 </gamma>
  <running> 0 </running>
</initialize>
