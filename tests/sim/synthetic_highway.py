#!/usr/bin/python3
"""Highway recordings of simulated traffic, made into planning problems as CommonRoad's
highD files are.

CommonRoad's highway recordings (highD, converted by commonroad-dataset-converter) are
windows of 150 steps at 25 Hz (0.04 s) on a straight road of 2-3 lanes per direction,
420 m plus 20 m on each side, with one recorded car replaced by the ego. None of them is
in the sets this repository has, so this makes files like them from a traffic simulation:
the intelligent driver model (Treiber et al. 2000) with MOBIL lane changes (Kesting et al.
2007), cars and trucks with desired speeds and time gaps drawn per vehicle, run for a
warm-up so that the traffic has settled, then recorded for the window.

The planning problem is made as the converter's EgoPlanningProblemCreator makes it (see
ego_from_recording.py): the replaced car's first state, and a goal at its last state
(a rectangle of length + 2 m by max(width + 1 m, 3.5 m), heading +- 0.2 rad, speed +- 10
m/s, time [0, last step + 25]); the car is removed (keep_ego false), so its follower
drives on as recorded and does not react to the ego.

Usage: synthetic_highway.py [--files N] [--seed S] [--dt DT] [--steps K] [--traffic free|dense] OUT_DIR
Writes OUT_DIR/ZAM_SynHighway-<seed>_<k>_T-1.xml. The same arguments give the same files.
"""
import argparse
import math
import os
import random

LANE_WIDTH = 3.75    # m
ROAD_LENGTH = 460.0  # m: highD's 420 m and 20 m on each side
WARMUP = 20.0        # s of traffic before the window
SPAWN_FROM = -700.0  # m: vehicles start this far before the map, so that the flow enters it
LANE_CHANGE_TIME = 4.0  # s


# Traffic per --traffic: the gaps vehicles start at [m] and their desired speeds (a car's
# mean grows by `per_lane` to the left) [m/s].
TRAFFIC = {
    'free': {'gap': (25.0, 70.0), 'car': 31.0, 'per_lane': 2.5, 'spread': 3.0, 'truck': 24.0},
    'dense': {'gap': (12.0, 30.0), 'car': 26.0, 'per_lane': 2.5, 'spread': 4.0, 'truck': 22.0},
}


class Vehicle:
    def __init__(self, vid, lane, x, truck, rng, traffic):
        self.id, self.lane, self.x, self.truck = vid, lane, x, truck
        self.length = rng.uniform(12.0, 18.0) if truck else rng.uniform(4.2, 5.0)
        self.width = 2.5 if truck else rng.uniform(1.8, 2.0)
        t = TRAFFIC[traffic]
        self.v0 = rng.gauss(t['truck'], 1.5) if truck else rng.gauss(t['car'] + t['per_lane'] * lane, t['spread'])
        self.gap = rng.uniform(1.2, 2.0) if truck else rng.uniform(0.7, 1.6)  # desired time gap [s]
        self.a_max, self.b = (0.8, 1.5) if truck else (1.4, 2.0)
        self.v = max(10.0, self.v0 - rng.uniform(0.0, 6.0))
        self.y = (lane + 0.5) * LANE_WIDTH
        self.change = None  # (from_y, to_y, t0) of a lane change under way
        self.acc = 0.0
        self.states = []  # (step, x, y, heading, v, a)


def idm(v, v0, dv, s, veh):
    s_star = 2.0 + max(0.0, v * veh.gap + v * dv / (2.0 * math.sqrt(veh.a_max * veh.b)))
    return veh.a_max * (1.0 - (v / max(v0, 1.0)) ** 4 - (s_star / max(s, 0.1)) ** 2)


def neighbours(vehicles, veh, lane):
    ahead = behind = None
    for o in vehicles:
        if o is veh or o.lane != lane:
            continue
        if o.x > veh.x and (ahead is None or o.x < ahead.x):
            ahead = o
        if o.x <= veh.x and (behind is None or o.x > behind.x):
            behind = o
    return ahead, behind


def accel(veh, ahead):
    if ahead is None:
        return idm(veh.v, veh.v0, 0.0, 1e9, veh)
    s = ahead.x - veh.x - 0.5 * (ahead.length + veh.length)
    return idm(veh.v, veh.v0, veh.v - ahead.v, s, veh)


def mobil(vehicles, veh, lanes, t):
    """The lane MOBIL moves `veh` to, or None (politeness 0.3, threshold 0.3 m/s^2, a new
    follower's braking at most 3 m/s^2; trucks keep to the two right lanes)."""
    if veh.change is not None:
        return None
    ahead, _ = neighbours(vehicles, veh, veh.lane)
    own = accel(veh, ahead)
    best, gain_best = None, 0.3
    for lane in (veh.lane - 1, veh.lane + 1):
        if lane < 0 or lane >= lanes or (veh.truck and lane > 1):
            continue
        new_ahead, new_behind = neighbours(vehicles, veh, lane)
        if new_ahead is not None and new_ahead.x - veh.x < 0.5 * (new_ahead.length + veh.length) + 2.0:
            continue
        if new_behind is not None and veh.x - new_behind.x < 0.5 * (new_behind.length + veh.length) + 2.0:
            continue
        follower_after = accel(new_behind, veh) if new_behind is not None else 0.0
        if follower_after < -3.0:
            continue
        follower_before = accel(new_behind, new_ahead) if new_behind is not None else 0.0
        bias = 0.2 if lane < veh.lane else 0.0  # keep right
        gain = accel(veh, new_ahead) - own + 0.3 * (follower_after - follower_before) + bias
        if gain > gain_best:
            best, gain_best = lane, gain
    return best


def simulate(rng, lanes, dt, steps, traffic):
    vehicles, vid = [], 1000
    for lane in range(lanes):
        x = SPAWN_FROM
        while x < ROAD_LENGTH + 300.0:
            truck = lane == 0 and rng.random() < 0.3
            vehicles.append(Vehicle(vid, lane, x, truck, rng, traffic))
            vid += 1
            x += rng.uniform(*TRAFFIC[traffic]['gap'])
    warm = int(round(WARMUP / dt))
    for k in range(warm + steps + 1):
        t = k * dt
        if k >= warm:
            for veh in vehicles:
                heading = 0.0
                if veh.change is not None:
                    y0, y1, t0 = veh.change
                    u = min(1.0, (t - t0) / LANE_CHANGE_TIME)
                    dy = (y1 - y0) * math.pi / (2.0 * LANE_CHANGE_TIME) * math.sin(math.pi * u)
                    heading = math.atan2(dy, max(veh.v, 0.1))
                veh.states.append((k - warm, veh.x, veh.y, heading, veh.v, veh.acc))
        for veh in vehicles:
            ahead, _ = neighbours(vehicles, veh, veh.lane)
            veh.acc = max(-8.0, accel(veh, ahead))
        for veh in vehicles:
            if rng.random() < dt:  # a lane change is considered about once a second
                lane = mobil(vehicles, veh, lanes, t)
                if lane is not None:
                    veh.change = (veh.y, (lane + 0.5) * LANE_WIDTH, t)
                    veh.lane = lane
        for veh in vehicles:
            v_new = max(0.0, veh.v + veh.acc * dt)
            veh.x += 0.5 * (veh.v + v_new) * dt
            veh.v = v_new
            if veh.change is not None:
                y0, y1, t0 = veh.change
                u = min(1.0, (t + dt - t0) / LANE_CHANGE_TIME)
                veh.y = y0 + (y1 - y0) * 0.5 * (1.0 - math.cos(math.pi * u))
                if u >= 1.0:
                    veh.change = None
    return vehicles


def on_map(s):
    return 0.0 <= s[1] <= ROAD_LENGTH


def state_xml(tag, s, full):
    out = (f'<{tag}><position><point><x>{s[1]:.4f}</x><y>{s[2]:.4f}</y></point></position>'
           f'<orientation><exact>{s[3]:.5f}</exact></orientation><time><exact>{s[0]}</exact></time>'
           f'<velocity><exact>{s[4]:.4f}</exact></velocity>')
    if full:
        out += f'<acceleration><exact>{s[5]:.4f}</exact></acceleration>'
    return out + f'</{tag}>'


def lanelet_xml(lane, lanes):
    def bound(tag, y, marking):
        pts = ''.join(f'<point><x>{x:.1f}</x><y>{y:.3f}</y></point>' for x in (0.0, ROAD_LENGTH / 2, ROAD_LENGTH))
        return f'<{tag}>{pts}<lineMarking>{marking}</lineMarking></{tag}>'
    out = f'  <lanelet id="{lane + 1}">\n    '
    out += bound('leftBound', (lane + 1) * LANE_WIDTH, 'solid' if lane == lanes - 1 else 'dashed')
    out += '\n    ' + bound('rightBound', lane * LANE_WIDTH, 'solid' if lane == 0 else 'dashed') + '\n'
    if lane > 0:
        out += f'    <adjacentRight ref="{lane}" drivingDir="same"/>\n'
    if lane < lanes - 1:
        out += f'    <adjacentLeft ref="{lane + 2}" drivingDir="same"/>\n'
    return out + '    <laneletType>highway</laneletType>\n  </lanelet>\n'


def recorded_spans(vehicles):
    """Each vehicle's states while on the map, as one contiguous span (the first one)."""
    spans = []
    for veh in vehicles:
        span = []
        for s in veh.states:
            if on_map(s):
                span.append(s)
            elif span:
                break
        if len(span) > 1:
            spans.append((veh, span))
    return spans


def scenario_xml(name, dt, lanes, spans, ego, steps):
    out = [f'<?xml version="1.0" encoding="UTF-8"?>\n<commonRoad benchmarkID="{name}" commonRoadVersion="2020a" '
           f'author="rtplan" affiliation="rtplan" source="tests/sim/synthetic_highway.py" tags="highway multi_lane" '
           f'date="2026-12-25" timeStepSize="{dt}">\n  <location><geoNameId>-999</geoNameId>'
           f'<gpsLatitude>999</gpsLatitude><gpsLongitude>999</gpsLongitude></location>\n']
    out += [lanelet_xml(lane, lanes) for lane in range(lanes)]
    for veh, span in spans:
        if veh is ego[0]:
            continue
        out.append(f'  <dynamicObstacle id="{veh.id}">\n    <type>{"truck" if veh.truck else "car"}</type>\n'
                   f'    <shape><rectangle><length>{veh.length:.3f}</length><width>{veh.width:.3f}</width></rectangle></shape>\n'
                   f'    {state_xml("initialState", span[0], True)}\n    <trajectory>\n')
        out += [f'      {state_xml("state", s, False)}\n' for s in span[1:]]
        out.append('    </trajectory>\n  </dynamicObstacle>\n')
    first, final = ego[1][0], ego[1][-1]
    veh = ego[0]
    out.append(f'  <planningProblem id="{veh.id + 100000}">\n'
               f'    <initialState><position><point><x>{first[1]:.4f}</x><y>{first[2]:.4f}</y></point></position>'
               f'<orientation><exact>{first[3]:.5f}</exact></orientation><time><exact>0</exact></time>'
               f'<velocity><exact>{first[4]:.4f}</exact></velocity><acceleration><exact>{first[5]:.4f}</exact></acceleration>'
               f'<yawRate><exact>0.0</exact></yawRate><slipAngle><exact>0.0</exact></slipAngle></initialState>\n'
               f'    <goalState><position><rectangle><length>{veh.length + 2.0:.3f}</length>'
               f'<width>{max(veh.width + 1.0, 3.5):.3f}</width><orientation>{final[3]:.5f}</orientation>'
               f'<center><x>{final[1]:.4f}</x><y>{final[2]:.4f}</y></center></rectangle></position>'
               f'<orientation><intervalStart>{final[3] - 0.2:.5f}</intervalStart><intervalEnd>{final[3] + 0.2:.5f}</intervalEnd></orientation>'
               f'<time><intervalStart>0</intervalStart><intervalEnd>{min(final[0] + 25, steps)}</intervalEnd></time>'
               f'<velocity><intervalStart>{final[4] - 10.0:.4f}</intervalStart><intervalEnd>{final[4] + 10.0:.4f}</intervalEnd></velocity>'
               f'</goalState>\n  </planningProblem>\n</commonRoad>\n')
    return ''.join(out)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('--files', type=int, default=40, help='recordings (each with 3 replaced cars)')
    ap.add_argument('--seed', type=int, default=1)
    ap.add_argument('--dt', type=float, default=0.04, help='time step [s] (highD: 0.04)')
    ap.add_argument('--steps', type=int, default=150, help='steps per window (the converter: 150)')
    ap.add_argument('--traffic', choices=sorted(TRAFFIC), default='free', help='free-flowing or dense traffic')
    ap.add_argument('out_dir')
    a = ap.parse_args()
    if a.files < 1 or a.dt <= 0 or a.steps < 10:
        ap.error('--files >= 1, --dt > 0 and --steps >= 10')
    os.makedirs(a.out_dir, exist_ok=True)
    made = 0
    for f in range(a.files):
        rng = random.Random(a.seed * 100003 + f)
        lanes = 2 + f % 2
        spans = recorded_spans(simulate(rng, lanes, a.dt, a.steps, a.traffic))
        cars = [(v, s) for v, s in spans if not v.truck and s[0][0] == 0]
        for k, ego in enumerate(rng.sample(cars, min(3, len(cars)))):
            name = f'ZAM_SynHighway-{a.seed}{f:03d}_{k + 1}_T-1'
            with open(os.path.join(a.out_dir, name + '.xml'), 'w') as out:
                out.write(scenario_xml(name, a.dt, lanes, spans, ego, a.steps))
            made += 1
    print(f'{made} planning problems in {a.out_dir}')


if __name__ == '__main__':
    main()
