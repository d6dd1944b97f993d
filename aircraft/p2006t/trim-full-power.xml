<?xml version="1.0"?>
<!-- Full power, the flight path free: JSBSim's full trim without the throttle (set every
     fcs/throttle-cmd-norm[n] to 1, or 0 for a stopped engine) and without the flight-path
     target, so the trim finds the steady climb (or descent) the engines give at that speed.
     The best rate of climb is then read, not searched for. Used by the climb and ceiling checks
     (tests/acceptance/test_bundled_p2006t_performance.cpp, campaigns/p2006t_feasibility.py):
     sortie trim, root ".", aircraft p2006t, init cruise_init, spec this file. -->
<trim mode="full">
  <remove name="fcs/throttle-cmd-norm"/>
  <remove name="flight-path/gamma-rad"/>
</trim>
