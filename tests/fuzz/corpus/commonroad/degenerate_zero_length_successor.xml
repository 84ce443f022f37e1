<?xml version="1.0" encoding="UTF-8"?>
<commonRoad benchmarkID="ZAM_Degenerate-4_1_T-1" commonRoadVersion="2020a" timeStepSize="0.1">
  <lanelet id="1">
    <leftBound><point><x>0</x><y>1.75</y></point><point><x>100</x><y>1.75</y></point></leftBound>
    <rightBound><point><x>0</x><y>-1.75</y></point><point><x>100</x><y>-1.75</y></point></rightBound>
    <successor ref="2"/>
  </lanelet>
  <lanelet id="2">
    <leftBound><point><x>100</x><y>1.75</y></point><point><x>100</x><y>1.75</y></point></leftBound>
    <rightBound><point><x>100</x><y>-1.75</y></point><point><x>100</x><y>-1.75</y></point></rightBound>
    <predecessor ref="1"/>
  </lanelet>
  <planningProblem id="100">
    <initialState>
      <position><point><x>15</x><y>0</y></point></position>
      <orientation><exact>0</exact></orientation>
      <time><exact>0</exact></time>
      <velocity><exact>10</exact></velocity>
      <yawRate><exact>0</exact></yawRate>
      <slipAngle><exact>0</exact></slipAngle>
    </initialState>
    <goalState>
      <time><intervalStart>10</intervalStart><intervalEnd>20</intervalEnd></time>
    </goalState>
  </planningProblem>
</commonRoad>
