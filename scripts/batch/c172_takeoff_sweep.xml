<?xml version="1.0"?>
<!-- The C172 takeoff and climb to 1000 ft over its flap setting and its rear-seat payload: 3 x 4 = 12
     flights of scripts/c172/takeoff.xml. The payload is an aircraft value (an input's initial value), so
     the batch builds one vehicle per payload and shares it among that payload's flap settings.
     kestrel batch scripts/batch/c172_takeoff_sweep.xml writes out/batch/summary.csv. -->
<batch name="C172 takeoff over flaps and payload">
  <sweep script="../c172/takeoff.xml">
    <parameter name="flaps" path="script/trim/set[signal=controls/flaps]@value" values="0 0.3333 0.6667"/>
    <parameter name="rear payload" path="aircraft/inputs/signal[payload/passengers]@initial" unit="kg"
               values="0 60 120 170"/>
  </sweep>
  <summary>
    <end signal="time" unit="s" header="time to 1000 ft"/>
    <max signal="velocity/calibrated-airspeed" unit="kt"/>
    <max signal="velocity/climb-rate" unit="ft/min"/>
    <min signal="attitude/pitch" unit="deg"/>
  </summary>
</batch>
