"""AT-LPP (kaboli-ral Eq. 4-5): competence, ε-greedy choice, baselines, oracle, stopping, inputs."""

import numpy as np
import pytest
from scipy import stats

from tactile_lib.experiments.active import learning_curves
from tactile_lib.active.atlpp import (ATLPP, TrialOracle, competence_matrix,
                                      split_trials, uniform_sampling)
from tactile_lib.active.synthetic import make_property_blobs


def _init(features, n=1):
    """First n trials of each object and property as the initial training set."""
    n_obj = next(iter(features.values())).shape[0]
    X = {k: a[:, :n].reshape(-1, a.shape[2]) for k, a in features.items()}
    y = {k: np.repeat(np.arange(n_obj), n) for k in features}
    return X, y


def test_competence_matrix_known_answer():
    H = {"a": np.array([0.0, 1.0, 2.0, 4.0]), "b": np.array([3.0, 3.0, 1.0, 1.0])}
    y = {"a": np.array([0, 0, 1, 1]), "b": np.array([0, 1, 0, 1])}
    np.testing.assert_allclose(competence_matrix(H, y, np.array([0, 1])), [[0.5, 2.0], [3.0, 2.0]])
    with pytest.raises(ValueError, match="no training sample"):
        competence_matrix(H, {"a": np.zeros(4, int), "b": y["b"]}, np.array([0, 1]))


def test_competence_is_lowest_on_perfectly_separable_data():
    f = make_property_blobs(6, 8, {"separable": (2, 40.0), "noise": (2, 0.0)}, rng=3)
    learner = ATLPP().fit(*_init(f, n=4))
    psi = learner.competence_
    assert psi.shape == (6, 2)
    assert np.all(psi[:, 0] < psi[:, 1])
    assert psi[:, 0].max() < psi[:, 1].min() - 0.1


def test_epsilon_one_is_uniform_random_choice():
    f = make_property_blobs(5, 3, {"s": (1, 1.0), "t": (2, 1.0), "c": (2, 1.0)}, rng=0)
    learner = ATLPP(epsilon=1.0, random_state=123).fit(*_init(f))
    n = 3000
    counts = np.zeros((5, 3))
    for _ in range(n):
        q = learner.query()
        counts[q.object_index, q.property_index] += 1
    # chi-square goodness of fit to the uniform distribution over the 15 pairs
    assert stats.chisquare(counts.ravel()).pvalue > 0.01
    assert counts.min() > 0


def test_epsilon_zero_is_greedy_on_competence():
    f = make_property_blobs(5, 3, {"s": (1, 0.3), "t": (2, 3.0)}, rng=1)
    learner = ATLPP(epsilon=0.0, random_state=0).fit(*_init(f, n=2))
    q = learner.query()
    assert learner.competence_[q.object_index, q.property_index] == pytest.approx(learner.competence_.max())
    np.testing.assert_allclose(q.scores, learner.competence_)
    # an unavailable best pair is never chosen
    mask = np.ones_like(learner.competence_, bool)
    mask[q.object_index, q.property_index] = False
    q2 = learner.query(available=mask)
    assert (q2.object_index, q2.property_index) != (q.object_index, q.property_index)
    assert np.isnan(q2.scores[q.object_index, q.property_index])


def test_uniform_baseline_is_round_robin():
    f = make_property_blobs(4, 6, {"s": (1, 1.0), "t": (2, 1.0)}, rng=2)
    learner = ATLPP(strategy="uniform", reselect_every=100).fit(*_init(f))
    seen = []
    for step in range(8):
        q = learner.query()
        seen.append((q.object_index, q.property_index))
        learner.teach(q.object, q.property, f[q.property][q.object_index, 1 + step // 8])
    assert sorted(seen) == [(c, k) for c in range(4) for k in range(2)]
    assert seen[:2] == [(0, 0), (0, 1)]
    np.testing.assert_array_equal(learner.n_samples_, 2)


def test_teach_refits_only_the_chosen_property():
    f = make_property_blobs(3, 5, {"s": (1, 1.0), "t": (2, 1.0)}, rng=4)
    learner = ATLPP(reselect_every=100).fit(*_init(f, n=3))
    before = dict(learner.models_)
    assert set(learner.hyperparameters_) == {"s", "t"}
    learner.teach(1, "t", f["t"][1, 4])
    assert learner.models_["s"] is before["s"] and learner.models_["t"] is not before["t"]
    assert learner.models_["t"].amplitude_ == before["t"].amplitude_      # hyperparameters reused
    assert learner.n_samples_[1, 1] == 4 and learner.n_steps_ == 1
    assert len(learner.uncertainty_history_) == 2


def test_should_stop_when_uncertainty_stalls():
    f = make_property_blobs(3, 4, {"s": (1, 1.0)}, rng=0)
    learner = ATLPP(patience=3, tol=0.01).fit(*_init(f))
    learner.uncertainty_history_ = [1.0, 0.9, 0.8, 0.7]
    assert not learner.should_stop()
    learner.uncertainty_history_ = [1.0, 0.5, 0.52, 0.55, 0.51]
    assert learner.should_stop()


def test_oracle_draws_unused_training_trials_only():
    f = make_property_blobs(2, 6, {"s": (1, 1.0)}, rng=0)
    train, test = split_trials(2, 6, 2, rng=1)
    assert np.intersect1d(train[0], test[0]).size == 0 and train.shape == (2, 4)
    oracle = TrialOracle(f, train, rng=0)
    drawn = [oracle.draw(0, "s") for _ in range(4)]
    expected = {float(v) for v in f["s"][0, train[0], 0]}
    assert {float(d[0]) for d in drawn} == expected
    assert oracle.available().tolist() == [[False], [True]]
    with pytest.raises(LookupError, match="no unused trial"):
        oracle.draw(0, "s")


def test_learning_curves_are_deterministic_and_learn_easy_data():
    f = make_property_blobs(4, 8, {"s": (1, 20.0), "t": (2, 20.0)}, rng=0)
    a = learning_curves(f, n_steps=6, n_test=3, rng=7)
    b = learning_curves(f, n_steps=6, n_test=3, rng=7)
    c = learning_curves(f, n_steps=6, n_test=3, rng=8)
    assert a == b and a != c
    assert len(a) == 3 * 7
    last = [r for r in a if r["step"] == 6]
    assert all(r["accuracy"] >= 0.9 for r in last)
    assert all(r["n_samples"] == 8 + 6 for r in last)


def test_degenerate_and_bad_inputs():
    f = make_property_blobs(3, 4, {"s": (1, 1.0), "t": (2, 1.0)}, rng=0)
    X, y = _init(f)
    with pytest.raises(ValueError, match="at least two objects"):
        ATLPP().fit({"s": X["s"][:1]}, {"s": y["s"][:1]})
    with pytest.raises(ValueError, match="no sample of objects"):
        ATLPP().fit(X, {"s": y["s"], "t": np.array([0, 0, 1])})
    Xn = {k: v.copy() for k, v in X.items()}
    Xn["t"][0, 0] = np.nan
    with pytest.raises(ValueError, match="NaN"):
        ATLPP().fit(Xn, y)
    with pytest.raises(ValueError, match="epsilon"):
        ATLPP(epsilon=1.5).fit(X, y)
    with pytest.raises(ValueError, match="strategy"):
        ATLPP(strategy="greedy").fit(X, y)
    learner = ATLPP().fit(X, y)
    with pytest.raises(ValueError, match="prop must be one of"):
        learner.teach(0, "thermal", [0.0])
    with pytest.raises(ValueError, match="2 features"):
        learner.teach(0, "t", [0.0])
    with pytest.raises(ValueError, match="learned objects"):
        learner.teach(7, "t", [0.0, 0.0])
    # constant features: legal; the model is uninformative, the competence is maximal (log C)
    const = {"s": np.ones((3, 4, 1))}
    psi = ATLPP().fit(*_init(const, n=2)).competence_
    np.testing.assert_allclose(psi, np.log(3), rtol=1e-6)
    with pytest.raises(ValueError, match="NaN"):
        learning_curves({"s": np.full((3, 4, 1), np.nan)}, n_steps=1, n_test=1, rng=0)
    with pytest.raises(ValueError, match="n_test"):
        learning_curves(f, n_steps=1, n_test=4, rng=0)


def test_sklearn_contract():
    from sklearn.base import clone

    learner = ATLPP(epsilon=0.3, patience=4)
    assert clone(learner).get_params() == learner.get_params()
    assert not hasattr(learner, "models_")
    with pytest.raises(AttributeError, match="not fitted"):  # NotFittedError is an AttributeError
        learner.query()
    assert uniform_sampling.__name__ == "uniform_sampling"


@pytest.mark.parametrize("method", ["predict", "predict_proba", "query", "should_stop"])
def test_methods_before_fit_raise_not_fitted(method):
    from sklearn.exceptions import NotFittedError

    learner = ATLPP()
    args = {"predict": ({"texture": np.zeros((1, 2))},), "predict_proba": ({"texture": np.zeros((1, 2))},)}.get(method, ())
    with pytest.raises(NotFittedError, match="not fitted"):
        getattr(learner, method)(*args)


@pytest.mark.parametrize("tol", [float("nan"), float("inf"), -1e-3, "0.1", True])
def test_tol_must_be_finite_non_negative(tol):
    f = make_property_blobs(rng=0)
    with pytest.raises(ValueError, match="tol"):
        ATLPP(tol=tol).fit(*_init(f))


@pytest.mark.parametrize("args,match", [((0, 5, 1), "n_objects"), ((3, 0, 1), "n_trials"), ((3, 5, 0), "n_test"),
                                        ((3, 5, 5), "n_test"), ((-2, 5, 1), "n_objects"), ((3.0, 5, 1), "n_objects")])
def test_split_trials_counts(args, match):
    from tactile_lib.active.atlpp import split_trials

    with pytest.raises(ValueError, match=match):
        split_trials(*args, rng=0)


def test_competence_sampling_greedy_and_exploration():
    from tactile_lib.active import competence_sampling

    class L:
        competence_ = np.array([[0.1, 0.9], [0.5, 0.2]])

    cand = np.array([[0, 0], [0, 1], [1, 0], [1, 1]])
    # epsilon = 0: always the largest Psi (object 0, property 1)
    for seed in range(5):
        idx, sc = competence_sampling(L, cand, rng=seed, epsilon=0.0)
        assert idx[0] == 1
        np.testing.assert_allclose(sc, [0.1, 0.9, 0.5, 0.2])
    # epsilon = 1: uniform over candidates
    picks = [competence_sampling(L, cand, rng=s, epsilon=1.0)[0][0] for s in range(400)]
    assert set(picks) == {0, 1, 2, 3} and abs(np.mean(np.array(picks) == 1) - 0.25) < 0.08
    with pytest.raises(ValueError, match="epsilon"):
        competence_sampling(L, cand, rng=0, epsilon=1.5)


def test_step_schedule_reselects_every_property_at_the_same_steps():
    from tactile_lib.active import make_property_blobs

    f = make_property_blobs(4, 12, {"a": (2, 3.0), "b": (2, 3.0)}, rng=3)
    X0 = {k: f[k][:, 0] for k in f}
    y0 = {k: np.arange(4) for k in f}
    learner = ATLPP(strategy="uniform", reselect_every=4, reselect_on="step", random_state=0).fit(X0, y0)
    hp0 = dict(learner.hyperparameters_)
    assert set(hp0) == {"a", "b"}
    seen = []
    for step in range(1, 9):
        q = learner.query()
        learner.teach(q.object, q.property, f[q.property][q.object_index, step])
        seen.append(dict(learner.hyperparameters_))
    # between re-selections (steps 1-3, 5-7) nothing changes; the schedule is the learner's step count
    assert seen[0] == seen[1] == seen[2] == hp0
    assert seen[4] == seen[5] == seen[6] == seen[3]
    with pytest.raises(ValueError, match="reselect_on"):
        ATLPP(reselect_on="sometimes").fit(X0, y0)
