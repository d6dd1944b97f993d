<?xml version="1.0"?>
<!--
  Rotax 912 S3: four-cylinder, four-stroke, liquid/air-cooled boxer with a 2.43:1 propeller
  gearbox (the gear ratio is in the propeller file, as JSBSim expects).
  Published (source material): minmp 18 inHg, maxmp 29.5 inHg, displacement 82.6 in^3,
  4 cycles, bore 3.31 in, stroke 2.4 in, compression 10.5, 95.3 hp, idle 900 rpm, max 5800 rpm.
  Ours: 4 cylinders (the 912's), sparkfaildrop as JSBSim's piston files.
  maxhp is the published 95.3 hp. (It was 98.5 for a while, the Rotax 912 S take-off rating of
    73.5 kW, to help the climb figures; more power only widens the gap between the two climb
    figures, see campaigns/p2006t_feasibility.py, so the published figure is back.) FGPiston
    calibrates its specific fuel consumption from maxhp with an approximate air flow: full
    throttle at sea level, 80 KTAS, gives 93.7 hp at 5800 rpm and 90.0 hp at 5516 rpm.
  REMOVED: bsfc 0.45 lb/hp/h (from the manual's 27 l/h at 5800 rpm). Given a bsfc, JSBSim's
    piston model takes the power from the fuel flow its air-flow model computes and ignores
    maxhp (this engine then made about 81 hp at full throttle); without it the model
    calibrates its specific fuel consumption from maxhp as above.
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
  <maxhp>                     95.3 </maxhp>
  <cycles>                     4.0 </cycles>
  <idlerpm>                  900.0 </idlerpm>
  <maxrpm>                  5800.0 </maxrpm>
  <maxthrottle>                1.0 </maxthrottle>
  <minthrottle>                0.1 </minthrottle>
  <sparkfaildrop>              0.1 </sparkfaildrop>
</piston_engine>
