"""Descriptors from raw arrays (no pybullet): import submodules explicitly, e.g.
``from tactile_lib.features.texture import texture_descriptor``."""
