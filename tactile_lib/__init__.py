"""tactile_lib — the library behind the tactile workbook.

See DESIGN.md for the layout. Dependencies point one way:
``runtime`` <- ``sim`` <- ``features`` <- algorithms <- ``experiments``, ``recording``, ``viz``.
"""

import os as _os
import warnings as _warnings

__version__ = "0.1.0"

if _os.environ.get("TACTILE_STRICT_WARNINGS") == "1":
    # Under the test harness (and nbval kernels) a DeprecationWarning raised from library code
    # is an error, so API drift in numpy/scipy/sklearn/torch shows up in CI, not in a student's run.
    _warnings.filterwarnings("error", category=DeprecationWarning, module=r"tactile_lib(\..*)?$")
