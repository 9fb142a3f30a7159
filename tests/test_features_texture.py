"""Texture descriptor of kaboli-ral Table II: known answers, batching, degenerate cells, bad input."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from tactile_lib.features.hjorth import complexity, linear_correlation, mobility
from tactile_lib.features.texture import (
    N_TEXTURE_FEATURES,
    TEXTURE_FEATURE_NAMES,
    texture_descriptor,
    texture_descriptors,
)

N_STEPS = 6000
N_CELLS = 7


def synthetic_acc(rng, n_steps=N_STEPS, n_cells=N_CELLS, amps=None):
    """x: sine (w = 0.4), y = 2 x - 9.81 (perfectly correlated, with gravity), z: white noise."""
    n = np.arange(n_steps)
    amps = np.ones(n_cells) if amps is None else np.asarray(amps, float)
    x = amps[None, :] * np.sin(0.4 * n[:, None] + rng.uniform(0, 2 * np.pi, n_cells))
    y = 2.0 * x - 9.81
    z = amps[None, :] * rng.normal(size=(n_steps, n_cells))
    return np.stack([x, y, z], axis=-1)


def test_names_and_length():
    assert N_TEXTURE_FEATURES == 12 == len(TEXTURE_FEATURE_NAMES)
    assert TEXTURE_FEATURE_NAMES[:3] == ("A_x", "A_y", "A_z")
    assert TEXTURE_FEATURE_NAMES[-3:] == ("L_xy", "L_xz", "L_yz")


def test_known_answers_of_synthetic_vibration():
    rng = np.random.default_rng(0)
    amps = np.linspace(0.5, 2.0, N_CELLS)
    td = texture_descriptor(synthetic_acc(rng, amps=amps))
    f = dict(zip(TEXTURE_FEATURE_NAMES, td))
    assert td.shape == (12,)
    mean_power = np.mean(amps ** 2)
    assert f["A_x"] == pytest.approx(mean_power / 2, rel=2e-3)       # sine power a^2 / 2
    assert f["A_y"] == pytest.approx(4 * mean_power / 2, rel=2e-3)   # y = 2x: 4x the power
    assert f["A_z"] == pytest.approx(mean_power, rel=0.05)            # unit-variance noise x a^2
    assert f["M_x"] == pytest.approx(2 * np.sin(0.2), rel=2e-3)
    assert f["M_y"] == pytest.approx(f["M_x"], rel=1e-9)              # offset/scale invariant
    assert f["M_z"] == pytest.approx(np.sqrt(2.0), rel=0.03)          # white noise
    assert f["C_x"] == pytest.approx(1.0, abs=3e-3)
    assert f["C_z"] == pytest.approx(np.sqrt(1.5), rel=0.03)
    assert f["L_xy"] == pytest.approx(1.0, abs=1e-9)
    tol = 4.5 / np.sqrt(N_STEPS)
    assert abs(f["L_xz"]) < tol and abs(f["L_yz"]) < tol


def test_descriptor_is_mean_of_per_cell_hjorth_values():
    rng = np.random.default_rng(1)
    acc = rng.normal(size=(300, N_CELLS, 3)).cumsum(axis=0)
    td = texture_descriptor(acc, sample_rate=1000.0)
    for k, axis_idx in enumerate(range(3)):
        assert td[3 + k] == pytest.approx(np.mean([mobility(acc[:, c, axis_idx], sample_rate=1000.0)
                                                  for c in range(N_CELLS)]))
        assert td[6 + k] == pytest.approx(np.mean([complexity(acc[:, c, axis_idx])
                                                  for c in range(N_CELLS)]))
    pairs = [(0, 1), (0, 2), (1, 2)]
    for k, (i, j) in enumerate(pairs):
        assert td[9 + k] == pytest.approx(np.mean([linear_correlation(acc[:, c, i], acc[:, c, j])
                                                  for c in range(N_CELLS)]))


def test_constant_cell_contributes_zeros():
    rng = np.random.default_rng(2)
    acc = synthetic_acc(rng, n_steps=500)
    acc[:, 3, :] = [0.0, 0.0, 9.81]  # a cell resting at gravity only, no vibration
    td = texture_descriptor(acc)
    others = texture_descriptor(np.delete(acc, 3, axis=1))
    assert np.all(np.isfinite(td))
    np.testing.assert_allclose(td, others * (N_CELLS - 1) / N_CELLS, rtol=1e-9, atol=1e-12)
    all_const = np.broadcast_to(np.array([0.1, -0.2, 9.81]), (50, N_CELLS, 3))
    np.testing.assert_array_equal(texture_descriptor(all_const)[3:], np.zeros(9))


def test_batched_equals_loop_and_rougher_is_more_active():
    rng = np.random.default_rng(3)
    smooth = [synthetic_acc(rng, n_steps=400, amps=np.full(N_CELLS, 0.1)) for _ in range(3)]
    rough = [synthetic_acc(rng, n_steps=400, amps=np.full(N_CELLS, 1.0)) for _ in range(3)]
    batch = np.stack(smooth + rough)
    tds = texture_descriptors(batch)
    assert tds.shape == (6, 12)
    for i in range(6):
        np.testing.assert_allclose(tds[i], texture_descriptor(batch[i]), rtol=1e-12)
    assert np.all(tds[3:, :3].min(axis=0) > tds[:3, :3].max(axis=0))


@settings(max_examples=25, deadline=None, derandomize=True)
@given(st.integers(0, 2**32 - 1), st.floats(0.01, 100.0), st.floats(-20.0, 20.0))
def test_cell_permutation_and_gain_offset(seed, gain, offset):
    rng = np.random.default_rng(seed)
    acc = rng.normal(size=(40, N_CELLS, 3))
    td = texture_descriptor(acc)
    perm = rng.permutation(N_CELLS)
    np.testing.assert_allclose(texture_descriptor(acc[:, perm]), td, rtol=1e-9, atol=1e-12)
    scaled = texture_descriptor(gain * acc + offset)
    np.testing.assert_allclose(scaled[:3], gain ** 2 * td[:3], rtol=1e-8)
    np.testing.assert_allclose(scaled[3:], td[3:], rtol=1e-7, atol=1e-9)
    assert np.all(np.abs(td[9:]) <= 1.0)


def test_bad_inputs():
    good = np.zeros((10, N_CELLS, 3))
    with pytest.raises(ValueError, match=r"acc must have 3 dimension\(s\); received shape \(10, 21\)"):
        texture_descriptor(np.zeros((10, 21)))
    with pytest.raises(ValueError, match=r"exactly 3 accelerometer axes.*\(10, 7, 2\)"):
        texture_descriptor(np.zeros((10, 7, 2)))
    with pytest.raises(ValueError, match=r"at least one cell.*\(10, 0, 3\)"):
        texture_descriptor(np.zeros((10, 0, 3)))
    with pytest.raises(ValueError, match=r"at least 4 samples.*\(3, 7, 3\)"):
        texture_descriptor(np.zeros((3, 7, 3)))
    bad = good.copy()
    bad[2, 1, 0] = np.nan
    with pytest.raises(ValueError, match="acc must contain only finite"):
        texture_descriptor(bad)
    with pytest.raises(TypeError, match="acc must be an array of real numbers"):
        texture_descriptor(good.astype(bool))
    with pytest.raises(ValueError, match="sample_rate"):
        texture_descriptor(good, sample_rate=-1.0)
    with pytest.raises(ValueError, match=r"acc must have 4 dimension\(s\)"):
        texture_descriptors(good)
    with pytest.raises(ValueError, match=r"\(2, 10, 7, 4\)"):
        texture_descriptors(np.zeros((2, 10, 7, 4)))
