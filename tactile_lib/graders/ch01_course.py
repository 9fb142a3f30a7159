"""Course exercises of chapter 01 beyond the notebook's checkers (see :mod:`.ch00_course`)."""

import numpy as np

from ..exercises import register_code_exercise, register_open_question


def _hjorth_mobility_reference(s):
    """Hjorth Mobility M(s) = sqrt(A(ds) / A(s)) of a 1-D signal, rad/sample (kaboli-ral Table II).

    s : array_like of shape (n_samples,), n_samples >= 3. A(.) is the population variance and ds the
    first difference s[n+1] - s[n]. Returns a float.
    """
    s = np.asarray(s, dtype=float)
    ds = np.diff(s)
    return float(np.sqrt(ds.var() / s.var()))


_rng = np.random.default_rng(1601)
_n = np.arange(200)
register_code_exercise(
    "01.c1",
    "Write `hjorth_mobility(s)`: the Hjorth Mobility $M(s) = \\sqrt{A(\\dot s) / A(s)}$ of a 1-D "
    "signal, with $A$ the population variance and $\\dot s$ the first difference. For a sine of "
    "$\\omega$ rad/sample it is close to $\\omega$.",
    _hjorth_mobility_reference,
    cases=((np.sin(0.3 * _n),), ([0.0, 1.0, 0.0, 2.0, 0.0],)),
    hidden_cases=((_rng.standard_normal(300),), (np.sin(0.05 * _n) + 0.1 * np.sin(1.2 * _n),)),
    points=2,
)
register_open_question(
    "01.q1",
    "Pressing is the least informative exploratory action, in kaboli-ral and in this simulation. Which "
    "physical property does pressing measure, and why do sliding and static contact separate more of "
    "the objects?",
    model_answer="Pressing measures stiffness (force change per indentation). Several objects have "
    "similar, high stiffness (rigid boxes, toolbox, detergent), so one feature leaves them confused; "
    "sliding measures texture (vibration descriptors) and static contact measures thermal properties "
    "(effusivity: heat flow from the warm skin), which differ between materials of similar stiffness. "
    "Full marks: stiffness, overlap of stiff objects, texture/thermal as the discriminating properties.",
    points=2,
)
