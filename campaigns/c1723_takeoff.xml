<?xml version="1.0"?>
<!-- The c172x takeoff and climb (JSBSim's scripts/c1723.xml) under dispersed weather and loading:
     the benchmark campaign of issue 5. The JSBSim root is ../shared/reference/jsbsim beside the
     checkout (read in place). -->
<campaign name="c1723_takeoff">
  <script root="../../shared/reference/jsbsim" file="scripts/c1723.xml"/>
  <runs>200</runs>
  <seed>1723</seed>
  <sampler>lhs</sampler>
  <time_limit>120</time_limit>
  <dispersions>
    <dispersion name="heading" property="ic/psi-true-deg" distribution="normal" sigma="2" reference="offset" unit="DEG"/>
    <dispersion name="wind" property="ic/vw-mag-fps" distribution="truncated_normal" mean="5" sigma="5" min="0" max="20" unit="FT/SEC"/>
    <dispersion name="wind_dir" property="ic/vw-dir-deg" distribution="uniform" min="0" max="360" unit="DEG"/>
    <dispersion name="dT" property="atmosphere/delta-T" distribution="normal" mean="0" sigma="9" unit="R"/>
  </dispersions>
  <record rate="10">
    <property>position/h-agl-ft</property>
    <property>velocities/vc-kts</property>
    <property>attitude/theta-deg</property>
  </record>
  <metrics>
    <metric name="h_agl_final" kind="final" unit="FT"><property>position/h-agl-ft</property></metric>
    <metric name="h_agl_max" kind="max" unit="FT"><property>position/h-agl-ft</property></metric>
    <metric name="vc_max" kind="max" unit="KTS"><property>velocities/vc-kts</property></metric>
    <metric name="t_liftoff" kind="time_of_event">
      <event><test> position/h-agl-ft gt 10 </test></event>
    </metric>
  </metrics>
</campaign>
