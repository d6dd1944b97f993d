<?xml version="1.0"?>
<!--
  The Stevens & Lewis F-16 (Aircraft Control and Simulation, Appendix A; NASA TP-1538 data), in
  JSBSim format, built by Sortie from the book's tables. Conventions follow the book:
  surface deflections in degrees with the book's signs (positive elevator trailing edge down,
  positive aileron and rudder as the book's DLDA/DNDR tables define them), alpha/beta tables in
  degrees, linear interpolation. The book extrapolates its tables linearly; JSBSim tables clamp,
  so every table carries one extra breakpoint each side holding the book's extrapolation
  (alpha -15 and 50 deg, elevator +-30 deg, |beta| 35 deg, beta +-40 deg).

  Environment, as in the book: a flat, non-rotating Earth (a sphere of radius 1e11 ft, so
  curvature is below 1e-6 over the envelope), constant gravity 32.17 ft/s^2 (GM = 32.17 R^2), and
  the book's atmosphere, rho = 2.377e-3 (1 - 0.703e-5 h)^4.14, T = 519 (1 - 0.703e-5 h) R
  (390 R above 35,000 ft), written to atmosphere/override/*.

  CG: aero/xcg-norm (fraction of the MAC, default 0.35 = the book's reference xcgr). The book
  keeps the inertia constant and moves only the moment reference, so here the mass stays put and
  the aerodynamic reference point moves by (xcgr - xcg) cbar: JSBSim's r x F transfer then adds the
  book's CZ (xcgr - xcg) and -CY (xcgr - xcg) cbar/b terms exactly.

  Engine (book ENGINE/TGEAR/PDOT/THRUST): propulsion/engine/power-cmd-pct = TGEAR(throttle);
  the power lag state propulsion/engine/power-state-pct (percent) with its rate
  propulsion/engine/power-rate-pct_sec (the book's PDOT); the power the thrust tables see,
  propulsion/engine/power-pct, is the commanded power while propulsion/engine/steady = 1 (the
  default: the engine in steady state, which is what trims need and all libfdm can do until an
  FCS integrator integrates the lag in time runs) and the lag state when it is 0 (Table 3.5-2,
  linearization with the lag as a property state). Thrust from the idle/military/maximum tables
  along the body x axis through the CG; engine angular momentum HX = 160 slug ft^2/s adds the
  gyroscopic moments -HX r (pitch) and +HX q (yaw).

  No landing gear, so a trim at zero altitude is in free air.
-->
<fdm_config name="f16-stevens-lewis" version="2.0" release="BETA">
  <fileheader>
    <author> Sortie </author>
    <description> Stevens, Lewis &amp; Johnson F-16 (3rd ed., Appendix A) </description>
  </fileheader>

  <planet name="flat non-rotating Earth, constant gravity (Stevens and Lewis)">
    <equatorial_radius unit="FT"> 1.0E+11 </equatorial_radius>
    <polar_radius unit="FT"> 1.0E+11 </polar_radius>
    <rotation_rate> 0.0 </rotation_rate>
    <GM unit="FT3/SEC2"> 3.217E+23 </GM>
    <J2> 0.0 </J2>
  </planet>

  <metrics>
    <wingarea unit="FT2"> 300.0 </wingarea>
    <wingspan unit="FT"> 30.0 </wingspan>
    <chord unit="FT"> 11.32 </chord>
    <location name="AERORP" unit="IN"> <x> 0.0 </x> <y> 0.0 </y> <z> 0.0 </z> </location>
    <location name="EYEPOINT" unit="IN"> <x> 0.0 </x> <y> 0.0 </y> <z> 0.0 </z> </location>
    <location name="VRP" unit="IN"> <x> 0.0 </x> <y> 0.0 </y> <z> 0.0 </z> </location>
  </metrics>

  <!-- The book text rounds the weight to 20,500 lbf; its code (and Table 3.5-2) use
       WEIGHT = 20,490.446 lbf with g = 32.17 ft/s^2: m = 636.94268 slug. -->
  <mass_balance negated_crossproduct_inertia="false">
    <ixx unit="SLUG*FT2"> 9496.0 </ixx>
    <iyy unit="SLUG*FT2"> 55814.0 </iyy>
    <izz unit="SLUG*FT2"> 63100.0 </izz>
    <ixy unit="SLUG*FT2"> 0.0 </ixy>
    <ixz unit="SLUG*FT2"> 982.0 </ixz>
    <iyz unit="SLUG*FT2"> 0.0 </iyz>
    <emptywt unit="SLUG"> 636.94267951507610 </emptywt>
    <location name="CG" unit="IN"> <x> 0.0 </x> <y> 0.0 </y> <z> 0.0 </z> </location>
  </mass_balance>

  <system name="book-atmosphere">
    <function name="atmosphere/override/temperature">
      <description> book ADC temperature [R] </description>
      <ifthen>
        <ge> <property>position/h-sl-ft</property> <value> 35000.0 </value> </ge>
        <value> 390.0 </value>
        <product>
          <value> 519.0 </value>
          <difference> <value> 1.0 </value> <product> <value> 0.703E-5 </value> <property>position/h-sl-ft</property> </product> </difference>
        </product>
      </ifthen>
    </function>
    <function name="atmosphere/override/density">
      <description> book ADC density [slug/ft^3] </description>
      <product>
        <value> 2.377E-3 </value>
        <pow>
          <difference> <value> 1.0 </value> <product> <value> 0.703E-5 </value> <property>position/h-sl-ft</property> </product> </difference>
          <value> 4.14 </value>
        </pow>
      </product>
    </function>
  </system>

  <flight_control name="f16-stevens-lewis">
    <property value="0.0">fcs/throttle-cmd-norm</property>
    <property value="0.35">aero/xcg-norm</property>
    <property value="1.0">propulsion/engine/steady</property>
    <property value="0.0">propulsion/engine/power-state-pct</property>
    <channel name="surfaces">
      <fcs_function name="fcs/elevator-pos-deg">
        <function> <product> <property>fcs/elevator-cmd-norm</property> <value> 25.0 </value> </product> </function>
        <clipto> <min> -25.0 </min> <max> 25.0 </max> </clipto>
      </fcs_function>
      <fcs_function name="fcs/elevator-pos-rad">
        <function> <toradians> <property>fcs/elevator-pos-deg</property> </toradians> </function>
      </fcs_function>
      <fcs_function name="fcs/left-aileron-pos-deg">
        <function> <product> <property>fcs/aileron-cmd-norm</property> <value> 21.5 </value> </product> </function>
        <clipto> <min> -21.5 </min> <max> 21.5 </max> </clipto>
      </fcs_function>
      <fcs_function name="fcs/left-aileron-pos-rad">
        <function> <toradians> <property>fcs/left-aileron-pos-deg</property> </toradians> </function>
      </fcs_function>
      <fcs_function name="fcs/right-aileron-pos-rad">
        <function> <product> <value> -1.0 </value> <property>fcs/left-aileron-pos-rad</property> </product> </function>
      </fcs_function>
      <fcs_function name="fcs/rudder-pos-deg">
        <function> <product> <property>fcs/rudder-cmd-norm</property> <value> 30.0 </value> </product> </function>
        <clipto> <min> -30.0 </min> <max> 30.0 </max> </clipto>
      </fcs_function>
      <fcs_function name="fcs/rudder-pos-rad">
        <function> <toradians> <property>fcs/rudder-pos-deg</property> </toradians> </function>
      </fcs_function>
    </channel>
    <channel name="cg">
      <!-- moves the moment reference by (xcgr - xcg) cbar, see the header -->
      <fcs_function name="aero/xcg-shift-in">
        <function>
          <product> <value> -135.84 </value> <difference> <property>aero/xcg-norm</property> <value> 0.35 </value> </difference> </product>
        </function>
        <output>metrics/aero-rp-x-in</output>
      </fcs_function>
    </channel>
    <channel name="engine">
      <!-- The book lets the throttle exceed 1 (Table 3.6-3's pull-up trims at 1.023). -->
      <fcs_function name="fcs/throttle-pos-norm">
        <function> <property>fcs/throttle-cmd-norm</property> </function>
        <clipto> <min> 0.0 </min> <max> 1.5 </max> </clipto>
      </fcs_function>
      <fcs_function name="propulsion/engine/power-cmd-pct">
        <description> TGEAR: commanded power [percent] </description>
        <function>
          <ifthen>
            <le> <property>fcs/throttle-pos-norm</property> <value> 0.77 </value> </le>
            <product> <value> 64.94 </value> <property>fcs/throttle-pos-norm</property> </product>
            <difference> <product> <value> 217.38 </value> <property>fcs/throttle-pos-norm</property> </product> <value> 117.38 </value> </difference>
          </ifthen>
        </function>
      </fcs_function>
      <fcs_function name="propulsion/engine/power-pct">
        <function>
          <ifthen>
            <ge> <property>propulsion/engine/steady</property> <value> 0.5 </value> </ge>
            <property>propulsion/engine/power-cmd-pct</property>
            <property>propulsion/engine/power-state-pct</property>
          </ifthen>
        </function>
      </fcs_function>
      <!-- PDOT: P2 is the power the engine heads for and T its rate, RTAU(P2 - P3) below 50 %
           or 5 /s above (the book's afterburner logic). -->
      <fcs_function name="propulsion/engine/power-target-pct">
        <function>
          <ifthen>
            <ge> <property>propulsion/engine/power-cmd-pct</property> <value> 50.0 </value> </ge>
            <ifthen> <ge> <property>propulsion/engine/power-state-pct</property> <value> 50.0 </value> </ge>
              <property>propulsion/engine/power-cmd-pct</property> <value> 60.0 </value> </ifthen>
            <ifthen> <ge> <property>propulsion/engine/power-state-pct</property> <value> 50.0 </value> </ge>
              <value> 40.0 </value> <property>propulsion/engine/power-cmd-pct</property> </ifthen>
          </ifthen>
        </function>
      </fcs_function>
      <fcs_function name="propulsion/engine/power-error-pct">
        <function> <difference> <property>propulsion/engine/power-target-pct</property> <property>propulsion/engine/power-state-pct</property> </difference> </function>
      </fcs_function>
      <fcs_function name="propulsion/engine/power-rate-pct_sec">
        <function>
          <product>
            <ifthen>
              <ge> <property>propulsion/engine/power-state-pct</property> <value> 50.0 </value> </ge>
              <value> 5.0 </value>
              <table>
                <description> RTAU </description>
                <independentVar lookup="row">propulsion/engine/power-error-pct</independentVar>
                <tableData>
                  25.0  1.0
                  50.0  0.1
                </tableData>
              </table>
            </ifthen>
            <property>propulsion/engine/power-error-pct</property>
          </product>
        </function>
      </fcs_function>
    </channel>
  </flight_control>

  <aerodynamics>
    <function name="propulsion/engine/thrust-idle-lbs">
        <table>
          <independentVar lookup="row">velocities/mach</independentVar>
          <independentVar lookup="column">position/h-sl-ft</independentVar>
          <tableData>
                               0     10000     20000     30000     40000     50000
                     0      1060       670       880      1140      1500      1860
                   0.2       635       425       690      1010      1330      1700
                   0.4        60        25       345       755      1130      1525
                   0.6     -1020      -710      -300       350       910      1360
                   0.8     -2700     -1900     -1300      -247       600      1100
                     1     -3600     -1400      -595      -342      -200       700
          </tableData>
        </table>
    </function>
    <function name="propulsion/engine/thrust-mil-lbs">
        <table>
          <independentVar lookup="row">velocities/mach</independentVar>
          <independentVar lookup="column">position/h-sl-ft</independentVar>
          <tableData>
                               0     10000     20000     30000     40000     50000
                     0     12680      9150      6200      3950      2450      1400
                   0.2     12680      9150      6313      4040      2470      1400
                   0.4     12610      9312      6610      4290      2600      1560
                   0.6     12640      9839      7090      4660      2840      1660
                   0.8     12390     10176      7750      5320      3250      1930
                     1     11680      9848      8050      6100      3800      2310
          </tableData>
        </table>
    </function>
    <function name="propulsion/engine/thrust-max-lbs">
        <table>
          <independentVar lookup="row">velocities/mach</independentVar>
          <independentVar lookup="column">position/h-sl-ft</independentVar>
          <tableData>
                               0     10000     20000     30000     40000     50000
                     0     20000     15000     10800      7000      4000      2500
                   0.2     21420     15700     11225      7323      4435      2600
                   0.4     22700     16860     12250      8154      5000      2835
                   0.6     24240     18910     13760      9285      5700      3215
                   0.8     26070     21075     15975     11115      6860      3950
                     1     28886     23319     18300     13484      8642      5057
          </tableData>
        </table>
    </function>
    <!-- Thrust is computed here, after the auxiliary stage has Mach (JSBSim runs propulsion at
         this point too); the force itself is the external reaction "engine". -->
    <function name="propulsion/engine/thrust-lbs">
      <ifthen>
        <lt> <property>propulsion/engine/power-pct</property> <value> 50.0 </value> </lt>
        <sum>
          <property>propulsion/engine/thrust-idle-lbs</property>
          <product>
            <difference> <property>propulsion/engine/thrust-mil-lbs</property> <property>propulsion/engine/thrust-idle-lbs</property> </difference>
            <property>propulsion/engine/power-pct</property> <value> 0.02 </value>
          </product>
        </sum>
        <sum>
          <property>propulsion/engine/thrust-mil-lbs</property>
          <product>
            <difference> <property>propulsion/engine/thrust-max-lbs</property> <property>propulsion/engine/thrust-mil-lbs</property> </difference>
            <difference> <property>propulsion/engine/power-pct</property> <value> 50.0 </value> </difference>
            <value> 0.02 </value>
          </product>
        </sum>
      </ifthen>
    </function>
    <function name="aero/coefficient/cx-basic">
      <description> CX(alpha, elevator) </description>
        <table>
          <independentVar lookup="row">aero/alpha-deg</independentVar>
          <independentVar lookup="column">fcs/elevator-pos-deg</independentVar>
          <tableData>
                             -30       -24       -12         0        12        24        30
                   -15   -0.1465    -0.117    -0.058    -0.024    -0.042    -0.093   -0.1185
                   -10   -0.1245    -0.099    -0.048    -0.022     -0.04    -0.083   -0.1045
                    -5   -0.1025    -0.081    -0.038     -0.02    -0.038    -0.073   -0.0905
                     0   -0.1015    -0.081     -0.04    -0.021    -0.039    -0.076   -0.0945
                     5    -0.084    -0.063    -0.021    -0.004    -0.025    -0.072   -0.0955
                    10   -0.0455    -0.025     0.016     0.032     0.006    -0.046    -0.072
                    15    0.0245     0.044     0.083     0.094     0.062     0.012    -0.013
                    20     0.082     0.097     0.127     0.128     0.087     0.024   -0.0075
                    25     0.101     0.113     0.137      0.13     0.085     0.025    -0.005
                    30    0.1365     0.145     0.162     0.154       0.1     0.043    0.0145
                    35     0.162     0.167     0.177     0.161      0.11     0.053    0.0245
                    40    0.1715     0.174     0.179     0.155     0.104     0.047    0.0185
                    45    0.1655     0.166     0.167     0.138     0.091      0.04    0.0145
                    50    0.1595     0.158     0.155     0.121     0.078     0.033    0.0105
          </tableData>
        </table>
    </function>
    <function name="aero/coefficient/cz-alpha">
      <description> CZ(alpha) at zero sideslip and elevator </description>
        <table>
          <independentVar lookup="row">aero/alpha-deg</independentVar>
          <tableData>
                   -15      1.299
                   -10       0.77
                    -5      0.241
                     0       -0.1
                     5     -0.416
                    10     -0.731
                    15     -1.053
                    20     -1.366
                    25     -1.646
                    30     -1.917
                    35      -2.12
                    40     -2.248
                    45     -2.229
                    50      -2.21
          </tableData>
        </table>
    </function>
    <function name="aero/coefficient/cm-basic">
      <description> CM(alpha, elevator) </description>
        <table>
          <independentVar lookup="row">aero/alpha-deg</independentVar>
          <independentVar lookup="column">fcs/elevator-pos-deg</independentVar>
          <tableData>
                             -30       -24       -12         0        12        24        30
                   -15    0.3205     0.242     0.085    -0.072    -0.203    -0.316   -0.3725
                   -10     0.267     0.205     0.081    -0.046    -0.174    -0.259   -0.3015
                    -5    0.2135     0.168     0.077     -0.02    -0.145    -0.202   -0.2305
                     0    0.2255     0.186     0.107    -0.009    -0.121    -0.184   -0.2155
                     5     0.239     0.196      0.11    -0.005    -0.127    -0.193    -0.226
                    10    0.2645     0.213      0.11    -0.006    -0.129    -0.199    -0.234
                    15     0.306     0.251     0.141      0.01    -0.102     -0.15    -0.174
                    20     0.304     0.245     0.127     0.006    -0.097     -0.16   -0.1915
                    25    0.2975     0.238     0.119    -0.001    -0.113    -0.167    -0.194
                    30    0.3115     0.252     0.133     0.014    -0.087    -0.104   -0.1125
                    35    0.2925     0.231     0.108         0    -0.084    -0.076    -0.072
                    40    0.2565     0.198     0.081    -0.013    -0.069    -0.041    -0.027
                    45    0.2415     0.192     0.093     0.032    -0.006    -0.005   -0.0045
                    50    0.2265     0.186     0.105     0.077     0.057     0.031     0.018
          </tableData>
        </table>
    </function>
    <function name="aero/coefficient/cl-beta-abs">
      <description> CL(alpha, |beta|) (times sign(beta)) </description>
        <table>
          <independentVar lookup="row">aero/alpha-deg</independentVar>
          <independentVar lookup="column">aero/mag-beta-deg</independentVar>
          <tableData>
                               0         5        10        15        20        25        30        35
                   -15         0     0.002     0.003     0.008      0.01     0.024     0.029     0.034
                   -10         0    -0.001    -0.003    -0.001         0     0.007     0.009     0.011
                    -5         0    -0.004    -0.009     -0.01     -0.01     -0.01    -0.011    -0.012
                     0         0    -0.008    -0.017     -0.02    -0.022    -0.023    -0.023    -0.023
                     5         0    -0.012    -0.024     -0.03    -0.034    -0.034    -0.037     -0.04
                    10         0    -0.016     -0.03    -0.039    -0.047    -0.049     -0.05    -0.051
                    15         0    -0.019    -0.034    -0.044    -0.046    -0.046    -0.047    -0.048
                    20         0     -0.02     -0.04     -0.05    -0.059    -0.068    -0.074     -0.08
                    25         0     -0.02    -0.037    -0.049    -0.061    -0.071    -0.079    -0.087
                    30         0    -0.015    -0.016    -0.023    -0.033     -0.06    -0.091    -0.122
                    35         0    -0.008    -0.002    -0.006    -0.036    -0.058    -0.076    -0.094
                    40         0    -0.013     -0.01    -0.014    -0.035    -0.062    -0.077    -0.092
                    45         0    -0.015    -0.019    -0.027    -0.035    -0.059    -0.076    -0.093
                    50         0    -0.017    -0.028     -0.04    -0.035    -0.056    -0.075    -0.094
          </tableData>
        </table>
    </function>
    <function name="aero/coefficient/cn-beta-abs">
      <description> CN(alpha, |beta|) (times sign(beta)) </description>
        <table>
          <independentVar lookup="row">aero/alpha-deg</independentVar>
          <independentVar lookup="column">aero/mag-beta-deg</independentVar>
          <tableData>
                               0         5        10        15        20        25        30        35
                   -15         0     0.017     0.034     0.055     0.051     0.062     0.068     0.074
                   -10         0     0.018     0.038     0.056     0.064     0.074     0.079     0.084
                    -5         0     0.019     0.042     0.057     0.077     0.086      0.09     0.094
                     0         0     0.018     0.042     0.059     0.076     0.093     0.106     0.119
                     5         0     0.019     0.042     0.058     0.074     0.089     0.106     0.123
                    10         0     0.019     0.043     0.058     0.073      0.08     0.096     0.112
                    15         0     0.018     0.039     0.053     0.057     0.062      0.08     0.098
                    20         0     0.013      0.03     0.032     0.029     0.049     0.068     0.087
                    25         0     0.007     0.017     0.012     0.007     0.022      0.03     0.038
                    30         0     0.004     0.004     0.002     0.012     0.028     0.064       0.1
                    35         0    -0.014    -0.035    -0.046    -0.034    -0.012     0.015     0.042
                    40         0    -0.017    -0.047    -0.071    -0.065    -0.002     0.011     0.024
                    45         0    -0.033    -0.057    -0.073    -0.041    -0.013    -0.001     0.011
                    50         0    -0.049    -0.067    -0.075    -0.017    -0.024    -0.013    -0.002
          </tableData>
        </table>
    </function>
    <function name="aero/coefficient/dlda">
      <description> DLDA(alpha, beta) </description>
        <table>
          <independentVar lookup="row">aero/alpha-deg</independentVar>
          <independentVar lookup="column">aero/beta-deg</independentVar>
          <tableData>
                             -40       -30       -20       -10         0        10        20        30        40
                   -15    -0.031     -0.03    -0.029    -0.031    -0.028    -0.037     -0.04    -0.037    -0.034
                   -10    -0.041    -0.041    -0.041    -0.042     -0.04    -0.043    -0.044    -0.043    -0.042
                    -5    -0.051    -0.052    -0.053    -0.053    -0.052    -0.049    -0.048    -0.049     -0.05
                     0    -0.053    -0.053    -0.053    -0.052    -0.051    -0.048    -0.048    -0.047    -0.046
                     5    -0.059    -0.056    -0.053    -0.051    -0.052    -0.049    -0.047    -0.045    -0.043
                    10     -0.05     -0.05     -0.05    -0.049    -0.048    -0.043    -0.042    -0.042    -0.042
                    15    -0.061    -0.056    -0.051    -0.049    -0.048    -0.042    -0.041    -0.037    -0.033
                    20    -0.098    -0.082    -0.066    -0.043    -0.042    -0.042     -0.02    -0.003     0.014
                    25    -0.075    -0.059    -0.043    -0.035    -0.037    -0.036    -0.028    -0.013     0.002
                    30    -0.046    -0.042    -0.038    -0.026    -0.031    -0.025    -0.013     -0.01    -0.007
                    35    -0.049    -0.038    -0.027    -0.016    -0.026    -0.021    -0.014    -0.003     0.008
                    40    -0.031    -0.027    -0.023    -0.018    -0.017    -0.016    -0.011    -0.007    -0.003
                    45    -0.018    -0.017    -0.016    -0.014    -0.012    -0.011     -0.01    -0.008    -0.006
                    50    -0.005    -0.007    -0.009     -0.01    -0.007    -0.006    -0.009    -0.009    -0.009
          </tableData>
        </table>
    </function>
    <function name="aero/coefficient/dldr">
      <description> DLDR(alpha, beta) </description>
        <table>
          <independentVar lookup="row">aero/alpha-deg</independentVar>
          <independentVar lookup="column">aero/beta-deg</independentVar>
          <tableData>
                             -40       -30       -20       -10         0        10        20        30        40
                   -15    -0.012    -0.007    -0.002     0.013     0.021     0.016     0.031     0.036     0.041
                   -10     0.003     0.005     0.007     0.013     0.018     0.015     0.021     0.023     0.025
                    -5     0.018     0.017     0.016     0.013     0.015     0.014     0.011      0.01     0.009
                     0     0.014     0.014     0.014     0.011     0.015     0.013      0.01     0.011     0.012
                     5     0.006      0.01     0.014     0.012     0.014     0.013     0.011     0.011     0.011
                    10    -0.023    -0.005     0.013     0.011     0.014     0.012      0.01     0.011     0.012
                    15     0.009     0.009     0.009     0.009     0.014     0.011     0.009      0.01     0.011
                    20     0.026     0.019     0.012     0.008     0.014     0.011     0.008     0.008     0.008
                    25     0.005     0.005     0.005     0.005     0.015      0.01      0.01      0.01      0.01
                    30         0         0         0    -0.002     0.013     0.008     0.006     0.006     0.006
                    35    -0.014    -0.005     0.004     0.005     0.011     0.008     0.005     0.014     0.023
                    40    -0.031    -0.011     0.009     0.003     0.006     0.007         0      0.02      0.04
                    45     0.009     0.008     0.007     0.005     0.001     0.003     0.001         0    -0.001
                    50     0.049     0.027     0.005     0.007    -0.004    -0.001     0.002     -0.02    -0.042
          </tableData>
        </table>
    </function>
    <function name="aero/coefficient/dnda">
      <description> DNDA(alpha, beta) </description>
        <table>
          <independentVar lookup="row">aero/alpha-deg</independentVar>
          <independentVar lookup="column">aero/beta-deg</independentVar>
          <tableData>
                             -40       -30       -20       -10         0        10        20        30        40
                   -15      0.04     0.029     0.018    -0.004    -0.011    -0.015    -0.038    -0.046    -0.054
                   -10         0     0.001     0.002    -0.006    -0.011    -0.015    -0.024    -0.022     -0.02
                    -5     -0.04    -0.027    -0.014    -0.008    -0.011    -0.015     -0.01     0.002     0.014
                     0    -0.018    -0.017    -0.016    -0.006     -0.01    -0.014    -0.004    -0.003    -0.002
                     5     -0.01    -0.013    -0.016    -0.006    -0.009    -0.012    -0.002    -0.005    -0.008
                    10     -0.01    -0.012    -0.014    -0.005    -0.008    -0.011    -0.001    -0.003    -0.005
                    15    -0.013    -0.016    -0.019    -0.008    -0.006    -0.008     0.003    -0.001    -0.005
                    20     0.023     0.001    -0.021    -0.005         0    -0.002     0.014    -0.009    -0.032
                    25     0.032     0.017     0.002     0.007     0.004     0.002     0.006    -0.009    -0.024
                    30      0.01     0.011     0.012     0.004     0.007     0.006    -0.001    -0.001    -0.001
                    35     0.019     0.017     0.015     0.007      0.01     0.012     0.004     0.003     0.002
                    40     0.001     0.008     0.015     0.006     0.004     0.011     0.004    -0.002    -0.008
                    45     0.021     0.016     0.011     0.006      0.01     0.011     0.006     0.001    -0.004
                    50     0.041     0.024     0.007     0.006     0.016     0.011     0.008     0.004         0
          </tableData>
        </table>
    </function>
    <function name="aero/coefficient/dndr">
      <description> DNDR(alpha, beta) </description>
        <table>
          <independentVar lookup="row">aero/alpha-deg</independentVar>
          <independentVar lookup="column">aero/beta-deg</independentVar>
          <tableData>
                             -40       -30       -20       -10         0        10        20        30        40
                   -15     0.037     0.016    -0.005    -0.033    -0.051    -0.042     -0.07     -0.09     -0.11
                   -10    -0.008    -0.018    -0.028    -0.037    -0.048    -0.043    -0.052    -0.062    -0.072
                    -5    -0.053    -0.052    -0.051    -0.041    -0.045    -0.044    -0.034    -0.034    -0.034
                     0    -0.061    -0.052    -0.043    -0.038    -0.045    -0.041    -0.036    -0.027    -0.018
                     5    -0.058    -0.052    -0.046     -0.04    -0.045    -0.041    -0.036    -0.028     -0.02
                    10    -0.063    -0.054    -0.045     -0.04    -0.044     -0.04    -0.035    -0.027    -0.019
                    15    -0.049    -0.049    -0.049    -0.038    -0.045    -0.038    -0.028    -0.027    -0.026
                    20    -0.061    -0.059    -0.057    -0.037    -0.047    -0.034    -0.024    -0.023    -0.022
                    25     -0.05    -0.051    -0.052     -0.03    -0.048    -0.035    -0.023    -0.023    -0.023
                    30     -0.03     -0.03     -0.03    -0.027    -0.049    -0.035     -0.02    -0.019    -0.018
                    35    -0.041    -0.037    -0.033    -0.024    -0.045    -0.029    -0.016    -0.009    -0.002
                    40    -0.022    -0.026     -0.03    -0.019    -0.033    -0.022     -0.01    -0.025     -0.04
                    45    -0.018    -0.013    -0.008    -0.013    -0.016    -0.009    -0.014     -0.01    -0.006
                    50    -0.014         0     0.014    -0.007     0.001     0.004    -0.018     0.005     0.028
          </tableData>
        </table>
    </function>
    <function name="aero/coefficient/cxq">
      <description> damping derivative CXQ(alpha) </description>
        <table>
          <independentVar lookup="row">aero/alpha-deg</independentVar>
          <tableData>
                   -15     -0.424
                   -10     -0.267
                    -5      -0.11
                     0      0.308
                     5       1.34
                    10       2.08
                    15       2.91
                    20       2.76
                    25       2.05
                    30        1.5
                    35       1.49
                    40       1.83
                    45       1.21
                    50       0.59
          </tableData>
        </table>
    </function>
    <function name="aero/coefficient/cyr">
      <description> damping derivative CYR(alpha) </description>
        <table>
          <independentVar lookup="row">aero/alpha-deg</independentVar>
          <tableData>
                   -15      0.912
                   -10      0.882
                    -5      0.852
                     0      0.876
                     5      0.958
                    10      0.962
                    15      0.974
                    20      0.819
                    25      0.483
                    30       0.59
                    35       1.21
                    40     -0.493
                    45      -1.04
                    50     -1.587
          </tableData>
        </table>
    </function>
    <function name="aero/coefficient/cyp">
      <description> damping derivative CYP(alpha) </description>
        <table>
          <independentVar lookup="row">aero/alpha-deg</independentVar>
          <tableData>
                   -15     -0.108
                   -10     -0.108
                    -5     -0.108
                     0     -0.188
                     5       0.11
                    10      0.258
                    15      0.226
                    20      0.344
                    25      0.362
                    30      0.611
                    35      0.529
                    40      0.298
                    45     -0.227
                    50     -0.752
          </tableData>
        </table>
    </function>
    <function name="aero/coefficient/czq">
      <description> damping derivative CZQ(alpha) </description>
        <table>
          <independentVar lookup="row">aero/alpha-deg</independentVar>
          <tableData>
                   -15        8.2
                   -10       -8.8
                    -5      -25.8
                     0      -28.9
                     5      -31.4
                    10      -31.2
                    15      -30.7
                    20      -27.7
                    25      -28.2
                    30        -29
                    35      -29.8
                    40      -38.3
                    45      -35.3
                    50      -32.3
          </tableData>
        </table>
    </function>
    <function name="aero/coefficient/clr">
      <description> damping derivative CLR(alpha) </description>
        <table>
          <independentVar lookup="row">aero/alpha-deg</independentVar>
          <tableData>
                   -15     -0.226
                   -10     -0.126
                    -5     -0.026
                     0      0.063
                     5      0.113
                    10      0.208
                    15       0.23
                    20      0.319
                    25      0.437
                    30       0.68
                    35        0.1
                    40      0.447
                    45      -0.33
                    50     -1.107
          </tableData>
        </table>
    </function>
    <function name="aero/coefficient/clp">
      <description> damping derivative CLP(alpha) </description>
        <table>
          <independentVar lookup="row">aero/alpha-deg</independentVar>
          <tableData>
                   -15     -0.361
                   -10      -0.36
                    -5     -0.359
                     0     -0.443
                     5      -0.42
                    10     -0.383
                    15     -0.375
                    20     -0.329
                    25     -0.294
                    30      -0.23
                    35      -0.21
                    40      -0.12
                    45       -0.1
                    50      -0.08
          </tableData>
        </table>
    </function>
    <function name="aero/coefficient/cmq">
      <description> damping derivative CMQ(alpha) </description>
        <table>
          <independentVar lookup="row">aero/alpha-deg</independentVar>
          <tableData>
                   -15      -9.02
                   -10      -7.21
                    -5       -5.4
                     0      -5.23
                     5      -5.26
                    10      -6.11
                    15      -6.64
                    20      -5.69
                    25         -6
                    30       -6.2
                    35       -6.4
                    40       -6.6
                    45         -6
                    50       -5.4
          </tableData>
        </table>
    </function>
    <function name="aero/coefficient/cnr">
      <description> damping derivative CNR(alpha) </description>
        <table>
          <independentVar lookup="row">aero/alpha-deg</independentVar>
          <tableData>
                   -15     -0.397
                   -10      -0.38
                    -5     -0.363
                     0     -0.378
                     5     -0.386
                    10      -0.37
                    15     -0.453
                    20      -0.55
                    25     -0.582
                    30     -0.595
                    35     -0.637
                    40      -1.02
                    45      -0.84
                    50      -0.66
          </tableData>
        </table>
    </function>
    <function name="aero/coefficient/cnp">
      <description> damping derivative CNP(alpha) </description>
        <table>
          <independentVar lookup="row">aero/alpha-deg</independentVar>
          <tableData>
                   -15       0.07
                   -10      0.061
                    -5      0.052
                     0      0.052
                     5     -0.012
                    10     -0.013
                    15     -0.024
                    20       0.05
                    25       0.15
                    30       0.13
                    35      0.158
                    40       0.24
                    45       0.15
                    50       0.06
          </tableData>
        </table>
    </function>
    <axis name="X">
      <function name="aero/force/x">
        <product>
          <property>aero/qbar-psf</property> <property>metrics/Sw-sqft</property>
          <sum>
            <property>aero/coefficient/cx-basic</property>
            <product> <property>aero/ci2vel</property> <property>velocities/q-rad_sec</property> <property>aero/coefficient/cxq</property> </product>
          </sum>
        </product>
      </function>
    </axis>
    <axis name="Y">
      <function name="aero/force/y">
        <product>
          <property>aero/qbar-psf</property> <property>metrics/Sw-sqft</property>
          <sum>
            <product> <value> -0.02 </value> <property>aero/beta-deg</property> </product>
            <product> <value> 0.00105 </value> <property>fcs/left-aileron-pos-deg</property> </product>
            <product> <value> 0.0028666666666666667 </value> <property>fcs/rudder-pos-deg</property> </product>
            <product> <property>aero/bi2vel</property>
              <sum>
                <product> <property>aero/coefficient/cyr</property> <property>velocities/r-rad_sec</property> </product>
                <product> <property>aero/coefficient/cyp</property> <property>velocities/p-rad_sec</property> </product>
              </sum>
            </product>
          </sum>
        </product>
      </function>
    </axis>
    <axis name="Z">
      <function name="aero/force/z">
        <product>
          <property>aero/qbar-psf</property> <property>metrics/Sw-sqft</property>
          <sum>
            <product>
              <property>aero/coefficient/cz-alpha</property>
              <difference> <value> 1.0 </value>
                <pow> <quotient> <property>aero/beta-deg</property> <value> 57.3 </value> </quotient> <value> 2.0 </value> </pow>
              </difference>
            </product>
            <product> <value> -0.0076 </value> <property>fcs/elevator-pos-deg</property> </product>
            <product> <property>aero/ci2vel</property> <property>velocities/q-rad_sec</property> <property>aero/coefficient/czq</property> </product>
          </sum>
        </product>
      </function>
    </axis>
    <axis name="ROLL">
      <function name="aero/moment/roll">
        <product>
          <property>aero/qbar-psf</property> <property>metrics/Sw-sqft</property> <property>metrics/bw-ft</property>
          <sum>
            <product> <property>aero/coefficient/cl-beta-abs</property> <sign> <property>aero/beta-deg</property> </sign> </product>
            <product> <property>aero/coefficient/dlda</property> <property>fcs/left-aileron-pos-deg</property> <value> 0.05 </value> </product>
            <product> <property>aero/coefficient/dldr</property> <property>fcs/rudder-pos-deg</property> <value> 0.033333333333333333 </value> </product>
            <product> <property>aero/bi2vel</property>
              <sum>
                <product> <property>aero/coefficient/clr</property> <property>velocities/r-rad_sec</property> </product>
                <product> <property>aero/coefficient/clp</property> <property>velocities/p-rad_sec</property> </product>
              </sum>
            </product>
          </sum>
        </product>
      </function>
    </axis>
    <axis name="PITCH">
      <function name="aero/moment/pitch">
        <product>
          <property>aero/qbar-psf</property> <property>metrics/Sw-sqft</property> <property>metrics/cbarw-ft</property>
          <sum>
            <property>aero/coefficient/cm-basic</property>
            <product> <property>aero/ci2vel</property> <property>velocities/q-rad_sec</property> <property>aero/coefficient/cmq</property> </product>
          </sum>
        </product>
      </function>
      <function name="aero/moment/engine-gyro-pitch">
        <description> engine angular momentum: -HX r [lbf ft] </description>
        <product> <value> -160.0 </value> <property>velocities/r-rad_sec</property> </product>
      </function>
    </axis>
    <axis name="YAW">
      <function name="aero/moment/yaw">
        <product>
          <property>aero/qbar-psf</property> <property>metrics/Sw-sqft</property> <property>metrics/bw-ft</property>
          <sum>
            <product> <property>aero/coefficient/cn-beta-abs</property> <sign> <property>aero/beta-deg</property> </sign> </product>
            <product> <property>aero/coefficient/dnda</property> <property>fcs/left-aileron-pos-deg</property> <value> 0.05 </value> </product>
            <product> <property>aero/coefficient/dndr</property> <property>fcs/rudder-pos-deg</property> <value> 0.033333333333333333 </value> </product>
            <product> <property>aero/bi2vel</property>
              <sum>
                <product> <property>aero/coefficient/cnr</property> <property>velocities/r-rad_sec</property> </product>
                <product> <property>aero/coefficient/cnp</property> <property>velocities/p-rad_sec</property> </product>
              </sum>
            </product>
          </sum>
        </product>
      </function>
      <function name="aero/moment/engine-gyro-yaw">
        <description> engine angular momentum: +HX q [lbf ft] </description>
        <product> <value> 160.0 </value> <property>velocities/q-rad_sec</property> </product>
      </function>
    </axis>
  </aerodynamics>

  <external_reactions>
    <force name="engine" frame="BODY">
      <function> <property>propulsion/engine/thrust-lbs</property> </function>
      <location unit="IN"> <x> 0.0 </x> <y> 0.0 </y> <z> 0.0 </z> </location>
      <direction> <x> 1.0 </x> <y> 0.0 </y> <z> 0.0 </z> </direction>
    </force>
  </external_reactions>
</fdm_config>
