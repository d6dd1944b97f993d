<?xml version="1.0"?>
<!--
  MT-Propeller MTV-21-A-C-F/CF178-05: two-blade hydraulic constant-speed, full-feathering
  propeller of the Tecnam P2006T.
  Published (source material): Ixx 0.3 kg m^2, diameter 1.78 m, 2 blades, pitch 10-30 deg,
  constant speed, full feathering, and one C_THRUST and one C_POWER curve against advance
  ratio J (J = 0.4 ... 1.3, the rows marked "published" below).
  Ours, so that JSBSim's constant-speed governor (which needs coefficients against J and blade
  angle) and feathering work:
  - Blade angle: the published curves are used as the 20 deg column. Their efficiency
    J CT / CP is 0.826 at every J, i.e. they describe an ideal constant-speed propeller on its
    operating line; we keep that efficiency at every blade angle by scaling CT and CP together
    with the blade angle (x 0.5 at 10 deg, x 1.5 at 30 deg). The governor then finds the blade
    angle that absorbs the engine's power at the commanded rpm.
  - 85 deg column: feathered (CT -0.005, CP 0), so a feathered dead engine stops its propeller.
    maxpitch is this feather angle; normal operation stays in 10-30 deg.
  - J = 0 and 0.2 rows (take-off) and J = 1.6 ... 2.4 (windmilling) are extrapolations: static
    CT/CP = 1.9 (3.9 lbf per hp at 2388 rpm, usual for constant-speed props), thrust falling to
    zero near J = 1.9.
  Gear ratio: the Rotax 912 S gearbox, 2.43 : 1 (5800 engine rpm = 2388 propeller rpm); the
  governor holds 1800-2388 propeller rpm (fcs/advance-cmd-norm 0 ... 1).
  Installation (ours): the published curves are the isolated propeller's (free air). Installed
  as a tractor on a wing nacelle, part of its thrust is lost to the airframe: the nacelle's
  blockage of the flow through the disc and the pressure rise on the nacelle behind it
  (ESDU 85015 introduces these effects and the thrust/drag bookkeeping that counts them as a
  thrust decrement; ESDU 86017 is the method for a propeller ahead of a body), and the
  scrubbing drag of the nacelle and wing in the slipstream (Raymer, Aircraft Design: A
  Conceptual Approach, ch. 13). Typical losses are 3-8% of the isolated thrust. Not estimated
  from the geometry (the nacelle lines are not published; scrubbing alone, with the slipstream's
  dynamic pressure rise T / A_disc = 13 psf at the best climb over about 65 ft^2 of nacelle and
  wing per side, Cf x form factor 0.006, is about 1.5%): the factor is fitted to the figures
  within that range. Without a loss the two climb figures are inconsistent (one engine's
  thrust power over the weight 948 ft/min, at most 938 allowed; tests/acceptance/
  test_bundled_p2006t_performance.cpp, ClimbFiguresNeedAnInstallationLoss); the most margin
  on the six figures is at the largest typical loss, 8% (campaigns/p2006t_feasibility.py):
  <ct_factor> 0.92 (published, i.e. the tables as they stand: 1.0).
  <cp_factor> stays 1 (published): the loss is a thrust decrement, the engine still delivers
  and the propeller absorbs the published power. (A cp_factor c would only move the governed
  blade angle: CT and CP scale together with the blade angle here, so the thrust would scale
  by 1 / c, a second loss factor in disguise.) The published tables are unchanged.
-->
<propeller name="MTV-21-A-C-F">
  <ixx unit="KG*M2"> 0.3 </ixx>
  <diameter unit="M"> 1.78 </diameter>
  <numblades> 2 </numblades>
  <gearratio> 2.43 </gearratio>
  <minpitch> 10 </minpitch>
  <maxpitch> 85 </maxpitch>
  <minrpm> 1800 </minrpm>
  <maxrpm> 2388 </maxrpm>
  <!-- Installation (ours, the note above): thrust 0.92 x the isolated propeller's (published:
       the tables as they stand, 1.0); power absorbed as published (cp_factor 1). -->
  <ct_factor> 0.92 </ct_factor>
  <cp_factor> 1.0 </cp_factor>

  <!-- rows J = 0.4 ... 1.3, column 20: published -->
  <table name="C_THRUST" type="internal">
    <tableData>
           10        20        30        85
      0.00000  0.052500  0.105000  0.157500 -0.005000
      0.20000  0.054000  0.108000  0.162000 -0.005000
      0.40000  0.053955  0.107910  0.161865 -0.005000
      0.50044  0.052130  0.104260  0.156390 -0.005000
      0.59935  0.049502  0.099004  0.148506 -0.005000
      0.69968  0.046554  0.093108  0.139662 -0.005000
      0.80003  0.043342  0.086684  0.130026 -0.005000
      0.89901  0.040085  0.080170  0.120255 -0.005000
      0.99801  0.036980  0.073960  0.110940 -0.005000
      1.09840  0.033829  0.067659  0.101489 -0.005000
      1.19880  0.030898  0.061796  0.092694 -0.005000
      1.30000  0.028451  0.056902  0.085353 -0.005000
      1.60000  0.015000  0.030000  0.045000 -0.005000
      2.00000 -0.005000 -0.010000 -0.015000 -0.005000
      2.40000 -0.025000 -0.050000 -0.075000 -0.005000
    </tableData>
  </table>

  <!-- rows J = 0.4 ... 1.3, column 20: published -->
  <table name="C_POWER" type="internal">
    <tableData>
           10        20        30        85
      0.00000  0.028000  0.056000  0.084000  0.000000
      0.20000  0.027000  0.054000  0.081000  0.000000
      0.40000  0.026135  0.052271  0.078407  0.000000
      0.50044  0.031593  0.063186  0.094779  0.000000
      0.59935  0.035930  0.071859  0.107789  0.000000
      0.69968  0.039447  0.078893  0.118340  0.000000
      0.80003  0.041992  0.083984  0.125976  0.000000
      0.89901  0.043641  0.087283  0.130924  0.000000
      0.99801  0.044694  0.089389  0.134083  0.000000
      1.09840  0.045000  0.090000  0.135000  0.000000
      1.19880  0.044859  0.089717  0.134576  0.000000
      1.30000  0.044791  0.089583  0.134375  0.000000
      1.60000  0.035000  0.070000  0.105000  0.000000
      2.00000  0.015000  0.030000  0.045000  0.000000
      2.40000 -0.010000 -0.020000 -0.030000  0.000000
    </tableData>
  </table>
</propeller>
