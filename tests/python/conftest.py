"""Fixtures of the Python module's tests: the source tree, the boresight executable, the mini model.

Run by ctest (one test per file, PYTHONPATH=build/python) or by hand:
    PYTHONPATH=build/python /usr/bin/python3 -m pytest tests/python
"""
import json
import os
import pathlib
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
MINI = ROOT / "models" / "mini" / "mini.urdf"
MINI_CONTROL = ROOT / "models" / "mini" / "control.yaml"


def cli_path():
    return os.environ.get("BORESIGHT_BINARY", str(ROOT / "build" / "boresight"))


def run_cli(*args, check=True):
    """Run the boresight executable; returns the CompletedProcess (text)."""
    p = subprocess.run([cli_path(), *map(str, args)], capture_output=True, text=True)
    if check and p.returncode != 0:
        raise AssertionError(f"boresight {' '.join(map(str, args))} exited {p.returncode}:\n{p.stdout}\n{p.stderr}")
    return p


def cli_json(*args):
    """Run a command with '--json -' and parse its stdout."""
    return json.loads(run_cli(*args, "--json", "-").stdout)


# A short tracking case on the mini model with a command step (so the loops move).
MINI_CASE = {
    "name": "mini-step",
    "model": str(MINI),
    "pose": {"azimuth_deg": 10, "elevation_deg": 45},
    "duration_s": 2,
    "settling_s": 0.5,
    "output": {"frames_hz": 10},
    "excitation": [{"type": "command_step", "axis": "el", "amplitude_arcsec": 5, "time_s": 0.2}],
}


def write_case(path, case):
    """The case dict as a YAML file (JSON is YAML)."""
    path.write_text(json.dumps(case, indent=2) + "\n")
    return path


@pytest.fixture
def mini_case_file(tmp_path):
    return write_case(tmp_path / "mini-step.yaml", MINI_CASE)
