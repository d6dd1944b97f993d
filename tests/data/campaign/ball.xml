<?xml version="1.0"?>
<!-- Campaign used by the campaign acceptance tests (tests/acceptance/test_campaign_*.cpp). -->
<campaign name="ball">
  <script root="." file="scripts/ball.xml"/>
  <runs>24</runs>
  <seed>20261216</seed>
  <sampler>lhs</sampler>
  <time_limit>60</time_limit>
  <dispersions>
    <dispersion name="heading" property="ic/psi-true-deg" distribution="normal" mean="0" sigma="5" unit="DEG"/>
    <dispersion name="wind" property="ic/vw-mag-fps" distribution="truncated_normal" mean="10" sigma="5" min="0" max="25" unit="FT/SEC"/>
    <dispersion name="pitch" property="ic/theta-deg" distribution="uniform" min="5" max="15" unit="DEG"/>
    <dispersion name="dT" property="atmosphere/delta-T" distribution="discrete" values="-10 0 10" weights="1 2 1" unit="R"/>
    <correlation names="heading wind">
      1.0 0.6
      0.6 1.0
    </correlation>
  </dispersions>
  <record rate="120">
    <property>position/h-sl-ft</property>
    <property>velocities/vt-fps</property>
    <property>velocities/p-rad_sec</property>
  </record>
  <metrics>
    <metric name="h_final" kind="final" unit="FT"><property>position/h-sl-ft</property></metric>
    <metric name="h_max" kind="max" unit="FT"><property>position/h-sl-ft</property></metric>
    <metric name="vt_min" kind="min" unit="FT/SEC"><property>velocities/vt-fps</property></metric>
    <metric name="t_apogee" kind="time_of_event">
      <event><test> velocities/v-down-fps ge 0 </test></event>
    </metric>
    <metric name="vt_at_apogee" kind="at_event" unit="FT/SEC">
      <function><product><property>velocities/vt-fps</property><value>1</value></product></function>
      <event><test> velocities/v-down-fps ge 0 </test></event>
    </metric>
  </metrics>
  <criteria>
    <criterion name="stays up" when="end"><test> position/h-sl-ft gt 2700 </test></criterion>
  </criteria>
</campaign>
