#!/usr/bin/python3
"""Writes rtplan's hand-made traffic-rule scenarios (issue 40) into scenarios/: a straight
one-lane road of two lanelets (0-100 m and 100-400 m) with a speed limit that drops, a
traffic light that turns red as the car comes, a yellow light too late to stop for, and a
stop sign. The ego starts at x0 with v0; its goal is the stretch 300-340 m."""
import sys

HEAD = '''<?xml version="1.0" encoding="UTF-8"?>
<commonRoad benchmarkID="{id}" commonRoadVersion="2020a" author="rtplan" affiliation="rtplan" source="hand-made" tags="urban" date="2026-12-22" timeStepSize="0.1">
  <location><geoNameId>-999</geoNameId><gpsLatitude>999</gpsLatitude><gpsLongitude>999</gpsLongitude></location>
'''


def bound(x0, x1, y):
    return ''.join(f'<point><x>{x:.1f}</x><y>{y}</y></point>' for x in (x0, (x0 + x1) / 2, x1))


def lanelet(i, x0, x1, pred, succ, refs):
    s = f'  <lanelet id="{i}">\n    <leftBound>{bound(x0, x1, 1.75)}<lineMarking>solid</lineMarking></leftBound>\n'
    s += f'    <rightBound>{bound(x0, x1, -1.75)}<lineMarking>solid</lineMarking></rightBound>\n'
    s += ''.join(f'    <predecessor ref="{p}"/>\n' for p in pred) + ''.join(f'    <successor ref="{p}"/>\n' for p in succ)
    s += '    <laneletType>urban</laneletType>\n' + refs + '  </lanelet>\n'
    return s


def sign(i, sid, value, x):
    v = f'<additionalValue>{value}</additionalValue>' if value is not None else ''
    return (f'  <trafficSign id="{i}"><trafficSignElement><trafficSignID>{sid}</trafficSignID>{v}</trafficSignElement>'
            f'<position><point><x>{x}</x><y>-2.5</y></point></position><virtual>false</virtual></trafficSign>\n')


def light(i, cycle):
    el = ''.join(f'<cycleElement><duration>{d}</duration><color>{c}</color></cycleElement>' for d, c in cycle)
    return (f'  <trafficLight id="{i}"><cycle>{el}<timeOffset>0</timeOffset></cycle>'
            f'<position><point><x>100.0</x><y>-2.5</y></point></position><active>true</active></trafficLight>\n')


def problem(x0, v0, t_end):
    return f'''  <planningProblem id="1">
    <initialState><position><point><x>{x0}</x><y>0.0</y></point></position><orientation><exact>0.0</exact></orientation><time><exact>0</exact></time><velocity><exact>{v0}</exact></velocity><acceleration><exact>0.0</exact></acceleration><yawRate><exact>0.0</exact></yawRate><slipAngle><exact>0.0</exact></slipAngle></initialState>
    <goalState>
      <time><intervalStart>0</intervalStart><intervalEnd>{t_end}</intervalEnd></time>
      <position><rectangle><length>40.0</length><width>3.5</width><orientation>0.0</orientation><center><x>320.0</x><y>0.0</y></center></rectangle></position>
    </goalState>
  </planningProblem>
</commonRoad>
'''


def scenario(name, first_refs, second_refs, extra, x0, v0, t_end):
    return (HEAD.format(id=name) + lanelet(1, 0.0, 100.0, [], [2], first_refs) + lanelet(2, 100.0, 400.0, [1], [], second_refs)
            + extra + problem(x0, v0, t_end))


def main(out):
    files = {
        # 13.9 m/s (50 km/h) on the first lanelet, 8.3 m/s (30 km/h) from 100 m on.
        'ZAM_SpeedLimit-1_1_T-1': scenario('ZAM_SpeedLimit-1_1_T-1', '    <trafficSignRef ref="11"/>\n', '    <trafficSignRef ref="12"/>\n',
                                           sign(11, '274', 13.89, 1.0) + sign(12, '274', 8.33, 100.0), 10.0, 13.5, 500),
        # Green 2 s, yellow 3 s, red 10 s, red-yellow 2 s: at 12 m/s from 5 m the car could stand
        # comfortably when the light turns yellow, and must stand through the red.
        'ZAM_RedLight-1_1_T-1': scenario('ZAM_RedLight-1_1_T-1', '    <trafficLightRef ref="21"/>\n', '',
                                         light(21, [(20, 'green'), (30, 'yellow'), (100, 'red'), (20, 'redYellow')]), 5.0, 12.0, 500),
        # Yellow from 1 s to 4 s, the front 22 m before the line at 14 m/s: too late to stop
        # at 1.5 m/s^2, through before red.
        'ZAM_YellowLight-1_1_T-1': scenario('ZAM_YellowLight-1_1_T-1', '    <trafficLightRef ref="31"/>\n', '',
                                            light(31, [(10, 'green'), (30, 'yellow'), (100, 'red'), (20, 'redYellow')]), 75.5, 14.0, 300),
        # A stop sign at the end of the first lanelet: stand before it, then go on.
        'ZAM_StopSign-1_1_T-1': scenario('ZAM_StopSign-1_1_T-1', '    <trafficSignRef ref="41"/>\n', '',
                                         sign(41, '206', None, 99.0), 20.0, 10.0, 500),
    }
    for name, text in files.items():
        with open(f'{out}/{name}.xml', 'w') as fh:
            fh.write(text)


if __name__ == '__main__':
    main(sys.argv[1] if len(sys.argv) > 1 else '.')
