"""Shared helpers of the formsim Python tests (run from CTest: tests/python/CMakeLists.txt)."""
import os
import subprocess
import sys

import pytest

SOURCE = os.environ.get("FORMSIM_SOURCE_DIR", os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..")))
sys.path.insert(0, os.path.join(SOURCE, "scenarios", "python"))  # the examples' laws


def scenario(name):
    return os.path.join(SOURCE, "scenarios", name)


def formsim_cli(*args, check=True):
    """The formsim program of this build (FORMSIM_EXE)."""
    exe = os.environ.get("FORMSIM_EXE")
    if not exe:
        pytest.skip("FORMSIM_EXE is not set (run through ctest)")
    r = subprocess.run([exe, *args], capture_output=True, text=True)
    if check and r.returncode != 0:
        raise AssertionError(f"formsim {' '.join(args)} exited {r.returncode}:\n{r.stderr}")
    return r


def read_bytes(path):
    with open(path, "rb") as f:
        return f.read()
