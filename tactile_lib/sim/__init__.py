"""pybullet simulation: worlds, materials and catalogues, sensor models, exploratory actions.

Import submodules explicitly (``from tactile_lib.sim.world import World``); this package's
``__init__`` stays light so that ``import tactile_lib.sim`` does not load pybullet.
"""
