<?xml version="1.0"?>
<!-- Both engines at one throttle (set fcs/throttle-link-norm=1, Systems/p2006t_fcs.xml): JSBSim's
     full trim without the right throttle, which follows the left. With both throttles free the
     trim has one variable too many (a throttle split trades against rudder and bank) and can
     end on a lopsided split. Used by the performance checks:
     sortie trim, root ".", aircraft p2006t, init cruise_init, spec this file,
     property fcs/throttle-link-norm=1. -->
<trim mode="full">
  <remove name="fcs/throttle-cmd-norm[1]"/>
</trim>
