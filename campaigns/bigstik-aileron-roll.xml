<?xml version="1.0"?>
<!--
  Giant Big Stik aileron roll, dispersed (issue 6, study 1): the published open-loop validation
  manoeuvre (trimmed flight, full aileron at 5 s, neutral at 6.5 s; script
  campaigns/scripts/bigstik_aileron_roll.xml) over mass, inertia and CG (the dispersion=
  attributes in aircraft/bigstik/bigstik.xml), aerodynamic coefficients (the factors of
  Systems/bigstik_fcs.xml), initial speed and wind.
  Run:     sortie campaign campaigns/bigstik-aileron-roll.xml
  Report:  sortie report <archive>
  Spreads (1 sigma, ours): coefficients 10% (roll damping and aileron power, the two that set
  the roll rate, drag and weathercock stiffness), lift 5%, Cm0 0.01 absolute; speed 3 ft/s;
  wind 6.6 ft/s (2 m/s) per horizontal component, the calm-day wind R/C flight tests are
  flown in. The wind is set just before the trim with the ground speed kept (JSBSim's rule),
  so a tail or head wind also lowers or raises the trimmed airspeed.
  Cm_alpha 3%: the published derivatives put the neutral point 1.47 MAC behind the CG (Cm_alpha
  / CL_alpha) and the tail's lift 2.06 MAC behind it (l_h / cbar); their difference is all the
  trim elevator has (-0.131 /rad of net pitch control), and a 10% spread (0.15 MAC per sigma)
  reversed it within 2.5 sigma, leaving one run in ten untrimmable. 3% is 4.4% MAC per sigma,
  the size of a neutral point estimate's error. With these spreads about 2% of the runs
  cannot trim within the 25 deg elevator throw (low airspeed in a tail wind with a low Cm0):
  those are reported as failed runs, with the trim's reason.
-->
<campaign name="bigstik-aileron-roll">
  <script root=".." file="campaigns/scripts/bigstik_aileron_roll.xml"/>
  <runs> 200 </runs>
  <seed> 20261216 </seed>
  <sampler> lhs </sampler>
  <time_limit unit="SEC"> 60 </time_limit>

  <dispersions>
    <dispersion name="Cl_p factor" property="aero/dispersion/Cl-p" distribution="normal" mean="1" sigma="0.1"/>
    <dispersion name="Cl_da factor" property="aero/dispersion/Cl-da" distribution="normal" mean="1" sigma="0.1"/>
    <dispersion name="CL factor" property="aero/dispersion/CL" distribution="normal" mean="1" sigma="0.05"/>
    <dispersion name="CD factor" property="aero/dispersion/CD" distribution="normal" mean="1" sigma="0.1"/>
    <dispersion name="Cm_alpha factor" property="aero/dispersion/Cm-alpha" distribution="normal" mean="1" sigma="0.03"/>
    <dispersion name="Cn_beta factor" property="aero/dispersion/Cn-beta" distribution="normal" mean="1" sigma="0.1"/>
    <dispersion name="Cm0" property="aero/bigstik/Cm0" distribution="normal" mean="0.15" sigma="0.01"/>
    <dispersion name="initial speed" property="ic/vt-fps" unit="FT/SEC" distribution="normal" mean="98" sigma="3"/>
    <dispersion name="wind north" property="study/wind-north-fps" unit="FT/SEC" distribution="normal" mean="0" sigma="6.6"/>
    <dispersion name="wind east" property="study/wind-east-fps" unit="FT/SEC" distribution="normal" mean="0" sigma="6.6"/>
  </dispersions>

  <record rate="20">
    <property> velocities/p-rad_sec </property>
    <property> attitude/phi-deg </property>
    <property> systems/roll-angle-integrated-rad </property>
    <property> attitude/theta-deg </property>
    <property> position/h-sl-ft </property>
    <property> velocities/vt-fps </property>
    <property> fcs/aileron-pos-rad </property>
  </record>

  <metrics>
    <metric name="peak roll rate" unit="deg/s" kind="max">
      <function> <product> <value> 57.29578 </value> <abs> <property> velocities/p-rad_sec </property> </abs> </product> </function>
    </metric>
    <metric name="peak roll angle" unit="deg" kind="max">
      <function> <product> <value> 57.29578 </value> <abs> <property> systems/roll-angle-integrated-rad </property> </abs> </product> </function>
    </metric>
    <metric name="altitude loss" unit="ft" kind="max">
      <function> <difference> <property> study/h0-ft </property> <property> position/h-sl-ft </property> </difference> </function>
    </metric>
    <!-- Time from the ailerons' return to neutral (6.5 s) until the wings are level for good
         (|phi| < 5 deg and |p| < 0.1 rad/s from then on): the last time they were not. (The
         first time they were is a poor measure: a run that has rolled 360 deg passes wings
         level with the roll rate crossing zero.) -->
    <metric name="time to wings level" unit="s" kind="max">
      <function>
        <ifthen>
          <or>
            <gt> <abs> <property> attitude/phi-deg </property> </abs> <value> 5 </value> </gt>
            <gt> <abs> <property> velocities/p-rad_sec </property> </abs> <value> 0.1 </value> </gt>
          </or>
          <difference> <property> simulation/sim-time-sec </property> <value> 6.5 </value> </difference>
          <value> 0 </value>
        </ifthen>
      </function>
    </metric>
  </metrics>

  <criteria>
    <criterion name="stays airborne" when="always">
      <test> position/h-agl-ft gt 20 </test>
    </criterion>
    <criterion name="wings level at the end" when="end">
      <test logic="AND">
        attitude/phi-deg lt 10
        attitude/phi-deg gt -10
      </test>
    </criterion>
  </criteria>
</campaign>
