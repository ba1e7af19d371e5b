"""The examples of scenarios/python run (shortened) and print what they promise."""
import os
import subprocess
import sys

import pandas as pd

from conftest import SOURCE

EXAMPLES = os.path.join(SOURCE, "scenarios", "python")


def example(name, *args):
    r = subprocess.run([sys.executable, os.path.join(EXAMPLES, name), *args], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    return r.stdout


def test_consensus_example_prints_its_table(tmp_path):
    out = example("consensus.py", "--out", str(tmp_path), "--set", "sim.duration=15")
    lines = out.strip().splitlines()
    assert lines[0].startswith("| law | robot-obstacle")
    assert [l.split(" | ")[0] for l in lines[2:]] == [
        "| thesis potential law (C++)", "| consensus (C++ built-in)", "| consensus (numpy)",
        "| consensus + obstacles (numpy)"]
    # The numpy twin moves as the built-in law: the same row but for the wall time.
    cpp, py = lines[3].split(" | ")[1:-1], lines[4].split(" | ")[1:-1]
    assert cpp == py


def test_consensus_law_is_at_most_40_lines():
    text = open(os.path.join(EXAMPLES, "consensus.py")).read().splitlines()
    start = next(i for i, l in enumerate(text) if l.startswith("def consensus("))
    end = next(i for i, l in enumerate(text) if i > start and l.startswith("def ") and not l.startswith("def consensus("))
    body = [l for l in text[start:end] if l.strip()]
    assert len(body) <= 40


def test_corner_study_smoke(tmp_path):
    out = example("corner_study.py", "--seeds", "2", "--jobs", "2", "--out", str(tmp_path), "--set", "sim.duration=10")
    assert "4 runs (2 seeds x 2)" in out
    df = pd.read_csv(tmp_path / "corner_study.csv")
    assert len(df) == 4 and set(df["rotate"]) == {False, True} and set(df["seed"]) == {1, 2}
    assert os.path.getsize(tmp_path / "corner_study.png") > 10_000
