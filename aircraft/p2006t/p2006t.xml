<?xml version="1.0"?>
<fdm_config name="Tecnam P2006T" version="2.0" release="ALPHA">
  <fileheader>
    <author>Sortie project</author>
    <filecreationdate>2026-12-16</filecreationdate>
    <version>1</version>
    <description>Tecnam P2006T four-seat light twin (2 x Rotax 912 S3, MTV-21 constant-speed
      propellers, retractable gear).</description>
    <reference refID="1" author="Sortie issue 6 (source material of this project)"
      title="P2006T metrics, mass, engines, propellers and certification figures" date="2026"/>
    <reference refID="2" author="J. Roskam" title="Airplane Flight Dynamics and Automatic
      Flight Controls, Part I, Appendix B (Cessna 310 data)" date="1995"/>
    <reference refID="3" author="D. E. Hoak et al." title="USAF Stability and Control DATCOM"
      date="1978"/>
    <note>
      Metrics, mass, engines and propellers are the published values. The aerodynamic
      coefficients are ours, estimated as follows and written in the published build-up form
      (lift: basic(alpha) + flap + elevator + alpha-dot + pitch rate; pitching moment likewise),
      all about the published AERORP (3.3, 0, 0.85) m, which lies at 36% MAC:
      * MAC leading edge at x = 2.81 m: the one position that puts the published crew loading
        (760 kg empty at 3.25 m + 2 x 90 kg at 2.15 m = 3.04 m) at the published forward
        CG limit, 16.5% MAC. The certified range 16.5-31% MAC is then x = 3.034-3.232 m.
      * Lift slope: DATCOM/Helmbold for the wing (A = 8.80, section slope 0.95 x 2 pi):
        4.82 /rad, plus the tail, a_t 4.0 /rad (A_h about 5), eta_t 0.9, Sh/S 0.174,
        d(epsilon)/d(alpha) = 2 a_w / (pi A) = 0.35: CL_alpha = 5.2 /rad. CL0 0.25 (NACA
        23015 section, alpha_0L -1.2 deg, wing incidence 1.5 deg). Clean CLmax 1.55 at 15 deg.
      * Flaps (single slotted, 35 deg): dCL 0.70 at full flap, chosen so the trimmed stall with
        full flap at MTOW is the certified 47 kt (CL 2.19; the trim elevator takes about 0.07).
      * Tail terms with tail volume V_h = Sh l_h / (S c) = 0.602 and elevator effectiveness
        tau 0.6 (elevator chord 40% of tail chord): CL_de = a_t eta Sh/S tau = 0.376,
        Cm_de = -CL_de l_h / c = -1.30; CL_q = 2 a_t eta V_h = 4.33, Cm_q = -CL_q l_h/c x 1.1
        (fuselage) = -16.5; CL_alphadot = CL_q d(eps)/d(alpha) = 1.51, Cm_alphadot = -5.22.
      * Neutral point 42% MAC (wing-tail 52%, less 6% for fuselage and the two nacelles ahead
        of the wing, DATCOM 4.3): Cm_alpha about AERORP = -5.2 (0.42 - 0.36) = -0.31 /rad.
        Cm0 0.03 trims cruise (CL 0.28) at mid CG with about -1 deg of elevator.
      * Drag: parabolic polar CD0 + k CL^2. First estimate, fitted by hand to the figures with
        the published propeller efficiency (0.826) and 95.3 hp: CD0 0.0241, k 0.0473 (e =
        0.765). Re-tuned with the model's own trims (engines, governors and propellers
        settled; tests/acceptance/test_bundled_p2006t_performance.cpp) at the published
        95.3 hp: CD0 0.0255, k 0.047 (e = 0.77). Those trims showed that with the published
        propeller tables as they stand (free air, isolated) no polar meets the two climbs
        together: their gap is at least one engine's thrust power over the weight (948 ft/min
        measured, at most 938 allowed within 5%) plus the one-engine-out drag
        (ClimbFiguresNeedAnInstallationLoss). The propeller is therefore installed with a
        thrust loss, ct_factor 0.92 (MTV-21-A-C-F.xml, where the justification is), and
        the polar re-tuned with it: CD0 0.0235, k 0.0438 (e = 0.83; the nacelles' and trim's
        lift-dependent drag included). Method (campaigns/p2006t_feasibility.py): in closed
        form on the model's measured engines, propellers and trim drag, over CD0 0.018-0.036,
        k 0.036-0.072, installation loss 3-8% and the one-engine-out drag x 0.5-1.5, the
        combination whose worst figure is furthest inside its 5% is the largest loss (8%), the
        rudder drag x 0.5 (0.015 per rad, was 0.03; the sideslip term adds nothing there: the
        one-engine-out trims fly banked without sideslip), CD0 0.0235; then k on the model's
        own trims for equal margins on the two climbs. Measured on the trims (the tests;
        before, at CD0 0.0255, k 0.047, no installation loss): max speed 152.0 kt (152.1),
        published 154; cruise at 75% and 7000 ft 143.2 kt (143.5), published 145; at 65% and
        9000 ft 136.9 kt (137.2), published 135; best climb at maximum continuous power (5500
        rpm, the power a climb to altitude may hold) 1256 ft/min (1375), published 1210; one
        engine out 361 ft/min with the right engine stopped (cruise_oei_init; 337 with it
        idling feathered, as the test flew it before), published 350. The climbs keep 1.2% of margin each: the
        most the two allow with an 8% loss. The service ceiling (about 19,200 ft: 437 ft/min
        at 13,440 ft, published 12,800 ft) is not met, and no defensible model meets it with
        the climbs (CeilingNeedsAPowerLapseNoPistonEngineHas, whatever the installation): a
        service ceiling below 13,440 ft needs the full-throttle power there under 45% of sea
        level's, where this engine (JSBSim's piston model) keeps 58% and any normally
        aspirated one about 60% (density ratio 0.66).
        Gear down adds 0.015; flaps 0.06 at 35 deg; sideslip 0.2 beta^2; rudder 0.015 |dr|
        (first estimate 0.03, above); elevator 0.02 |de|.
        The knobs are properties (aero/p2006t/CD0, k, Cm0 in Systems/p2006t_fcs.xml).
      * Lateral-directional: the published vertical tail (1.01 m^2 at 1.04 m) has a volume
        coefficient of 0.006, a tenth of any flying twin's, so it cannot be used to estimate
        Cn_beta; these derivatives are the Cessna 310's (Roskam, ref. 2), a twin of the same
        span (11.25 m) and wing area (16.3 m^2).
      Conventions: JSBSim's (positive aileron rolls right, positive elevator is trailing edge
      down, positive rudder yaws left).
    </note>
  </fileheader>

  <metrics>
    <wingarea unit="M2"> 14.76 </wingarea>
    <wingspan unit="M"> 11.4 </wingspan>
    <chord unit="M"> 1.36 </chord>
    <htailarea unit="M2"> 2.57 </htailarea>
    <htailarm unit="M"> 4.7 </htailarm>
    <vtailarea unit="M2"> 1.01 </vtailarea>
    <vtailarm unit="M"> 1.04 </vtailarm>
    <location name="AERORP" unit="M"> <x> 3.3 </x> <y> 0.0 </y> <z> 0.85 </z> </location>
    <location name="EYEPOINT" unit="M"> <x> 2.15 </x> <y> 0.0 </y> <z> 0.72 </z> </location>
    <location name="VRP" unit="M"> <x> 0.0 </x> <y> 0.0 </y> <z> 0.0 </z> </location>
  </metrics>

  <!-- Default loading = the certification condition, MTOW 1180 kg: empty 760 kg, crew 2 x 90,
       full fuel 2 x 72 kg (2 x 100 l at 0.72 kg/l, tanks in the wings), rear passengers 96 kg:
       CG at 3.063 m = 18.6% MAC. A CG sweep at constant weight moves REAR_PASSENGERS
       (inertia/pointmass-location-X-inches[2]): x = 2.74 m gives 16.5% MAC, 5.18 m 31% MAC
       (a ballast abstraction, the CG is what matters). PAYLOAD_AFT is 0 kg spare ballast. -->
  <mass_balance>
    <ixx unit="KG*M2"> 1617.0 </ixx>
    <iyy unit="KG*M2"> 1927.0 </iyy>
    <izz unit="KG*M2"> 2931.0 </izz>
    <ixz unit="KG*M2"> -221.3 </ixz>
    <emptywt unit="KG"> 760.0 </emptywt>
    <location name="CG" unit="M"> <x> 3.25 </x> <y> 0.0 </y> <z> 0.56 </z> </location>
    <pointmass name="PILOT">
      <weight unit="KG"> 90.0 </weight>
      <location unit="M"> <x> 2.15 </x> <y> -0.5 </y> <z> 0.7 </z> </location>
    </pointmass>
    <pointmass name="CO-PILOT">
      <weight unit="KG"> 90.0 </weight>
      <location unit="M"> <x> 2.15 </x> <y> 0.5 </y> <z> 0.7 </z> </location>
    </pointmass>
    <pointmass name="REAR_PASSENGERS">
      <weight unit="KG"> 96.0 </weight>
      <location unit="M"> <x> 3.10 </x> <y> 0.0 </y> <z> 0.7 </z> </location>
    </pointmass>
    <pointmass name="PAYLOAD_AFT">
      <weight unit="KG"> 0.0 </weight>
      <location unit="M"> <x> 4.20 </x> <y> 0.0 </y> <z> 0.6 </z> </location>
    </pointmass>
  </mass_balance>

  <!-- Tricycle retractable gear (ours; positions from the three-view, wheels 0.45 m below the
       CG datum line). Static loads at MTOW: 83.5% on the mains (1086 lbf each), 429 lbf on the
       nose; springs for 0.1 m static compression, dampers 0.6 of critical. -->
  <ground_reactions>
    <contact type="BOGEY" name="NOSE">
      <location unit="M"> <x> 0.85 </x> <y> 0.0 </y> <z> -0.45 </z> </location>
      <static_friction> 0.8 </static_friction>
      <dynamic_friction> 0.5 </dynamic_friction>
      <rolling_friction> 0.02 </rolling_friction>
      <spring_coeff unit="LBS/FT"> 1310 </spring_coeff>
      <damping_coeff unit="LBS/FT/SEC"> 160 </damping_coeff>
      <damping_coeff_rebound unit="LBS/FT/SEC"> 320 </damping_coeff_rebound>
      <max_steer unit="DEG"> 20 </max_steer>
      <brake_group> NONE </brake_group>
      <retractable> 1 </retractable>
    </contact>
    <contact type="BOGEY" name="LEFT_MAIN">
      <location unit="M"> <x> 3.5 </x> <y> -1.4 </y> <z> -0.45 </z> </location>
      <static_friction> 0.8 </static_friction>
      <dynamic_friction> 0.5 </dynamic_friction>
      <rolling_friction> 0.02 </rolling_friction>
      <spring_coeff unit="LBS/FT"> 3310 </spring_coeff>
      <damping_coeff unit="LBS/FT/SEC"> 400 </damping_coeff>
      <damping_coeff_rebound unit="LBS/FT/SEC"> 800 </damping_coeff_rebound>
      <max_steer unit="DEG"> 0 </max_steer>
      <brake_group> LEFT </brake_group>
      <retractable> 1 </retractable>
    </contact>
    <contact type="BOGEY" name="RIGHT_MAIN">
      <location unit="M"> <x> 3.5 </x> <y> 1.4 </y> <z> -0.45 </z> </location>
      <static_friction> 0.8 </static_friction>
      <dynamic_friction> 0.5 </dynamic_friction>
      <rolling_friction> 0.02 </rolling_friction>
      <spring_coeff unit="LBS/FT"> 3310 </spring_coeff>
      <damping_coeff unit="LBS/FT/SEC"> 400 </damping_coeff>
      <damping_coeff_rebound unit="LBS/FT/SEC"> 800 </damping_coeff_rebound>
      <max_steer unit="DEG"> 0 </max_steer>
      <brake_group> RIGHT </brake_group>
      <retractable> 1 </retractable>
    </contact>
    <contact type="STRUCTURE" name="TAIL">
      <location unit="M"> <x> 7.5 </x> <y> 0.0 </y> <z> 0.3 </z> </location>
      <static_friction> 0.2 </static_friction>
      <dynamic_friction> 0.2 </dynamic_friction>
      <spring_coeff unit="LBS/FT"> 20000 </spring_coeff>
      <damping_coeff unit="LBS/FT/SEC"> 1000 </damping_coeff>
    </contact>
    <contact type="STRUCTURE" name="LEFT_TIP">
      <location unit="M"> <x> 3.3 </x> <y> -5.7 </y> <z> 1.2 </z> </location>
      <static_friction> 0.2 </static_friction>
      <dynamic_friction> 0.2 </dynamic_friction>
      <spring_coeff unit="LBS/FT"> 10000 </spring_coeff>
      <damping_coeff unit="LBS/FT/SEC"> 2000 </damping_coeff>
    </contact>
    <contact type="STRUCTURE" name="RIGHT_TIP">
      <location unit="M"> <x> 3.3 </x> <y> 5.7 </y> <z> 1.2 </z> </location>
      <static_friction> 0.2 </static_friction>
      <dynamic_friction> 0.2 </dynamic_friction>
      <spring_coeff unit="LBS/FT"> 10000 </spring_coeff>
      <damping_coeff unit="LBS/FT/SEC"> 2000 </damping_coeff>
    </contact>
  </ground_reactions>

  <!-- Engines on the wing, propeller discs 1.0 m ahead of the leading edge, 1.6 m either side
       of the centre line, thrust line 1.2 m above the datum (0.64 m above the CG). Both
       propellers turn clockwise seen from behind (not counter-rotating). -->
  <propulsion>
    <engine file="Rotax_912S3">
      <feed> 0 </feed>
      <thruster file="MTV-21-A-C-F">
        <location unit="M"> <x> 1.8 </x> <y> -1.6 </y> <z> 1.2 </z> </location>
        <orient unit="DEG"> <roll> 0 </roll> <pitch> 0 </pitch> <yaw> 0 </yaw> </orient>
        <sense> 1 </sense>
      </thruster>
    </engine>
    <engine file="Rotax_912S3">
      <feed> 1 </feed>
      <thruster file="MTV-21-A-C-F">
        <location unit="M"> <x> 1.8 </x> <y> 1.6 </y> <z> 1.2 </z> </location>
        <orient unit="DEG"> <roll> 0 </roll> <pitch> 0 </pitch> <yaw> 0 </yaw> </orient>
        <sense> 1 </sense>
      </thruster>
    </engine>
    <tank type="FUEL">
      <location unit="M"> <x> 3.2 </x> <y> -1.5 </y> <z> 1.1 </z> </location>
      <capacity unit="KG"> 72.0 </capacity>
      <contents unit="KG"> 72.0 </contents>
    </tank>
    <tank type="FUEL">
      <location unit="M"> <x> 3.2 </x> <y> 1.5 </y> <z> 1.1 </z> </location>
      <capacity unit="KG"> 72.0 </capacity>
      <contents unit="KG"> 72.0 </contents>
    </tank>
  </propulsion>

  <system file="p2006t_fcs"/>

  <aerodynamics>
    <function name="aero/p2006t/CL-basic">
      <description>Basic lift against alpha, flaps up (CL0 0.25, 5.2 /rad, CLmax 1.55)</description>
      <table>
        <independentVar lookup="row">aero/alpha-rad</independentVar>
        <tableData>
          -1.5708  0.000
          -0.7854 -0.700
          -0.3491 -0.850
          -0.2443 -1.050
          -0.2094 -0.960
           0.0000  0.250
           0.1920  1.248
           0.2094  1.339
           0.2269  1.430
           0.2443  1.500
           0.2618  1.550
           0.2793  1.520
           0.3142  1.350
           0.3491  1.200
           0.5236  1.000
           0.7854  0.900
           1.5708  0.000
        </tableData>
      </table>
    </function>

    <function name="aero/p2006t/CL">
      <sum>
        <property> aero/p2006t/CL-basic </property>
        <table>
          <independentVar lookup="row">fcs/flap-pos-deg</independentVar>
          <tableData>
             0.0  0.000
            10.0  0.250
            20.0  0.450
            35.0  0.700
          </tableData>
        </table>
        <product> <value> 0.376 </value> <property> fcs/elevator-pos-rad </property> </product>
        <product>
          <value> 1.51 </value>
          <property> aero/alphadot-rad_sec </property>
          <property> aero/ci2vel </property>
        </product>
        <product>
          <value> 4.33 </value>
          <property> velocities/q-aero-rad_sec </property>
          <property> aero/ci2vel </property>
        </product>
      </sum>
    </function>

    <axis name="DRAG">
      <function name="aero/force/drag">
        <product>
          <property> aero/qbar-psf </property>
          <property> metrics/Sw-sqft </property>
          <sum>
            <property> aero/p2006t/CD0 </property>
            <product>
              <property> aero/p2006t/k </property>
              <property> aero/p2006t/CL </property>
              <property> aero/p2006t/CL </property>
            </product>
            <product> <value> 0.015 </value> <property> gear/gear-pos-norm </property> </product>
            <table>
              <independentVar lookup="row">fcs/flap-pos-deg</independentVar>
              <tableData>
                 0.0  0.000
                10.0  0.008
                20.0  0.025
                35.0  0.060
              </tableData>
            </table>
            <product>
              <value> 0.2 </value>
              <property> aero/beta-rad </property>
              <property> aero/beta-rad </property>
            </product>
            <product> <value> 0.02 </value> <abs> <property> fcs/elevator-pos-rad </property> </abs> </product>
            <!-- rudder: first estimate 0.03, now 0.015 (the Drag note) -->
            <product> <value> 0.015 </value> <abs> <property> fcs/rudder-pos-rad </property> </abs> </product>
          </sum>
        </product>
      </function>
    </axis>

    <axis name="SIDE">
      <function name="aero/force/side">
        <product>
          <property> aero/qbar-psf </property>
          <property> metrics/Sw-sqft </property>
          <sum>
            <product> <value> -0.698 </value> <property> aero/beta-rad </property> </product>
            <product> <value> 0.230 </value> <property> fcs/rudder-pos-rad </property> </product>
          </sum>
        </product>
      </function>
    </axis>

    <axis name="LIFT">
      <function name="aero/force/lift">
        <product>
          <property> aero/qbar-psf </property>
          <property> metrics/Sw-sqft </property>
          <property> aero/p2006t/CL </property>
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
            <product> <value> -0.110 </value> <property> aero/beta-rad </property> </product>
            <product>
              <value> -0.552 </value>
              <property> velocities/p-aero-rad_sec </property>
              <property> aero/bi2vel </property>
            </product>
            <product>
              <value> 0.0729 </value>
              <property> velocities/r-aero-rad_sec </property>
              <property> aero/bi2vel </property>
            </product>
            <product> <value> 0.172 </value> <property> fcs/aileron-pos-rad </property> </product>
            <product> <value> 0.0192 </value> <property> fcs/rudder-pos-rad </property> </product>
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
            <property> aero/p2006t/Cm0 </property>
            <product> <value> -0.31 </value> <property> aero/alpha-rad </property> </product>
            <table>
              <independentVar lookup="row">fcs/flap-pos-deg</independentVar>
              <tableData>
                 0.0  0.000
                10.0 -0.020
                20.0 -0.035
                35.0 -0.050
              </tableData>
            </table>
            <product> <value> -1.30 </value> <property> fcs/elevator-pos-rad </property> </product>
            <product>
              <value> -5.22 </value>
              <property> aero/alphadot-rad_sec </property>
              <property> aero/ci2vel </property>
            </product>
            <product>
              <value> -16.5 </value>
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
            <product> <value> 0.1444 </value> <property> aero/beta-rad </property> </product>
            <product>
              <value> -0.0257 </value>
              <property> velocities/p-aero-rad_sec </property>
              <property> aero/bi2vel </property>
            </product>
            <product>
              <value> -0.1495 </value>
              <property> velocities/r-aero-rad_sec </property>
              <property> aero/bi2vel </property>
            </product>
            <product> <value> -0.0168 </value> <property> fcs/aileron-pos-rad </property> </product>
            <product> <value> -0.1152 </value> <property> fcs/rudder-pos-rad </property> </product>
          </sum>
        </product>
      </function>
    </axis>
  </aerodynamics>
</fdm_config>
