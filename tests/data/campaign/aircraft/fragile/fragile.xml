<?xml version="1.0"?>
<!-- The campaign test ball with an inertia dispersion of one sigma = nominal: about one run in six
     gets ixx <= 0 and must be recorded as failed while the others complete. -->
<fdm_config name="fragile" version="2.0" release="BETA">
  <metrics>
    <wingarea unit="FT2"> 0.1963495 </wingarea>
    <wingspan unit="FT"> 0.5 </wingspan>
    <chord unit="FT"> 0.5 </chord>
    <location name="AERORP" unit="IN"> <x> 0.0 </x> <y> 0.0 </y> <z> 0.0 </z> </location>
    <location name="EYEPOINT" unit="IN"> <x> 0.0 </x> <y> 0.0 </y> <z> 0.0 </z> </location>
    <location name="VRP" unit="IN"> <x> 0.0 </x> <y> 0.0 </y> <z> 0.0 </z> </location>
  </metrics>
  <mass_balance>
    <ixx unit="SLUG*FT2" dispersion="3.6" type="gaussian"> 3.6 </ixx>
    <iyy unit="SLUG*FT2"> 3.6 </iyy>
    <izz unit="SLUG*FT2"> 3.6 </izz>
    <emptywt unit="SLUG" dispersion="0.05" type="uniform"> 1.0 </emptywt>
    <location name="CG" unit="IN"> <x> 0.0 </x> <y> 0.0 </y> <z> 0.0 </z> </location>
  </mass_balance>
  <ground_reactions/>
  <aerodynamics>
    <axis name="DRAG">
      <function name="aero/force/drag">
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <value dispersion="0.01" type="gaussian"> 0.1 </value>
        </product>
      </function>
    </axis>
    <axis name="ROLL">
      <function name="aero/moment/roll">
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>metrics/bw-ft</property>
          <value> 0.002 </value>
        </product>
      </function>
    </axis>
  </aerodynamics>
</fdm_config>
