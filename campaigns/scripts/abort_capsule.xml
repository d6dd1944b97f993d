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
             1  -9.00
             2  -9.00
             3 -10.58
             4 -11.93
             5 -14.85
             6 -16.20
             7 -17.78
             8 -17.78
             9 -16.20
            10 -13.28
            11 -10.35
            12  -9.00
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
             1  -5.40
             2  -5.40
             3  -6.53
             4  -6.98
             5  -8.55
             6  -9.00
             7 -10.12
             8 -10.12
             9  -9.00
            10  -7.42
            11  -5.85
            12  -5.40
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
             1  -1.80
             2  -1.80
             3  -2.48
             4  -2.02
             5  -2.25
             6  -1.80
             7  -2.48
             8  -2.48
             9  -1.80
            10  -1.57
            11  -1.35
            12  -1.80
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
             1   1.80
             2   1.80
             3   1.57
             4   2.93
             5   4.05
             6   5.40
             7   5.17
             8   5.17
             9   5.40
            10   4.28
            11   3.15
            12   1.80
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
             1   4.73
             2   4.73
             3   4.95
             4   6.75
             5   8.78
             6  10.58
             7  10.80
             8  10.80
             9  10.58
            10   8.55
            11   6.53
            12   4.73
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
             1   6.98
             2   6.98
             3   7.65
             4   9.45
             5  11.93
             6  13.72
             7  14.40
             8  14.40
             9  13.72
            10  11.25
            11   8.78
            12   6.98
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
             1   9.22
             2   9.22
             3  10.35
             4  12.15
             5  15.08
             6  16.88
             7  18.00
             8  18.00
             9  16.88
            10  13.95
            11  11.03
            12   9.22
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
             1  11.47
             2  11.47
             3  13.05
             4  14.85
             5  18.23
             6  20.03
             7  21.60
             8  21.60
             9  20.03
            10  16.65
            11  13.28
            12  11.47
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
             1  12.60
             2  12.60
             3  14.40
             4  16.20
             5  19.57
             6  21.38
             7  23.18
             8  23.18
             9  21.38
            10  18.00
            11  14.62
            12  12.83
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
             1  12.60
             2  12.60
             3  14.40
             4  16.20
             5  19.12
             6  20.93
             7  22.73
             8  22.73
             9  20.93
            10  18.00
            11  15.08
            12  13.28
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
             1  12.60
             2  12.60
             3  14.40
             4  16.20
             5  18.68
             6  20.48
             7  22.28
             8  22.28
             9  20.48
            10  18.00
            11  15.53
            12  13.72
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
             1  12.60
             2  12.60
             3  14.40
             4  16.20
             5  18.23
             6  20.03
             7  21.82
             8  21.82
             9  20.03
            10  18.00
            11  15.97
            12  14.18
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
             1  12.38
             2  12.38
             3  14.18
             4  15.97
             5  18.00
             6  20.03
             7  21.82
             8  21.82
             9  20.03
            10  18.00
            11  15.97
            12  14.18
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
             1  11.93
             2  11.93
             3  13.72
             4  15.53
             5  18.00
             6  20.48
             7  22.28
             8  22.28
             9  20.48
            10  18.00
            11  15.53
            12  13.72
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
             1  11.47
             2  11.47
             3  13.28
             4  15.08
             5  18.00
             6  20.93
             7  22.73
             8  22.73
             9  20.93
            10  18.00
            11  15.08
            12  13.28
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
             1  11.03
             2  11.03
             3  12.83
             4  14.62
             5  18.00
             6  21.38
             7  23.18
             8  23.18
             9  21.38
            10  18.00
            11  14.62
            12  12.83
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
             1   9.68
             2   9.90
             3  11.93
             4  14.18
             5  18.00
             6  21.60
             7  23.40
             8  23.40
             9  21.60
            10  17.78
            11  13.72
            12  11.47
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
             1   7.42
             2   8.10
             3  10.58
             4  13.72
             5  18.00
             6  21.60
             7  23.40
             8  23.40
             9  21.60
            10  17.32
            11  12.38
            12   9.22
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
             1   5.17
             2   6.30
             3   9.22
             4  13.28
             5  18.00
             6  21.60
             7  23.40
             8  23.40
             9  21.60
            10  16.88
            11  11.03
            12   6.98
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
             1   2.93
             2   4.50
             3   7.88
             4  12.83
             5  18.00
             6  21.60
             7  23.40
             8  23.40
             9  21.60
            10  16.43
            11   9.68
            12   4.73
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
