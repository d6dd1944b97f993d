<?xml version="1.0"?>
<!--
  16 x 8 in two-blade fixed-pitch wooden propeller for the Zenoah G-26A (the size the
  Big Stik builders' guides recommend for 25-26 cm^3 engines).

  The source material gives no propeller data. These C_THRUST / C_POWER curves are ours: smooth
  fits with the shape and levels of wind-tunnel data for pitch/diameter 0.5 propellers of this
  size in the UIUC Propeller Data Site (Brandt and Selig, AIAA 2011-1255): static CT 0.105 and
  CP 0.046, peak efficiency about 0.70 near J = 0.5, zero thrust near J = 0.72.
    CT(J) = 0.105 - 0.02 J - 0.17 J^2     CP(J) = 0.046 + 0.015 J - 0.065 J^2 (J <= 0.8)
  Beyond J = 0.8 the blade is windmilling; the curves are continued to J = 1.2 with the
  slopes of the same data. Ixx: 16 in wooden prop, about 0.06 kg (2 oz) spread along the blade
  (mL^2/12 with L = 0.406 m) = 0.0008 kg m^2 = 0.0006 slug ft^2.
-->
<propeller name="16x8 fixed pitch">
  <ixx unit="SLUG*FT2"> 0.0006 </ixx>
  <diameter unit="IN"> 16.0 </diameter>
  <numblades> 2 </numblades>
  <minpitch> 0 </minpitch>
  <maxpitch> 0 </maxpitch>

  <table name="C_THRUST" type="internal">
    <tableData>
      0.0   0.1050
      0.1   0.1013
      0.2   0.0942
      0.3   0.0837
      0.4   0.0698
      0.5   0.0525
      0.6   0.0318
      0.7   0.0077
      0.8  -0.0198
      1.0  -0.0600
      1.2  -0.1000
    </tableData>
  </table>

  <table name="C_POWER" type="internal">
    <tableData>
      0.0   0.0460
      0.1   0.0469
      0.2   0.0464
      0.3   0.0446
      0.4   0.0416
      0.5   0.0372
      0.6   0.0316
      0.7   0.0246
      0.8   0.0164
      1.0   0.0000
      1.2  -0.0200
    </tableData>
  </table>
</propeller>
