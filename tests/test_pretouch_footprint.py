"""The proximity footprint shared by the sensor (cone rays), the grid update and the planner (Eq. 3)."""

import numpy as np
import pytest

from tactile_lib.pretouch import (OccupancyGrid, PretouchConfig, SyntheticWorkspace, Box, cone_half_angle,
                                  cone_ray_directions, detection_kernel, detection_probability,
                                  proximity_mean_std, sensor_footprint)
from tactile_lib.pretouch import footprint, grid, planner

CFG = PretouchConfig()


def test_cone_geometry_follows_d_max_and_height():
    assert cone_half_angle(CFG) == pytest.approx(np.arctan(0.05 / 0.10))
    d = cone_ray_directions(CFG)
    assert d.shape == (19, 3)
    assert np.allclose(np.linalg.norm(d, axis=1), 1.0)
    assert np.all(d[:, 2] < 0)
    # the outermost ring meets the table (10 cm below) exactly d_max from the axis
    r_table = 0.10 * np.hypot(d[:, 0], d[:, 1]) / -d[:, 2]
    assert r_table.max() == pytest.approx(CFG.d_max)


def test_footprint_weights_are_eq3_inside_the_cone_and_zero_outside():
    xy = np.array([[0.30, 0.30]])
    cols, w = sensor_footprint(CFG, xy)
    centres = CFG.column_centre(cols)
    r = np.hypot(*(centres - xy[0]).T)
    assert np.all(r <= CFG.d_max)
    assert np.allclose(w[0], detection_probability(r, CFG.p_max, CFG.d_max, CFG.sigma))
    # every column whose centre lies within d_max is there
    all_ij = np.argwhere(np.ones(CFG.grid_shape[:2], bool))
    inside = np.hypot(*(CFG.column_centre(all_ij) - xy[0]).T) <= CFG.d_max
    assert {tuple(c) for c in cols} == {tuple(c) for c in all_ij[inside]}


def test_grid_updates_columns_inside_the_cone_only():
    g = OccupancyGrid(CFG)
    xy = CFG.sensor_positions((10, 10))
    mu, _ = proximity_mean_std(0.03)
    cols = g.update(xy, np.full(7, float(mu)))
    changed = np.argwhere(np.any(g.p != 0.5, axis=2))
    assert {tuple(c) for c in changed} <= {tuple(c) for c in cols}
    assert (10, 10) in {tuple(c) for c in changed}          # inside: updated
    assert np.all(g.p[16, 10] == 0.5)                         # 24 cm away: outside, unchanged
    assert np.all(g.p[10, 18] == 0.5)


def test_planner_and_sensor_share_one_footprint_function():
    # one function object: the planner's kernel and the grid's footprint both call it
    assert planner.detection_probability is footprint.detection_probability
    assert grid.sensor_footprint is footprint.sensor_footprint
    K = detection_kernel(CFG)
    nx, ny = CFG.grid_shape[:2]
    dx, dy = CFG.cell_size[:2]
    assert K[nx - 1 + 1, ny - 1] == pytest.approx(detection_probability(dx))
    # the grid's weight for the column one step along x from a sensor at a column centre
    xy = CFG.column_centre(np.array([[5, 5]]))
    cols, w = sensor_footprint(CFG, xy)
    k = [tuple(c) for c in cols].index((6, 5))
    assert w[0, k] == pytest.approx(K[nx - 1 + 1, ny - 1])
    assert w[0, [tuple(c) for c in cols].index((5, 5))] == pytest.approx(K[nx - 1, ny - 1])


def test_synthetic_cone_sees_a_box_beside_the_sensor():
    box = Box((0.30, 0.30, 0.03), (0.04, 0.04, 0.06))
    cone = SyntheticWorkspace([box], CFG, cone=True, noise=False)
    ray = SyntheticWorkspace([box], CFG, cone=False, noise=False)
    beside = np.array([[0.30 + 0.035, 0.30]])       # 1.5 cm beyond the box's edge
    assert ray.distances(beside)[0] == pytest.approx(0.10)
    assert cone.distances(beside)[0] < 0.06           # the slanted rays hit its top (4 cm below)
    assert cone.distances(np.array([[0.30, 0.30]]))[0] == pytest.approx(0.04)
    assert cone.distances(np.array([[0.9, 0.55]]))[0] == pytest.approx(0.10)


def test_footprint_rejects_bad_input():
    with pytest.raises(ValueError, match="sensor_xy"):
        sensor_footprint(CFG, np.zeros(3))
    with pytest.raises(ValueError, match="rings"):
        cone_ray_directions(CFG, rings=())
