"""EVAL: the PointConv grasp-type network, its loss, model files and the Scorer.

``build_model(config, n_types)`` (configs ``paper`` / ``compact``), ``summed_cross_entropy``,
``save_model`` / ``load_model(path, spec=None) -> Scorer``; ``Scorer.score(crops) -> k×n``.
"""

from .io import ModelFileError, load_model, read_model_file, save_model
from .loss import class_weights_from_labels, summed_cross_entropy
from .model import (
    CONFIGS,
    CROP_BOX,
    EnsembleNets,
    GraspTypeNet,
    NetConfig,
    SeparateNets,
    build_model,
    count_parameters,
    resolve_config,
)
from .scorer import Scorer

__all__ = [
    "CONFIGS",
    "CROP_BOX",
    "EnsembleNets",
    "GraspTypeNet",
    "ModelFileError",
    "NetConfig",
    "Scorer",
    "SeparateNets",
    "build_model",
    "class_weights_from_labels",
    "count_parameters",
    "load_model",
    "read_model_file",
    "resolve_config",
    "save_model",
    "summed_cross_entropy",
]
