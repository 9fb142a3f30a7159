"""Dataset interop: the authors' HDF5 layout (round trip, missing poses, empty procedures), the
three-condition features, and the committed dataset's layout."""

import h5py
import numpy as np
import pytest

from tactile_lib.datasets import load_dataset
from tactile_lib.recognition.procedures import features_table, procedure_features
from tactile_lib.datasets.uskin import (
    RecordedProcedure,
    drop_invalid_frames,
    read_hdf5,
    write_hdf5,
)
from tactile_lib.features.grasp import grasp_feature_specs


def proc(name, pose, grasp, T, seed=0):
    g = np.random.default_rng(seed)
    return RecordedProcedure(name, pose, grasp, g.normal(size=(T, 18, 3)), np.arange(T) / 180.0)


def test_hdf5_round_trip_with_missing_pose_and_empty_procedure(tmp_path):
    procs = [proc("brush", 0, 0, 200, 1), proc("brush", 0, 1, 0), proc("brush", 2, 0, 150, 2),   # no pose 1
             proc("tennis_ball", 4, 14, 120, 3)]
    path = write_hdf5(tmp_path / "uskin.h5", procs)
    with h5py.File(path, "r") as fh:
        assert fh["brush/Pose1/Exp1/tactile_data_raw/x"].shape == (18, 200)
        assert fh["tennis_ball/Pose5/Exp15/tactile_timestamps"].shape == (120,)
        assert "Pose2" not in fh["brush"]
    back = read_hdf5(path)
    assert [(p.object_name, p.pose, p.grasp) for p in back] == [("brush", 0, 0), ("brush", 0, 1), ("brush", 2, 0),
                                                                 ("tennis_ball", 4, 14)]
    for a, b in zip(procs, back):
        assert np.array_equal(a.readings, b.readings)
        assert np.allclose(a.timestamps, b.timestamps)
    assert back[1].readings.shape == (0, 18, 3)
    assert len(read_hdf5(path, skip_empty=True)) == 3
    assert back[0].rate == pytest.approx(180.0)


def test_hdf5_nan_frames_dropped_and_bad_shapes(tmp_path):
    p = proc("marker_pen", 0, 0, 100)
    p.readings[5, 3, 2] = np.nan
    path = write_hdf5(tmp_path / "nan.h5", [p])
    back = read_hdf5(path)
    assert back[0].readings.shape[0] == 99 and np.all(np.isfinite(back[0].readings))
    with h5py.File(tmp_path / "bad.h5", "w") as fh:
        g = fh.require_group("brush/Pose1/Exp1/tactile_data_raw")
        for c in "xyz":
            g.create_dataset(c, data=np.zeros((17, 10)))
    with pytest.raises(ValueError, match=r"\(18, T\)"):
        read_hdf5(tmp_path / "bad.h5")
    with pytest.raises(FileNotFoundError):
        read_hdf5(tmp_path / "missing.h5")


def test_hdf5_empty_pose_group(tmp_path):
    with h5py.File(tmp_path / "e.h5", "w") as fh:
        fh.require_group("teddy_bear/Pose3")          # a pose with no procedures
    assert read_hdf5(tmp_path / "e.h5") == []


def test_procedure_features_conditions_and_short_procedures():
    g = np.random.default_rng(0)
    x = g.normal(size=(800, 18, 3))
    f = procedure_features(x, 180.0, rng=1)
    assert f["valid"]
    assert f["dynamic"].shape == (len(grasp_feature_specs("dynamic")),)
    assert f["short"].shape == (len(grasp_feature_specs("short")),)
    assert 0 <= f["short_start"] <= 800 - 360 and 0 <= f["static_frame"] < 800
    # shorter than the 2 s window: the whole procedure is the short window
    assert procedure_features(x[:200], 180.0, rng=1)["valid"]
    # shorter than one 0.5 s feature window: not valid, zeros
    tiny = procedure_features(x[:50], 180.0, rng=1)
    assert not tiny["valid"] and not tiny["dynamic"].any()
    with pytest.raises(ValueError, match=r"\(T, 18, 3\)"):
        procedure_features(np.zeros((10, 18)), 180.0)


def test_features_table_and_drop_invalid_frames():
    procs = [proc("a", 0, 0, 300, 1), proc("b", 1, 0, 300, 2), proc("a", 1, 1, 10, 3)]
    t = features_table(procs, rng=0)
    assert t["object_names"].tolist() == ["a", "b"]
    assert t["object"].tolist() == [0, 1, 0] and t["valid"].tolist() == [True, True, False]
    x = np.zeros((4, 18, 3))
    x[2, 0, 0] = np.inf
    assert drop_invalid_frames(x).shape == (3, 18, 3)
    with pytest.raises(ValueError):
        features_table([])


def test_committed_dataset_layout():
    ds = load_dataset("kirby_uskin")
    n = ds["object"].shape[0]
    assert ds["object_names"].shape == (10,)
    for c in ("dynamic", "short", "static"):
        assert ds[f"X_{c}"].shape == (n, len(grasp_feature_specs(c)))
        assert ds[f"names_{c}"].tolist() == [s.name for s in grasp_feature_specs(c)]
        assert np.all(np.isfinite(ds[f"X_{c}"]))
    assert set(np.unique(ds["pose"])) <= set(range(5))
    k = ds["raw_index"].shape[0]
    assert ds["raw_readings"].shape[0] == k and ds["raw_readings"].dtype == np.int16
    assert np.all(ds["n_frames"][ds["raw_index"]] == ds["raw_n_frames"])
