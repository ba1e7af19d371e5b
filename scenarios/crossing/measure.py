#!/usr/bin/env python3
"""The crossing table of docs/safety.md ("Crossing"): each crossing file with each law, against
the same robots alone.

    /usr/bin/python3 scenarios/crossing/measure.py FORMSIM OUT [FILE ...] [--laws a,b,...] [--escape]

--escape runs the swarm with the escape layer on as well, its places given anew off
(controller.escape.reassign_period=0), so that the robots must still cross.

For each file and law it runs, with `--set controller.type=LAW`:
  - the swarm, for max(the file's duration, 3 x the lone time + 20 s);
  - the lone time: each of the robots farthest from their places (the three farthest, which
    all start heading to their places, so the farthest is the slowest alone) in a run of its
    own, with only itself (its start and its place, the same law), safety on; the lone time is
    the largest of their `arrived_time`s.
Prints a Markdown table: arrived, the time to arrive, the lone time, their ratio (the target of
issue 25 is at most 2), contacts, and the wall time of the swarm's run. OUT receives one run
folder per run (it must not exist, or be a folder this script made before).
"""
import json
import math
import os
import subprocess
import sys
import time

LAWS = ["potential", "consensus", "behavior", "leader_follower"]


def load_yaml(path):
    sys.path.insert(0, "/usr/lib/python3/dist-packages")
    import yaml  # Debian's python3-yaml
    with open(path) as f:
        return yaml.safe_load(f)


def run(formsim, scenario, out, sets):
    args = [formsim, "run", scenario, "--out", out, "--force", "--quiet"]
    for s in sets:
        args += ["--set", s]
    t0 = time.monotonic()
    proc = subprocess.run(args, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    wall = time.monotonic() - t0
    path = os.path.join(out, "metrics.json")
    if not os.path.exists(path):
        sys.exit(f"measure.py: {scenario}: formsim run failed: {proc.stderr.strip()}")
    with open(path) as f:
        return json.load(f), wall


def lone_scenario(spec, i, path):
    import yaml
    s = dict(spec)
    s["robots"] = {"count": 1, "start": [spec["robots"]["start"][i]]}
    s["formation"] = {"shape": "offsets", "offsets": [spec["formation"]["offsets"][i]], "neighbors": "none",
                      "frame": spec["formation"].get("frame", "world")}
    s["name"] = f"{spec['name']}_lone{i}"
    s.pop("expect", None)
    with open(path, "w") as f:
        yaml.safe_dump(s, f)


def main():
    args = [a for a in sys.argv[1:] if not a.startswith("--laws") and a != "--escape"]
    layers = (["controller.escape.enabled=true", "controller.escape.reassign_period=0"]
              if "--escape" in sys.argv[1:] else [])
    laws = LAWS
    for a in sys.argv[1:]:
        if a.startswith("--laws"):
            laws = a.split("=", 1)[1].split(",")
    if len(args) < 2:
        sys.exit(__doc__)
    formsim, out = args[0], args[1]
    here = os.path.dirname(os.path.abspath(__file__))
    files = args[2:] or sorted(os.path.join(here, f) for f in os.listdir(here) if f.endswith(".yaml"))
    os.makedirs(out, exist_ok=True)
    print("| file | robots | law | arrived | time to arrive [s] | alone [s] | ratio | contacts | wall [s] |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    for path in files:
        spec = load_yaml(path)
        name = spec["name"]
        starts, offsets = spec["robots"]["start"], spec["formation"]["offsets"]
        way = [math.hypot(o[0] - s[0], o[1] - s[1]) for s, o in zip(starts, offsets)]
        farthest = sorted(range(len(way)), key=lambda k: (-way[k], k))[:3]
        for law in laws:
            lone = 0.0
            for i in farthest:
                lone_path = os.path.join(out, f"{name}_lone{i}.yaml")
                lone_scenario(spec, i, lone_path)
                m, _ = run(formsim, lone_path, os.path.join(out, f"{name}_{law}_lone{i}"),
                           [f"controller.type={law}", "sim.duration=3000"])
                if m.get("arrived_time") is None:
                    sys.exit(f"measure.py: {name} robot {i} alone with {law} did not arrive in 3000 s")
                lone = max(lone, m["arrived_time"])
            duration = max(spec["sim"]["duration"], 3 * lone + 20)
            m, wall = run(formsim, path, os.path.join(out, f"{name}_{law}"),
                          [f"controller.type={law}", f"sim.duration={duration:g}"] + layers)
            c = m["collisions"]
            t = m.get("arrived_time")
            ratio = f"{t / lone:.2f}" if t is not None and lone > 0 else "–"
            print(f"| {name} | {len(starts)} | {law} | {'yes' if m.get('arrived') else 'no'} | "
                  f"{'–' if t is None else f'{t:.1f}'} | {lone:.1f} | {ratio} | "
                  f"{c['robot_robot'] + c['robot_obstacle']} | {wall:.1f} |", flush=True)


if __name__ == "__main__":
    main()
