#!/usr/bin/env python3
"""Seeds of fuzz_run_folder (tests/fuzz/regressions_folder/) from real run folders.

Usage: python3 tests/fuzz/make_folder_seeds.py OUT_DIR RUN_DIR...

Each RUN_DIR (written by `formsim run`) gives a few inputs: its files '\\0'-separated in the
order of fuzz_run_folder.cpp's kFiles, the CSVs cut to their first time steps so that an input
stays a few kB (libFuzzer's max_len follows the largest seed), and variants that reach the
readers' other paths: a file left out (b'\\x01'), a time step cut short, a killed run (no
metrics.json), a sweep folder with a run that is not there. Deterministic in the folders.
"""
import json
import os
import sys

FILES = ["scenario.json", "metrics.json", "trajectory.csv", "leader.csv", "series.csv", "sensed.csv",
         "rays.csv", "places.csv", "run.json", "exit_code", "sweep.json"]
ABSENT = b"\x01"
STEPS = 4  # time steps kept of trajectory.csv and leader.csv


def head(data, lines):
    return b"".join(data.splitlines(keepends=True)[:lines])


def read(run_dir):
    files = {}
    for name in FILES:
        path = os.path.join(run_dir, name)
        files[name] = open(path, "rb").read() if os.path.isfile(path) else ABSENT
    count = json.loads(files["scenario.json"])["count"]
    if files["run.json"] != ABSENT:
        # The recorded command line names the folder the run was written to: this machine's
        # path has no place in the repository.
        run = json.loads(files["run.json"])
        command = run.get("command", [])
        for i in range(len(command) - 1):
            if command[i] == "--out":
                command[i + 1] = "out/" + os.path.basename(os.path.normpath(run_dir))
        files["run.json"] = (json.dumps(run, indent=2, sort_keys=True) + "\n").encode()
    files["trajectory.csv"] = head(files["trajectory.csv"], 1 + STEPS * count)
    files["leader.csv"] = head(files["leader.csv"], 1 + STEPS)
    files["series.csv"] = head(files["series.csv"], 1 + STEPS)
    for name in ("sensed.csv", "rays.csv"):
        if files[name] != ABSENT:
            files[name] = head(files[name], 1 + 3 * count)
    return files


def pack(files):
    return b"\0".join(files[name] for name in FILES)


def main():
    out = sys.argv[1]
    for run_dir in sys.argv[2:]:
        base = os.path.basename(os.path.normpath(run_dir))
        files = read(run_dir)
        variants = {"full": dict(files)}
        variants["no_series"] = dict(files, **{"series.csv": ABSENT})
        cut = files["trajectory.csv"].splitlines(keepends=True)
        variants["step_cut_short"] = dict(files, **{"trajectory.csv": b"".join(cut[:-1])})
        variants["killed_no_metrics"] = dict(files, **{"metrics.json": ABSENT})
        sweep = {"scenario": "s.yaml", "axes": [{"key": "seed"}],
                 "runs": [{"index": 0, "name": "run", "values": ["1"], "seed": 1},
                          {"index": 1, "name": "missing", "values": ["2"], "seed": 2}]}
        variants["sweep_two_runs"] = dict(files, **{"exit_code": b"0\n",
                                                    "sweep.json": json.dumps(sweep).encode()})
        for name, v in variants.items():
            with open(os.path.join(out, f"{base}_{name}"), "wb") as f:
                f.write(pack(v))
    open(os.path.join(out, "empty"), "wb").close()


if __name__ == "__main__":
    main()
