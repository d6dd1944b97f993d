<?xml version="1.0"?>
<!--
  Abort capsule impact footprint (issue 6, study 3): release state, month of the reference
  atmosphere, winds and axial force dispersed; descent under drogues and mains to impact
  (campaigns/scripts/abort_capsule.xml). The report draws the impact footprint with its 95%
  ellipse from the impact latitude/longitude metrics.
  Means are the nominal release (aircraft/abort_capsule/release_init.xml), written out.
  Spreads (ours): release altitude 2,000 ft, speed 40 ft/s, flight-path angle 4 deg, heading
  3 deg (an abort anywhere in a short window of the ascent); month uniform over the year;
  wind 20 ft/s per horizontal component (a uniform wind through the descent; a range wind
  profile would be the next step); axial force 5%.
-->
<campaign name="abort-capsule">
  <script root=".." file="campaigns/scripts/abort_capsule.xml"/>
  <runs> 200 </runs>
  <seed> 19690716 </seed>
  <sampler> lhs </sampler>
  <time_limit unit="SEC"> 120 </time_limit>

  <dispersions>
    <dispersion name="release altitude" property="ic/h-sl-ft" unit="FT" distribution="normal" mean="30000" sigma="2000"/>
    <dispersion name="release speed" property="ic/vt-fps" unit="FT/SEC" distribution="normal" mean="850" sigma="40"/>
    <dispersion name="flight-path angle" property="ic/gamma-deg" unit="DEG" distribution="normal" mean="35" sigma="4"/>
    <dispersion name="heading" property="ic/psi-true-deg" unit="DEG" distribution="normal" mean="90" sigma="3"/>
    <dispersion name="month" property="study/month" distribution="discrete" values="1 2 3 4 5 6 7 8 9 10 11 12"/>
    <dispersion name="wind north" property="study/wind-north-fps" unit="FT/SEC" distribution="normal" mean="0" sigma="20"/>
    <dispersion name="wind east" property="study/wind-east-fps" unit="FT/SEC" distribution="normal" mean="0" sigma="20"/>
    <dispersion name="CA factor" property="aero/dispersion/CA" distribution="normal" mean="1" sigma="0.05"/>
  </dispersions>

  <record rate="2">
    <property> position/h-sl-ft </property>
    <property> velocities/vt-fps </property>
    <property> aero/qbar-psf </property>
    <property> accelerations/Nz </property>
    <property> atmosphere/delta-T </property>
    <property> position/lat-geod-deg </property>
    <property> position/long-gc-deg </property>
  </record>

  <metrics>
    <metric name="impact latitude" unit="deg" kind="final"> <property> position/lat-geod-deg </property> </metric>
    <metric name="impact longitude" unit="deg" kind="final"> <property> position/long-gc-deg </property> </metric>
    <metric name="peak load factor" unit="g" kind="max">
      <function>
        <pow>
          <sum>
            <pow> <property> accelerations/Nx </property> <value> 2 </value> </pow>
            <pow> <property> accelerations/Ny </property> <value> 2 </value> </pow>
            <pow> <property> accelerations/Nz </property> <value> 2 </value> </pow>
          </sum>
          <value> 0.5 </value>
        </pow>
      </function>
    </metric>
    <metric name="peak dynamic pressure" unit="psf" kind="max"> <property> aero/qbar-psf </property> </metric>
    <metric name="descent time" unit="s" kind="final"> <property> simulation/sim-time-sec </property> </metric>
    <metric name="impact speed" unit="ft/s" kind="final"> <property> velocities/vt-fps </property> </metric>
  </metrics>

  <criteria>
    <criterion name="reaches the surface" when="end">
      <test> position/h-sl-ft lt 1 </test>
    </criterion>
    <criterion name="load factor below 10 g" when="always">
      <test> accelerations/Nz lt 10 </test>
    </criterion>
  </criteria>
</campaign>
