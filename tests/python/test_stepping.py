"""formsim.Simulation against `formsim run`: the same bytes for the same scenario."""
import json
import math
import os

import numpy as np
import pytest

import formsim
from conftest import formsim_cli, read_bytes, scenario

PASSAGE = scenario("fig5_6_passage.yaml")
# 8 s of the passage, every step recorded.
SHORT = ["sim.duration=8", "output.trajectory_every=1"]


def cli_run(tmp_path, name, *sets):
    out = tmp_path / name
    args = ["run", PASSAGE, "--out", str(out), "--quiet"]
    for s in sets:
        args += ["--set", s]
    r = formsim_cli(*args, check=False)
    assert r.returncode in (0, 3), r.stderr  # 3: the shortened passage fails its expect: checks
    return out


def stepped_trajectory(sim):
    """trajectory.csv written from sim.state() at every step, as runScenario records it."""
    lines = ["t,robot,x,y,theta,v,omega,hx,hy,F,T"]
    num = formsim.csv_number
    while True:
        t = num(sim.time)
        for i, row in enumerate(sim.state()):
            lines.append(",".join([t, str(i)] + [num(x) for x in row]))
        if sim.done:
            break
        sim.step()
    return ("\n".join(lines) + "\n").encode()


def test_stepping_gives_the_cli_trajectory_bytes(tmp_path):
    out = cli_run(tmp_path, "cli", *SHORT)
    sim = formsim.Simulation(formsim.load(PASSAGE, set=SHORT))
    assert sim.steps == 400 and sim.n == 12
    assert stepped_trajectory(sim) == read_bytes(out / "trajectory.csv")
    assert sim.done and math.isclose(sim.time, 8.0)
    assert sim.step() == 0  # nothing after the end


def test_run_writes_the_cli_files(tmp_path):
    out = cli_run(tmp_path, "cli", *SHORT)
    result = formsim.run(formsim.load(PASSAGE, set=SHORT), out=tmp_path / "py", trajectory=True)
    assert result.status == "complete" and result.code == 3 and not result.expectations_ok
    for f in ("trajectory.csv", "leader.csv", "series.csv", "scenario.json"):
        assert read_bytes(tmp_path / "py" / f) == read_bytes(out / f), f
    m = json.load(open(out / "metrics.json"))
    assert {k: v for k, v in result.metrics.items() if k != "wall_seconds"} == \
        {k: v for k, v in m.items() if k != "wall_seconds"}
    assert result.outputs["trajectory"].endswith("trajectory.csv")
    traj = result.trajectory
    assert traj["x"].shape == (401, 12) and traj["t"].shape == (401,)
    assert traj["t"][-1] == 8.0


def test_metrics_at_the_end_equal_the_run(tmp_path):
    result = formsim.run(formsim.load(PASSAGE, set=SHORT), out=tmp_path / "py")
    sim = formsim.Simulation(formsim.load(PASSAGE, set=SHORT))
    sim.step(10_000)
    m = sim.metrics()
    assert m["status"] == "complete"
    assert m["formation_error"] == result.metrics["formation_error"]
    assert m["collisions"] == result.metrics["collisions"]


def test_leader_sensed_contacts():
    sim = formsim.Simulation(formsim.load(PASSAGE, set=SHORT))
    leader = sim.leader()
    assert list(leader["p"]) == [-25.0, 0.0]
    assert math.isclose(np.linalg.norm(leader["v"]), 0.4)
    # Robot 0 starts 6 m ahead of the leader, 19 m from the blocks: nothing within 3 m.
    s = sim.sensed(0)
    assert s["points"].shape == (0, 2)
    sim.set_pose(0, 1.0, 4.0, math.pi / 2)  # 1 m below the upper block (y >= 5), facing it
    s = sim.sensed(0)
    assert s["points"].shape[0] >= 1 and list(s["obstacle"]) == [0]
    assert min(s["distance"]) == pytest.approx(1.0, abs=0.05)
    assert sim.new_contacts() == []
    sim.set_pose(1, 1.0, 4.9, 0.0)  # its 0.4 m chassis overlaps the block: a contact begins
    sim.step()
    kinds = {(k, a, b) for _, k, a, b in sim.new_contacts()}
    assert ("robot_obstacle", 1, 0) in kinds


def test_pose_and_force_are_validated_and_act():
    sim = formsim.Simulation(formsim.load(PASSAGE, set=SHORT))
    sim.set_pose(3, 2.5, -1.5, 0.25, v=0.5)
    x, y, theta, v = sim.state()[3][:4]
    assert (x, y, theta, v) == pytest.approx((2.5, -1.5, 0.25, 0.5), abs=1e-6)
    with pytest.raises(IndexError):
        sim.set_pose(12, 0, 0, 0)
    with pytest.raises(ValueError):
        sim.set_pose(0, math.nan, 0, 0)
    with pytest.raises(ValueError):
        sim.apply_force(0, (math.inf, 0))
    with pytest.raises(ValueError):
        sim.apply_force(0, (1, 2, 3))
    with pytest.raises(IndexError):
        sim.apply_force(-1, (1, 0))
    # A 50 N push along the heading for one step changes the speed by about f dt / m = 1 m/s.
    a = formsim.Simulation(formsim.load(PASSAGE, set=SHORT))
    b = formsim.Simulation(formsim.load(PASSAGE, set=SHORT))
    a.apply_force(0, (50.0, 0.0))
    a.step()
    b.step()
    dv = a.state()[0][3] - b.state()[0][3]
    assert dv == pytest.approx(50.0 * 0.02 / 1.0, rel=0.05)


def test_places_are_the_runs_places_csv(tmp_path):
    """sim.places() at every step follows places.csv and ends at metrics.json's places.final."""
    path = scenario(os.path.join("challenge", "passage100.yaml"))
    sets = ["sim.duration=30"]
    out = tmp_path / "cli"
    args = ["run", path, "--out", str(out), "--quiet"]
    for s in sets:
        args += ["--set", s]
    formsim_cli(*args)
    expected = list(range(100))
    changes = {}
    with open(out / "places.csv") as f:
        next(f)
        for line in f:
            step, _, robot, place = line.strip().split(",")
            changes.setdefault(int(step), []).append((int(robot), int(place)))
    assert changes, "the run gave places anew (the test could fail)"
    sim = formsim.Simulation(formsim.load(path, set=sets))
    while True:
        for robot, place in changes.get(sim.step_index, []):
            expected[robot] = place
        assert list(sim.places()) == expected, f"step {sim.step_index}"
        if sim.done:
            break
        sim.step()
    final = json.loads((out / "metrics.json").read_text())["places"]["final"]
    assert list(sim.places()) == final
