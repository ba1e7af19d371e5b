"""formsim.load: files, --set and --seed, dicts, and the loader's errors as ScenarioError."""
import math

import pytest

import formsim
from conftest import formsim_cli, scenario

PASSAGE = scenario("fig5_6_passage.yaml")

# A small scenario as a dict: the keys of a scenario file.
DIAMOND = {
    "name": "dict_diamond",
    "seed": 4,
    "sim": {"dt": 0.02, "duration": 3.0},
    "robots": {"count": 4, "start": [[0, 0, 0], [2, 0, 0], [0, 2, 0], [2, 2, 0]]},
    "formation": {"shape": "diamond", "spacing": 2.0},
    "controller": {"type": "potential", "k_vl": 0.5, "saturation": math.inf},
    "leader": {"path": [[1, 1], [6, 1]], "speed": 0.3},
}


def test_load_file_with_set_and_seed():
    spec = formsim.load(PASSAGE, set={"controller.k_vl": 0.2, "sim.duration": 10}, seed=3)
    assert spec.count == 12
    assert spec.seed == 3
    assert spec.duration == 10
    assert spec.controller == "potential"
    assert spec.name == "fig5_6_passage"
    assert spec.overrides == ["controller.k_vl=0.2", "sim.duration=10"]


def test_scenario_error_has_the_cli_message(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text(open(PASSAGE).read().replace("k_vl: 0.1", "k_vl: -3"))
    with pytest.raises(formsim.ScenarioError) as e:
        formsim.load(str(bad))
    cli = formsim_cli("validate", str(bad), check=False)
    assert cli.returncode == 2
    assert cli.stderr.strip() == "formsim: " + str(e.value)
    assert e.value.file == str(bad)
    assert e.value.key == "controller.k_vl"
    assert e.value.line == open(PASSAGE).read().splitlines().index("  k_vl: 0.1") + 1
    assert e.value.column > 0
    assert isinstance(e.value, ValueError)


def test_set_error_names_the_override():
    with pytest.raises(formsim.ScenarioError) as e:
        formsim.load(PASSAGE, set={"robot.radius": "wide"})
    cli = formsim_cli("validate", PASSAGE, "--set", "robot.radius=wide", check=False)
    assert cli.stderr.strip() == "formsim: " + str(e.value)
    assert e.value.key == "robot.radius"


def test_missing_file():
    with pytest.raises(formsim.ScenarioError, match="no_such.yaml"):
        formsim.load("no_such.yaml")


def test_dict_is_validated_like_a_file():
    spec = formsim.load(DIAMOND)
    assert spec.count == 4 and spec.seed == 4 and spec.source == "<dict>"
    bad = dict(DIAMOND, controller={"type": "potential", "k_vl": 0.5, "k_nope": 1})
    with pytest.raises(formsim.ScenarioError) as e:
        formsim.load(bad, name="my_study")
    assert e.value.key == "controller.k_nope"
    assert str(e.value).startswith("my_study:")
    assert e.value.line > 0
    with pytest.raises(formsim.ScenarioError, match="robots.count"):
        formsim.load(dict(DIAMOND, robots={"count": 0}))
    with pytest.raises(TypeError):
        formsim.load(dict(DIAMOND, seed=object()))


def test_dict_and_file_give_the_same_motion(tmp_path):
    # The same scenario written as a file by hand: both runs must be bit-identical.
    text = """name: dict_diamond
seed: 4
sim: {dt: 0.02, duration: 3.0}
robots: {count: 4, start: [[0, 0, 0], [2, 0, 0], [0, 2, 0], [2, 2, 0]]}
formation: {shape: diamond, spacing: 2.0}
controller: {type: potential, k_vl: 0.5, saturation: none}
leader: {path: [[1, 1], [6, 1]], speed: 0.3}
"""
    path = tmp_path / "diamond.yaml"
    path.write_text(text)
    a = formsim.Simulation(formsim.load(DIAMOND))
    b = formsim.Simulation(formsim.load(str(path)))
    a.step(150)
    b.step(150)
    assert a.done and b.done
    assert (a.state() == b.state()).all()


def test_controllers_lists_the_built_in_laws():
    names = formsim.controllers()
    for n in ("potential", "graph", "consensus"):
        assert n in names


def test_dict_strings_outside_the_bmp_load_as_written():
    # A name with characters beyond U+FFFF (issue 26): json.dumps's ASCII escapes made them
    # surrogate pairs, which the loader refused as not UTF-8.
    name = "swarm \U0001F916 caf\u00e9 \u2192 \U0001D4B3"
    spec = formsim.load(dict(DIAMOND, name=name))
    assert spec.name == name
    assert formsim.load(DIAMOND, set={"name": name}).name == name


def test_bad_arguments_get_formsim_messages_not_pybind11_ones():
    # issue 26: load(seed=-1) and register_controller with bad arguments showed raw pybind11
    # "incompatible function arguments" messages.
    with pytest.raises(ValueError, match=r"formsim: load: seed must be an integer in 0\.\.18446744073709551615, found -1"):
        formsim.load(DIAMOND, seed=-1)
    with pytest.raises(ValueError, match="found 18446744073709551616"):
        formsim.load(DIAMOND, seed=2**64)
    with pytest.raises(TypeError, match="seed must be an integer"):
        formsim.load(DIAMOND, seed=1.5)
    assert formsim.load(DIAMOND, seed=2**64 - 1).seed == 2**64 - 1
    for kwargs, match in [(dict(name="", law=lambda s: None), "name must be a non-empty string"),
                          (dict(name="x_law", law=5), "law must be callable"),
                          (dict(name="x_law", law=lambda s: None, params="k"), "params must be a list of dicts"),
                          (dict(name="x_law", law=lambda s: None, params=[3]), r"params\[0\] must be a dict"),
                          (dict(name="x_law", law=lambda s: None, formation="ring"), "formation must be 'places' or 'edges'"),
                          (dict(name="x_law", law=lambda s: None, nearby_radius=-1), "nearby_radius"),
                          (dict(name="x_law", law=lambda s: None, nearby_radius="far"), "nearby_radius")]:
        with pytest.raises((TypeError, ValueError), match=match):
            formsim.register_controller(**kwargs)
    assert "x_law" not in formsim.controllers()
