"""Model files: one ``torch.save`` file holding the weights and a card that says what they are.

Why a card inside the file: a model is only meaningful for one gripper (its grasp types,
their order, its geometry through the crop), one input size and one crop box. Loading
checks those against the caller's gripper spec and input size and refuses a mismatch with a
message naming the file, rather than scoring garbage.

Weights are stored as float16 (half the size of float32; batch-norm running statistics stay
float32 since variances can underflow half precision). A loaded model computes in float32
from those rounded weights, so save → load → save → load is bit-exact and a saved model
differs from its in-memory original by the fp16 rounding only.
"""

from __future__ import annotations

import datetime as _dt
from pathlib import Path
from typing import Any

import torch
from torch import nn

from .. import __version__, atomic
from .model import CROP_BOX, EnsembleNets, NetConfig, build_model, count_parameters

FORMAT_VERSION = 1
WEIGHT_DTYPES = {"float16": torch.float16, "bfloat16": torch.bfloat16, "float32": torch.float32}


class ModelFileError(ValueError):
    """A model file is missing, unreadable, or made for another gripper / input size."""

    def __init__(self, path: str | Path, message: str, field: str | None = "model"):
        super().__init__(f"{path}: {message}")
        self.path, self.message, self.field = str(path), message, field


def _model_arch(model: nn.Module) -> str:
    if isinstance(model, EnsembleNets):
        return "ensemble"
    return "separate" if hasattr(model, "nets") else "combined"


def save_model(
    path: str | Path,
    model: nn.Module,
    *,
    type_names: list[str],
    gripper_name: str,
    gripper_hash: str,
    dataset_hash: str = "",
    metrics: dict | None = None,
    extra: dict | None = None,
    weight_dtype: str = "float16",
) -> dict:
    """Write ``model`` and its card to ``path`` atomically (tmp + rename); returns the card."""
    if len(type_names) != model.n_types:
        raise ValueError(f"{len(type_names)} type names for a model with {model.n_types} types")
    cfg: NetConfig = model.config
    dtype = WEIGHT_DTYPES[weight_dtype]
    state = {}
    for key, val in model.state_dict().items():
        if val.is_floating_point() and "running_" not in key:
            state[key] = val.detach().to(dtype)
        else:
            state[key] = val.detach().clone()
    card = {
        "format_version": FORMAT_VERSION,
        "version": __version__,
        "config": cfg.to_dict(),
        "arch": _model_arch(model),
        "members": len(model.nets) if isinstance(model, EnsembleNets) else 1,
        "n_types": model.n_types,
        "type_names": list(type_names),
        "gripper_name": gripper_name,
        "gripper_hash": gripper_hash,
        "n_points": cfg.n_points,
        "crop_box": [list(b) for b in CROP_BOX],
        "dataset_hash": dataset_hash,
        "metrics": metrics or {},
        "params": count_parameters(model),
        "weight_dtype": weight_dtype,
        "created": _dt.datetime.now(_dt.UTC).isoformat(timespec="seconds"),
        **(extra or {}),
    }
    with atomic.atomic_open(path) as fh:  # a service may be loading the old file right now
        torch.save({"card": card, "state_dict": state}, fh)
    return card


def read_model_file(path: str | Path) -> tuple[nn.Module, dict]:
    """(model in eval mode, float32, card) from a file, with no compatibility checks."""
    path = Path(path)
    if not path.is_file():
        raise ModelFileError(path, "no such model file (train one with `multigrasp train`)")
    try:
        blob = torch.load(path, map_location="cpu", weights_only=True)
        card, state = blob["card"], blob["state_dict"]
    except Exception as exc:  # torch raises many types for a corrupt/foreign file
        raise ModelFileError(path, f"not a multigrasp model file ({type(exc).__name__}: {exc})") from exc
    if card.get("format_version") != FORMAT_VERSION:
        raise ModelFileError(
            path, f"model file format {card.get('format_version')} but this code reads {FORMAT_VERSION}"
        )
    model = build_model(card["config"], card["n_types"], card["arch"], int(card.get("members", 1)))
    state = {k: (v.float() if v.is_floating_point() else v) for k, v in state.items()}
    model.load_state_dict(state)
    model.eval()
    return model, card


def check_card(path: str | Path, card: dict, spec: Any = None, n_points: int | None = None) -> None:
    """Refuse a model made for another gripper (spec hash, grasp-type names) or input size."""
    if spec is not None:
        if card["gripper_hash"] != spec.hash:
            raise ModelFileError(
                path,
                f"model was trained for gripper {card['gripper_name']!r} (spec hash "
                f"{card['gripper_hash']}) but the service runs {spec.name!r} (hash {spec.hash}); "
                "retrain the model for this gripper or load the matching spec",
            )
        unknown = [t for t in card["type_names"] if t not in spec.type_names]
        if unknown:
            raise ModelFileError(
                path,
                f"model grasp types {unknown} are not types of gripper {spec.name!r} "
                f"({', '.join(spec.type_names)})",
            )
        order = [spec.type_names.index(t) for t in card["type_names"]]
        if order != sorted(order):
            raise ModelFileError(path, "model grasp types are not in the gripper spec's order")
    if n_points is not None and card["n_points"] != n_points:
        raise ModelFileError(
            path,
            f"model takes crops of {card['n_points']} points but {n_points} were requested; "
            f"crop with n_points={card['n_points']} or load a model for {n_points} points",
        )
    if [list(b) for b in CROP_BOX] != [list(b) for b in card["crop_box"]]:
        raise ModelFileError(
            path, f"model was trained on crop box {card['crop_box']}, this code uses {CROP_BOX}"
        )


def load_model(
    path: str | Path,
    spec: Any = None,
    n_points: int | None = None,
    threads: int | None = None,
    bf16: str | bool = "auto",
):
    """A :class:`~multigrasp.network.scorer.Scorer` for the model in ``path``, after checking
    it against ``spec`` (a GripperSpec) and ``n_points`` when given."""
    from .scorer import Scorer

    model, card = read_model_file(path)
    check_card(path, card, spec, n_points)
    return Scorer(model, card, spec=spec, threads=threads, bf16=bf16, path=str(path))
