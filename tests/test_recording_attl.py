"""Chapter 05 recording: entities of one ATTL run, the blueprint, and rerun's own verifier."""

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from tactile_lib import recording as R
from tactile_lib.recording import attl as ra

PROPS = ("stiffness", "texture")


def _write(folder, monkeypatch):
    monkeypatch.setenv("TACTILE_RERUN", "on")
    rec = R.start_recording("unit_attl", folder=folder, blueprint=ra.blueprint())
    ra.log_objects(rec, ["n0", "n1", "n2"], ["p0", "p1"], PROPS)
    for step in range(3):
        sel = np.array([[0, 1], [1, 1], [0, 0]])
        gam = np.full((3, 2), 0.1 * step)
        ra.log_transfer_step(rec, step, sel, gam, PROPS, accuracy={"ATTL": 0.5, "ATL": 0.4},
                             relatedness=[0.7, 0.3], choice=f"step {step}")
    return rec.close()


def test_attl_recording_entities(tmp_path, monkeypatch):
    path = _write(tmp_path, monkeypatch)
    paths = R.read_entity_paths(path)
    for e in ["/learning/transfer/gamma", "/learning/transfer/selected_prior", "/learning/gamma/texture",
              "/learning/selected_prior/stiffness", "/learning/accuracy/ATTL", "/learning/accuracy/ATL",
              "/learning/transfer/relatedness", "/learning/choice", "/learning/objects"]:
        assert e in paths


def test_attl_recording_verifies_with_rerun_cli(tmp_path, monkeypatch):
    path = _write(tmp_path, monkeypatch)
    rerun = Path(sys.executable).with_name("rerun")
    if not rerun.exists():
        pytest.skip("rerun CLI not installed next to this interpreter")
    out = subprocess.run([str(rerun), "rrd", "verify", str(path)], capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stderr


def test_attl_recording_bad_shapes_and_disabled(tmp_path, monkeypatch):
    monkeypatch.setenv("TACTILE_RERUN", "off")
    rec = R.start_recording("unit_attl_off", folder=tmp_path)
    with pytest.raises(ValueError, match="shape"):
        ra.log_transfer_step(rec, 0, np.zeros((3, 2)), np.zeros((2, 2)), PROPS)
    ra.log_transfer_step(rec, 0, np.zeros((3, 2)), np.zeros((3, 2)), PROPS)     # a no-op when disabled
    ra.log_objects(rec, ["a"], ["b"], PROPS)
    assert rec.close() is None
