<?xml version="1.0"?>
<fdm_config name="Abort capsule" version="2.0" release="ALPHA">
  <fileheader>
    <author>Sortie project</author>
    <filecreationdate>2026-12-16</filecreationdate>
    <version>1</version>
    <description>Crew capsule of Apollo command-module size after a launch abort (escape tower
      gone), falling ballistically heat shield first, with drogue and main parachutes.</description>
    <reference refID="1" author="NASA" title="Apollo Operations Handbook, Command and Service
      Module, Vol. 1 (SM2A-03-Block II): earth landing system" date="1969"/>
    <reference refID="2" author="W. C. Moseley Jr., R. H. Moore, J. E. Hughes"
      title="Stability characteristics of the Apollo command module, NASA TN D-3890" date="1967"/>
    <note>
      Our own model, sized after the Apollo CM (ref. 1): maximum diameter 3.91 m (reference area
      12.0 m^2, reference length the diameter), mass 5560 kg (12,260 lb: the CM at abort with
      the escape tower jettisoned), roll inertia 0.3 m R^2 and pitch/yaw inertia of a cone of
      the CM's height (3.5 m) about its CG, rounded.
      Aerodynamics heat shield forward, valid for total angles of attack below about 30 deg:
      axial force CA(Mach) with the shape of ref. 2's data (subsonic 0.85, transonic peak 1.45
      near Mach 1.3, 1.3 hypersonic), normal force slope 0.3 /rad, static stability
      Cm_alpha = -0.2 /rad about the CG (reference length the diameter), pitch damping
      Cm_q = -0.1; the axial force falls off as cos(alpha) cos(beta) (a stand-in past 30 deg). The CG is on the axis (no trim lift): the vehicle is ballistic.
      The transonic dynamic instability of blunt capsules is not modelled.
      Parachutes (ref. 1 sizes): two 16.5 ft conical-ribbon drogues, CdS 210 ft^2 together,
      opened at 24,000 ft descending; three 83.5 ft ring-sail mains, CdS 11,000 ft^2 together
      (31 ft/s descent at sea level), opened at 10,000 ft. Reefing is represented by ramping
      each canopy's CdS in over its opening time (drogue 2 s, mains 8 s) from the script.
    </note>
  </fileheader>

  <metrics>
    <wingarea unit="M2"> 12.0 </wingarea>
    <wingspan unit="M"> 3.91 </wingspan>
    <chord unit="M"> 3.91 </chord>
    <location name="AERORP" unit="M"> <x> 1.1 </x> <y> 0.0 </y> <z> 0.0 </z> </location>
    <location name="EYEPOINT" unit="M"> <x> 1.5 </x> <y> 0.0 </y> <z> 0.5 </z> </location>
    <location name="VRP" unit="M"> <x> 0.0 </x> <y> 0.0 </y> <z> 0.0 </z> </location>
  </metrics>

  <!-- Structural x runs from the heat shield (x = 0) towards the apex. -->
  <mass_balance>
    <ixx unit="KG*M2"> 6400.0 </ixx>
    <iyy unit="KG*M2"> 5700.0 </iyy>
    <izz unit="KG*M2"> 5700.0 </izz>
    <emptywt unit="KG"> 5560.0 </emptywt>
    <location name="CG" unit="M"> <x> 1.1 </x> <y> 0.0 </y> <z> 0.0 </z> </location>
  </mass_balance>

  <system name="capsule-parachutes">
    <property value="0.0"> systems/chutes/drogue-cmd </property>
    <property value="0.0"> systems/chutes/main-cmd </property>
    <property value="210.0"> systems/chutes/drogue-CdS-sqft </property>
    <property value="11000.0"> systems/chutes/main-CdS-sqft </property>
    <property value="1.0"> aero/dispersion/CA </property>
    <channel name="canopy">
      <fcs_function name="systems/chutes/force-lbs">
        <function>
          <product>
            <property> aero/qbar-psf </property>
            <sum>
              <product>
                <property> systems/chutes/drogue-CdS-sqft </property>
                <property> systems/chutes/drogue-cmd </property>
              </product>
              <product>
                <property> systems/chutes/main-CdS-sqft </property>
                <property> systems/chutes/main-cmd </property>
              </product>
            </sum>
          </product>
        </function>
      </fcs_function>
      <fcs_function name="systems/chutes/inverse-speed">
        <function>
          <quotient> <value> 1.0 </value> <max> <property> velocities/vt-fps </property> <value> 10.0 </value> </max> </quotient>
        </function>
      </fcs_function>
    </channel>
  </system>

  <!-- Riser attachment at the apex (x = 3.2 m); force along the relative wind, opposing it. -->
  <external_reactions>
    <force name="drogue" frame="WIND">
      <function>
        <product>
          <property> aero/qbar-psf </property>
          <property> systems/chutes/drogue-CdS-sqft </property>
          <property> systems/chutes/drogue-cmd </property>
        </product>
      </function>
      <location unit="M"> <x> 3.2 </x> <y> 0.0 </y> <z> 0.0 </z> </location>
      <direction> <x> -1 </x> <y> 0 </y> <z> 0 </z> </direction>
    </force>
    <force name="mains" frame="WIND">
      <function>
        <product>
          <property> aero/qbar-psf </property>
          <property> systems/chutes/main-CdS-sqft </property>
          <property> systems/chutes/main-cmd </property>
        </product>
      </function>
      <location unit="M"> <x> 3.2 </x> <y> 0.0 </y> <z> 0.0 </z> </location>
      <direction> <x> -1 </x> <y> 0 </y> <z> 0 </z> </direction>
    </force>
    <!-- Riser and canopy pitch/yaw damping: a canopy on a riser of effective length L = 20 ft
         crossing the air at q L adds a side force F q L / V at arm L, i.e. a damping moment
         -F L^2 q / V (F the canopy force). Without it the blunt body's negative lift slope
         (CN_alpha - CA < 0) pumps the pendulum swing under the canopy. -->
    <moment name="canopy-damping-pitch" frame="BODY">
      <function>
        <product>
          <value> -400.0 </value>
          <property> systems/chutes/force-lbs </property>
          <property> velocities/q-aero-rad_sec </property>
          <property> systems/chutes/inverse-speed </property>
        </product>
      </function>
      <direction> <x> 0 </x> <y> 1 </y> <z> 0 </z> </direction>
    </moment>
    <moment name="canopy-damping-yaw" frame="BODY">
      <function>
        <product>
          <value> -400.0 </value>
          <property> systems/chutes/force-lbs </property>
          <property> velocities/r-aero-rad_sec </property>
          <property> systems/chutes/inverse-speed </property>
        </product>
      </function>
      <direction> <x> 0 </x> <y> 0 </y> <z> 1 </z> </direction>
    </moment>
  </external_reactions>

  <aerodynamics>
    <axis name="AXIAL">
      <function name="aero/force/axial">
        <product>
          <property> aero/qbar-psf </property>
          <property> metrics/Sw-sqft </property>
          <property> aero/dispersion/CA </property>
          <cos> <property> aero/alpha-rad </property> </cos>
          <cos> <property> aero/beta-rad </property> </cos>
          <table>
            <independentVar lookup="row">velocities/mach</independentVar>
            <tableData>
               0.0  0.85
               0.6  0.95
               0.9  1.10
               1.2  1.40
               1.5  1.45
               2.0  1.45
               3.0  1.40
               5.0  1.35
              10.0  1.30
            </tableData>
          </table>
        </product>
      </function>
    </axis>
    <axis name="SIDE">
      <function name="aero/force/side">
        <product>
          <property> aero/qbar-psf </property>
          <property> metrics/Sw-sqft </property>
          <value> -0.3 </value>
          <sin> <property> aero/beta-rad </property> </sin>
        </product>
      </function>
    </axis>
    <axis name="NORMAL">
      <function name="aero/force/normal">
        <product>
          <property> aero/qbar-psf </property>
          <property> metrics/Sw-sqft </property>
          <value> 0.3 </value>
          <sin> <property> aero/alpha-rad </property> </sin>
        </product>
      </function>
    </axis>
    <axis name="ROLL">
      <function name="aero/moment/roll">
        <product>
          <property> aero/qbar-psf </property>
          <property> metrics/Sw-sqft </property>
          <property> metrics/bw-ft </property>
          <value> -0.01 </value>
          <property> velocities/p-aero-rad_sec </property>
          <property> aero/bi2vel </property>
        </product>
      </function>
    </axis>
    <axis name="PITCH">
      <function name="aero/moment/pitch">
        <product>
          <property> aero/qbar-psf </property>
          <property> metrics/Sw-sqft </property>
          <property> metrics/cbarw-ft </property>
          <sum>
            <product> <value> -0.2 </value> <sin> <property> aero/alpha-rad </property> </sin> </product>
            <product>
              <value> -0.1 </value>
              <property> velocities/q-aero-rad_sec </property>
              <property> aero/ci2vel </property>
            </product>
          </sum>
        </product>
      </function>
    </axis>
    <axis name="YAW">
      <function name="aero/moment/yaw">
        <product>
          <property> aero/qbar-psf </property>
          <property> metrics/Sw-sqft </property>
          <property> metrics/bw-ft </property>
          <sum>
            <product> <value> 0.2 </value> <sin> <property> aero/beta-rad </property> </sin> </product>
            <product>
              <value> -0.1 </value>
              <property> velocities/r-aero-rad_sec </property>
              <property> aero/bi2vel </property>
            </product>
          </sum>
        </product>
      </function>
    </axis>
  </aerodynamics>
</fdm_config>
