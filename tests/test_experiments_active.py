"""Chapter 03-04 support code: rerun logging, figures, data loader, synthetic stand-ins, samples_to_reach."""

import matplotlib

matplotlib.use("Agg")

import numpy as np
import pandas as pd
import pytest

from tactile_lib.active import ATOD, make_property_blobs
from tactile_lib.experiments.active import load_property_features, make_kaboli_ral_standin, samples_to_reach
from tactile_lib.recording.active import (discrimination_blueprint, learning_blueprint, log_discrimination_episode,
                                          log_learning_step)
from tactile_lib.active.synthetic import KABOLI_RAL_NAMES
from tactile_lib.recording import read_entity_paths, start_recording
from tactile_lib.viz.active import (plot_competence, plot_discrimination, plot_learning_curves,
                                    plot_similarity_matrices)


def test_recording_entities(tmp_path):
    f = make_property_blobs(3, 6, {"a": (2, 5.0), "b": (1, 5.0)}, rng=0)
    X = {k: v[:, :4].reshape(-1, v.shape[2]) for k, v in f.items()}
    y = {k: np.repeat(np.arange(3), 4) for k in f}
    od = ATOD(max_actions=2).fit(X, y)
    ep = od.discriminate(lambda k: f[k][1, 5])
    rec = start_recording("test_active", blueprint=learning_blueprint(), folder=tmp_path)
    log_learning_step(rec, 0, np.ones((3, 2)), 0.5, 1.0, "object 1 / a")
    nxt = log_discrimination_episode(rec, ep, object_name="box 0", first_step=1, names=["x", "y", "z"])
    path = rec.close()
    assert nxt == 1 + 2 + 1
    paths = read_entity_paths(path)
    for p in ("/learning/competence", "/learning/accuracy", "/learning/uncertainty", "/learning/choice",
              "/learning/posterior", "/learning/action", "/learning/map_probability"):
        assert p in paths or p.lstrip("/") in paths
    assert discrimination_blueprint() is not None


def test_figures_are_returned():
    rows = [dict(repetition=r, strategy=s, n_samples=n, accuracy=0.1 * n + r * 0.01)
            for r in range(2) for s in ("competence", "uniform") for n in range(3)]
    fig = plot_learning_curves(pd.DataFrame(rows), level=0.2)
    assert fig.axes[0].get_xlabel() == "training samples collected"
    assert plot_competence(np.eye(3, 2), ["a", "b", "c"], ["s", "t"]).axes
    assert len(plot_similarity_matrices({"s": np.eye(3), "t": np.eye(3)}, ["a", "b", "c"]).axes) >= 2
    disc = pd.DataFrame([dict(strategy=s, n_actions=n, correct=True, map_probability=0.5)
                         for s in ("confusion", "random") for n in (1, 2)])
    assert len(plot_discrimination(disc).axes) == 2


def test_samples_to_reach():
    rows = [dict(repetition=r, strategy=s, n_samples=n, accuracy=a)
            for r in range(2) for s, curve in (("competence", [0.2, 0.6, 0.7]), ("uniform", [0.2, 0.3, 0.4]))
            for n, a in zip((9, 10, 11), curve)]
    assert samples_to_reach(pd.DataFrame(rows), 0.55) == {"competence": 10, "uniform": None}
    with pytest.raises(ValueError, match="level"):
        samples_to_reach(pd.DataFrame(rows), 1.5)


def test_standin_and_loader():
    f, names = make_kaboli_ral_standin(n_trials=4, rng=0)
    assert names == KABOLI_RAL_NAMES and f["thermal"].shape == (9, 4, 20) and f["texture"].shape == (9, 4, 12)
    g, _ = make_kaboli_ral_standin(n_trials=4, rng=0)
    assert all(np.array_equal(f[k], g[k]) for k in f)
    data = load_property_features("standin")
    assert data.source == "synthetic stand-in" and "thermal" in data.transformers
    from tactile_lib.datasets import DatasetError

    with pytest.raises(DatasetError):          # a missing dataset is an error, never the stand-in
        load_property_features("no_such_dataset")
    with pytest.raises(ValueError, match="n_objects"):
        make_property_blobs(0, 3)


def test_protocol_never_trains_on_a_test_trial():
    """kaboli-ral §VII-C: the test database (here trials 0-4) is never used for training, however
    many samples a strategy draws — every training row of the learner comes from the pool."""
    from tactile_lib.active import ATLPP, TrialOracle, make_property_blobs
    from tactile_lib.experiments.active import prepare_active_split

    f = make_property_blobs(3, 12, {"a": (2, 3.0), "b": (2, 3.0)}, rng=4)
    sp = prepare_active_split(f, test_trials=np.arange(5), rng=0)
    assert np.all(sp.test == np.arange(5)) and not np.isin(sp.train, np.arange(5)).any()
    assert not np.isin(sp.init_pick, np.arange(5)).any()
    oracle = TrialOracle(sp.data, sp.pool, rng=1)
    learner = ATLPP(strategy="random", random_state=2).fit(sp.X0, sp.y0)
    while oracle.available().any():
        q = learner.query(available=oracle.available())
        learner.teach(q.object, q.property, oracle.draw(q.object_index, q.property))
    for k in f:
        test_rows = sp.data[k][:, :5].reshape(-1, 2)
        trained = learner.X_[k]
        assert trained.shape[0] == 3 * 7                       # every pool trial + the initial one
        assert not (trained[:, None, :] == test_rows[None, :, :]).all(-1).any()
    with pytest.raises(ValueError, match="test_trials"):
        prepare_active_split(f, test_trials=np.arange(11))


def test_claims_on_the_standin_are_marked():
    assert load_property_features("standin").claim_note == "synthetic stand-in"
    assert load_property_features("kaboli_ral").claim_note == ""
