<?xml version="1.0" encoding="UTF-8"?>
<runscript name="NESC Atmos_04: sphere over a round non-rotating Earth: 1/R^2 gravitation">
  <description>NASA/TM-2015-218675 check case Atmos_04: sphere over a round non-rotating Earth: 1/R^2 gravitation (definition in
    ../shared/reference/nasa/CASES.md). 30 s, 10 Hz output with the NESC column names.</description>
  <use aircraft="sphere_round_earth" initialize="reset_Atmos_04"/>
  <run start="0.0" end="30" dt="0.001">
    <!-- Adams-Bashforth 4 (JSBSim's eAdamsBashforth4 = 5) for all four integrators at 1 kHz:
         JSBSim's own deck reaches 3e-7 deg/s on Atmos_02 with these settings
         (outputs/Atmos_02/README.md), and JSBSim can run this deck unchanged. -->
    <property value="5"> simulation/integrator/rate/rotational </property>
    <property value="5"> simulation/integrator/rate/translational </property>
    <property value="5"> simulation/integrator/position/rotational </property>
    <property value="5"> simulation/integrator/position/translational </property>
    <!-- JSBSim's standard gravity model: GM/r^2, radial. -->
    <property value="0"> simulation/gravity-model </property>
  </run>

  <output name="Atmos_04.csv" type="CSV" rate="10">
    <function name="convert-heading-deg-To-Yaw" type="template">
      <difference>
        <fmod>
          <sum>
            <property> # </property>
            <value> 180.0 </value>
          </sum>
          <value> 360.0 </value>
        </fmod>
        <value> 180 </value>
      </difference>
    </function>

    <function name="convert-rad-To-deg" type="template">
      <product>
        <property> # </property>
        <quotient>
          <value> 180.0 </value>
          <pi/>
        </quotient>
      </product>
    </function>

    <property caption="gePosition_ft_X"> position/ecef-x-ft </property>
    <property caption="gePosition_ft_Y"> position/ecef-y-ft </property>
    <property caption="gePosition_ft_Z"> position/ecef-z-ft </property>
    <property caption="altitudeMsl_ft"> position/h-sl-ft </property>
    <property caption="longitude_deg"> position/long-gc-deg </property>
    <property caption="latitude_deg"> position/lat-geod-deg </property>
    <property caption="eulerAngle_deg_Yaw" apply="convert-heading-deg-To-Yaw"> attitude/psi-deg </property>
    <property caption="eulerAngle_deg_Pitch"> attitude/theta-deg </property>
    <property caption="eulerAngle_deg_Roll"> attitude/phi-deg </property>
    <property caption="bodyAngularRateWrtEi_deg_s_Roll" apply="convert-rad-To-deg"> velocities/pi-rad_sec </property>
    <property caption="bodyAngularRateWrtEi_deg_s_Pitch" apply="convert-rad-To-deg"> velocities/qi-rad_sec </property>
    <property caption="bodyAngularRateWrtEi_deg_s_Yaw" apply="convert-rad-To-deg"> velocities/ri-rad_sec </property>
    <property caption="localGravity_ft_s2"> accelerations/gravity-ft_sec2 </property>
    <property caption="feVelocity_ft_s_X"> velocities/v-north-fps </property>
    <property caption="feVelocity_ft_s_Y"> velocities/v-east-fps </property>
    <property caption="feVelocity_ft_s_Z"> velocities/v-down-fps </property>
    <property caption="speedOfSound_ft_s"> atmosphere/a-fps </property>
    <property caption="airDensity_slug_ft3"> atmosphere/rho-slugs_ft3 </property>
    <property caption="ambientPressure_lbf_ft2"> atmosphere/P-psf </property>
    <property caption="ambientTemperature_dgR"> atmosphere/T-R </property>
    <property caption="dynamicPressure_lbf_ft2"> aero/qbar-psf </property>
    <property caption="mach"> velocities/mach </property>
  </output>
</runscript>
