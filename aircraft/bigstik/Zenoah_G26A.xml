<?xml version="1.0"?>
<!--
  Zenoah G-26A: single-cylinder air-cooled two-stroke (the G26 brush-cutter engine converted for
  R/C aircraft), as fitted to the Giant Big Stik in the source material.

  Sources and choices (ours; the published Big Stik data names the engine but gives no figures):
  - displacement 25.4 cm^3 = 1.55 in^3 (Zenoah G26 designation; bore 34 mm, stroke 28 mm).
  - power: JSBSim's own data tree models this engine (engine/Zenoah_G-26A.xml, as an electric
    stand-in) with 2207 W = 2.96 hp; we keep that maximum power.
  - 2 cycles (two-stroke), idle 2000 rpm and maximum 10000 rpm: the range R/C users quote for
    the G26 on 16-18 in propellers.
  - manifold pressure range: a carburetted, unthrottled-at-full engine; 8 to 29.9 inHg, as in
    JSBSim's small piston files (minmp idle, maxmp ambient at sea level).
  - bore, stroke and cylinders must be given: JSBSim's piston model otherwise takes a 4-cylinder
    aero engine's (5.125 x 4.375 in), whose piston speed and friction would swamp a 25 cm^3
    engine at 10000 rpm. Compression ratio 7.5: usual for small two-strokes (ours).
  - no <bsfc>: given one, JSBSim's piston model takes the power from the fuel flow (its air
    flow is a four-stroke's, half a two-stroke's), and the 0.8 lb/hp/hr of small carburetted
    two-strokes gave 1.9 hp less friction: the engine stopped at the 4000 rpm start. Without it
    the model calibrates its indicated specific fuel consumption so that full throttle at
    10000 rpm at sea level gives maxhp.
  - static friction 0.02 hp: JSBSim's default, 1.5 hp, is sized for its default 200 hp engine
    (0.75%); at 1.5 hp it took half this engine's power at any rpm and the engine would not
    run. Scaled by power: 0.0075 x 2.96 hp = 0.022 hp.
-->
<piston_engine name="Zenoah G-26A">
  <minmp unit="INHG">          8.0 </minmp>
  <maxmp unit="INHG">         29.9 </maxmp>
  <displacement unit="IN3">   1.55 </displacement>
  <bore unit="IN">            1.34 </bore>
  <stroke unit="IN">          1.10 </stroke>
  <cylinders>                  1 </cylinders>
  <compression-ratio>          7.5 </compression-ratio>
  <maxhp>                     2.96 </maxhp>
  <cycles>                     2.0 </cycles>
  <idlerpm>                 2000.0 </idlerpm>
  <maxrpm>                 10000.0 </maxrpm>
  <static-friction unit="HP">  0.02 </static-friction>
  <maxthrottle>                1.0 </maxthrottle>
  <minthrottle>                0.1 </minthrottle>
  <sparkfaildrop>              0.1 </sparkfaildrop>
</piston_engine>
