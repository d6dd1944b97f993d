<?xml version="1.0"?>
<!--
  Abort capsule descent (issue 6, study 3): from the release state (aircraft/abort_capsule/
  release_init.xml, dispersed by campaigns/abort-capsule.xml) to impact, under a monthly
  reference atmosphere and a constant wind.

  Reference atmosphere: the temperature deviation from the 1976 US Standard Atmosphere for the
  month study/month (1-12) is written to atmosphere/delta-T by script events: at release from
  the month x altitude table, then on the way down once per 2,500 ft band with the table's
  value at the middle of the band (those one-column tables are the same table, interpolated).
  Each layer so flies at its month's temperature, as a range reference atmosphere is used. A
  single delta-T also shifts the pressure below it hydrostatically; refreshed every 2,500 ft
  the density differs from integrating the monthly profile by less than 1%.
  The table (deviation in Rankine against altitude in ft, one column per month) is ours:
  representative monthly means for a subtropical coastal launch range (Cape Canaveral-like),
  from climatological monthly mean surface temperatures (about 16 C in January to 28 C in
  July-August) and typical tropical radiosonde temperatures aloft (a troposphere warmer than
  the standard one and a tropopause near 16 km, colder). They show the method; use the range's
  own reference atmosphere for real work.

  Events: drogues at 24,000 ft descending (CdS in over 2 s), mains at 10,000 ft (CdS in over
  8 s, standing in for reefing); the run ends at impact (altitude above sea level below 0).
-->
<runscript name="abort capsule descent">
  <use aircraft="abort_capsule" initialize="release_init"/>
  <run start="0.0" end="900" dt="0.01">
    <property value="7"> study/month </property>
    <!-- Wind (constant, through the whole descent), written to the atmosphere at release:
         a value given to atmosphere/wind-* before the initial conditions is reset by them. -->
    <property value="0"> study/wind-north-fps </property>
    <property value="0"> study/wind-east-fps </property>

    <event name="wind">
      <condition> simulation/sim-time-sec ge 0 </condition>
      <set name="atmosphere/wind-north-fps"> <function> <p> study/wind-north-fps </p> </function> </set>
      <set name="atmosphere/wind-east-fps"> <function> <p> study/wind-east-fps </p> </function> </set>
    </event>

    <event name="reference atmosphere at release">
      <condition> simulation/sim-time-sec ge 0 </condition>
      <set name="atmosphere/delta-T">
        <function>
          <table>
            <independentVar lookup="row"> position/h-sl-ft </independentVar>
            <independentVar lookup="column"> study/month </independentVar>
            <tableData>
                       1      2      3      4      5      6      7      8      9     10     11     12
                 0     1.8    3.6    7.2   12.6   18.0   21.6   23.4   23.4   21.6   16.2    9.0    3.6
             10000    10.8   10.8   12.6   14.4   18.0   21.6   23.4   23.4   21.6   18.0   14.4   12.6
             20000    12.6   12.6   14.4   16.2   18.0   19.8   21.6   21.6   19.8   18.0   16.2   14.4
             30000    12.6   12.6   14.4   16.2   19.8   21.6   23.4   23.4   21.6   18.0   14.4   12.6
             40000     3.6    3.6    3.6    5.4    7.2    9.0    9.0    9.0    9.0    7.2    5.4    3.6
             50000   -10.8  -10.8  -12.6  -14.4  -18.0  -19.8  -21.6  -21.6  -19.8  -16.2  -12.6  -10.8
            </tableData>
          </table>
        </function>
      </set>
    </event>

    <event name="reference atmosphere 47500-50000 ft">
      <condition>
        position/h-sl-ft le 50000
        position/h-sl-ft gt 47500
        velocities/h-dot-fps lt 0
      </condition>
      <set name="atmosphere/delta-T">
        <function> <table> <independentVar> study/month </independentVar> <tableData>
             1  -9.000
             2  -9.000
             3 -10.575
             4 -11.925
             5 -14.850
             6 -16.200
             7 -17.775
             8 -17.775
             9 -16.200
            10 -13.275
            11 -10.350
            12  -9.000
        </tableData> </table> </function>
      </set>
    </event>
    <event name="reference atmosphere 45000-47500 ft">
      <condition>
        position/h-sl-ft le 47500
        position/h-sl-ft gt 45000
        velocities/h-dot-fps lt 0
      </condition>
      <set name="atmosphere/delta-T">
        <function> <table> <independentVar> study/month </independentVar> <tableData>
             1  -5.400
             2  -5.400
             3  -6.525
             4  -6.975
             5  -8.550
             6  -9.000
             7 -10.125
             8 -10.125
             9  -9.000
            10  -7.425
            11  -5.850
            12  -5.400
        </tableData> </table> </function>
      </set>
    </event>
    <event name="reference atmosphere 42500-45000 ft">
      <condition>
        position/h-sl-ft le 45000
        position/h-sl-ft gt 42500
        velocities/h-dot-fps lt 0
      </condition>
      <set name="atmosphere/delta-T">
        <function> <table> <independentVar> study/month </independentVar> <tableData>
             1  -1.800
             2  -1.800
             3  -2.475
             4  -2.025
             5  -2.250
             6  -1.800
             7  -2.475
             8  -2.475
             9  -1.800
            10  -1.575
            11  -1.350
            12  -1.800
        </tableData> </table> </function>
      </set>
    </event>
    <event name="reference atmosphere 40000-42500 ft">
      <condition>
        position/h-sl-ft le 42500
        position/h-sl-ft gt 40000
        velocities/h-dot-fps lt 0
      </condition>
      <set name="atmosphere/delta-T">
        <function> <table> <independentVar> study/month </independentVar> <tableData>
             1   1.800
             2   1.800
             3   1.575
             4   2.925
             5   4.050
             6   5.400
             7   5.175
             8   5.175
             9   5.400
            10   4.275
            11   3.150
            12   1.800
        </tableData> </table> </function>
      </set>
    </event>
    <event name="reference atmosphere 37500-40000 ft">
      <condition>
        position/h-sl-ft le 40000
        position/h-sl-ft gt 37500
        velocities/h-dot-fps lt 0
      </condition>
      <set name="atmosphere/delta-T">
        <function> <table> <independentVar> study/month </independentVar> <tableData>
             1   4.725
             2   4.725
             3   4.950
             4   6.750
             5   8.775
             6  10.575
             7  10.800
             8  10.800
             9  10.575
            10   8.550
            11   6.525
            12   4.725
        </tableData> </table> </function>
      </set>
    </event>
    <event name="reference atmosphere 35000-37500 ft">
      <condition>
        position/h-sl-ft le 37500
        position/h-sl-ft gt 35000
        velocities/h-dot-fps lt 0
      </condition>
      <set name="atmosphere/delta-T">
        <function> <table> <independentVar> study/month </independentVar> <tableData>
             1   6.975
             2   6.975
             3   7.650
             4   9.450
             5  11.925
             6  13.725
             7  14.400
             8  14.400
             9  13.725
            10  11.250
            11   8.775
            12   6.975
        </tableData> </table> </function>
      </set>
    </event>
    <event name="reference atmosphere 32500-35000 ft">
      <condition>
        position/h-sl-ft le 35000
        position/h-sl-ft gt 32500
        velocities/h-dot-fps lt 0
      </condition>
      <set name="atmosphere/delta-T">
        <function> <table> <independentVar> study/month </independentVar> <tableData>
             1   9.225
             2   9.225
             3  10.350
             4  12.150
             5  15.075
             6  16.875
             7  18.000
             8  18.000
             9  16.875
            10  13.950
            11  11.025
            12   9.225
        </tableData> </table> </function>
      </set>
    </event>
    <event name="reference atmosphere 30000-32500 ft">
      <condition>
        position/h-sl-ft le 32500
        position/h-sl-ft gt 30000
        velocities/h-dot-fps lt 0
      </condition>
      <set name="atmosphere/delta-T">
        <function> <table> <independentVar> study/month </independentVar> <tableData>
             1  11.475
             2  11.475
             3  13.050
             4  14.850
             5  18.225
             6  20.025
             7  21.600
             8  21.600
             9  20.025
            10  16.650
            11  13.275
            12  11.475
        </tableData> </table> </function>
      </set>
    </event>
    <event name="reference atmosphere 27500-30000 ft">
      <condition>
        position/h-sl-ft le 30000
        position/h-sl-ft gt 27500
        velocities/h-dot-fps lt 0
      </condition>
      <set name="atmosphere/delta-T">
        <function> <table> <independentVar> study/month </independentVar> <tableData>
             1  12.600
             2  12.600
             3  14.400
             4  16.200
             5  19.575
             6  21.375
             7  23.175
             8  23.175
             9  21.375
            10  18.000
            11  14.625
            12  12.825
        </tableData> </table> </function>
      </set>
    </event>
    <event name="reference atmosphere 25000-27500 ft">
      <condition>
        position/h-sl-ft le 27500
        position/h-sl-ft gt 25000
        velocities/h-dot-fps lt 0
      </condition>
      <set name="atmosphere/delta-T">
        <function> <table> <independentVar> study/month </independentVar> <tableData>
             1  12.600
             2  12.600
             3  14.400
             4  16.200
             5  19.125
             6  20.925
             7  22.725
             8  22.725
             9  20.925
            10  18.000
            11  15.075
            12  13.275
        </tableData> </table> </function>
      </set>
    </event>
    <event name="reference atmosphere 22500-25000 ft">
      <condition>
        position/h-sl-ft le 25000
        position/h-sl-ft gt 22500
        velocities/h-dot-fps lt 0
      </condition>
      <set name="atmosphere/delta-T">
        <function> <table> <independentVar> study/month </independentVar> <tableData>
             1  12.600
             2  12.600
             3  14.400
             4  16.200
             5  18.675
             6  20.475
             7  22.275
             8  22.275
             9  20.475
            10  18.000
            11  15.525
            12  13.725
        </tableData> </table> </function>
      </set>
    </event>
    <event name="reference atmosphere 20000-22500 ft">
      <condition>
        position/h-sl-ft le 22500
        position/h-sl-ft gt 20000
        velocities/h-dot-fps lt 0
      </condition>
      <set name="atmosphere/delta-T">
        <function> <table> <independentVar> study/month </independentVar> <tableData>
             1  12.600
             2  12.600
             3  14.400
             4  16.200
             5  18.225
             6  20.025
             7  21.825
             8  21.825
             9  20.025
            10  18.000
            11  15.975
            12  14.175
        </tableData> </table> </function>
      </set>
    </event>
    <event name="reference atmosphere 17500-20000 ft">
      <condition>
        position/h-sl-ft le 20000
        position/h-sl-ft gt 17500
        velocities/h-dot-fps lt 0
      </condition>
      <set name="atmosphere/delta-T">
        <function> <table> <independentVar> study/month </independentVar> <tableData>
             1  12.375
             2  12.375
             3  14.175
             4  15.975
             5  18.000
             6  20.025
             7  21.825
             8  21.825
             9  20.025
            10  18.000
            11  15.975
            12  14.175
        </tableData> </table> </function>
      </set>
    </event>
    <event name="reference atmosphere 15000-17500 ft">
      <condition>
        position/h-sl-ft le 17500
        position/h-sl-ft gt 15000
        velocities/h-dot-fps lt 0
      </condition>
      <set name="atmosphere/delta-T">
        <function> <table> <independentVar> study/month </independentVar> <tableData>
             1  11.925
             2  11.925
             3  13.725
             4  15.525
             5  18.000
             6  20.475
             7  22.275
             8  22.275
             9  20.475
            10  18.000
            11  15.525
            12  13.725
        </tableData> </table> </function>
      </set>
    </event>
    <event name="reference atmosphere 12500-15000 ft">
      <condition>
        position/h-sl-ft le 15000
        position/h-sl-ft gt 12500
        velocities/h-dot-fps lt 0
      </condition>
      <set name="atmosphere/delta-T">
        <function> <table> <independentVar> study/month </independentVar> <tableData>
             1  11.475
             2  11.475
             3  13.275
             4  15.075
             5  18.000
             6  20.925
             7  22.725
             8  22.725
             9  20.925
            10  18.000
            11  15.075
            12  13.275
        </tableData> </table> </function>
      </set>
    </event>
    <event name="reference atmosphere 10000-12500 ft">
      <condition>
        position/h-sl-ft le 12500
        position/h-sl-ft gt 10000
        velocities/h-dot-fps lt 0
      </condition>
      <set name="atmosphere/delta-T">
        <function> <table> <independentVar> study/month </independentVar> <tableData>
             1  11.025
             2  11.025
             3  12.825
             4  14.625
             5  18.000
             6  21.375
             7  23.175
             8  23.175
             9  21.375
            10  18.000
            11  14.625
            12  12.825
        </tableData> </table> </function>
      </set>
    </event>
    <event name="reference atmosphere 7500-10000 ft">
      <condition>
        position/h-sl-ft le 10000
        position/h-sl-ft gt 7500
        velocities/h-dot-fps lt 0
      </condition>
      <set name="atmosphere/delta-T">
        <function> <table> <independentVar> study/month </independentVar> <tableData>
             1   9.675
             2   9.900
             3  11.925
             4  14.175
             5  18.000
             6  21.600
             7  23.400
             8  23.400
             9  21.600
            10  17.775
            11  13.725
            12  11.475
        </tableData> </table> </function>
      </set>
    </event>
    <event name="reference atmosphere 5000-7500 ft">
      <condition>
        position/h-sl-ft le 7500
        position/h-sl-ft gt 5000
        velocities/h-dot-fps lt 0
      </condition>
      <set name="atmosphere/delta-T">
        <function> <table> <independentVar> study/month </independentVar> <tableData>
             1   7.425
             2   8.100
             3  10.575
             4  13.725
             5  18.000
             6  21.600
             7  23.400
             8  23.400
             9  21.600
            10  17.325
            11  12.375
            12   9.225
        </tableData> </table> </function>
      </set>
    </event>
    <event name="reference atmosphere 2500-5000 ft">
      <condition>
        position/h-sl-ft le 5000
        position/h-sl-ft gt 2500
        velocities/h-dot-fps lt 0
      </condition>
      <set name="atmosphere/delta-T">
        <function> <table> <independentVar> study/month </independentVar> <tableData>
             1   5.175
             2   6.300
             3   9.225
             4  13.275
             5  18.000
             6  21.600
             7  23.400
             8  23.400
             9  21.600
            10  16.875
            11  11.025
            12   6.975
        </tableData> </table> </function>
      </set>
    </event>
    <event name="reference atmosphere 0-2500 ft">
      <condition>
        position/h-sl-ft le 2500
        position/h-sl-ft gt 0
        velocities/h-dot-fps lt 0
      </condition>
      <set name="atmosphere/delta-T">
        <function> <table> <independentVar> study/month </independentVar> <tableData>
             1   2.925
             2   4.500
             3   7.875
             4  12.825
             5  18.000
             6  21.600
             7  23.400
             8  23.400
             9  21.600
            10  16.425
            11   9.675
            12   4.725
        </tableData> </table> </function>
      </set>
    </event>

    <event name="drogues">
      <condition>
        position/h-sl-ft le 24000
        velocities/h-dot-fps lt 0
      </condition>
      <set name="systems/chutes/drogue-cmd" value="1" action="FG_RAMP" tc="2"/>
    </event>
    <event name="mains">
      <condition>
        position/h-sl-ft le 10000
        velocities/h-dot-fps lt 0
      </condition>
      <set name="systems/chutes/drogue-cmd" value="0"/>
      <set name="systems/chutes/main-cmd" value="1" action="FG_RAMP" tc="8"/>
    </event>
    <event name="impact">
      <condition> position/h-sl-ft lt 0 </condition>
      <set name="simulation/terminate" value="1"/>
    </event>
  </run>
</runscript>
