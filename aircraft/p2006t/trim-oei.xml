<?xml version="1.0"?>
<!-- One engine out (the right one, engine[1], stopped and feathered): JSBSim's full trim
     without that engine's throttle; the live engine's throttle, elevator, ailerons, rudder
     and the attitude balance the asymmetric thrust. Used by the single-engine climb check:
     sortie trim, root ".", aircraft p2006t, init cruise_init, spec this file. -->
<trim mode="full">
  <remove name="fcs/throttle-cmd-norm[1]"/>
</trim>
