"""Object catalogues: counts, the papers' qualitative structure, pybullet bodies, bad inputs."""

import math

import numpy as np
import pytest

from tactile_lib.sim import catalogue as cat
from tactile_lib.sim.world import World

RAL = {o.name: o for o in cat.KABOLI_RAL_OBJECTS}
ATTL = cat.KABOLI_ATTL_OBJECTS
NEW = ATTL[cat.KABOLI_ATTL_N_PRIOR:]


def test_counts_and_unique_names():
    assert len(cat.KABOLI_RAL_OBJECTS) == 9
    assert len(ATTL) == 28 and cat.KABOLI_ATTL_N_PRIOR == 21
    for objs in (cat.KABOLI_RAL_OBJECTS, ATTL):
        assert len({o.name for o in objs}) == len(objs)


def test_ral_shapes_and_stiffness_structure():
    assert {"triangle", "box", "cross", "heart"} <= {o.shape for o in cat.KABOLI_RAL_OBJECTS}
    k = {n: cat.contact_stiffness(o.material) for n, o in RAL.items()}
    soft = ["soft_sponge", "sponge", "toy_block"]
    assert k["soft_sponge"] < k["sponge"] < k["toy_block"]
    rigid = [v for n, v in k.items() if n not in soft]
    assert k["toy_block"] < 0.3 * min(rigid)
    assert max(rigid) / min(rigid) < 1.5                 # rigid objects share similar stiffness
    # toolbox and detergent: both smooth
    assert RAL["toolbox"].material.texture.asperity_slope < 0.01
    assert RAL["tableware_detergent"].material.texture.asperity_slope < 0.01


def _level(prop, spec):
    m = spec.material
    if prop == "S":
        return m.stiffness
    if prop == "T":
        return m.texture.asperity_slope
    return m.effusivity


def test_new_objects_honour_fig4_ratings():
    order = ["--", "-", "+", "++"]
    for spec in NEW:
        ratings = dict(r.split(":") for r in spec.ratings.split())
        for prop in ("S", "C"):
            target = cat.RATING_LEVELS[prop][ratings[prop]]
            assert 0.5 * target <= _level(prop, spec) <= 2.0 * target, (spec.name, prop)
        # texture: the rating's level is the nearest in log space
        slope = _level("T", spec)
        nearest = min(order, key=lambda r: abs(math.log(slope / cat.RATING_LEVELS["T"][r])))
        assert nearest == ratings["T"], spec.name


def _eff_level(prop, spec):
    # what the sensor sees: stiffness in series with the skin cover
    return cat.contact_stiffness(spec.material) if prop == "S" else _level(prop, spec)


@pytest.mark.parametrize("prop,key", [("S", "stiffness"), ("T", "texture"), ("C", "thermal")])
def test_unrelated_prior_sets_of_section_5_5(prop, key):
    members = set(cat.KABOLI_ATTL_UNRELATED[key])
    assert len(members) == 5 and max(members) < cat.KABOLI_ATTL_N_PRIOR
    new_vals = np.log([_eff_level(prop, s) for s in NEW])
    for i, spec in enumerate(ATTL[: cat.KABOLI_ATTL_N_PRIOR]):
        if prop == "T":
            # texture relation = same roughness and spatial scale (period / correlation length)
            t = spec.material.texture
            sig = np.log([t.asperity_slope, t.period or t.correlation_length])
            new_sig = np.log([[n.material.texture.asperity_slope, n.material.texture.period or n.material.texture.correlation_length] for n in NEW])
            dist = np.min(np.abs(new_sig - sig).max(axis=1))
        else:
            dist = np.min(np.abs(new_vals - math.log(_eff_level(prop, spec))))
        if i in members:
            assert dist > math.log(1.5), (spec.name, dist)     # unlike every new object
        else:
            assert dist < math.log(1.5), (spec.name, dist)     # like at least one new object


def test_paper_numbered_sets():
    assert [i + 1 for i in cat.KABOLI_ATTL_UNRELATED["stiffness"]] == [1, 2, 3, 9, 13]
    assert [i + 1 for i in cat.KABOLI_ATTL_UNRELATED["texture"]] == [6, 7, 9, 10, 21]
    assert [i + 1 for i in cat.KABOLI_ATTL_UNRELATED["thermal"]] == [4, 6, 8, 10, 13]


@pytest.mark.parametrize("shape", cat.SHAPES)
def test_create_body_every_shape(shape):
    spec = next(o for o in ATTL + cat.KABOLI_RAL_OBJECTS if o.shape == shape)
    with World(rng=0) as w:
        cat.create_table(w)
        b = cat.create_body(w, spec, (0.3, 0.3), yaw=0.5)
        lo, hi = np.asarray(w.call("getAABB", b))
        assert hi[2] == pytest.approx(spec.height, abs=3e-3)
        assert lo[2] == pytest.approx(0.0, abs=3e-3)
        assert np.all(hi[:2] - lo[:2] <= np.hypot(*spec.size[:2]) + 1e-2)
        dyn = w.call("getDynamicsInfo", b, -1)
        assert dyn[0] == 0.0                              # static
        assert dyn[1] == pytest.approx(spec.material.friction)
        poly = cat.footprint_polygon(spec)
        assert poly.shape[1] == 2 and len(poly) >= 3


def test_create_body_bad_inputs():
    spec = cat.KABOLI_RAL_OBJECTS[0]
    with World(rng=0) as w:
        with pytest.raises(TypeError, match="spec"):
            cat.create_body(w, "sponge", (0, 0))
        with pytest.raises(ValueError, match="position"):
            cat.create_body(w, spec, (0, 0, 0, 0))
        with pytest.raises(ValueError, match="position"):
            cat.create_body(w, spec, (np.nan, 0))
        with pytest.raises(ValueError, match="yaw"):
            cat.create_body(w, spec, (0, 0), yaw=float("inf"))
        with pytest.raises(ValueError, match="size"):
            cat.create_table(w, size=(1, 0, 1))


def test_object_spec_validation():
    m = cat.KABOLI_RAL_OBJECTS[0].material
    with pytest.raises(ValueError, match="shape"):
        cat.ObjectSpec("x", (0.1, 0.1, 0.1), "sphere", m)
    with pytest.raises(ValueError, match="size"):
        cat.ObjectSpec("x", (0.1, -0.1, 0.1), "box", m)
    with pytest.raises(TypeError, match="material"):
        cat.ObjectSpec("x", (0.1, 0.1, 0.1), "box", "foam")
    with pytest.raises(TypeError):
        cat.contact_stiffness("foam")
    with pytest.raises(TypeError):
        cat.footprint_polygon("box")
