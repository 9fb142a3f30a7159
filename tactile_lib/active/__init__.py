"""Active touch (kaboli-ral §V–VI; kaboli-attl §4.2.3): one-vs-all GP observation models, the AT-LPP
active learner of physical properties and the AT-OD active object discriminator.

Arrays in, arrays out: nothing here imports the simulator. Features are dicts
``{property: ndarray (n_objects, n_trials, n_features)}``.
"""

from .atlpp import (ATLPP, STRATEGIES, PairQuery, TrialOracle, competence_matrix, competence_sampling,
                    random_sampling, split_trials, uniform_sampling)
from .atod import (ACTION_STRATEGIES, ATOD, Episode, bayes_update, expected_confusion, min_confusion_action,
                   random_action, similarity_matrix)
from .gp import OneVsAllGPC, shannon_entropy
from .synthetic import make_property_blobs

__all__ = [
    "OneVsAllGPC", "shannon_entropy",
    "ATLPP", "STRATEGIES", "PairQuery", "TrialOracle", "competence_matrix", "competence_sampling",
    "uniform_sampling", "random_sampling", "split_trials",
    "ATOD", "ACTION_STRATEGIES", "Episode", "bayes_update", "expected_confusion",
    "min_confusion_action", "random_action", "similarity_matrix",
    "make_property_blobs",
]
