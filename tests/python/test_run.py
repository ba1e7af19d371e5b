"""formsim.run's refusals, plots and expect:, and the installed package."""
import os
import subprocess
import sys

import pytest

import formsim
from conftest import read_bytes, scenario

PASSAGE = scenario("fig5_6_passage.yaml")
SMALL = {
    "name": "small",
    "sim": {"dt": 0.02, "duration": 4},
    "robots": {"count": 4, "start": [[0, 0, 0], [2, 0, 0], [0, 2, 0], [2, 2, 0]]},
    "formation": {"shape": "diamond"},
    "controller": {"type": "potential"},
    "leader": {"path": [[1, 1], [3, 1]], "speed": 0.3},
    "expect": {"collisions.robot_robot": 0},
}


def test_unusable_folder_is_refused_untouched(tmp_path):
    f = tmp_path / "a_file"
    f.write_text("keep me")
    with pytest.raises(formsim.RunError, match="^formsim: "):
        formsim.run(formsim.load(SMALL), out=f)
    assert f.read_text() == "keep me"


def test_plots_and_expectations(tmp_path):
    r = formsim.run(formsim.load(SMALL), out=tmp_path / "p", plots=True)
    assert r.code == 0 and r.expectations_ok and "pass  collisions.robot_robot" in r.expectations
    pngs = [f for f in os.listdir(r.outputs["plots"]) if f.endswith(".png")]
    assert len(pngs) >= 3
    bad = formsim.load(dict(SMALL, expect={"formation_error.max": {"max": 1e-9}}))
    r = formsim.run(bad, out=tmp_path / "q")
    assert r.code == 3 and not r.expectations_ok and r.status == "complete"


def test_installed_package_imports_and_runs(tmp_path):
    build, cmake = os.environ.get("FORMSIM_BUILD_DIR"), os.environ.get("FORMSIM_CMAKE")
    if not build or not cmake:
        pytest.skip("run through ctest (FORMSIM_BUILD_DIR, FORMSIM_CMAKE)")
    prefix = tmp_path / "prefix"
    subprocess.run([cmake, "--install", build, "--prefix", str(prefix), "--component", "python"], check=True,
                   capture_output=True)
    site = prefix / os.environ["FORMSIM_PYTHON_INSTALL_DIR"]
    code = ("import formsim, sys; spec = formsim.load(%r); r = formsim.run(spec, out=sys.argv[1]);"
            "print(formsim.__file__); print(r.status)") % (SMALL,)
    env = dict(os.environ, PYTHONPATH=str(site))
    out = subprocess.run([sys.executable, "-c", code, str(tmp_path / "out")], env=env, capture_output=True,
                         text=True, check=True).stdout.split()
    assert out[0].startswith(str(site)) and out[1] == "complete"
    assert read_bytes(tmp_path / "out" / "metrics.json").startswith(b"{")
