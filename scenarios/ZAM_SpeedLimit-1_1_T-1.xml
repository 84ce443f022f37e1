<?xml version="1.0" encoding="UTF-8"?>
<commonRoad benchmarkID="ZAM_SpeedLimit-1_1_T-1" commonRoadVersion="2020a" author="rtplan" affiliation="rtplan" source="hand-made" tags="urban" date="2026-12-22" timeStepSize="0.1">
  <location><geoNameId>-999</geoNameId><gpsLatitude>999</gpsLatitude><gpsLongitude>999</gpsLongitude></location>
  <lanelet id="1">
    <leftBound><point><x>0.0</x><y>1.75</y></point><point><x>50.0</x><y>1.75</y></point><point><x>100.0</x><y>1.75</y></point><lineMarking>solid</lineMarking></leftBound>
    <rightBound><point><x>0.0</x><y>-1.75</y></point><point><x>50.0</x><y>-1.75</y></point><point><x>100.0</x><y>-1.75</y></point><lineMarking>solid</lineMarking></rightBound>
    <successor ref="2"/>
    <laneletType>urban</laneletType>
    <trafficSignRef ref="11"/>
  </lanelet>
  <lanelet id="2">
    <leftBound><point><x>100.0</x><y>1.75</y></point><point><x>250.0</x><y>1.75</y></point><point><x>400.0</x><y>1.75</y></point><lineMarking>solid</lineMarking></leftBound>
    <rightBound><point><x>100.0</x><y>-1.75</y></point><point><x>250.0</x><y>-1.75</y></point><point><x>400.0</x><y>-1.75</y></point><lineMarking>solid</lineMarking></rightBound>
    <predecessor ref="1"/>
    <laneletType>urban</laneletType>
    <trafficSignRef ref="12"/>
  </lanelet>
  <trafficSign id="11"><trafficSignElement><trafficSignID>274</trafficSignID><additionalValue>13.89</additionalValue></trafficSignElement><position><point><x>1.0</x><y>-2.5</y></point></position><virtual>false</virtual></trafficSign>
  <trafficSign id="12"><trafficSignElement><trafficSignID>274</trafficSignID><additionalValue>8.33</additionalValue></trafficSignElement><position><point><x>100.0</x><y>-2.5</y></point></position><virtual>false</virtual></trafficSign>
  <planningProblem id="1">
    <initialState><position><point><x>10.0</x><y>0.0</y></point></position><orientation><exact>0.0</exact></orientation><time><exact>0</exact></time><velocity><exact>13.5</exact></velocity><acceleration><exact>0.0</exact></acceleration><yawRate><exact>0.0</exact></yawRate><slipAngle><exact>0.0</exact></slipAngle></initialState>
    <goalState>
      <time><intervalStart>0</intervalStart><intervalEnd>500</intervalEnd></time>
      <position><rectangle><length>40.0</length><width>3.5</width><orientation>0.0</orientation><center><x>320.0</x><y>0.0</y></center></rectangle></position>
    </goalState>
  </planningProblem>
</commonRoad>
