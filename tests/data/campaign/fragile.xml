<?xml version="1.0"?>
<!-- Diverging runs (tests/acceptance/test_campaign_failures.cpp): the model-file dispersion of
     ixx drives the inertia to zero or below in some runs. -->
<campaign name="fragile">
  <script root="." file="scripts/fragile.xml"/>
  <runs>40</runs>
  <seed>7</seed>
  <sampler>random</sampler>
  <record rate="10"><property>velocities/p-rad_sec</property></record>
  <metrics>
    <metric name="p_max" kind="max" unit="RAD/SEC"><property>velocities/p-rad_sec</property></metric>
  </metrics>
</campaign>
