<?xml version="1.0"?>
<!--
  Rotax 912 S3: four-cylinder, four-stroke, liquid/air-cooled boxer with a 2.43:1 propeller
  gearbox (the gear ratio is in the propeller file, as JSBSim expects).
  Published (source material): minmp 18 inHg, maxmp 29.5 inHg, displacement 82.6 in^3,
  4 cycles, bore 3.31 in, stroke 2.4 in, compression 10.5, 95.3 hp, idle 900 rpm, max 5800 rpm.
  Ours: 4 cylinders (the 912's), sparkfaildrop as JSBSim's piston files.
  CHANGED: maxhp 98.5 (published 95.3). The Rotax 912 S operator's manual rates the engine at
    73.5 kW (98.6 hp) take-off power at 5800 rpm; the 95.3 hp of the source material is below
    that rating. maxhp is what JSBSim's model gives at full throttle, 5800 rpm, sea level.
  REMOVED: bsfc 0.45 lb/hp/h (from the manual's 27 l/h at 5800 rpm). Given a bsfc, JSBSim's
    piston model takes the power from the fuel flow its air-flow model computes and ignores
    maxhp (this engine then made about 81 hp at full throttle); without it the model
    calibrates its specific fuel consumption so that full throttle at maxrpm gives maxhp.
    The fuel flow (from the air flow) is unchanged by this.
  Mixture: the 912's constant-depression carburettors have no mixture control and hold the
    mixture with altitude; Systems/p2006t_fcs.xml scales fcs/mixture-pos-norm by the
    pressure ratio (JSBSim's full-rich mixture is otherwise set for sea level and the engine
    floods above 9000 ft).
-->
<piston_engine name="Rotax 912 S3">
  <minmp unit="INHG">         18.0 </minmp>
  <maxmp unit="INHG">         29.5 </maxmp>
  <displacement unit="IN3">   82.6 </displacement>
  <bore unit="IN">             3.31 </bore>
  <stroke unit="IN">           2.4 </stroke>
  <cylinders>                  4 </cylinders>
  <compression-ratio>         10.5 </compression-ratio>
  <maxhp>                     98.5 </maxhp>  <!-- published 95.3, see above -->
  <cycles>                     4.0 </cycles>
  <idlerpm>                  900.0 </idlerpm>
  <maxrpm>                  5800.0 </maxrpm>
  <maxthrottle>                1.0 </maxthrottle>
  <minthrottle>                0.1 </minthrottle>
  <sparkfaildrop>              0.1 </sparkfaildrop>
</piston_engine>
