<?xml version="1.0"?>
<!--
  Rotax 912 S3: four-cylinder, four-stroke, liquid/air-cooled boxer with a 2.43:1 propeller
  gearbox (the gear ratio is in the propeller file, as JSBSim expects).
  Published (source material): minmp 18 inHg, maxmp 29.5 inHg, displacement 82.6 in^3,
  4 cycles, bore 3.31 in, stroke 2.4 in, compression 10.5, 95.3 hp, idle 900 rpm, max 5800 rpm.
  Ours: 4 cylinders (the 912's), bsfc 0.45 lb/hp/h (Rotax 912 S operator's manual fuel flow,
  27 l/h at 5800 rpm and 95 hp with 0.72 kg/l fuel), sparkfaildrop as JSBSim's piston files.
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
  <bsfc>                       0.45 </bsfc>
  <maxthrottle>                1.0 </maxthrottle>
  <minthrottle>                0.1 </minthrottle>
  <sparkfaildrop>              0.1 </sparkfaildrop>
</piston_engine>
