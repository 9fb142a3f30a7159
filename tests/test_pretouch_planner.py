"""Planner (Eq. 2–3, non-detection update, baselines) and the exploration loop."""

import numpy as np
import pytest

from tactile_lib.pretouch import (ActivePlanner, Box, OccupancyGrid, PretouchConfig, RandomPlanner,
                                  SweepPlanner, SyntheticWorkspace, detection_kernel,
                                  detection_probability, explore_workspace, neighbours)

SMALL = PretouchConfig(workspace_size=(0.4, 0.24, 0.1), grid_shape=(10, 9, 10), max_moves=200)


def test_detection_model_eq3():
    assert detection_probability(0.0) == pytest.approx(0.9)
    assert detection_probability(0.05) == pytest.approx(0.9 * np.exp(-0.6))
    assert np.all(np.diff(detection_probability(np.linspace(0, 0.2, 9))) < 0)
    k = detection_kernel(PretouchConfig())
    assert k.shape == (53, 47) and k[26, 23] == pytest.approx(0.9)
    with pytest.raises(ValueError, match="distance_m"):
        detection_probability(-1.0)


def test_neighbours_respect_the_border():
    assert len(neighbours((0, 0), (27, 24))) == 3
    assert len(neighbours((5, 5), (27, 24))) == 8
    with pytest.raises(ValueError, match="grid"):
        neighbours((27, 0), (27, 24))


def test_non_detection_update_discounts_the_visited_neighbourhood():
    cfg = PretouchConfig()
    pl = ActivePlanner(cfg)
    pl.visited((10, 10))
    q = pl.non_detection
    assert q[10, 10] == pytest.approx(0.1) and q[11, 10] > q[10, 10] and q[20, 20] > 0.999
    assert np.all((q > 0) & (q <= 1))


def test_active_moves_towards_unexplored_space_and_away_from_searched_space():
    cfg = PretouchConfig()
    g = OccupancyGrid(cfg)
    pl = ActivePlanner(cfg)
    for i in range(0, 6):  # pretend a row was searched and found empty to the left
        pl.visited((i, 10))
        g.p[i, 10, :] = 0.01
    nxt = pl.next((5, 10), g)
    assert nxt[0] == 6  # moves on into the unexplored part
    assert len(pl.last_scores) == 8


def test_sweep_visits_every_column_once_per_pass():
    pl = SweepPlanner(SMALL)
    g = OccupancyGrid(SMALL)
    cur = np.array([0, 0])
    seen = {tuple(cur)}
    for _ in range(10 * 9 - 1):
        nxt = pl.next(cur, g)
        assert np.max(np.abs(nxt - cur)) == 1  # neighbouring moves only
        cur = nxt
        seen.add(tuple(cur))
    assert len(seen) == 90


def test_random_planner_is_seeded():
    a = [RandomPlanner(SMALL, rng=3).next((4, 4), None).tolist() for _ in range(1)]
    b = [RandomPlanner(SMALL, rng=3).next((4, 4), None).tolist() for _ in range(1)]
    assert a == b
    with pytest.raises(ValueError, match="scope"):
        RandomPlanner(SMALL, scope="anywhere")


def test_explore_empty_workspace_lowers_entropy_and_stops():
    ws = SyntheticWorkspace([], SMALL, rng=0)
    r = explore_workspace(ws, "sweep", SMALL, max_moves=50)
    assert r.entropy.shape == (51,) and r.columns.shape == (51, 2) and r.trajectory.shape == (51, 3)
    assert r.entropy[-1] < r.entropy[0] < 1.0
    assert np.allclose(r.trajectory[:, 2], SMALL.sensor_height)


def test_entropy_stop_criterion():
    cfg = PretouchConfig(workspace_size=(0.12, 0.08, 0.03), grid_shape=(3, 3, 3), entropy_stop=0.2)
    r = explore_workspace(SyntheticWorkspace([], cfg, rng=1), "sweep", cfg, max_moves=100)
    assert r.stopped == "entropy" and r.entropy[-1] < 0.2 and r.n_moves < 100


@pytest.mark.parametrize("strategy", ["active", "sweep", "random"])
def test_explore_is_deterministic_for_a_seed(strategy):
    box = Box((0.2, 0.12, 0.03), (0.1, 0.08, 0.06))
    runs = [explore_workspace(SyntheticWorkspace([box], SMALL, rng=5), strategy, SMALL, rng=2, max_moves=40) for _ in range(2)]
    assert np.array_equal(runs[0].columns, runs[1].columns)
    assert np.array_equal(runs[0].probabilities, runs[1].probabilities)


def test_explore_bad_inputs():
    ws = SyntheticWorkspace([], SMALL, rng=0)
    with pytest.raises(ValueError, match="strategy"):
        explore_workspace(ws, "spiral", SMALL, max_moves=3)
    with pytest.raises(ValueError, match="max_moves"):
        explore_workspace(ws, "active", SMALL, max_moves=-1)
    with pytest.raises(TypeError, match="callable"):
        explore_workspace(None, "active", SMALL)
    with pytest.raises(ValueError, match=r"\[0, 1\]"):
        explore_workspace(lambda xy: np.full(len(xy), 2.0), "active", SMALL, max_moves=2)
    with pytest.raises(ValueError, match="7 readings"):
        explore_workspace(lambda xy: np.zeros(3), "active", SMALL, max_moves=2)


@pytest.mark.parametrize("start", [(0.9, 0.9), (0.5, 1), ("a", "b"), (0, 0, 0), (float("nan"), 0)])
def test_explore_rejects_non_integer_start(start):
    ws = SyntheticWorkspace([], SMALL, rng=0)
    with pytest.raises(ValueError, match="start"):
        explore_workspace(ws, "sweep", SMALL, max_moves=1, start=start)
