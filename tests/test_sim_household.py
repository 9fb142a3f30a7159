"""sim.household: twelve objects, one per DIRECT world, resting on the table at the origin."""

import numpy as np
import pytest

from tactile_lib.sim.household import (
    HOUSEHOLD_NAMES,
    HOUSEHOLD_OBJECTS,
    HouseholdObject,
    build_household_scene,
    household_object,
)


def test_twelve_distinct_objects_including_the_papers_named_ones():
    assert len(HOUSEHOLD_OBJECTS) == 12
    assert len(set(HOUSEHOLD_NAMES)) == 12
    for name in ("cleaner_bottle", "coffee_bottle", "shampoo", "sugar_box", "tape"):
        assert name in HOUSEHOLD_NAMES


@pytest.mark.parametrize("name", HOUSEHOLD_NAMES)
def test_object_rests_on_table_centred(name):
    with build_household_scene(name) as scene:
        lo, hi = scene.aabb
        assert lo.shape == hi.shape == (3,)
        assert abs(lo[2]) < 2e-3 and np.all(hi > lo)
        np.testing.assert_allclose((lo[:2] + hi[:2]) / 2, 0.0, atol=1e-6)
        assert 0.03 < hi[2] < 0.3
        # a ray straight down at the bbox centre from above meets either object or table
        r = scene.world.call("rayTest", [0, 0, 1.0], [0, 0, -0.01])[0]
        assert r[0] in (scene.object_id, scene.table_id)
        assert isinstance(scene.client, int)


def test_yaw_rotates_bounding_box():
    with build_household_scene("sugar_box") as a, build_household_scene("sugar_box", yaw=np.pi / 2) as b:
        ea, eb = a.aabb[1] - a.aabb[0], b.aabb[1] - b.aabb[0]
        np.testing.assert_allclose(ea[[1, 0, 2]], eb, atol=2e-3)


def test_tape_has_a_hole_and_worlds_are_independent():
    with build_household_scene("tape") as s1, build_household_scene("mug") as s2:
        assert s1.client != s2.client
        r = s1.world.call("rayTest", [0, 0, 1.0], [0, 0, -0.01])[0]
        assert r[0] == s1.table_id


def test_bad_inputs():
    with pytest.raises(ValueError, match="name"):
        household_object("teapot")
    with pytest.raises(ValueError, match="index"):
        household_object(12)
    with pytest.raises(ValueError, match="yaw"):
        build_household_scene("mug", yaw=np.nan)
    with pytest.raises(ValueError, match="shape kind"):
        HouseholdObject("x", (("cone", (1,), (0, 0, 0), (0, 0, 0)),))
