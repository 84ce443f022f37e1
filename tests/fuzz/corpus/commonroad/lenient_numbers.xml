<?xml version="1.0" encoding="UTF-8"?>
<commonRoad benchmarkID="ZAM_Numbers-1_1_T-1" commonRoadVersion="2020a" timeStepSize=".1">
  <lanelet id="1">
    <leftBound><point><x>0</x><y>1.75</y></point><point><x>0</x><y>1.75</y></point><point><x>0</x><y>1.75</y></point><point><x>100</x><y>1.75</y></point><point><x>100</x><y>1.75</y></point></leftBound>
    <rightBound><point><x>0</x><y>-1.75</y></point><point><x>0</x><y>-1.75</y></point><point><x>0</x><y>-1.75</y></point><point><x>100</x><y>-1.75</y></point><point><x>100</x><y>-1.75</y></point></rightBound>
  </lanelet>
  <planningProblem id="100">
    <initialState>
      <position><point><x> 1.5e1 </x><y>0<!-- c -->0</y></point></position>
      <orientation><exact>0</exact></orientation>
      <time><exact>0</exact></time>
      <velocity><exact>+10.</exact></velocity>
      <yawRate><exact>0</exact></yawRate>
      <slipAngle><exact>0</exact></slipAngle>
    </initialState>
    <goalState>
      <time><intervalStart>10</intervalStart><intervalEnd>20</intervalEnd></time>
    </goalState>
  </planningProblem>
</commonRoad>
