<?xml version="1.0" encoding="UTF-8"?>
<runscript name="NESC Atmos_13p1: F-16 subsonic altitude change with the F16_control autopilot">
  <description>NASA/TM-2015-218675 check case Atmos_13p1: the NESC F-16 from the Atmos_11 trim
    with F16_control.dml's autopilot (and so its SAS) engaged from t = 0, holding the trim altitude
    and airspeed (fcs/f16/keas-cmd, set by the test to the trimmed KEAS) and heading 45 deg; at
    t = 5 s a +100 ft altitude command. 20 s, 10 Hz output with the NESC column names (pitch
    relative to the geodetic horizon, as NESC's). The test passes the trim with --property and
    --initfile, as for Atmos_11.</description>
  <use aircraft="f16" initialize="reset_Atmos_11"/>
  <run start="0.0" end="20" dt="0.001">
    <!-- Adams-Bashforth 4 (JSBSim's eAdamsBashforth4 = 5) for all four integrators at 1 kHz:
         JSBSim's own deck reaches 3e-7 deg/s on Atmos_02 with these settings
         (outputs/Atmos_02/README.md), and JSBSim can run this deck unchanged. -->
    <property value="5"> simulation/integrator/rate/rotational </property>
    <property value="5"> simulation/integrator/rate/translational </property>
    <property value="5"> simulation/integrator/position/rotational </property>
    <property value="5"> simulation/integrator/position/translational </property>
    <property value="1"> fcs/f16/sas-on </property>
    <property value="1"> fcs/f16/ap-on </property>
    <event name="command step">
      <condition> simulation/sim-time-sec ge 5.0 </condition>
      <set name="fcs/f16/altitude-cmd-ft" value="100" type="FG_DELTA"/>
      <notify/>
    </event>
  </run>

  <output name="Atmos_13p1.csv" type="CSV" rate="10">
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
    <property caption="eulerAngle_deg_Pitch"> fcs/f16/theta-geod-deg </property>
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
    <property caption="keas"> velocities/ve-kts </property>
    <property caption="altitude_cmd_ft"> fcs/f16/altitude-cmd-ft </property>
    <property caption="keas_cmd"> fcs/f16/keas-cmd </property>
    <property caption="udot"> accelerations/udot-ft_sec2 </property>
    <property caption="wdot"> accelerations/wdot-ft_sec2 </property>
    <property caption="qdot"> accelerations/qdot-rad_sec2 </property>
  </output>
</runscript>
