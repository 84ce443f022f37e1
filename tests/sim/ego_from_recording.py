#!/usr/bin/python3
"""Planning problems made from recorded cars, as CommonRoad's dataset converter makes them.

The highway recordings of CommonRoad (highD and the like) are made by
commonroad-dataset-converter's EgoPlanningProblemCreator: a recorded car's first state
is the initial state, and its last state the middle of the goal, which is

  - position: a rectangle of the car's length + 2 m and max(width + 1 m, 3.5 m), at the
    car's last position and heading,
  - orientation: the last heading +- 0.2 rad,
  - velocity: the last speed +- 10 m/s,
  - time: [0, last step + 25], at most the scenario's last step.

The car's recording stays in the file (the converter's keep_ego): rtplan sim and the
checker leave out the recording that starts where the ego starts. So every other car
drives as recorded, the follower of the car the ego replaces included, and does not react.

Usage: ego_from_recording.py [--per-file N] [--min-seconds S] OUT_DIR FILE.xml...
Writes OUT_DIR/<file stem>_R.xml with up to N planning problems (recorded cars present
from step 0 whose record lasts at least S seconds and ends on a lanelet; every k-th of
them by id, so that the choice is fixed). Files without such a car are skipped, and said so.
"""
import argparse
import os
import sys
import xml.etree.ElementTree as ET

from shapely.geometry import Point, Polygon

ORIENTATION_HALF_RANGE = 0.2  # rad, the converter's default
VELOCITY_HALF_RANGE = 10.0    # m/s, likewise
TIME_STEP_HALF_RANGE = 25     # steps, likewise


def states_of(obstacle):
    """(step, x, y, heading, speed) of an obstacle's initial state and trajectory, or None
    where a state is not an exact point (the converter makes no problem of such a car)."""
    out = []
    nodes = [obstacle.find('initialState')]
    traj = obstacle.find('trajectory')
    if traj is not None:
        nodes += traj.findall('state')
    for n in nodes:
        if n is None or n.find('position/point') is None or n.find('time/exact') is None:
            return None
        try:
            out.append((int(round(float(n.findtext('time/exact')))), float(n.findtext('position/point/x')),
                        float(n.findtext('position/point/y')), float(n.findtext('orientation/exact')),
                        float(n.findtext('velocity/exact'))))
        except (TypeError, ValueError):
            return None
    return out


def dynamic_cars(root):
    """The file's dynamic obstacles of type car, in both formats (2018b <obstacle> with a
    <role>, 2020a <dynamicObstacle>)."""
    for o in root.iter('obstacle'):
        if o.findtext('role') == 'dynamic' and o.findtext('type') == 'car':
            yield o
    for o in root.iter('dynamicObstacle'):
        if o.findtext('type') == 'car':
            yield o


def lanelet_polygons(root):
    polys = []
    for l in root.iter('lanelet'):
        left = [(float(p.findtext('x')), float(p.findtext('y'))) for p in l.findall('leftBound/point')]
        right = [(float(p.findtext('x')), float(p.findtext('y'))) for p in l.findall('rightBound/point')]
        if len(left) >= 2 and len(right) >= 2:
            poly = Polygon(left + right[::-1])
            polys.append(poly if poly.is_valid else poly.buffer(0))
    return polys


def exact(tag, value):
    e = ET.Element(tag)
    ET.SubElement(e, 'exact').text = repr(value)
    return e


def interval(tag, lo, hi):
    e = ET.Element(tag)
    ET.SubElement(e, 'intervalStart').text = repr(lo)
    ET.SubElement(e, 'intervalEnd').text = repr(hi)
    return e


def planning_problem(pid, states, length, width, last_step):
    first, final = states[0], states[-1]
    pp = ET.Element('planningProblem', id=str(pid))
    init = ET.SubElement(pp, 'initialState')
    pos = ET.SubElement(init, 'position')
    pt = ET.SubElement(pos, 'point')
    ET.SubElement(pt, 'x').text = repr(first[1])
    ET.SubElement(pt, 'y').text = repr(first[2])
    init.append(exact('orientation', first[3]))
    init.append(exact('time', 0))
    init.append(exact('velocity', first[4]))
    init.append(exact('acceleration', 0.0))
    init.append(exact('yawRate', 0.0))
    init.append(exact('slipAngle', 0.0))
    goal = ET.SubElement(pp, 'goalState')
    gpos = ET.SubElement(goal, 'position')
    rect = ET.SubElement(gpos, 'rectangle')
    ET.SubElement(rect, 'length').text = repr(length + 2.0)
    ET.SubElement(rect, 'width').text = repr(max(width + 1.0, 3.5))
    ET.SubElement(rect, 'orientation').text = repr(final[3])
    centre = ET.SubElement(rect, 'center')
    ET.SubElement(centre, 'x').text = repr(final[1])
    ET.SubElement(centre, 'y').text = repr(final[2])
    goal.append(interval('orientation', final[3] - ORIENTATION_HALF_RANGE, final[3] + ORIENTATION_HALF_RANGE))
    goal.append(interval('time', 0, min(final[0] + TIME_STEP_HALF_RANGE, last_step)))
    goal.append(interval('velocity', final[4] - VELOCITY_HALF_RANGE, final[4] + VELOCITY_HALF_RANGE))
    return pp


def convert(path, out_dir, per_file, min_seconds):
    tree = ET.parse(path)
    root = tree.getroot()
    dt = float(root.get('timeStepSize', '0.1'))
    cars = []
    last_step = 0
    for o in dynamic_cars(root):
        st = states_of(o)
        if st:
            last_step = max(last_step, st[-1][0])
        if not st or st[0][0] != 0 or (st[-1][0] - st[0][0]) * dt < min_seconds:
            continue
        rect = o.find('shape/rectangle')
        if rect is None:
            continue
        cars.append((int(o.get('id')), st, float(rect.findtext('length')), float(rect.findtext('width'))))
    lanes = lanelet_polygons(root)
    cars = [c for c in cars if any(p.contains(Point(c[1][-1][1], c[1][-1][2])) for p in lanes)]
    if not cars:
        return None
    cars.sort()
    step = max(1, len(cars) // per_file)
    chosen = cars[::step][:per_file]
    for pp in list(root.iter('planningProblem')):
        root.remove(pp)
    ids = [int(e.get('id')) for e in root.iter() if e.get('id', '').lstrip('-').isdigit()]
    next_id = max(ids) + 1
    for k, (_, st, length, width) in enumerate(chosen):
        root.append(planning_problem(next_id + k, st, length, width, last_step))
    stem = os.path.splitext(os.path.basename(path))[0]
    out = os.path.join(out_dir, stem + '_R.xml')
    if os.path.exists(out) and os.path.samefile(out, path):
        raise SystemExit(f'{out}: would overwrite its source')
    ET.indent(tree)
    tree.write(out, encoding='utf-8', xml_declaration=True)
    return out, len(chosen)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('--per-file', type=int, default=8, help='planning problems per file, at most')
    ap.add_argument('--min-seconds', type=float, default=6.0, help='shortest record a car must have [s]')
    ap.add_argument('out_dir')
    ap.add_argument('files', nargs='+')
    a = ap.parse_args()
    if a.per_file < 1 or a.min_seconds < 0:
        ap.error('--per-file must be >= 1 and --min-seconds >= 0')
    os.makedirs(a.out_dir, exist_ok=True)
    total = 0
    for f in a.files:
        try:
            r = convert(f, a.out_dir, a.per_file, a.min_seconds)
        except (ET.ParseError, ValueError, OSError) as e:
            print(f'{f}: skipped: {e}', file=sys.stderr)
            continue
        if r is None:
            print(f'{f}: skipped: no recorded car from step 0 lasting {a.min_seconds} s and ending on a lanelet', file=sys.stderr)
            continue
        total += r[1]
    print(f'{total} planning problems in {a.out_dir}')


if __name__ == '__main__':
    main()
