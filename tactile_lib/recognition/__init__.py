"""Grasp object recognition protocols (kirby-uskin §IV): classifiers, conditions, feature selection and
leave-one-pose-out generalisation. Arrays in, tables out; no simulator imports.

See :mod:`tactile_lib.recognition.protocols`.
"""

from .protocols import (
    CLASSIFIER_NAMES,
    ForestPredictor,
    PoseResult,
    compare_classifiers,
    condition_selection,
    confusion,
    feature_type_accuracies,
    leave_one_pose_out,
    make_classifier,
    mean_per_object_accuracy,
    select_feature_variants,
    selected_columns,
    split_accuracies,
)

__all__ = [
    "CLASSIFIER_NAMES",
    "ForestPredictor",
    "PoseResult",
    "compare_classifiers",
    "condition_selection",
    "confusion",
    "feature_type_accuracies",
    "leave_one_pose_out",
    "make_classifier",
    "mean_per_object_accuracy",
    "select_feature_variants",
    "selected_columns",
    "split_accuracies",
]
