"""The GIL is released while C++ steps: another Python thread runs meanwhile."""
import threading
import time

import numpy as np
import pytest

import formsim
from conftest import scenario

PASSAGE = scenario("fig5_6_passage.yaml")


def ticks_during(work):
    """How often the main thread woke (from 1 ms sleeps) while `work` ran on another thread.
    A call that holds the GIL keeps the main thread from waking until it returns: then the
    count stays at a few; released, the main thread wakes all along."""
    started = threading.Event()

    def worker():
        started.set()
        work()

    t = threading.Thread(target=worker)
    t.start()
    started.wait()
    ticks = 0
    while t.is_alive():
        time.sleep(0.001)
        ticks += 1
    t.join()
    return ticks


def test_step_releases_the_gil():
    # A long single call: the whole passage (14,000 steps) in one step().
    sim = formsim.Simulation(formsim.load(PASSAGE, set=["sim.threads=1"]))
    ticks = ticks_during(lambda: sim.step(14_000))
    assert sim.done
    assert ticks >= 20


def test_run_releases_the_gil(tmp_path):
    spec = formsim.load(PASSAGE, set=["output.trajectory_every=1"])
    ticks = ticks_during(lambda: formsim.run(spec, out=tmp_path / "r"))
    assert ticks >= 20


def test_two_runs_in_threads_give_the_serial_results(tmp_path):
    from concurrent.futures import ThreadPoolExecutor

    seeds = [1, 2, 3, 4]
    corner = scenario("beyond/corner_random.yaml")

    def one(seed, tag="serial"):
        return formsim.run(formsim.load(corner, seed=seed, set=["sim.duration=30"]),
                           out=tmp_path / f"{tag}{seed}").metrics["formation_error"]

    with ThreadPoolExecutor(2) as pool:
        parallel = list(pool.map(lambda s: one(s, "parallel"), seeds))
    serial = [one(s) for s in seeds]
    assert parallel == serial


def test_a_python_law_from_two_threads():
    # The law takes the GIL for its own call only: two simulations with Python laws in two
    # threads both finish, with the results of one thread alone.
    def law(step):
        return -1.0 * (step.h - step.place) - 2.0 * (step.hdot - step.leader_v)

    spec = formsim.load(PASSAGE, set=["sim.duration=10"])
    results = {}

    def go(name):
        sim = formsim.Simulation(spec, controller=law)
        sim.step(1000)
        results[name] = sim.state()

    threads = [threading.Thread(target=go, args=(k,)) for k in ("a", "b")]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    alone = formsim.Simulation(spec, controller=law)
    alone.step(1000)
    assert np.array_equal(results["a"], alone.state()) and np.array_equal(results["b"], alone.state())


def test_one_simulation_stepped_from_four_threads_takes_turns():
    # Box2D's world is not thread-safe and step() releases the GIL: calls from several threads
    # must take turns (it aborted inside Box2D). The steps add up, and the state is the one
    # a single thread reaches in as many steps.
    spec = formsim.load(PASSAGE, set=["sim.threads=1"])
    shared = formsim.Simulation(spec)
    errors = []

    def work():
        try:
            for _ in range(25):
                shared.step(20)
                shared.state()
                shared.apply_force(0, (0.0, 0.0))
        except Exception as e:  # noqa: BLE001 - any failure is the test's
            errors.append(e)

    threads = [threading.Thread(target=work) for _ in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert errors == []
    assert shared.step_index == 4 * 25 * 20
    alone = formsim.Simulation(spec)
    alone.step(4 * 25 * 20)
    assert np.array_equal(shared.state(), alone.state())


def test_a_law_that_calls_its_own_simulation_is_refused():
    sims = []

    def meddling(step):
        sims[0].state()
        return np.zeros((step.n, 2))

    sim = formsim.Simulation(formsim.load(PASSAGE, set=["controller={type: consensus}", "sim.threads=1"]),
                             controller=meddling)
    sims.append(sim)
    with pytest.raises(RuntimeError, match="from inside this Simulation's own step"):
        sim.step(1)


def test_set_pose_and_apply_force_refuse_values_beyond_boxs_floats():
    sim = formsim.Simulation(formsim.load(PASSAGE))
    for bad in [dict(x=1e300, y=0, theta=0), dict(x=0, y=-2e5, theta=0), dict(x=0, y=0, theta=1e300),
                dict(x=0, y=0, theta=0, v=1e300)]:
        with pytest.raises(ValueError, match="set_pose"):
            sim.set_pose(0, **bad)
    with pytest.raises(ValueError, match="apply_force"):
        sim.apply_force(0, (1e300, 0.0))
    sim.set_pose(0, 1.0, 2.0, 0.5)  # in range: accepted
    sim.step(1)
    assert np.all(np.isfinite(sim.state()))
