
import numpy as np
import pytest

from tactile_lib import experiments as ex


def noisy_curve(rng, repetition, n_points=4):
    """Module level, so joblib can pickle it."""
    noise = rng.normal(size=n_points)
    return [{"x": i, "y": float(i + noise[i])} for i in range(n_points)]


def one_row(rng, repetition):
    return {"value": float(rng.random())}


def test_run_repetitions_tidy_table():
    df = ex.run_repetitions(noisy_curve, 3, rng=0, progress=False)
    assert list(df.columns) == ["repetition", "x", "y"]
    assert len(df) == 12
    assert df["repetition"].tolist() == [0] * 4 + [1] * 4 + [2] * 4


def test_run_repetitions_same_for_any_n_jobs():
    a = ex.run_repetitions(noisy_curve, 4, rng=11, n_jobs=1, progress=False)
    b = ex.run_repetitions(noisy_curve, 4, rng=11, n_jobs=2, progress=False)
    np.testing.assert_array_equal(a.to_numpy(), b.to_numpy())


def test_run_repetitions_seed_matters_and_reps_differ():
    a = ex.run_repetitions(one_row, 3, rng=1, progress=False)["value"].to_numpy()
    b = ex.run_repetitions(one_row, 3, rng=2, progress=False)["value"].to_numpy()
    assert len(set(a)) == 3 and not np.array_equal(a, b)


def test_run_repetitions_kwargs_forwarded():
    df = ex.run_repetitions(noisy_curve, 2, rng=0, progress=False, n_points=2)
    assert len(df) == 4


@pytest.mark.parametrize("n", [0, -1, 1.5, True])
def test_run_repetitions_rejects_bad_count(n):
    with pytest.raises(ValueError, match="n_repetitions"):
        ex.run_repetitions(one_row, n, rng=0, progress=False)


def test_run_repetitions_rejects_bad_return_and_jobs():
    with pytest.raises(TypeError, match="mapping"):
        ex.run_repetitions(lambda rng, repetition: 3.0, 1, rng=0, progress=False)
    with pytest.raises(ValueError, match="repetition"):
        ex.run_repetitions(lambda rng, repetition: {"repetition": 1}, 1, rng=0, progress=False)
    with pytest.raises(ValueError, match="n_jobs"):
        ex.run_repetitions(one_row, 1, rng=0, n_jobs=0, progress=False)
    with pytest.raises(TypeError, match="callable"):
        ex.run_repetitions(3, 1, rng=0, progress=False)
