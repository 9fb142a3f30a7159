"""The one-vs-all GP observation model: same probabilities as scikit-learn, degenerate inputs."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from sklearn.gaussian_process import GaussianProcessClassifier
from sklearn.gaussian_process.kernels import RBF
from sklearn.gaussian_process.kernels import ConstantKernel as C
from sklearn.pipeline import make_pipeline
from sklearn.preprocessing import StandardScaler

from tactile_lib.active.gp import OneVsAllGPC, shannon_entropy


def _blobs(n_classes, n_per, d, sep, seed):
    rng = np.random.default_rng(seed)
    X = np.concatenate([rng.normal(sep * i, 1.0, (n_per, d)) for i in range(n_classes)])
    return X, np.repeat(np.arange(n_classes), n_per), rng.normal(sep, 2.0, (25, d))


@pytest.mark.parametrize("n_classes", [2, 3, 9])
def test_same_probabilities_as_sklearn_fixed_kernel(n_classes):
    X, y, Xt = _blobs(n_classes, 6, 3, 0.8, n_classes)
    ours = OneVsAllGPC(amplitude=4.0, length_scale=1.5, standardize=False).fit(X, y)
    ref = GaussianProcessClassifier(C(4.0) * RBF(1.5), optimizer=None).fit(X, y)
    np.testing.assert_allclose(ours.predict_proba(Xt), ref.predict_proba(Xt), atol=1e-8)
    np.testing.assert_array_equal(ours.predict(Xt), ref.predict(Xt))
    # the Laplace log marginal likelihoods agree problem by problem
    ests = ref.base_estimator_.estimators_ if n_classes > 2 else [ref.base_estimator_]
    np.testing.assert_allclose(ours.log_marginal_likelihoods_, [e.log_marginal_likelihood_value_ for e in ests],
                               rtol=1e-9)


def test_standardised_matches_sklearn_pipeline():
    X, y, Xt = _blobs(4, 5, 2, 1.0, 1)
    X = X * [100.0, 0.01]
    Xt = Xt * [100.0, 0.01]
    ours = OneVsAllGPC(amplitude=2.0, length_scale=0.7).fit(X, y)
    ref = make_pipeline(StandardScaler(), GaussianProcessClassifier(C(2.0) * RBF(0.7), optimizer=None)).fit(X, y)
    np.testing.assert_allclose(ours.predict_proba(Xt), ref.predict_proba(Xt), atol=1e-8)


def test_grid_selection_picks_the_best_marginal_likelihood():
    X, y, _ = _blobs(3, 6, 2, 2.0, 2)
    m = OneVsAllGPC(amplitude_grid=[1.0, 8.0], length_scale_grid=[0.3, 1.0, 3.0]).fit(X, y)
    assert m.grid_scores_.shape == (2, 3)
    i, j = np.unravel_index(np.argmax(m.grid_scores_), (2, 3))
    assert (m.amplitude_, m.length_scale_) == ([1.0, 8.0][i], [0.3, 1.0, 3.0][j])
    fixed = OneVsAllGPC(amplitude=m.amplitude_, length_scale=m.length_scale_).fit(X, y)
    assert fixed.log_marginal_likelihood_ == pytest.approx(m.grid_scores_.max())


@settings(max_examples=25, deadline=None, derandomize=True)
@given(seed=st.integers(0, 10_000), n_classes=st.integers(2, 5), d=st.integers(1, 4))
def test_probabilities_are_normalised(seed, n_classes, d):
    X, y, Xt = _blobs(n_classes, 3, d, 1.0, seed)
    P = OneVsAllGPC(amplitude=4.0, length_scale=1.0).fit(X, y).predict_proba(Xt)
    assert P.shape == (len(Xt), n_classes)
    assert np.all(np.isfinite(P)) and np.all(P >= 0) and np.all(P <= 1)
    np.testing.assert_allclose(P.sum(1), 1.0, atol=1e-12)


def test_one_sample_per_class_interpolates():
    X = np.array([[0.0, 0.0], [5.0, 0.0], [0.0, 5.0]])
    m = OneVsAllGPC().fit(X, [0, 1, 2])
    np.testing.assert_array_equal(m.predict(X), [0, 1, 2])


def test_constant_features_give_an_input_independent_model():
    X = np.ones((12, 3))
    y = np.repeat(np.arange(3), 4)
    P = OneVsAllGPC().fit(X, y).predict_proba(np.array([[1.0, 1.0, 1.0], [7.0, -3.0, 2.0]]))
    np.testing.assert_allclose(P[0], P[1], atol=1e-12)
    np.testing.assert_allclose(P[0], 1 / 3, atol=1e-9)


def test_bad_inputs():
    X, y, _ = _blobs(3, 4, 2, 1.0, 0)
    with pytest.raises(ValueError, match="at least two classes"):
        OneVsAllGPC().fit(X, np.zeros(len(X)))
    Xn = X.copy()
    Xn[0, 0] = np.nan
    with pytest.raises(ValueError, match="NaN"):
        OneVsAllGPC().fit(Xn, y)
    with pytest.raises(ValueError, match="shape"):
        OneVsAllGPC().fit(X, y[:-1])
    with pytest.raises(ValueError, match="both amplitude and length_scale"):
        OneVsAllGPC(amplitude=1.0).fit(X, y)
    m = OneVsAllGPC().fit(X, y)
    with pytest.raises(ValueError, match="2 features"):
        m.predict_proba(np.zeros((1, 3)))
    with pytest.raises(AttributeError, match="not fitted"):
        OneVsAllGPC().predict_proba(X)


def test_shannon_entropy_known_values():
    np.testing.assert_allclose(shannon_entropy(np.full((2, 4), 0.25)), np.log(4))
    assert shannon_entropy(np.array([0.0, 1.0, 0.0])) == 0.0
    with pytest.raises(ValueError):
        shannon_entropy(np.array([np.nan, 1.0]))
