import json

import numpy as np
import pytest

from tactile_lib.datasets import DatasetError, dataset_paths, load_dataset, save_dataset


def _arrays(seed=0):
    rng = np.random.default_rng(seed)
    return {"X": rng.normal(size=(3, 4)), "names": np.array(["a", "b", "c"]), "flags": np.array([True, False, True])}


def test_round_trip(tmp_path):
    save_dataset("demo", _arrays(), seed=0, params={"n": 3}, description="unit", folder=tmp_path)
    ds = load_dataset("demo", folder=tmp_path)
    np.testing.assert_array_equal(ds["X"], _arrays()["X"])
    assert ds["names"].tolist() == ["a", "b", "c"]
    assert ds.manifest["seed"] == 0 and ds.manifest["params"] == {"n": 3}
    assert ds.manifest["arrays"]["X"] == {"shape": [3, 4], "dtype": "float64"}
    with pytest.raises(KeyError, match="has no array"):
        ds["missing"]


def test_same_arrays_same_bytes(tmp_path):
    a = save_dataset("demo", _arrays(), seed=0, folder=tmp_path / "a")
    b = save_dataset("demo", _arrays(), seed=0, folder=tmp_path / "b")
    assert a.read_bytes() == b.read_bytes()
    assert (tmp_path / "a/demo.json").read_bytes() == (tmp_path / "b/demo.json").read_bytes()


def test_checksum_mismatch_detected(tmp_path):
    npz = save_dataset("demo", _arrays(), seed=0, folder=tmp_path)
    data = bytearray(npz.read_bytes())
    data[-30] ^= 0xFF
    npz.write_bytes(bytes(data))
    with pytest.raises(DatasetError, match="checksum mismatch"):
        load_dataset("demo", folder=tmp_path)


def test_missing_files(tmp_path):
    with pytest.raises(DatasetError, match="manifest .* is missing"):
        load_dataset("nothing", folder=tmp_path)
    npz = save_dataset("demo", _arrays(), seed=0, folder=tmp_path)
    npz.unlink()
    with pytest.raises(DatasetError, match="data file .* is missing"):
        load_dataset("demo", folder=tmp_path)


def test_corrupt_manifest(tmp_path):
    save_dataset("demo", _arrays(), seed=0, folder=tmp_path)
    (tmp_path / "demo.json").write_text("{not json")
    with pytest.raises(DatasetError, match="not valid JSON"):
        load_dataset("demo", folder=tmp_path)


def test_no_temp_files_left(tmp_path):
    save_dataset("demo", _arrays(), seed=0, folder=tmp_path)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["demo.json", "demo.npz"]
    assert all(p.stat().st_mode & 0o777 == 0o644 for p in tmp_path.iterdir())
    json.loads((tmp_path / "demo.json").read_text())


@pytest.mark.parametrize("name", ["", "a/b", "a.b", 3])
def test_bad_names(name, tmp_path):
    with pytest.raises(ValueError, match="name"):
        dataset_paths(name, tmp_path)


def test_bad_arrays(tmp_path):
    with pytest.raises(ValueError, match="non-empty"):
        save_dataset("demo", {}, seed=0, folder=tmp_path)
    with pytest.raises(ValueError, match="identifiers"):
        save_dataset("demo", {"a-b": np.zeros(2)}, seed=0, folder=tmp_path)
    with pytest.raises(TypeError, match="object"):
        save_dataset("demo", {"a": np.array([{}, 1], dtype=object)}, seed=0, folder=tmp_path)
