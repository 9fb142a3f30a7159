"""Visuo-tactile learning (algorithms: point clouds in, predictions out; no simulator).

* :mod:`.pointnet`, :mod:`.losses`, :mod:`.active` — xAVTNet, MMD / CORAL / VTLoss, MC-dropout
  queries (murali-xavtnet §II-A–C), chapter 08;
* :mod:`.nbt` — occupancy grid over an object's bounding box, taxel ray traversal and the
  next-best-touch planner by expected information gain (murali-xavtnet §II-D), chapter 09.

Import from the submodules (``from tactile_lib.visuotactile.nbt import ...``).
"""
