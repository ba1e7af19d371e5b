"""The layers behind every law (docs/safety.md, "Every law, every door"): controller.safety and
controller.escape apply to a built-in law, to a Python law passed as controller= (run and
Simulation) and to a Python law registered by name, the same way: metrics.json has their keys
and a head-on swap that collides with the law alone is contact-free with the safety layer.
(The fourth door, a C++ law registered by name, is tests/escape/test_every_law.cpp.)"""
import numpy as np
import pytest

import formsim

# Two robots 10 m apart, each sent to the other's start around a leader at rest at the origin:
# both lines run through the origin, so a law that only tracks its place drives them head on.
def swap(controller):
    return {
        "name": "swap",
        "sim": {"dt": 0.05, "duration": 30},
        "robot": {"radius": 0.4, "handle_length": 0.2, "sensor": {"rays": 32, "range": 3.0}},
        "robots": {"count": 2, "start": [[-5, 0, 0], [5, 0.1, 3.14159]]},
        "formation": {"shape": "offsets", "neighbors": "none", "offsets": [[5, 0.1], [-5, 0]]},
        "controller": controller,
        "leader": {"position": [0, 0]},
    }


# The layers are the scenario's, beside the law's keys. Escape's places given anew are off: they
# would give the robots back their own sides and undo the head-on (the test is the safety layer's).
SAFETY = {"safety": {"enabled": True, "margin": 0.1}}
ESCAPE = {"escape": {"enabled": True, "reassign_period": 0}}


def track(step):
    """Place tracking only (nothing keeps robots apart): u = -0.4 (h - place) - 0.9 hdot, |u| <= 2."""
    u = -0.4 * (step.h - step.place) - 0.9 * step.hdot
    n = np.maximum(np.linalg.norm(u, axis=1, keepdims=True) / 2.0, 1.0)
    return u / n


def velocity_track(step):
    """The same pull as unicycle velocities (v, omega) toward the place (another command kind)."""
    e = step.place - step.h
    c, s = np.cos(step.theta), np.sin(step.theta)
    v = np.clip(0.5 * (c * e[:, 0] + s * e[:, 1]), -0.8, 0.8)
    w = np.clip(2.0 * (-s * e[:, 0] + c * e[:, 1]) / np.maximum(np.linalg.norm(e, axis=1), 0.2), -2.0, 2.0)
    return "unicycle_velocity", np.stack([v, w], axis=1)


formsim.register_controller("py_track_layers", track, summary="place tracking, for the layer tests")
formsim.register_controller("py_velocity_track_layers", velocity_track, summary="velocity tracking, for the layer tests")

BUILTIN = {"type": "consensus", "k_p": 0, "k_v": 0, "k_l": 0.4, "k_d": 0.9, "saturation": 2.0}
REGISTERED = {"type": "py_track_layers"}
REGISTERED_VELOCITY = {"type": "py_velocity_track_layers"}


def load(controller, layers):
    c = dict(controller)
    for layer in layers:
        c.update(layer)
    return formsim.load(swap(c), name="swap.yaml")


# The doors of this file, each as (name, the spec's controller, the law passed as controller=);
# the velocity laws return unicycle_velocity commands.
DOORS = [
    ("builtin", BUILTIN, None),
    ("python_run", BUILTIN, track),
    ("python_registered", REGISTERED, None),
    ("python_velocity_run", BUILTIN, velocity_track),
    ("python_velocity_registered", REGISTERED_VELOCITY, None),
]


def collisions(metrics):
    c = metrics["collisions"]
    return c["robot_robot"] + c["robot_obstacle"]


@pytest.mark.parametrize("door,controller,law", DOORS, ids=[d[0] for d in DOORS])
def test_safety_applies_through_every_door(tmp_path, door, controller, law):
    off = formsim.run(load(controller, []), out=tmp_path / "off", controller=law)
    assert off.ok, off.metrics.get("message")
    assert "safety" not in off.metrics
    assert collisions(off.metrics) > 0  # the law alone drives them into each other
    on = formsim.run(load(controller, [SAFETY]), out=tmp_path / "on", controller=law)
    assert on.ok, on.metrics.get("message")
    assert on.metrics["safety"]["active_robot_steps"] > 0
    assert collisions(on.metrics) == 0
    if law is not None:
        assert on.metrics["controller"] == law.__name__


@pytest.mark.parametrize("door,controller,law", DOORS, ids=[d[0] for d in DOORS])
def test_safety_and_escape_apply_through_every_door(tmp_path, door, controller, law):
    r = formsim.run(load(controller, [SAFETY, ESCAPE]), out=tmp_path / "both", controller=law)
    assert r.ok, r.metrics.get("message")
    assert "safety" in r.metrics and "blocked" in r.metrics and "places" in r.metrics
    assert r.metrics["blocked"]["robots"] == [] and not r.metrics["blocked"]["ended_run"]
    assert collisions(r.metrics) == 0


def test_simulation_keeps_the_layers_of_the_spec():
    # Simulation(spec, controller=law) is the other way in for a Python law.
    for layers, has_escape in (([SAFETY], False), ([SAFETY, ESCAPE], True)):
        sim = formsim.Simulation(load(BUILTIN, layers), controller=track)
        sim.step(10_000)
        m = sim.metrics()
        assert sim.done and "safety" in m and ("blocked" in m) == has_escape
        assert collisions(m) == 0
