<?xml version="1.0" encoding="UTF-8"?>
<runscript name="NESC Atmos_11: F-16 trimmed at 10,013 ft, then 180 s open loop">
  <description>NASA/TM-2015-218675 check case Atmos_11: the NESC F-16 (DAVE-ML aero, prop,
    inertia) trimmed for level flight at 10,013 ft and 565.685 ft/s, then flown open loop for 180 s
    (definition in ../shared/reference/nasa/CASES.md). 10 Hz output with the NESC column names.
    The trimmed stick and throttle (fcs/f16/long-trim, throttle-trim, through F16_control.dml with
    its SAS and autopilot off) default to the F-16 package README's trim; the test trims the deck
    and passes its own with --property and --initfile.</description>
  <use aircraft="f16" initialize="reset_Atmos_11"/>
  <run start="0.0" end="180" dt="0.001">
    <!-- Adams-Bashforth 4 (JSBSim's eAdamsBashforth4 = 5) for all four integrators at 1 kHz:
         JSBSim's own deck reaches 3e-7 deg/s on Atmos_02 with these settings
         (outputs/Atmos_02/README.md), and JSBSim can run this deck unchanged. -->
    <property value="5"> simulation/integrator/rate/rotational </property>
    <property value="5"> simulation/integrator/rate/translational </property>
    <property value="5"> simulation/integrator/position/rotational </property>
    <property value="5"> simulation/integrator/position/translational </property>
  </run>

  <output name="Atmos_11.csv" type="CSV" rate="10">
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
    <property caption="aero_bodyForce_lbf_X"> forces/fbx-aero-lbs </property>
    <property caption="aero_bodyForce_lbf_Y"> forces/fby-aero-lbs </property>
    <property caption="aero_bodyForce_lbf_Z"> forces/fbz-aero-lbs </property>
    <property caption="aero_bodyMoment_ftlbf_L"> moments/l-aero-lbsft </property>
    <property caption="aero_bodyMoment_ftlbf_M"> moments/m-aero-lbsft </property>
    <property caption="aero_bodyMoment_ftlbf_N"> moments/n-aero-lbsft </property>
    <property caption="elevator_deg"> fcs/f16/elevator-deg </property>
    <property caption="throttle_pct"> fcs/f16/throttle-pct </property>
    <property caption="alpha_deg"> aero/alpha-deg </property>
    <property caption="udot"> accelerations/udot-ft_sec2 </property>
    <property caption="wdot"> accelerations/wdot-ft_sec2 </property>
    <property caption="qdot"> accelerations/qdot-rad_sec2 </property>
  </output>
</runscript>
