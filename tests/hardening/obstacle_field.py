#!/usr/bin/python3
"""Writes a scenario with N trees and the escape layer on (issue 26: the escape road map at
2,000 obstacles). The layout is a jittered grid, 2.5 m apart, with jitter and radii from a
fixed linear congruential sequence: the same N gives the same bytes on every machine.

    /usr/bin/python3 tests/hardening/obstacle_field.py 2000 > out/field2000.yaml
    build/tools/formsim run out/field2000.yaml --out out/field2000

Six robots in a diamond follow the leader along the field's middle row (a lane kept free), so
robots whose places are behind trees take detours: the road map is built and queried.
"""
import sys


def main() -> None:
    n = int(sys.argv[1]) if len(sys.argv) > 1 else 2000
    if not 1 <= n <= 100000:
        sys.exit("obstacle_field.py: N must be in 1..100000")
    cols = 50  # trees per row; rows grow with N
    pitch = 2.5  # [m] between grid points
    state = 12345

    def uniform() -> float:
        # A 31-bit LCG (glibc's constants): fixed, portable, enough for jitter.
        nonlocal state
        state = (1103515245 * state + 12345) % 2**31
        return state / 2**31

    trees = []
    row = 0
    while len(trees) < n:
        # Rows alternate above and below the leader's lane y = 0 (|y| >= 3 m).
        y0 = (3.0 + pitch * (row // 2)) * (1 if row % 2 == 0 else -1)
        for c in range(cols):
            if len(trees) == n:
                break
            x = -10.0 + pitch * c + 0.6 * (uniform() - 0.5)
            y = y0 + 0.6 * (uniform() - 0.5)
            r = 0.3 + 0.3 * uniform()
            trees.append((x, y, r))
        row += 1

    print(f"# {n} trees on a jittered grid (tests/hardening/obstacle_field.py {n}); escape layer on.")
    print(f"name: field{n}")
    print("seed: 1")
    print("sim: {dt: 0.05, duration: 2}")
    print("robot: {radius: 0.4, mass: 1.0, handle_length: 0.2, sensor: {rays: 24, range: 3.0}}")
    print("robots:")
    print("  count: 6")
    print("  start: {random: {region: [[-14, -2], [-8, 2]], min_separation: 1.2}}")
    print("formation: {shape: diamond, spacing: 3.0, frame: world}")
    print("controller:")
    print("  type: potential")
    print("  k_vl: 0.1")
    print("  k_iv: 0.05")
    print("  k_ob: 1.0")
    print("  k_f: 0.6")
    print("  rotate_obstacle_force: false")
    print("  saturation: 1.0")
    print("  escape: {enabled: true}")
    print("leader: {path: [[-8, 0], [120, 0]], speed: 0.3}")
    print("obstacles:")
    for x, y, r in trees:
        print(f"  - circle: {{center: [{x:.3f}, {y:.3f}], radius: {r:.3f}}}")
    print("output: {trajectory_every: 20}")


if __name__ == "__main__":
    main()
