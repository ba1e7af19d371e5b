#!/usr/bin/python3
"""Cost of a control law written in Python: the numpy consensus law (consensus.py) against the
built-in C++ consensus law, on the same swarm, ms per whole step (sense, control, physics, metrics).

    PYTHONPATH=build/python /usr/bin/python3 scenarios/python/bench_consensus.py [--robots 1000,10000]

The swarm: N robots in a square grid formation (2 m spacing, lattice neighbours) starting on
their places, a leader moving at 0.5 m/s, random boxes ahead (sensed by 16 rays of 3 m), one
thread. Median of --repeats timings of --steps steps after --warmup steps, wall and CPU time
of the stepping thread (the laws take turns, see ms_per_step). docs/performance.md has the table.
"""
import argparse
import math
import statistics
import time

import numpy as np

import formsim
from consensus import consensus


def swarm(n, seed=1):
    side = math.ceil(math.sqrt(n))
    spacing = 2.0
    k = np.arange(n)
    # The grid shape's offsets are centred on the leader; start every robot on its place.
    x = (k % side - (side - 1) / 2) * spacing
    y = (k // side - (math.ceil(n / side) - 1) / 2) * spacing
    half = side * spacing / 2
    rng = np.random.default_rng(seed)
    boxes = [{"box": {"center": [float(cx), float(cy)], "size": [1.0, 1.0]}}
             for cx, cy in zip(rng.uniform(half + 5, half + 60, n // 10), rng.uniform(-half, half, n // 10))]
    return {
        "name": f"bench_consensus_{n}",
        "seed": seed,
        "sim": {"dt": 1 / 60, "duration": 60, "threads": 1},
        "robot": {"sensor": {"rays": 16, "range": 3.0}},
        "robots": {"count": n, "start": [[float(a), float(b), 0.0] for a, b in zip(x, y)]},
        "formation": {"shape": "grid", "spacing": spacing},
        "controller": {"type": "consensus"},
        "leader": {"path": [[0, 0], [1000, 0]], "speed": 0.5},
        "obstacles": boxes,
        "output": {"trajectory_every": 10},
    }


def ms_per_step(spec, laws, warmup, steps, repeats):
    """{law: (wall ms/step, CPU ms/step)}, medians over `repeats`. The laws take turns within
    each repeat, so a load that comes and goes on a shared machine falls on all of them alike;
    the CPU time (of this thread, which steps: sim.threads is 1) leaves out the time the
    thread waited for a core."""
    sims = {name: formsim.Simulation(spec, controller=law) for name, law in laws.items()}
    for sim in sims.values():
        sim.step(warmup)
    wall = {name: [] for name in laws}
    cpu = {name: [] for name in laws}
    for _ in range(repeats):
        for name, sim in sims.items():
            w0, c0 = time.perf_counter(), time.thread_time()
            sim.step(steps)
            cpu[name].append((time.thread_time() - c0) / steps * 1e3)
            wall[name].append((time.perf_counter() - w0) / steps * 1e3)
    return {name: (statistics.median(wall[name]), statistics.median(cpu[name])) for name in laws}


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--robots", default="1000,10000")
    p.add_argument("--steps", type=int, default=100)
    p.add_argument("--warmup", type=int, default=20)
    p.add_argument("--repeats", type=int, default=3)
    a = p.parse_args()
    print("| robots | C++ consensus ms/step | numpy consensus ms/step | ratio | Python part ms/step "
          "| CPU: C++ | CPU: numpy | CPU ratio |")
    print("| ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |")
    for n in (int(s) for s in a.robots.split(",")):
        spec = formsim.load(swarm(n), name=f"bench_{n}")
        r = ms_per_step(spec, {"cpp": None, "numpy": consensus}, a.warmup, a.steps, a.repeats)
        (cw, cc), (pw, pc) = r["cpp"], r["numpy"]
        print(f"| {n:,} | {cw:.3f} | {pw:.3f} | {pw / cw:.2f} | {pw - cw:.3f} | {cc:.3f} | {pc:.3f} | {pc / cc:.2f} |")

if __name__ == "__main__":
    main()
