#!/usr/bin/python3
"""A 100-seed study of the corner (scenarios/beyond/corner_random.yaml) with and without the
rotation of the obstacle force, collected into a pandas DataFrame and plotted with matplotlib.

    PYTHONPATH=build/python /usr/bin/python3 scenarios/python/corner_study.py [--seeds 100] [--jobs N]

Each seed draws other random starts. The runs are spread over the cores by a
concurrent.futures thread pool: formsim releases the GIL while it steps, so threads run in
parallel (no process start-up, no pickling). Success, as in docs/beyond.md: no collision and
the formation recovered (converged_time not null). Writes OUT/corner_study.csv and
OUT/corner_study.png and prints the success table and the wall time.
"""
import argparse
import os
import time
from concurrent.futures import ThreadPoolExecutor

import matplotlib

matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt  # noqa: E402
import pandas as pd  # noqa: E402

import formsim  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
CORNER = os.path.join(HERE, "..", "beyond", "corner_random.yaml")


def one_run(seed, rotate, overrides):
    spec = formsim.load(CORNER, seed=seed,
                        set=[f"controller.rotate_obstacle_force={'true' if rotate else 'false'}", *overrides])
    sim = formsim.Simulation(spec)
    sim.step(sim.steps)
    m = sim.metrics()
    c = m["collisions"]
    return {"seed": seed, "rotate": rotate, "robot_obstacle": c["robot_obstacle"], "robot_robot": c["robot_robot"],
            "max_error": m["formation_error"]["max"], "final_error": m["formation_error"]["final"],
            "converged_time": m["converged_time"],
            "success": c["robot_obstacle"] == 0 and c["robot_robot"] == 0 and m["converged_time"] is not None}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=int, default=100, help="seeds 1..N (default 100)")
    parser.add_argument("--jobs", type=int, default=os.cpu_count(), help="threads (default: the cores)")
    parser.add_argument("--out", default="out/corner-study")
    parser.add_argument("--set", action="append", default=[], help="KEY=VALUE for every run (e.g. sim.duration=60)")
    args = parser.parse_args()
    os.makedirs(args.out, exist_ok=True)

    start = time.perf_counter()
    jobs = [(seed, rotate) for seed in range(1, args.seeds + 1) for rotate in (False, True)]
    with ThreadPoolExecutor(max_workers=args.jobs) as pool:
        rows = list(pool.map(lambda job: one_run(*job, args.set), jobs))
    wall = time.perf_counter() - start
    df = pd.DataFrame(rows).sort_values(["rotate", "seed"]).reset_index(drop=True)
    df.to_csv(os.path.join(args.out, "corner_study.csv"), index=False)

    summary = df.groupby("rotate").agg(runs=("seed", "size"), success=("success", "mean"),
                                       collisions=("robot_obstacle", "sum"), max_error_median=("max_error", "median"),
                                       converged_median=("converged_time", "median"))
    print(summary.to_string(float_format=lambda x: f"{x:.3f}"))

    fig, (a, b) = plt.subplots(1, 2, figsize=(11, 4.2))
    for rotate, group in df.groupby("rotate"):
        label = "rotated F_OB" if rotate else "plain F_OB"
        a.scatter(group["seed"], group["max_error"], s=14, label=label)
        b.hist(group["converged_time"].dropna(), bins=20, alpha=0.6, label=f"{label}: {group['success'].mean():.0%} success")
    a.set(xlabel="seed", ylabel="max formation error [m]", title="corner, random starts")
    b.set(xlabel="converged time [s]", ylabel="runs", title="recovery of the formation")
    a.legend()
    b.legend()
    fig.tight_layout()
    plot = os.path.join(args.out, "corner_study.png")
    fig.savefig(plot, dpi=110)
    print(f"{len(jobs)} runs ({args.seeds} seeds x 2) on {args.jobs} threads in {wall:.1f} s wall; plot: {plot}")


if __name__ == "__main__":
    main()
