"""sim.camera: hemisphere viewpoints, Rodrigues orientation (Eq. 1-2), depth -> world cloud."""

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from tactile_lib.sim.camera import (
    DepthCameraConfig,
    capture_cloud,
    depth_to_points,
    look_at_rotation,
    remove_outliers,
    remove_table,
    render_depth,
    rodrigues,
    sample_hemisphere_viewpoints,
    subsample,
)
from tactile_lib.sim.household import build_household_scene

coord = st.floats(-1.0, 1.0, allow_nan=False)


@given(st.tuples(coord, coord, st.floats(0.05, 1.0)), st.tuples(coord, coord, st.floats(-0.2, 0.2)))
def test_optical_axis_points_at_centroid_for_any_viewpoint(p, o):
    p, o = np.array(p), np.array(o)
    if np.linalg.norm(p - o) < 1e-3:
        return
    R = look_at_rotation(p, o)
    np.testing.assert_allclose(R.T @ R, np.eye(3), atol=1e-9)
    assert np.linalg.det(R) == pytest.approx(1.0)
    np.testing.assert_allclose(R[:, 2], (o - p) / np.linalg.norm(o - p), atol=1e-9)


def test_straight_above_is_defined():
    R = look_at_rotation([0, 0, 1], [0, 0, 0])
    np.testing.assert_allclose(R[:, 2], [0, 0, -1], atol=1e-12)


def test_rodrigues_matches_known_rotation():
    R = rodrigues([0, 0, 1], np.pi / 2)
    np.testing.assert_allclose(R @ [1, 0, 0], [0, 1, 0], atol=1e-12)


def test_viewpoints_on_hemisphere_zone():
    V = sample_hemisphere_viewpoints([0, 0, 0.1], 200, rng=0)
    d = V - [0, 0, 0.1]
    r = np.linalg.norm(d, axis=1)
    assert np.all((r >= 0.5) & (r <= 0.7))
    el = np.degrees(np.arcsin(d[:, 2] / r))
    assert np.all((el >= 20 - 1e-9) & (el <= 80 + 1e-9))
    np.testing.assert_array_equal(V, sample_hemisphere_viewpoints([0, 0, 0.1], 200, rng=0))


@pytest.fixture(scope="module")
def box():
    with build_household_scene("sugar_box") as s:
        yield s


def test_noiseless_depth_reproduces_box_top(box):
    cfg = DepthCameraConfig(noise=False)
    p = np.array([0.0, 0.0, 0.7])
    R = look_at_rotation(p, box.centroid)
    D = render_depth(box, p, R, cfg)
    assert D.shape == (288, 320)
    P = depth_to_points(D, p, R, cfg)
    top = P[np.abs(P[:, 0]) < 0.04]
    top = top[np.abs(top[:, 1]) < 0.015]
    top = top[top[:, 2] > 0.1]
    assert len(top) > 50
    np.testing.assert_allclose(top[:, 2], box.aabb[1][2], atol=2e-3)


def test_capture_removes_table_and_stays_in_bbox(box):
    v = capture_cloud(box, [0.4, 0.2, 0.4], rng=0)
    lo, hi = box.aabb
    assert v.points.shape[0] > 300
    assert np.all(v.points[:, 2] > 0.005)
    inside = np.all((v.points >= lo - 0.01) & (v.points <= hi + 0.01), axis=1)
    assert inside.mean() > 0.97
    w = capture_cloud(box, [0.4, 0.2, 0.4], rng=0)
    np.testing.assert_array_equal(v.points, w.points)


def test_processing_helpers():
    rng = np.random.default_rng(0)
    P = rng.normal(size=(500, 3)) * 0.01 + [0, 0, 0.1]
    P = np.vstack([P, [[1.0, 1.0, 1.0]], [[0.0, 0.0, 0.001]]])
    assert len(remove_table(P)) == 501
    Q = remove_outliers(P)
    assert not np.any(np.all(Q == [1.0, 1.0, 1.0], axis=1))
    S = subsample(P[:100], 256, rng=0)
    assert S.shape == (256, 3)
    assert subsample(P, 64, rng=0).shape == (64, 3)


def test_bad_inputs():
    with pytest.raises(ValueError, match="differ"):
        look_at_rotation([0, 0, 1], [0, 0, 1])
    with pytest.raises(ValueError, match="position"):
        look_at_rotation([0, np.nan, 1], [0, 0, 0])
    with pytest.raises(ValueError, match=r"\(n, 3\)"):
        subsample(np.zeros((10, 2)), 4)
    with pytest.raises(ValueError, match="finite"):
        remove_table(np.full((3, 3), np.nan))
    with pytest.raises(ValueError, match="at least 1"):
        subsample(np.zeros((0, 3)), 4)
    with pytest.raises(ValueError, match="n must"):
        sample_hemisphere_viewpoints([0, 0, 0], 0)
    with pytest.raises(ValueError, match="near"):
        DepthCameraConfig(near=3.0)
    with pytest.raises(ValueError, match="depth must have shape"):
        depth_to_points(np.zeros((3, 3)), [0, 0, 1], np.eye(3))
