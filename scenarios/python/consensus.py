#!/usr/bin/python3
"""A consensus formation law in numpy, run on the thesis's passage (Fig. 5.6) against the thesis law.

    PYTHONPATH=build/python /usr/bin/python3 scenarios/python/consensus.py [--out out/py-consensus]

consensus() is the twin of the built-in C++ law `controller.type: consensus` (core/
consensus_controller.hpp; tests/python checks that both give the same commands to 1e-12).
With k_ob > 0 it also turns away from the obstacle points the robot senses (the thesis's
rotated obstacle force), which the built-in law cannot: it has no obstacle term. The table
compares four runs of the passage.
"""
import argparse
import os
import time

import numpy as np

import formsim


def consensus(step, k_p=0.5, k_v=1.0, k_l=0.5, k_d=1.0, k_ob=0.0, saturation=np.inf):
    """u_i = -k_p sum_j ((h_i - h_j) - (o_i - o_j)) - k_v sum_j (hdot_i - hdot_j)
             - k_l (h_i - (q_VL + o_i)) - k_d (hdot_i - v_VL) + a_VL  [+ F_OB],  |u_i| <= saturation.
    F_OB (k_ob > 0): the thesis's obstacle force sum_m k_ob (h_i - q_m) / |h_i - q_m|^2 over the
    sensed points q_m, turned onto the bisector of its direction and the direction to the
    leader (eq. 3.10-3.14), so that a robot pushed back by a wall slides along it instead."""
    n, h, hdot, o = step.n, step.h, step.hdot, step.offset

    def per_robot(rows, values):  # sum of each robot's entries (CSR rows -> N x 2)
        return np.stack([np.bincount(rows, values[:, 0], n), np.bincount(rows, values[:, 1], n)], axis=1)

    def unit(v):
        return v / np.maximum(np.linalg.norm(v, axis=1, keepdims=True), 1e-300)

    i = step.nbr_robot
    disp = per_robot(i, (h[i] - step.nbr_h) - (o[i] - step.nbr_offset))
    rel = per_robot(i, hdot[i] - step.nbr_hdot)
    u = -k_p * disp - k_v * rel - k_l * (h - step.place) - k_d * (hdot - step.leader_v) + step.leader_a
    if k_ob > 0.0:
        m = step.sensed_robot
        r = h[m] - step.sensed
        f_ob = per_robot(m, k_ob * r / np.einsum("ij,ij->i", r, r)[:, None])
        u += np.linalg.norm(f_ob, axis=1, keepdims=True) * unit(unit(f_ob) + unit(step.leader_p - h))
    norm = np.linalg.norm(u, axis=1)
    return u * np.where(norm > saturation, saturation / np.maximum(norm, 1e-300), 1.0)[:, None]


def avoiding(step):
    """consensus with the obstacle term and the thesis run's 1 m/s² saturation."""
    return consensus(step, k_ob=2.0, saturation=1.0)


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenario", default=os.path.join(here, "..", "fig5_6_passage.yaml"))
    parser.add_argument("--out", default="out/py-consensus")
    parser.add_argument("--frames", action="store_true", help="also write the frames of each run")
    parser.add_argument("--set", action="append", default=[], help="KEY=VALUE for every run (e.g. sim.duration=40)")
    args = parser.parse_args()

    rows = []
    cpp_consensus = ["controller={type: consensus}"]  # the built-in twin, at its defaults
    for label, folder, controller, overrides in [
        ("thesis potential law (C++)", "potential", None, []),
        ("consensus (C++ built-in)", "consensus_cpp", None, cpp_consensus),
        ("consensus (numpy)", "consensus_py", consensus, []),
        ("consensus + obstacles (numpy)", "avoiding_py", avoiding, []),
    ]:
        # expect={}: the file's checks are the thesis law's; the table compares the laws instead.
        spec = formsim.load(args.scenario, set=overrides + ["expect={}"] + args.set)
        out = os.path.join(args.out, folder)
        start = time.perf_counter()
        result = formsim.run(spec, out=out, controller=controller, frames=args.frames, force=True)
        wall = time.perf_counter() - start
        m = result.metrics
        rows.append((label, m["collisions"]["robot_obstacle"], m["collisions"]["robot_robot"],
                     m["formation_error"]["max"], m["formation_error"]["final"], m["shape_error"]["max"], wall))

    head = ("law", "robot-obstacle", "robot-robot", "form. err max [m]", "final [m]", "shape err max [m]", "wall [s]")
    print("| " + " | ".join(head) + " |")
    print("| --- | " + " | ".join("---:" for _ in head[1:]) + " |")
    for r in rows:
        print(f"| {r[0]} | {r[1]} | {r[2]} | {r[3]:.3f} | {r[4]:.3f} | {r[5]:.3f} | {r[6]:.2f} |")


if __name__ == "__main__":
    main()
