"""Chapter 06 scenarios: dataset generation, classes-to-clusters EM, the transfer study."""

from __future__ import annotations

import numpy as np
import pytest

from tactile_lib.datasets import load_dataset
from tactile_lib.experiments import btl
from tactile_lib.runtime import spawn_rngs
from tactile_lib.sim.biotac import simulate_slide


def test_simulate_trials_uses_one_spawned_generator_per_trial():
    slides = btl.simulate_trials(2, names=("orange", "tooth_brush"), rng=5)
    child = spawn_rngs(5, 4)[3]
    np.testing.assert_array_equal(slides[3].pac, simulate_slide("tooth_brush", rng=child).pac)
    assert [s.object_name for s in slides] == ["orange", "orange", "tooth_brush", "tooth_brush"]


def test_generate_and_load_small_dataset(tmp_path):
    a = btl.generate_btl_dataset(1, n_raw_per_object=1, folder=tmp_path, seed=3)
    ds = load_dataset(btl.DATASET_NAME, folder=tmp_path)
    assert ds["X"].shape == (10, 78) and np.all(np.isfinite(ds["X"]))
    assert ds["raw_pac"].shape == (10, 100, 22) and ds["raw_pac"].dtype == np.float32
    assert list(ds["object_names"]) == list(btl.OBJECT_NAMES)
    assert float(ds["pac_rate"]) == 2200.0 and ds.manifest["seed"] == 3
    np.testing.assert_array_equal(ds["X"], a["X"])
    with pytest.raises(ValueError, match="n_per_object"):
        btl.generate_btl_dataset(0, save=False)


def _blobs(n_per=30, n_classes=10, d=12, spread=0.6, seed=0):
    rng = np.random.default_rng(seed)
    centres = rng.normal(size=(n_classes, d)) * 3
    y = np.repeat(np.arange(n_classes), n_per)
    return centres[y] + spread * rng.normal(size=(y.size, d)), y


def test_em_classes_to_clusters_on_separated_blobs():
    X, y = _blobs()
    r = btl.em_clustering(X, y, rng=0)
    assert r.confusion.shape == (10, 10) and r.confusion.sum() == 300
    assert r.accuracy > 0.9 and r.accuracy == pytest.approx(np.trace(r.confusion) / 300)
    assert sorted(r.cluster_to_class) == list(range(10))
    b = btl.bic_curve(X, range(2, 14, 2), rng=0)
    assert b.shape == (6,) and int(np.argmin(b)) >= 3        # 10 blobs: the minimum at k >= 8
    with pytest.raises(ValueError, match="NaN or inf"):
        btl.em_clustering(np.full((5, 2), np.nan), np.zeros(5, int))


def test_transfer_curves_shape_and_priors_help_related_tasks():
    """New classes that are small shifts of prior classes: priors help at one sample."""
    rng = np.random.default_rng(1)
    d = 20
    centres = rng.normal(size=(6, d)) * 2
    new_c = centres[:4] + 0.3 * rng.normal(size=(4, d))
    y = np.repeat(np.arange(10), 40)
    C = np.vstack([centres, new_c])
    X = C[y] + 1.5 * rng.normal(size=(400, d))
    names = [f"o{i}" for i in range(10)]
    f = btl.transfer_curves(X, y, names=names, prior_objects=names[:6], new_objects=names[6:],
                            n_samples=(1, 5), n_test=20, n_repetitions=12, rng=0)
    assert len(f) == 24 and set(f["n_samples"]) == {1, 5}
    assert {"LS-SVM", "transfer", "transfer (random priors)", "lambda_norm", "lambda_o0"} <= set(f.columns)
    assert np.all(f["lambda_norm"] <= 1 + 1e-9)
    one = f[f.n_samples == 1]
    assert (one["transfer"] - one["LS-SVM"]).mean() > 0.0
    m, lo, hi = btl.mean_interval(one["transfer"] - one["LS-SVM"])
    assert lo <= m <= hi
    s = btl.summarise_curves(f)
    assert list(s.index) == [1, 5] and s.values.max() <= 100
    with pytest.raises(ValueError, match="trials; n_test"):
        btl.transfer_curves(X, y, names=names, prior_objects=names[:6], new_objects=names[6:],
                            n_test=35, n_repetitions=2)
    with pytest.raises(ValueError, match="at least 2 repetitions"):
        btl.mean_interval([1.0])
