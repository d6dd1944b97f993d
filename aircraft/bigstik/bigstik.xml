<?xml version="1.0"?>
<fdm_config name="Giant Big Stik" version="2.0" release="ALPHA">
  <fileheader>
    <author>Sortie project</author>
    <filecreationdate>2026-12-16</filecreationdate>
    <version>1</version>
    <description>GreatPlanes Giant Big Stik: aerobatic R/C airplane (13 lb, 6.7 ft span, Zenoah
      G-26A two-stroke), modelled as a UAV for sense-and-avoid studies.</description>
    <reference refID="1" author="Sortie issue 6 (source material of this project)"
      title="Giant Big Stik published metrics, mass properties and stability derivatives"
      date="2026"/>
    <note>
      Published values are used as given except where marked REPLACED; each replacement keeps
      the published value beside it and says why. Engine, propeller, landing gear and the FCS
      are ours (the source material gives none); their files state their sources.
      Sign conventions: JSBSim's (fcs/elevator-pos-rad positive trailing edge down,
      fcs/aileron-pos-rad positive for a right roll, fcs/rudder-pos-rad positive trailing
      edge left). The published lateral derivatives use delta_a positive for a LEFT roll
      (Cl_da = -0.2, with adverse Cn_da = +0.0108), so the aerodynamics use
      delta_a = -fcs/aileron-pos-rad.
      Dispersion hooks: every coefficient group is multiplied by a factor in
      aero/dispersion/* (1 by default), and PAYLOAD is a point mass of 0 lb at the CG whose
      weight and location a study may change.
    </note>
  </fileheader>

  <metrics>
    <wingarea unit="FT2"> 10.538 </wingarea>
    <wingspan unit="FT"> 6.709 </wingspan>
    <chord unit="FT"> 1.148 </chord>
    <htailarea unit="FT2"> 1.69 </htailarea>
    <htailarm unit="FT"> 2.36 </htailarm>
    <vtailarea unit="FT2"> 1.05 </vtailarea>
    <vtailarm unit="FT"> 2.27 </vtailarm>
    <!-- REPLACED: published AERORP (18.4961, 0, 2.5591) in. JSBSim applies the aerodynamic
         moment coefficients about AERORP and transfers the forces to the CG. The published
         pitch derivatives trim with neutral elevator at CL = Cm0 CL_alpha / -Cm_alpha = 0.102
         (100 ft/s at sea level, the type's cruise) only if they are taken about the CG, as
         stability derivatives normally are; applied at the published AERORP (4.0 in behind
         and 2.6 in above the CG) they would add -0.29 CL to Cm, and trim at 100 ft/s would
         need -13 deg of elevator. So AERORP is put at the nominal CG; moving the CG in a study
         then moves it relative to AERORP with the correct moment change. -->
    <location name="AERORP" unit="IN">
      <x> 14.4881 </x>
      <y> 0.0 </y>
      <z> 0.0 </z>
    </location>
    <location name="EYEPOINT" unit="IN">
      <x> 7.09 </x>
      <y> -18.0 </y>
      <z> 45.0 </z>
    </location>
    <location name="VRP" unit="IN">
      <x> 0.0 </x>
      <y> 0.0 </y>
      <z> 0.0 </z>
    </location>
  </metrics>

  <!-- dispersion= is JSBSim's model-dispersion attribute (applied only when a campaign, or
       JSBSim with JSBSIM_DISPERSE, asks): inertias 5% (1 sigma), weight 0.3 lb (fuel load and
       build variation), CG 0.3 in (2% MAC) along x. -->
  <mass_balance>
    <ixx unit="SLUG*FT2" dispersion="0.0152" type="gaussian"> 0.3046 </ixx>
    <iyy unit="SLUG*FT2" dispersion="0.0238" type="gaussian"> 0.4752 </iyy>
    <izz unit="SLUG*FT2" dispersion="0.0352" type="gaussian"> 0.7036 </izz>
    <ixz unit="SLUG*FT2"> 0.0951 </ixz>
    <ixy unit="SLUG*FT2"> 0.0 </ixy>
    <iyz unit="SLUG*FT2"> 0.0 </iyz>
    <emptywt unit="LBS" dispersion="0.3" type="gaussian"> 13.0 </emptywt>
    <location name="CG" unit="IN">
      <x dispersion="0.3" type="gaussian"> 14.4881 </x>
      <y> 0.0 </y>
      <z> 0.0 </z>
    </location>
    <pointmass name="PAYLOAD">
      <weight unit="LBS"> 0.0 </weight>
      <location unit="IN">
        <x> 14.4881 </x>
        <y> 0.0 </y>
        <z> 0.0 </z>
      </location>
    </pointmass>
  </mass_balance>

  <!-- Taildragger gear (ours). Origin of the structural frame at the firewall, x aft, z up.
       Mains 4 in ahead of the CG and 10 in below it, tail wheel 52 in aft: static loads
       5.9 lb per main, 1.25 lb on the tail wheel. Springs give about 0.5 in (mains) and 0.25 in
       (tail) of static compression; dampers about 0.6 of critical (2 sqrt(k m)). -->
  <ground_reactions>
    <contact type="BOGEY" name="LEFT_MAIN">
      <location unit="IN"> <x> 10.5 </x> <y> -7.0 </y> <z> -10.0 </z> </location>
      <static_friction> 0.8 </static_friction>
      <dynamic_friction> 0.5 </dynamic_friction>
      <rolling_friction> 0.05 </rolling_friction>
      <spring_coeff unit="LBS/FT"> 150.0 </spring_coeff>
      <damping_coeff unit="LBS/FT/SEC"> 6.0 </damping_coeff>
      <damping_coeff_rebound unit="LBS/FT/SEC"> 12.0 </damping_coeff_rebound>
      <max_steer unit="DEG"> 0.0 </max_steer>
      <brake_group> NONE </brake_group>
      <retractable> 0 </retractable>
    </contact>
    <contact type="BOGEY" name="RIGHT_MAIN">
      <location unit="IN"> <x> 10.5 </x> <y> 7.0 </y> <z> -10.0 </z> </location>
      <static_friction> 0.8 </static_friction>
      <dynamic_friction> 0.5 </dynamic_friction>
      <rolling_friction> 0.05 </rolling_friction>
      <spring_coeff unit="LBS/FT"> 150.0 </spring_coeff>
      <damping_coeff unit="LBS/FT/SEC"> 6.0 </damping_coeff>
      <damping_coeff_rebound unit="LBS/FT/SEC"> 12.0 </damping_coeff_rebound>
      <max_steer unit="DEG"> 0.0 </max_steer>
      <brake_group> NONE </brake_group>
      <retractable> 0 </retractable>
    </contact>
    <contact type="BOGEY" name="TAIL_WHEEL">
      <location unit="IN"> <x> 52.0 </x> <y> 0.0 </y> <z> -4.5 </z> </location>
      <static_friction> 0.8 </static_friction>
      <dynamic_friction> 0.5 </dynamic_friction>
      <rolling_friction> 0.05 </rolling_friction>
      <spring_coeff unit="LBS/FT"> 60.0 </spring_coeff>
      <damping_coeff unit="LBS/FT/SEC"> 2.0 </damping_coeff>
      <damping_coeff_rebound unit="LBS/FT/SEC"> 4.0 </damping_coeff_rebound>
      <max_steer unit="DEG"> 30.0 </max_steer>
      <brake_group> NONE </brake_group>
      <retractable> 0 </retractable>
    </contact>
    <contact type="STRUCTURE" name="LEFT_WING_TIP">
      <location unit="IN"> <x> 18.5 </x> <y> -40.25 </y> <z> 2.6 </z> </location>
      <static_friction> 0.2 </static_friction>
      <dynamic_friction> 0.2 </dynamic_friction>
      <spring_coeff unit="LBS/FT"> 500.0 </spring_coeff>
      <damping_coeff unit="LBS/FT/SEC"> 20.0 </damping_coeff>
    </contact>
    <contact type="STRUCTURE" name="RIGHT_WING_TIP">
      <location unit="IN"> <x> 18.5 </x> <y> 40.25 </y> <z> 2.6 </z> </location>
      <static_friction> 0.2 </static_friction>
      <dynamic_friction> 0.2 </dynamic_friction>
      <spring_coeff unit="LBS/FT"> 500.0 </spring_coeff>
      <damping_coeff unit="LBS/FT/SEC"> 20.0 </damping_coeff>
    </contact>
    <contact type="STRUCTURE" name="SPINNER">
      <location unit="IN"> <x> -4.0 </x> <y> 0.0 </y> <z> 0.0 </z> </location>
      <static_friction> 0.2 </static_friction>
      <dynamic_friction> 0.2 </dynamic_friction>
      <spring_coeff unit="LBS/FT"> 500.0 </spring_coeff>
      <damping_coeff unit="LBS/FT/SEC"> 20.0 </damping_coeff>
    </contact>
  </ground_reactions>

  <propulsion>
    <engine file="Zenoah_G26A">
      <feed> 0 </feed>
      <thruster file="prop_16x8">
        <location unit="IN"> <x> -4.0 </x> <y> 0.0 </y> <z> 0.0 </z> </location>
        <orient unit="DEG"> <roll> 0 </roll> <pitch> 0 </pitch> <yaw> 0 </yaw> </orient>
        <sense> 1 </sense>
      </thruster>
    </engine>
    <!-- 16 oz (US) tank of 25:1 petrol/oil, 0.75 lb of fuel; at the CG as in the kit plan. -->
    <tank type="FUEL">
      <location unit="IN"> <x> 14.4881 </x> <y> 0.0 </y> <z> 0.0 </z> </location>
      <capacity unit="LBS"> 0.75 </capacity>
      <contents unit="LBS"> 0.75 </contents>
    </tank>
  </propulsion>

  <system file="bigstik_fcs"/>

  <aerodynamics>
    <!-- Total lift coefficient, reused by the induced drag. The published model is linear
         (CL0 0.0, CL_alpha 5.32 /rad); the stall above 12 deg (symmetric airfoil, CLmax 1.18
         at 14 deg, flat-plate behaviour past 30 deg) is ours so that dispersed runs which
         depart stay physical. -->
    <function name="aero/bigstik/CL-basic">
      <table>
        <independentVar lookup="row">aero/alpha-rad</independentVar>
        <tableData>
          -1.5708  0.000
          -0.7854 -0.850
          -0.5236 -0.750
          -0.3491 -0.850
          -0.2793 -1.100
          -0.2443 -1.180
          -0.2094 -1.114
           0.0000  0.000
           0.2094  1.114
           0.2443  1.180
           0.2793  1.100
           0.3491  0.850
           0.5236  0.750
           0.7854  0.850
           1.5708  0.000
        </tableData>
      </table>
    </function>

    <function name="aero/bigstik/CL">
      <product>
        <property> aero/dispersion/CL </property>
        <sum>
          <property> aero/bigstik/CL-basic </property>
          <!-- REPLACED: published CL_de = -5.0 /rad. That would make the elevator produce 94%
               of the wing's lift slope, with the sign of a canard; it is 17 times the tail lift
               the published Cm_de implies. We use the tail lift that Cm_de = -0.458 and the
               tail arm give: CL_de = -Cm_de cbar / l_h = 0.458 x 1.148 / 2.36 = 0.223 /rad. -->
          <product> <value> 0.223 </value> <property> fcs/elevator-pos-rad </property> </product>
          <product>
            <value> 1.7 </value>
            <property> aero/alphadot-rad_sec </property>
            <property> aero/ci2vel </property>
          </product>
          <product>
            <value> 3.9 </value>
            <property> velocities/q-aero-rad_sec </property>
            <property> aero/ci2vel </property>
          </product>
        </sum>
      </product>
    </function>

    <!-- delta_a in the published convention (positive = left roll). -->
    <function name="aero/bigstik/delta-a-rad">
      <product> <value> -1.0 </value> <property> fcs/aileron-pos-rad </property> </product>
    </function>

    <axis name="DRAG">
      <function name="aero/force/drag">
        <description>CD0 + k CL^2 + control-surface drag</description>
        <product>
          <property> aero/qbar-psf </property>
          <property> metrics/Sw-sqft </property>
          <property> aero/dispersion/CD </property>
          <sum>
            <!-- REPLACED: published CD0 = 0.1. At the neutral-elevator trim point (100 ft/s,
                 sea level) it needs 2.2 hp of thrust power, more than the 2.96 hp G-26A gives
                 through a 0.70-efficient propeller (2.1 hp), leaving no climb, where the type
                 climbs vertically. A component build-up (Raymer, Aircraft Design, 12.5:
                 turbulent flat-plate friction at Re 6e5 on wing 21.5, fuselage 7 and tail
                 5.5 ft^2 wetted with form factors 1.4/1.3/1.3, plus 0.010 fixed gear and 0.005
                 engine and cooling) gives 0.039; we use 0.040. -->
            <value> 0.040 </value>
            <product>
              <value> 0.0877 </value>
              <property> aero/bigstik/CL </property>
              <property> aero/bigstik/CL </property>
            </product>
            <product> <value> 0.0135 </value> <abs> <property> fcs/elevator-pos-rad </property> </abs> </product>
            <product> <value> 0.0302 </value> <abs> <property> fcs/aileron-pos-rad </property> </abs> </product>
            <product> <value> 0.0303 </value> <abs> <property> fcs/rudder-pos-rad </property> </abs> </product>
          </sum>
        </product>
      </function>
    </axis>

    <axis name="SIDE">
      <function name="aero/force/side">
        <product>
          <property> aero/qbar-psf </property>
          <property> metrics/Sw-sqft </property>
          <property> aero/dispersion/CY </property>
          <sum>
            <product> <value> -0.83 </value> <property> aero/beta-rad </property> </product>
            <product> <value> -0.075 </value> <property> aero/bigstik/delta-a-rad </property> </product>
            <product> <value> 0.1914 </value> <property> fcs/rudder-pos-rad </property> </product>
          </sum>
        </product>
      </function>
    </axis>

    <axis name="LIFT">
      <function name="aero/force/lift">
        <product>
          <property> aero/qbar-psf </property>
          <property> metrics/Sw-sqft </property>
          <property> aero/bigstik/CL </property>
        </product>
      </function>
    </axis>

    <axis name="ROLL">
      <function name="aero/moment/roll">
        <product>
          <property> aero/qbar-psf </property>
          <property> metrics/Sw-sqft </property>
          <property> metrics/bw-ft </property>
          <sum>
            <product> <value> -0.074 </value> <property> aero/beta-rad </property> </product>
            <product>
              <value> -0.41 </value>
              <property> aero/dispersion/Cl-p </property>
              <property> velocities/p-aero-rad_sec </property>
              <property> aero/bi2vel </property>
            </product>
            <product>
              <value> 0.107 </value>
              <property> velocities/r-aero-rad_sec </property>
              <property> aero/bi2vel </property>
            </product>
            <product>
              <value> -0.2 </value>
              <property> aero/dispersion/Cl-da </property>
              <property> aero/bigstik/delta-a-rad </property>
            </product>
            <!-- REPLACED: published Cl_dr = -0.107 /rad: the same number as Cl_r with the sign
                 of a fin below the roll axis. The fin's side force CY_dr = 0.1914 acts about
                 z_v = 0.5 ft above the CG: Cl_dr = CY_dr z_v / b = 0.1914 x 0.5 / 6.709 = 0.0143. -->
            <product> <value> 0.0143 </value> <property> fcs/rudder-pos-rad </property> </product>
          </sum>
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
            <property> aero/bigstik/Cm0 </property>
            <!-- Cm_alpha -7.8 (published); its dispersion factor f scales the slope about the
                 cruise trim alpha (0.027 rad): -7.8 [alpha + (f - 1)(alpha - 0.027)]. With the
                 published derivatives the net elevator power at trim is only -0.131 /rad
                 (Cm_de plus the CL_de lift moved through Cm_alpha / CL_alpha), so a factor
                 applied about alpha = 0 (0.1 x 7.8 x 0.027 = 0.021 of Cm per sigma) needed 9 deg
                 of elevator per sigma and left one run in ten untrimmable within the 25 deg
                 throw. Trim uncertainty is dispersed by Cm0 instead. -->
            <product>
              <value> -7.8 </value>
              <sum>
                <property> aero/alpha-rad </property>
                <product>
                  <difference>
                    <property> aero/dispersion/Cm-alpha </property>
                    <value> 1.0 </value>
                  </difference>
                  <difference>
                    <property> aero/alpha-rad </property>
                    <value> 0.027 </value>
                  </difference>
                </product>
              </sum>
            </product>
            <product>
              <value> -0.458 </value>
              <property> aero/dispersion/Cm-de </property>
              <property> fcs/elevator-pos-rad </property>
            </product>
            <product>
              <value> -3.5 </value>
              <property> aero/alphadot-rad_sec </property>
              <property> aero/ci2vel </property>
            </product>
            <product>
              <value> -6.813 </value>
              <property> aero/dispersion/Cm-q </property>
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
            <product>
              <value> 0.071 </value>
              <property> aero/dispersion/Cn-beta </property>
              <property> aero/beta-rad </property>
            </product>
            <product>
              <value> -0.0575 </value>
              <property> velocities/p-aero-rad_sec </property>
              <property> aero/bi2vel </property>
            </product>
            <product>
              <value> -0.12032 </value>
              <property> velocities/r-aero-rad_sec </property>
              <property> aero/bi2vel </property>
            </product>
            <product> <value> 0.0108 </value> <property> aero/bigstik/delta-a-rad </property> </product>
            <product> <value> -0.062 </value> <property> fcs/rudder-pos-rad </property> </product>
          </sum>
        </product>
      </function>
    </axis>
  </aerodynamics>
</fdm_config>
