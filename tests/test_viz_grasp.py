"""Chapter 07 figures and the rerun recording of one procedure (entities, timeline, blueprint)."""

import numpy as np
import pandas as pd

from tactile_lib.recording import grasp as rg
from tactile_lib.recording import read_entity_paths, start_recording
from tactile_lib.recognition import PoseResult
from tactile_lib.viz import grasp as vg


def fake_procedure(T=60, seed=0):
    g = np.random.default_rng(seed)
    x = g.normal(0, 0.05, size=(T, 18, 3))
    x[:, :, 2] += 1.0
    poses = np.zeros((-(-T // 6), 7))
    poses[:, 6] = 1.0
    poses[:, 2] = np.linspace(0, 0.1, poses.shape[0])
    return x, poses


def test_figures_have_labels():
    x, _ = fake_procedure()
    fig = vg.plot_taxel_frame(x[0])
    assert "normal" in fig.axes[-1].get_ylabel()
    fig = vg.plot_procedure(x, 180.0)
    assert fig.axes[0].get_xlabel().startswith("time") and "(N)" in fig.axes[0].get_ylabel()
    df = pd.DataFrame([{"condition": c, "classifier": k, "split": s, "accuracy": 0.5}
                       for c in ("dynamic", "short", "static") for k in ("RF", "GNB") for s in range(3)])
    fig = vg.plot_accuracy_boxes(df)
    assert len(fig.axes) == 3 and "%" in fig.axes[0].get_ylabel()
    r = PoseResult(0, 0.5, np.eye(3), np.arange(3), np.arange(3))
    fig = vg.plot_confusions([r], ["a", "b", "c"])
    assert "pose 1" in fig.axes[0].get_title()


def test_rerun_recording_of_one_procedure(tmp_path):
    x, poses = fake_procedure()
    rec = start_recording("07_shear_grasp_recognition", blueprint=rg.blueprint(), folder=tmp_path)
    rg.log_procedure(rec, x, 180.0, poses, poses, label="tennis_ball")
    path = rec.close()
    paths = read_entity_paths(path)
    for p in ("/world/gripper", "/world/object", "/world/gripper/taxels", "/world/phase", "/skin/total/normal",
              "/skin/taxel_0/normal"):
        assert p in paths or p.lstrip("/") in paths
