"""Transfer of prior tactile knowledge (algorithms: arrays in, arrays out; no simulator).

* :mod:`.attl` — active tactile transfer learning (kaboli-attl Eq. 2–9), chapter 05;
* :mod:`.lssvm` — LS-SVM and multi-model LS-SVM transfer (kaboli-btl Eq. 6–7), chapter 06.

Import from the submodules (``from tactile_lib.transfer.attl import ...``).
"""
