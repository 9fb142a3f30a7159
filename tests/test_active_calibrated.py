"""The calibrated probability variant beside Eq. 4's one-vs-all normalisation."""

import numpy as np
import pytest
from scipy.special import softmax

from tactile_lib.active import ATLPP, CalibratedOneVsAllGPC, OneVsAllGPC, expected_calibration_error, make_property_blobs


def _blobs():
    f = make_property_blobs(5, 10, {"a": (3, 4.0)}, rng=0)
    X = f["a"].reshape(-1, 3)
    y = np.repeat(np.arange(5), 10)
    return X, y


def test_calibrated_is_the_softmax_of_the_moderated_latent_means():
    X, y = _blobs()
    m = CalibratedOneVsAllGPC(amplitude=16.0, length_scale=1.0).fit(X, y)
    mean, var = m.latent_mean_and_variance(X[:4])
    expected = softmax((mean / np.sqrt(1 + np.pi * var / 8)).T, axis=1)
    np.testing.assert_allclose(m.predict_proba(X[:4]), expected)
    np.testing.assert_allclose(m.predict_proba(X).sum(1), 1.0)


def test_calibrated_is_more_confident_on_own_training_samples_same_latents():
    X, y = _blobs()
    a = OneVsAllGPC(amplitude=16.0, length_scale=1.0).fit(X, y)
    b = CalibratedOneVsAllGPC(amplitude=16.0, length_scale=1.0).fit(X, y)
    np.testing.assert_allclose(a.latent_mean_and_variance(X)[0], b.latent_mean_and_variance(X)[0])
    own = lambda m: m.predict_proba(X)[np.arange(len(y)), y].mean()
    assert own(b) > own(a)


def test_two_classes_use_the_single_problem():
    X, y = _blobs()
    keep = y < 2
    m = CalibratedOneVsAllGPC(amplitude=4.0, length_scale=1.0).fit(X[keep], y[keep])
    p = m.predict_proba(X[keep])
    assert p.shape == (keep.sum(), 2)
    np.testing.assert_allclose(p.sum(1), 1.0)


def test_expected_calibration_error_known_answers():
    # perfectly calibrated: confidence 1 and always right
    assert expected_calibration_error(np.eye(3), np.arange(3)) == 0.0
    # confidence 0.9, always wrong: ECE = 0.9
    P = np.array([[0.9, 0.1], [0.9, 0.1]])
    assert expected_calibration_error(P, np.array([1, 1])) == pytest.approx(0.9)
    with pytest.raises(ValueError, match="n_bins"):
        expected_calibration_error(P, np.array([1, 1]), n_bins=0)


def test_atlpp_accepts_the_calibrated_variant_and_rejects_unknown_names():
    X, y = _blobs()
    X0 = {"a": X[::10]}
    y0 = {"a": y[::10]}
    learner = ATLPP(probability="calibrated", random_state=0).fit(X0, y0)
    assert isinstance(learner.models_["a"], CalibratedOneVsAllGPC)
    with pytest.raises(ValueError, match="probability"):
        ATLPP(probability="platt").fit(X0, y0)
