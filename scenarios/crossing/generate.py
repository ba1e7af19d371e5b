#!/usr/bin/env python3
"""Writes the crossing scenarios of scenarios/crossing/ (issue 25, docs/safety.md "Crossing").

Each file starts its robots where other robots' places are, so that paths cross: robot i holds
place i for the whole run (no escape layer, so no places given anew), and must go through the
others to reach it. The starts are explicit (no random draw), headings toward the place.

    /usr/bin/python3 scenarios/crossing/generate.py [DIR]    # default: this file's folder

The test scenarios.crossing.generated checks that the committed files are this script's output.
Robots: 0.4 m across (radius 0.2 m, handle 0.1 m), sensing 16 rays to 3 m, dt 0.02 s, the
safety layer on with its defaults; the law is the potential law with its defaults
(`--law` or `--set controller.type=...` runs another one).
"""
import math
import os
import sys

HEADER = """# Crossing (issue 25, docs/safety.md "Crossing"): {what}
# Written by scenarios/crossing/generate.py; do not edit by hand.
name: {name}
sim: {{dt: 0.02, duration: {duration}}}
robot:
  radius: 0.2
  mass: 1.0
  handle_length: 0.1
  sensor: {{rays: 16, range: 3.0}}
robots:
  count: {n}
  start:
{starts}
formation:
  shape: offsets
  neighbors: {neighbors}
  frame: world
  offsets:
{offsets}
controller:
  type: potential
  safety: {{enabled: true}}
leader: {{position: [0, 0]}}
output: {{trajectory_every: 25, convergence_tolerance: 0.3, arrival_window: 2}}
expect:
  arrived: 1
  collisions.robot_robot: 0
  collisions.robot_obstacle: 0
"""


def num(x):
    s = f"{x:.6f}".rstrip("0").rstrip(".")
    return "0" if s in ("-0", "") else s


def write(folder, name, what, starts, places, neighbors="none"):
    n = len(starts)
    assert n == len(places)
    # Time enough for the slowest built-in law (potential, about 4 s per metre alone) to arrive
    # at 4 times its lone time (the target is 2 times).
    way = max(math.hypot(px - x, py - y) for (x, y), (px, py) in zip(starts, places))
    duration = int(math.ceil(40 + 16 * way))
    lines = []
    for (x, y), (px, py) in zip(starts, places):
        heading = math.atan2(py - y, px - x) if (px, py) != (x, y) else 0.0
        lines.append(f"    - [{num(x)}, {num(y)}, {num(heading)}]")
    offsets = [f"    - [{num(x)}, {num(y)}]" for x, y in places]
    text = HEADER.format(what=what, name=name, duration=duration, n=n, starts="\n".join(lines),
                         offsets="\n".join(offsets), neighbors=neighbors)
    with open(os.path.join(folder, name + ".yaml"), "w") as f:
        f.write(text)


def circle(n, radius):
    return [(radius * math.cos(2 * math.pi * k / n), radius * math.sin(2 * math.pi * k / n)) for k in range(n)]


def grid(columns, rows, spacing):
    x0, y0 = -(columns - 1) * spacing / 2, -(rows - 1) * spacing / 2
    return [(x0 + c * spacing, y0 + r * spacing) for r in range(rows) for c in range(columns)]


def main():
    folder = sys.argv[1] if len(sys.argv) > 1 else os.path.dirname(os.path.abspath(__file__))
    # Swaps across a circle: robot i starts at the antipode of its place; the symmetric start in
    # which reciprocal velocity obstacles (ORCA) deadlock. Circumference 1.6 m per robot.
    for n in (16, 64, 250):
        radius = max(5.0, 1.6 * n / (2 * math.pi))
        places = circle(n, radius)
        starts = [places[(k + n // 2) % n] for k in range(n)]
        write(folder, f"swap{n}", f"{n} robots on a circle {num(2 * radius)} m across swap with their antipodes.",
              starts, places)
    # A grid turned in place by 180 degrees: robot i starts on the place of robot n-1-i.
    for columns, rows in ((4, 4), (10, 10), (25, 10)):
        n = columns * rows
        places = grid(columns, rows, 1.5)
        starts = [places[n - 1 - k] for k in range(n)]
        write(folder, f"grid_turn{n}", f"a {columns} x {rows} grid at 1.5 m turned in place by 180 degrees.",
              starts, places)
    # Two groups crossing at right angles: an 8-wide block going east through a block going
    # north, both through the same square.
    for depth in (2, 8):
        a = grid(8, depth, 1.5)
        shift = 6.0 + depth * 1.5
        east = [(y - shift, x) for x, y in a], [(y + shift, x) for x, y in a]
        north = [(x, y - shift) for x, y in a], [(x, y + shift) for x, y in a]
        starts = east[0] + north[0]
        places = east[1] + north[1]
        write(folder, f"cross_groups{len(starts)}",
              f"two blocks of {len(a)} robots (8 wide, {depth} deep, 1.5 m) cross at right angles.",
              starts, places)
    # A switch between two shapes: a grid becomes a circle; robot i takes the circle's place i
    # (by angle) from the grid's row-major order, so most paths cross.
    for side in (6, 10):
        n = side * side
        starts = grid(side, side, 1.5)
        radius = max(5.0, 1.6 * n / (2 * math.pi))
        places = circle(n, radius)
        write(folder, f"shape_switch{n}", f"a {side} x {side} grid at 1.5 m becomes a circle {num(2 * radius)} m across.",
              starts, places)


if __name__ == "__main__":
    main()
