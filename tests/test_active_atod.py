"""AT-OD (kaboli-ral Eq. 6-7): similarity, Bayes update, confusion-minimising actions, episodes."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from tactile_lib.experiments.active import discrimination_curves
from tactile_lib.active.atod import (ATOD, bayes_update, expected_confusion,
                                     object_similarity)
from tactile_lib.active.gp import OneVsAllGPC
from tactile_lib.active.synthetic import make_property_blobs


def _train(features, n=5):
    n_obj = next(iter(features.values())).shape[0]
    X = {k: a[:, :n].reshape(-1, a.shape[2]) for k, a in features.items()}
    y = {k: np.repeat(np.arange(n_obj), n) for k in features}
    return X, y


def test_similarity_rows_are_well_formed():
    f = make_property_blobs(5, 6, {"s": (2, 1.0)}, rng=0)
    X, y = _train(f)
    S = object_similarity(OneVsAllGPC().fit(X["s"], y["s"]), X["s"], y["s"])
    assert S.shape == (5, 5)
    assert np.all(S >= 0) and np.all(S <= 1)
    np.testing.assert_allclose(S.sum(1), 1.0, atol=1e-12)
    # each object resembles itself most under a model trained on it
    assert np.all(np.argmax(S, axis=1) == np.arange(5))
    with pytest.raises(ValueError, match="every object"):
        object_similarity(OneVsAllGPC().fit(X["s"], y["s"]), X["s"][:5], y["s"][:5])


def test_expected_confusion_known_answers():
    p = np.full(4, 0.25)
    assert expected_confusion(p, np.eye(4)[None]) == pytest.approx([0.0])
    assert expected_confusion(p, np.full((1, 4, 4), 0.25)) == pytest.approx([0.75])
    # a certain posterior on object 0 with s_00 > 0 has no confusion at all
    assert expected_confusion(np.array([1.0, 0, 0, 0]), np.full((1, 4, 4), 0.25)) == pytest.approx([0.0])
    with pytest.raises(ValueError, match="shape"):
        expected_confusion(p, np.eye(3)[None])


@settings(max_examples=50, deadline=None, derandomize=True)
@given(prior=st.lists(st.floats(0.01, 1.0), min_size=2, max_size=8), data=st.data())
def test_posterior_is_normalised(prior, data):
    lik = data.draw(st.lists(st.floats(1e-6, 1.0), min_size=len(prior), max_size=len(prior)))
    post = bayes_update(prior, lik)
    assert post.shape == (len(prior),) and np.all(post >= 0)
    assert post.sum() == pytest.approx(1.0)
    np.testing.assert_allclose(post, np.array(prior) * lik / np.dot(prior, lik))


def test_bayes_update_bad_inputs():
    with pytest.raises(ValueError, match="zero for every object"):
        bayes_update([0.5, 0.5], [0.0, 0.0])
    with pytest.raises(ValueError, match="non-negative"):
        bayes_update([0.5, np.nan], [1.0, 1.0])
    with pytest.raises(ValueError, match="equal length"):
        bayes_update([0.5, 0.5], [1.0])


def test_decisive_observation_moves_map_and_best_action_comes_first():
    f = make_property_blobs(6, 8, {"noise": (2, 0.0), "decisive": (2, 30.0)}, rng=1)
    X, y = _train(f)
    od = ATOD(max_actions=3).fit(X, y)
    assert np.diag(od.similarity_["decisive"]).min() > np.diag(od.similarity_["noise"]).max()
    q = od.query()
    prop, scores = q.property, q.scores
    assert prop == "decisive" and scores[1] < scores[0] and q.property_index == 1
    od.teach("decisive", f["decisive"][4, 7])          # a held-out trial of object 4
    assert od.map_ == 4 and od.posterior_.max() > 0.3
    np.testing.assert_allclose(od.posterior_.sum(), 1.0)
    ep = od.discriminate(lambda k: f[k][2, 6])
    assert len(ep.actions) == 3 and ep.actions[0] == "decisive"
    assert ep.map_objects[-1] == 2
    assert ep.posteriors.shape == (4, 6)


def test_target_map_stops_early_and_random_baseline():
    f = make_property_blobs(3, 8, {"a": (2, 30.0), "b": (2, 30.0)}, rng=2)
    X, y = _train(f)
    od = ATOD(max_actions=5, target_map=0.4).fit(X, y)
    ep = od.discriminate(lambda k: f[k][1, 7])
    assert len(ep.actions) < 5 and ep.map_probabilities[-1] >= 0.4
    rnd = ATOD(strategy="random", max_actions=40, random_state=0).fit(X, y)
    acts = rnd.discriminate(lambda k: f[k][0, 7]).actions
    assert set(acts) == {"a", "b"}


def test_discrimination_curves_deterministic():
    f = make_property_blobs(4, 10, {"s": (1, 3.0), "t": (2, 3.0)}, rng=0)
    a = discrimination_curves(f, n_learning_steps=4, max_actions=3, n_test=3, rng=3)
    b = discrimination_curves(f, n_learning_steps=4, max_actions=3, n_test=3, rng=3)
    assert a == b and len(a) == 2 * 4 * 3
    assert {r["strategy"] for r in a} == {"confusion", "random"}


def test_atod_bad_inputs():
    f = make_property_blobs(3, 6, {"a": (2, 3.0)}, rng=2)
    X, y = _train(f)
    with pytest.raises(ValueError, match="max_actions"):
        ATOD(max_actions=0).fit(X, y)
    with pytest.raises(ValueError, match="target_map"):
        ATOD(target_map=1.5).fit(X, y)
    od = ATOD().fit(X, y)
    with pytest.raises(ValueError, match="prop must be one of"):
        od.teach("b", [0.0, 0.0])
    with pytest.raises(ValueError, match="NaN"):
        od.teach("a", [np.nan, 0.0])
    with pytest.raises(ValueError, match="prior"):
        od.reset(prior=[1.0, 0.0])
    with pytest.raises(ValueError, match="lacks properties"):
        ATOD(models={}).fit(X, y)


@pytest.mark.parametrize("call", ["reset", "query", "teach", "map_", "done"])
def test_atod_before_fit_raises_not_fitted(call):
    from sklearn.exceptions import NotFittedError

    d = ATOD()
    with pytest.raises(NotFittedError, match="not fitted"):
        if call == "map_":
            d.map_
        elif call == "teach":
            d.teach("texture", np.zeros(2))
        else:
            getattr(d, call)()


@pytest.mark.parametrize("posterior", [[np.nan, 0.5, 0.5], [0.5, 0.5, 0.5], [-0.5, 1.0, 0.5], []])
def test_expected_confusion_rejects_bad_posteriors(posterior):
    S = np.ones((2, 3, 3)) / 3
    with pytest.raises(ValueError, match="posterior"):
        expected_confusion(np.asarray(posterior, float), S)


class _FixedModel:
    """A stand-in observation model whose posterior is fixed (for hand-computed cases)."""

    def __init__(self, p):
        self.classes_ = np.array([0, 1])
        self._p = np.asarray(p, float)

    def predict_proba(self, X):
        return np.tile(self._p, (np.atleast_2d(X).shape[0], 1))


def test_atod_update_uses_the_likelihood_and_the_prior_separately_hand_case():
    """Eq. 6–7's Bayes step by hand: the model says p_GPC = (0.6, 0.4) after training on three
    samples of object 0 and one of object 1 (π = (0.75, 0.25)). Likelihood ∝ p_GPC / π = (0.8, 1.6);
    with a uniform prior the posterior is (1/3, 2/3) — not (0.6, 0.4), which is what multiplying the
    GPC's posterior in as a likelihood would give."""
    X = {"s": np.zeros((4, 1))}
    y = {"s": np.array([0, 0, 0, 1])}
    od = ATOD(models={"s": _FixedModel([0.6, 0.4])}).fit(X, y)
    np.testing.assert_allclose(od.class_prior_["s"], [0.75, 0.25])
    od.teach("s", [0.0])
    np.testing.assert_allclose(od.posterior_, [1 / 3, 2 / 3])
    # the discrimination prior enters separately: p(c) = (0.8, 0.2) → (0.64, 0.32) / 0.96
    od.reset(prior=[0.8, 0.2]).teach("s", [0.0])
    np.testing.assert_allclose(od.posterior_, [2 / 3, 1 / 3])
    # a second observation multiplies the likelihood in again: (1/3·0.8, 2/3·1.6) → (0.2, 0.8)
    od.reset().teach("s", [0.0]).teach("s", [0.0])
    np.testing.assert_allclose(od.posterior_, [0.2, 0.8])


def test_likelihood_from_posterior_hand_case_and_bad_input():
    from tactile_lib.active import likelihood_from_posterior

    np.testing.assert_allclose(likelihood_from_posterior([0.6, 0.4], [0.75, 0.25]), [1 / 3, 2 / 3])
    with pytest.raises(ValueError, match="class_prior"):
        likelihood_from_posterior([0.6, 0.4], [1.0, 0.0])


def test_min_confusion_gamma_discount_hand_case():
    """Eq. 7: E(J)^γ with γ = 1/(n + 1). Action 0 has E = 0.25, action 1 E = 0.36. Unused, action 0
    wins (0.25 < 0.36); used once, its score is 0.25^(1/2) = 0.5 > 0.36 and action 1 wins."""
    from tactile_lib.active import min_confusion_action

    class D:
        posterior_ = np.array([0.5, 0.5])
        # similarities giving J = 0.25 and 0.36 for both objects: s = [[1-a, a], [a, 1-a]]
        similarity_stack_ = np.stack([[[0.75, 0.25], [0.25, 0.75]], [[0.64, 0.36], [0.36, 0.64]]])
        counts_ = np.array([0, 0])

    idx, sc = min_confusion_action(D, np.array([0, 1]))
    np.testing.assert_allclose(sc, [0.25, 0.36])
    assert idx[0] == 0
    D.counts_ = np.array([1, 0])
    idx, sc = min_confusion_action(D, np.array([0, 1]))
    np.testing.assert_allclose(sc, [0.5, 0.36])
    assert idx[0] == 1
