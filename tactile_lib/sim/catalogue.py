"""Object catalogues of the two papers and the pybullet bodies that stand for them.

Every object is an upright extrusion (a flat top of height ``size[2]`` that the skin presses,
slides on and rests on) of one of five footprints: ``box``, ``cylinder``, ``triangle``, ``cross``
and ``heart``.

:data:`KABOLI_RAL_OBJECTS` — the nine objects of kaboli-ral §VII-A ("glass, metal, cardboard,
and plastic objects with regular and irregular textures"; triangular, rectangular, cross and
heart shapes; sponge, soft sponge, toy block, toolbox, tableware detergent, glass triangle, metal
heart, cardboard box, plastic cross). Each object is the paper's named material with its
handbook parameters (:data:`tactile_lib.sim.materials.MATERIALS`, sources there) and sizes and
surface patterns as such objects have them. No parameter was chosen to make a finding of the
paper come out: whatever the chapters measure on them (which objects are alike in which
property, how informative each action is) is a result, reported as such in notebooks 01–04.

:data:`KABOLI_ATTL_OBJECTS` — the 21 prior + 7 new objects of kaboli-attl §5.1. The paper
describes its new objects only by the subjective ratings of Fig. 4(b); these are mapped to
quantitative levels by :data:`RATING_LEVELS`. The prior objects' parameters place the paper's
§5.5 "unrelated" prior sets (stiffness: paper objects {1, 2, 3, 9, 13}; texture {6, 7, 9, 10, 21};
thermal {4, 6, 8, 10, 13}) where the paper says they are — unlike every new object in that
property — because that is part of the experiment's set-up as the paper states it, not one of
its results. The sets are exported 0-based in :data:`KABOLI_ATTL_UNRELATED`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .materials import MATERIALS, Material, TextureModel

__all__ = [
    "SHAPES",
    "ObjectSpec",
    "KABOLI_RAL_OBJECTS",
    "KABOLI_ATTL_OBJECTS",
    "KABOLI_ATTL_N_PRIOR",
    "KABOLI_ATTL_UNRELATED",
    "RATING_LEVELS",
    "SKIN_CELL_STIFFNESS",
    "SKIN_CELL_DAMPING",
    "contact_stiffness",
    "create_body",
    "create_table",
    "footprint_polygon",
]

#: Footprint shapes understood by :func:`create_body`.
SHAPES: tuple[str, ...] = ("box", "cylinder", "triangle", "cross", "heart")

#: Stiffness of one skin cell's elastomer cover, N/m (2 mm of indentation on a rigid surface
#: gives ≈ 20 N per cell, ≈ 6.6 N per force sensor: inside the 10-N range of Table I).
SKIN_CELL_STIFFNESS: float = 1.0e4
#: Damping of one skin cell's cover, N·s/m.
SKIN_CELL_DAMPING: float = 3.0


@dataclass(frozen=True)
class ObjectSpec:
    """One experimental object.

    Attributes
    ----------
    name : str
    size : tuple of 3 floats
        Bounding box L × W × H, m (L along the object's x axis before yaw).
    shape : str
        Footprint, one of :data:`SHAPES`.
    material : Material
    description : str
        What it stands for, and why its parameters are what they are.
    ratings : str
        kaboli-attl Fig. 4-style subjective ratings ``"S:+ T:-- C:++"`` (new objects; design
        intent for the others), or ``""``.
    """

    name: str
    size: tuple[float, float, float]
    shape: str
    material: Material
    description: str = ""
    ratings: str = ""

    def __post_init__(self):
        if not isinstance(self.name, str) or not self.name:
            raise ValueError(f"name must be a non-empty string; received {self.name!r}")
        if self.shape not in SHAPES:
            raise ValueError(f"shape must be one of {SHAPES}; received {self.shape!r}")
        if len(self.size) != 3 or not all(isinstance(s, (int, float)) and math.isfinite(s) and s > 0 for s in self.size):
            raise ValueError(f"size must be three positive lengths (L, W, H) in m; received {self.size!r}")
        if not isinstance(self.material, Material):
            raise TypeError(f"material must be a Material; received {type(self.material).__name__}")

    @property
    def height(self) -> float:
        """Height of the flat top above the object's base, m."""
        return float(self.size[2])


def contact_stiffness(material: Material) -> float:
    """Per-cell contact stiffness, N/m: the material in series with the skin cover,
    ``1 / (1/k_material + 1/SKIN_CELL_STIFFNESS)``."""
    if not isinstance(material, Material):
        raise TypeError(f"material must be a Material; received {type(material).__name__}")
    return 1.0 / (1.0 / material.stiffness + 1.0 / SKIN_CELL_STIFFNESS)


def _var(base: str, **changes) -> Material:
    """A variant of a base material (name, stiffness, texture or thermal changed)."""
    import dataclasses

    m = MATERIALS[base]
    tex = changes.pop("texture", None)
    if tex is not None:
        changes["texture"] = TextureModel(*tex)
    return dataclasses.replace(m, **changes)


# --------------------------------------------------------------------------- kaboli-ral (9)

KABOLI_RAL_OBJECTS: tuple[ObjectSpec, ...] = (
    ObjectSpec("sponge", (0.14, 0.09, 0.045), "box", _var("polyurethane_foam", name="sponge"),
               "kitchen sponge: dry open-cell polyurethane foam, coarse irregular pores"),
    ObjectSpec("soft_sponge", (0.15, 0.10, 0.05), "box", _var("polyurethane_foam_soft", name="soft_sponge"),
               "very soft bath sponge: softer and finer-pored than the sponge"),
    ObjectSpec("toy_block", (0.12, 0.12, 0.06), "cross", _var("eva_foam", name="toy_block", density=60.0),
               "cross-shaped EVA-foam toy block: between the sponges and the rigid objects in stiffness"),
    ObjectSpec("toolbox", (0.30, 0.16, 0.12), "box", _var("abs_plastic", name="toolbox"),
               "ABS toolbox lid: rigid, smooth (confusable with the detergent by texture)"),
    ObjectSpec("tableware_detergent", (0.10, 0.06, 0.20), "box", _var("hdpe_plastic", name="tableware_detergent"),
               "HDPE detergent bottle (blow-moulded, smooth); the liquid behind the wall is not modelled"),
    ObjectSpec("glass_triangle", (0.14, 0.12, 0.05), "triangle", _var("glass", name="glass_triangle"),
               "triangular glass block: rigid, very smooth, high effusivity"),
    ObjectSpec("metal_heart", (0.14, 0.13, 0.06), "heart",
               _var("steel", name="metal_heart", texture=(1.5e-6, 1.0e-3, 2.0e-3, 6e-6)),
               "heart-shaped steel tin with a regular embossed pattern (2 mm period): highest effusivity"),
    ObjectSpec("cardboard_box", (0.22, 0.16, 0.10), "box",
               _var("cardboard", name="cardboard_box", texture=(25e-6, 1.5e-3, 4.0e-3, 8e-6)),
               "corrugated cardboard box (C-flute, 4 mm pitch): paper-fibre roughness over the flutes"),
    ObjectSpec("plastic_cross", (0.14, 0.14, 0.05), "cross",
               _var("hdpe_plastic", name="plastic_cross", thermal_conductivity=0.35, density=1400.0,
                    specific_heat=1500.0, texture=(3e-6, 1.0e-3, 1.0e-3, 18e-6)),
               "cross-shaped glass-fibre reinforced nylon (PA66-GF30: k 0.35 W/(m·K), ρ 1400 kg/m³, "
               "c 1500 J/(kg·K), supplier data sheets) with fine regular ribs (1 mm period)"),
)

# --------------------------------------------------------------------------- kaboli-attl (21 + 7)

#: Quantitative levels of kaboli-attl Fig. 4's ratings used for the new objects:
#: stiffness (material N/m per cell), texture (asperity slope Rq/λc), effusivity (W·s^½/(m²·K)).
RATING_LEVELS: dict[str, dict[str, float]] = {
    "S": {"--": 80.0, "-": 1000.0, "+": 2.0e4, "++": 1.0e6},
    "T": {"--": 4e-4, "-": 5e-3, "+": 2e-2, "++": 8e-2},
    "C": {"--": 50.0, "-": 560.0, "+": 1500.0, "++": 8000.0},
}

KABOLI_ATTL_N_PRIOR: int = 21


def _obj(name, size, shape, k, tex, e, base, desc, ratings="") -> ObjectSpec:
    """An attl object: stiffness ``k`` (N/m), texture tuple, effusivity ``e`` (set by override)."""
    mat = _var(base, name=name, stiffness=float(k), texture=tex, effusivity_override=float(e))
    return ObjectSpec(name, size, shape, mat, desc, ratings)


_SMOOTH = (0.4e-6, 1.0e-3, 0.0, 0.0)
_ROUGH_PLUS = (12e-6, 0.6e-3, 0.0, 0.0)
_ROUGH_PP = (40e-6, 0.5e-3, 0.0, 0.0)
_RIBS_PP = (8e-6, 1.0e-3, 1.5e-3, 28e-6)

KABOLI_ATTL_OBJECTS: tuple[ObjectSpec, ...] = (
    # ---- prior objects, paper numbers 1..21 -------------------------------------------------
    _obj("silicone_stress_ball_pad", (0.10, 0.10, 0.05), "cylinder", 300, _SMOOTH, 560, "rubber",
         "unrelated in stiffness: between the new objects' S-- and S- levels", "S:(gap) T:-- C:-"),
    _obj("hard_rubber_block", (0.12, 0.08, 0.05), "box", 3000, (0.8e-6, 1.0e-3, 0, 0), 590, "rubber",
         "unrelated in stiffness: between S- and S+", "S:(gap) T:-- C:-"),
    _obj("gel_insole", (0.18, 0.08, 0.03), "box", 420, (0.6e-6, 1.2e-3, 0, 0), 540, "rubber",
         "unrelated in stiffness: between S-- and S-", "S:(gap) T:-- C:-"),
    _obj("styrofoam_box", (0.20, 0.15, 0.10), "box", 2e4, _ROUGH_PLUS, 30, "polyurethane_foam",
         "unrelated in thermal cues: expanded polystyrene, far below every new object's effusivity",
         "S:+ T:+ C:(very low)"),
    _obj("ceramic_mug", (0.09, 0.09, 0.10), "cylinder", 1e6, (0.5e-6, 1.0e-3, 0, 0), 1600, "ceramic",
         "glazed ceramic: like the glass bottle in all three properties", "S:++ T:-- C:+"),
    _obj("felt_covered_block", (0.14, 0.10, 0.06), "box", 1000, (50e-6, 0.18e-3, 0, 0), 75, "felt",
         "unrelated in texture (very fine fibres: high-frequency vibration) and thermal cues (felt)",
         "S:- T:(fibrous) C:(very low)"),
    _obj("corrugated_plastic_sheet", (0.20, 0.20, 0.02), "box", 2e4, (2e-6, 1.0e-3, 5.0e-3, 70e-6), 585, "hdpe_plastic",
         "unrelated in texture: coarse regular ridges (5 mm period, 2 Hz at 1 cm/s)", "S:+ T:(coarse regular) C:-"),
    _obj("cork_board", (0.20, 0.15, 0.02), "box", 2e4, _ROUGH_PLUS, 95, "wood",
         "unrelated in thermal cues: cork is an insulator", "S:+ T:+ C:(very low)"),
    _obj("knurled_rubber_grip", (0.12, 0.05, 0.04), "cylinder", 2500, (2e-6, 1.0e-3, 0.35e-3, 10e-6), 590, "rubber",
         "unrelated in stiffness (between S- and S+) and texture (fine knurl, 0.35 mm period)",
         "S:(gap) T:(fine regular) C:-"),
    _obj("fleece_cushion", (0.20, 0.20, 0.08), "box", 80, (110e-6, 0.15e-3, 0, 0), 45, "felt",
         "unrelated in texture (fluffy fibres) and thermal cues (insulator)", "S:-- T:(fibrous) C:(very low)"),
    _obj("aluminium_can", (0.066, 0.066, 0.12), "cylinder", 2e4, _SMOOTH, 9500, "aluminium",
         "thin-walled smooth metal: like the steel bottle (painted, so not much above steel)", "S:+ T:-- C:++"),
    _obj("plastic_toolbox", (0.30, 0.16, 0.12), "box", 1e6, (0.5e-6, 1.0e-3, 0, 0), 520, "abs_plastic",
         "rigid smooth ABS", "S:++ T:-- C:-"),
    _obj("kitchen_sponge", (0.14, 0.09, 0.045), "box", 160, (40e-6, 0.55e-3, 0, 0), 45, "polyurethane_foam",
         "unrelated in stiffness (between S-- and S-) and thermal cues (foam)", "S:(gap) T:++ C:(very low)"),
    _obj("tableware_detergent", (0.10, 0.06, 0.20), "box", 2e4, (0.5e-6, 1.1e-3, 0, 0), 1500, "hdpe_plastic",
         "liquid-filled bottle", "S:+ T:-- C:+"),
    _obj("marble_coaster", (0.10, 0.10, 0.02), "box", 1e6, _ROUGH_PLUS, 1600, "ceramic",
         "honed marble", "S:++ T:+ C:+"),
    _obj("sandpaper_block", (0.12, 0.07, 0.04), "box", 1e6, _ROUGH_PP, 560, "wood",
         "coarse sandpaper on wood", "S:++ T:++ C:-"),
    _obj("glass_jar", (0.09, 0.09, 0.12), "cylinder", 1e6, (0.3e-6, 1.0e-3, 0, 0), 1500, "glass",
         "smooth glass", "S:++ T:-- C:+"),
    _obj("rubber_toy", (0.10, 0.08, 0.06), "heart", 1000, _ROUGH_PLUS, 560, "rubber",
         "heart-shaped soft rubber toy with a matte finish", "S:- T:+ C:-"),
    _obj("ribbed_steel_tin", (0.14, 0.14, 0.08), "cross", 2e4, _RIBS_PP, 8000, "steel",
         "steel tin with pressed ribs", "S:+ T:++ C:++"),
    _obj("soft_gel_ball_pad", (0.10, 0.10, 0.05), "cylinder", 80, _SMOOTH, 560, "rubber",
         "very soft smooth silicone gel", "S:-- T:-- C:-"),
    _obj("woven_plastic_basket", (0.25, 0.18, 0.10), "box", 2e4, (150e-6, 3.0e-3, 0, 0), 560, "hdpe_plastic",
         "unrelated in texture: large, low-frequency irregular weave (3 mm correlation length)",
         "S:+ T:(coarse irregular) C:-"),
    # ---- new objects, paper numbers 22..28 (Fig. 4(b) ratings) --------------------------------
    _obj("steel_bottle", (0.07, 0.07, 0.22), "cylinder", RATING_LEVELS["S"]["+"], (0.4e-6, 1.0e-3, 0, 0),
         RATING_LEVELS["C"]["++"], "steel", "new object 1", "S:+ T:-- C:++"),
    _obj("terracotta_pot", (0.12, 0.12, 0.10), "cylinder", RATING_LEVELS["S"]["+"], (40e-6, 0.5e-3, 0, 0),
         RATING_LEVELS["C"]["+"], "ceramic", "new object 2", "S:+ T:++ C:+"),
    _obj("glass_bottle", (0.07, 0.07, 0.25), "cylinder", RATING_LEVELS["S"]["++"], (0.3e-6, 1.0e-3, 0, 0),
         RATING_LEVELS["C"]["+"], "glass", "new object 3", "S:++ T:-- C:+"),
    _obj("ribbed_ceramic_vase", (0.11, 0.11, 0.16), "cylinder", RATING_LEVELS["S"]["+"], (8e-6, 1.0e-3, 1.5e-3, 30e-6),
         RATING_LEVELS["C"]["+"], "ceramic", "new object 4", "S:+ T:++ C:+"),
    _obj("granite_block", (0.12, 0.10, 0.05), "box", RATING_LEVELS["S"]["++"], (12e-6, 0.6e-3, 0, 0),
         2000.0, "ceramic", "new object 5", "S:++ T:+ C:+"),
    _obj("silicone_gel_pad", (0.12, 0.12, 0.03), "box", RATING_LEVELS["S"]["--"], (0.4e-6, 1.2e-3, 0, 0),
         RATING_LEVELS["C"]["-"], "rubber", "new object 6", "S:-- T:-- C:-"),
    _obj("rubber_ball_half", (0.10, 0.10, 0.05), "cylinder", RATING_LEVELS["S"]["-"], (0.6e-6, 1.0e-3, 0, 0),
         600.0, "rubber", "new object 7", "S:- T:-- C:-"),
)

#: §5.5's unrelated prior sets, 0-based indices into :data:`KABOLI_ATTL_OBJECTS`
#: (paper numbers minus one).
KABOLI_ATTL_UNRELATED: dict[str, tuple[int, ...]] = {
    "stiffness": (0, 1, 2, 8, 12),
    "texture": (5, 6, 8, 9, 20),
    "thermal": (3, 5, 7, 9, 12),
    "all_properties": (1, 2, 5, 9, 12),
}


# --------------------------------------------------------------------------- geometry


def footprint_polygon(spec: ObjectSpec, n: int = 48) -> np.ndarray:
    """Outline of the object's footprint in its own frame (before yaw), shape (m, 2), metres.

    Used by the skin simulator to decide which cells are over the object and by plots.
    """
    if not isinstance(spec, ObjectSpec):
        raise TypeError(f"spec must be an ObjectSpec; received {type(spec).__name__}")
    L, W, _ = spec.size
    if spec.shape == "box":
        return np.array([[-L / 2, -W / 2], [L / 2, -W / 2], [L / 2, W / 2], [-L / 2, W / 2]])
    if spec.shape == "cylinder":
        t = np.linspace(0, 2 * np.pi, n, endpoint=False)
        return np.stack([L / 2 * np.cos(t), W / 2 * np.sin(t)], axis=1)
    if spec.shape == "triangle":
        return np.array([[-L / 2, -W / 2], [L / 2, -W / 2], [0.0, W / 2]])
    if spec.shape == "cross":
        a, b = L / 2, W / 2
        ta, tb = L / 6, W / 6
        return np.array([[-ta, -b], [ta, -b], [ta, -tb], [a, -tb], [a, tb], [ta, tb], [ta, b], [-ta, b],
                         [-ta, tb], [-a, tb], [-a, -tb], [-ta, -tb]])
    # heart: parametric curve scaled to the bounding box
    t = np.linspace(0, 2 * np.pi, n, endpoint=False)
    x = 16 * np.sin(t) ** 3
    y = 13 * np.cos(t) - 5 * np.cos(2 * t) - 2 * np.cos(3 * t) - np.cos(4 * t)
    x = (x - x.min()) / np.ptp(x) - 0.5
    y = (y - y.min()) / np.ptp(y) - 0.5
    return np.stack([x * L, y * W], axis=1)


def _collision_parts(spec: ObjectSpec):
    """(geom kind, params, local position, local yaw) parts whose union is the object."""
    L, W, H = spec.size
    if spec.shape == "box":
        return [("box", (L / 2, W / 2, H / 2), (0, 0, 0), 0.0)]
    if spec.shape == "cylinder":
        return [("cylinder", (min(L, W) / 2, H), (0, 0, 0), 0.0)]
    if spec.shape == "cross":
        return [("box", (L / 2, W / 6, H / 2), (0, 0, 0), 0.0), ("box", (L / 6, W / 2, H / 2), (0, 0, 0), 0.0)]
    if spec.shape == "triangle":
        return [("mesh", footprint_polygon(spec), (0, 0, 0), 0.0)]
    # heart: two lobes (cylinders) over a square turned by 45° (a convex-part decomposition)
    r = 0.27 * L
    s = 0.5 * L
    return [
        ("cylinder", (r, H), (-0.22 * L, 0.18 * W, 0), 0.0),
        ("cylinder", (r, H), (0.22 * L, 0.18 * W, 0), 0.0),
        ("box", (s / 2, s / 2, H / 2), (0, -0.05 * W, 0), math.pi / 4),
    ]


_COLOURS = {
    "polyurethane_foam": (0.95, 0.85, 0.3, 1), "polyurethane_foam_soft": (0.95, 0.7, 0.5, 1),
    "eva_foam": (0.3, 0.6, 0.95, 1), "abs_plastic": (0.85, 0.2, 0.2, 1), "hdpe_plastic": (0.3, 0.8, 0.4, 1),
    "glass": (0.7, 0.9, 0.95, 0.6), "steel": (0.6, 0.6, 0.65, 1), "aluminium": (0.75, 0.75, 0.8, 1),
    "cardboard": (0.7, 0.55, 0.35, 1), "wood": (0.6, 0.45, 0.3, 1), "rubber": (0.25, 0.25, 0.25, 1),
    "felt": (0.5, 0.3, 0.6, 1), "ceramic": (0.85, 0.75, 0.65, 1),
}


def _colour(spec: ObjectSpec):
    for key, rgba in _COLOURS.items():
        if spec.material.name.startswith(key) or spec.material.name == key:
            return rgba
    h = sum(map(ord, spec.name))
    return (0.3 + 0.5 * ((h * 37) % 100) / 100, 0.3 + 0.5 * ((h * 53) % 100) / 100, 0.5, 1.0)


def create_table(world, *, size=(1.10, 0.64, 0.02), height: float = 0.0) -> int:
    """A static table slab whose top surface is at ``height`` (m); size L × W × thickness, m.
    Returns the pybullet body id."""
    if len(size) != 3 or any(not math.isfinite(s) or s <= 0 for s in size):
        raise ValueError(f"size must be three positive lengths in m; received {size!r}")
    p = world.p
    half = [size[0] / 2, size[1] / 2, size[2] / 2]
    col = world.call("createCollisionShape", p.GEOM_BOX, halfExtents=half)
    vis = world.call("createVisualShape", p.GEOM_BOX, halfExtents=half, rgbaColor=(0.8, 0.8, 0.75, 1))
    body = world.call("createMultiBody", baseMass=0, baseCollisionShapeIndex=col, baseVisualShapeIndex=vis,
                      basePosition=[size[0] / 2, size[1] / 2, height - size[2] / 2])
    world.call("changeDynamics", body, -1, lateralFriction=0.6)
    return body


def create_body(world, spec: ObjectSpec, position, yaw: float = 0.0) -> int:
    """Create the static pybullet body of ``spec`` in ``world``.

    Parameters
    ----------
    world : tactile_lib.sim.world.World
    spec : ObjectSpec
    position : sequence of 2 or 3 floats
        (x, y) or (x, y, z) of the footprint centre at the object's base, m (z defaults to 0, the
        table top).
    yaw : float
        Rotation about the vertical axis, rad.

    Returns
    -------
    int
        The pybullet body id. Contact parameters: ``lateralFriction = material.friction``,
        ``contactStiffness = contact_stiffness(material)`` (material in series with the skin
        cover, per contact point, N/m) and ``contactDamping = material.damping +
        SKIN_CELL_DAMPING``, N·s/m.
    """
    if not isinstance(spec, ObjectSpec):
        raise TypeError(f"spec must be an ObjectSpec; received {type(spec).__name__}")
    pos = np.asarray(position, dtype=float).ravel()
    if pos.shape not in ((2,), (3,)) or not np.all(np.isfinite(pos)):
        raise ValueError(f"position must be (x, y) or (x, y, z) in m, finite; received {position!r}")
    if pos.shape == (2,):
        pos = np.append(pos, 0.0)
    if not isinstance(yaw, (int, float, np.floating)) or not math.isfinite(yaw):
        raise ValueError(f"yaw must be a finite angle in rad; received {yaw!r}")
    p = world.p
    H = spec.height
    positions, orients = [], []
    col_ids = []
    for kind, prm, lpos, lyaw in _collision_parts(spec):
        if kind == "box":
            col_ids.append(("box", dict(halfExtents=list(prm))))
        elif kind == "cylinder":
            col_ids.append(("cylinder", dict(radius=prm[0], height=prm[1])))
        else:
            poly = np.asarray(prm)
            verts = [[x, y, z] for z in (-H / 2, H / 2) for x, y in poly]
            col_ids.append(("mesh", dict(vertices=verts)))
        positions.append(list(lpos))
        orients.append(list(p.getQuaternionFromEuler([0, 0, lyaw])))
    geom = {"box": p.GEOM_BOX, "cylinder": p.GEOM_CYLINDER, "mesh": p.GEOM_MESH}
    shape_types = [geom[k] for k, _ in col_ids]
    half_extents = [d.get("halfExtents", [0, 0, 0]) for _, d in col_ids]
    radii = [d.get("radius", 0.0) for _, d in col_ids]
    lengths = [d.get("height", 0.0) for _, d in col_ids]
    rgba = _colour(spec)
    if len(col_ids) == 1 and col_ids[0][0] == "mesh":
        col = world.call("createCollisionShape", p.GEOM_MESH, vertices=col_ids[0][1]["vertices"])
        vis = world.call("createVisualShape", p.GEOM_MESH, vertices=col_ids[0][1]["vertices"],
                         indices=_prism_indices(len(col_ids[0][1]["vertices"]) // 2), rgbaColor=rgba)
    else:
        col = world.call("createCollisionShapeArray", shape_types, halfExtents=half_extents, radii=radii,
                         lengths=lengths, collisionFramePositions=positions, collisionFrameOrientations=orients)
        vis = world.call("createVisualShapeArray", shape_types, halfExtents=half_extents, radii=radii,
                         lengths=lengths, visualFramePositions=positions, visualFrameOrientations=orients,
                         rgbaColors=[rgba] * len(shape_types))
    body = world.call(
        "createMultiBody", baseMass=0, baseCollisionShapeIndex=col, baseVisualShapeIndex=vis,
        basePosition=[float(pos[0]), float(pos[1]), float(pos[2]) + H / 2],
        baseOrientation=p.getQuaternionFromEuler([0, 0, float(yaw)]),
    )
    m = spec.material
    world.call("changeDynamics", body, -1, lateralFriction=m.friction,
               contactStiffness=contact_stiffness(m), contactDamping=m.damping + SKIN_CELL_DAMPING)
    return body


def _prism_indices(n: int) -> list[int]:
    """Triangle indices of an extruded convex polygon with ``n`` vertices (bottom 0..n-1, top n..2n-1)."""
    idx = []
    for i in range(1, n - 1):
        idx += [0, i + 1, i]             # bottom
        idx += [n, n + i, n + i + 1]     # top
    for i in range(n):
        j = (i + 1) % n
        idx += [i, j, n + j, i, n + j, n + i]
    return idx
