"""Graders for notebook 02's exercises (active pre-touch exploration)."""

import numpy as np

from ..exercises import numeric_grader as _close, register_exercise
from ..pretouch import PretouchConfig, detection_probability
from ..skin_spec import cell_centres

_CFG = PretouchConfig()


register_exercise(
    "02.1",
    "Eq. 3: probability of detecting an object in the neighbouring column along x (one cell length, "
    "1.10 m / 27, from the end effector) with P_max = 0.9, d_max = 5 cm, σ = 0.6.",
    _close(float(detection_probability(_CFG.cell_size[0])), 1e-4,
           "P_D = P_max · exp(−σ (d / d_max)²) with d the cell length along x in metres."),
)
register_exercise(
    "02.2",
    "How many moves does the uniform sweep need to sense every column of the paper's 27 × 24 grid once "
    "(the start column is sensed before the first move)?",
    _close(27 * 24 - 1, 0.0, "one new column per move; the first column costs no move."),
)
register_exercise(
    "02.3",
    "Two objects are separated along x. What is the smallest gap (m) that guarantees, for any alignment with "
    "the grid, one whole column between them whose 7 sensors all miss both objects? (sensor span along x: "
    "the skin's cells reach ±14 mm from the centre)",
    _close(float(_CFG.cell_size[0] + 2 * np.abs(cell_centres()[:, 0]).max()), 1e-3,
           "a column is read as free only if no sensor in it sees an object: the gap must hold a cell length "
           "plus the sensor span on both sides."),
    points=2,
)
