<?xml version="1.0" encoding="UTF-8"?>
<runscript name="ball throw">
  <description>Campaign test: the ball flies 6 s unless it reaches the ground first.</description>
  <use aircraft="ball" initialize="launch"/>
  <run start="0.0" end="6" dt="0.008333333333333333">
    <event name="ground">
      <condition> position/h-agl-ft lt 0 </condition>
      <set name="simulation/terminate" value="1"/>
    </event>
  </run>
</runscript>
