<?xml version="1.0" encoding="UTF-8"?>
<commonRoad benchmarkID="ZAM_RedLight-1_1_T-1" commonRoadVersion="2020a" author="rtplan" affiliation="rtplan" source="hand-made" tags="urban" date="2026-12-22" timeStepSize="0.1">
  <location><geoNameId>-999</geoNameId><gpsLatitude>999</gpsLatitude><gpsLongitude>999</gpsLongitude></location>
  <lanelet id="1">
    <leftBound><point><x>0.0</x><y>1.75</y></point><point><x>50.0</x><y>1.75</y></point><point><x>100.0</x><y>1.75</y></point><lineMarking>solid</lineMarking></leftBound>
    <rightBound><point><x>0.0</x><y>-1.75</y></point><point><x>50.0</x><y>-1.75</y></point><point><x>100.0</x><y>-1.75</y></point><lineMarking>solid</lineMarking></rightBound>
    <successor ref="2"/>
    <laneletType>urban</laneletType>
    <trafficLightRef ref="21"/>
  </lanelet>
  <lanelet id="2">
    <leftBound><point><x>100.0</x><y>1.75</y></point><point><x>250.0</x><y>1.75</y></point><point><x>400.0</x><y>1.75</y></point><lineMarking>solid</lineMarking></leftBound>
    <rightBound><point><x>100.0</x><y>-1.75</y></point><point><x>250.0</x><y>-1.75</y></point><point><x>400.0</x><y>-1.75</y></point><lineMarking>solid</lineMarking></rightBound>
    <predecessor ref="1"/>
    <laneletType>urban</laneletType>
  </lanelet>
  <trafficLight id="21"><cycle><cycleElement><duration>20</duration><color>green</color></cycleElement><cycleElement><duration>30</duration><color>yellow</color></cycleElement><cycleElement><duration>100</duration><color>red</color></cycleElement><cycleElement><duration>20</duration><color>redYellow</color></cycleElement><timeOffset>0</timeOffset></cycle><position><point><x>100.0</x><y>-2.5</y></point></position><active>true</active></trafficLight>
  <planningProblem id="1">
    <initialState><position><point><x>5.0</x><y>0.0</y></point></position><orientation><exact>0.0</exact></orientation><time><exact>0</exact></time><velocity><exact>12.0</exact></velocity><acceleration><exact>0.0</exact></acceleration><yawRate><exact>0.0</exact></yawRate><slipAngle><exact>0.0</exact></slipAngle></initialState>
    <goalState>
      <time><intervalStart>0</intervalStart><intervalEnd>500</intervalEnd></time>
      <position><rectangle><length>40.0</length><width>3.5</width><orientation>0.0</orientation><center><x>320.0</x><y>0.0</y></center></rectangle></position>
    </goalState>
  </planningProblem>
</commonRoad>
