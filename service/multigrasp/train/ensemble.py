"""Merge trained COMBINED model files into one ensemble model file (``network.EnsembleNets``).

Why merge finished files instead of training an ensemble: the three seeds of Table I are
trained anyway (one ``multigrasp train`` each, resumable); the shipped model is their
average, so it costs no extra training and each member's own figures stay in the card.

Members must agree on everything the service checks (config, grasp types, gripper, input
size) and on the data and split they were trained on: an object-split ensemble is tested on
the same held-out objects as each member; a random-split ensemble only when every member has
the same split seed (otherwise one member's test candidates are another's training data).
"""

from __future__ import annotations

from pathlib import Path

from ..errors import InputError
from ..network import build_model, read_model_file, save_model
from .evaluate import evaluate_model_file, write_json

MUST_AGREE = (
    "config",
    "type_names",
    "gripper_name",
    "gripper_hash",
    "n_points",
    "crop_box",
    "dataset_hash",
    "shards",
)


def merge(paths: list[str | Path], out: str | Path, data: str | Path, cache_dir=None) -> dict:
    """Write the ensemble of ``paths`` to ``out`` (+ ``out.json``), with its test metrics on
    the members' split; returns its card."""
    from .trainer import summary

    if len(paths) < 2:
        raise InputError("an ensemble needs at least 2 model files", field="models")
    members = [read_model_file(p) for p in paths]
    first = members[0][1]
    for path, (_, card) in zip(paths, members, strict=True):
        if card["arch"] != "combined":
            raise InputError(
                f"{path}: only COMBINED models can be ensembled, this one is {card['arch']}", field="models"
            )
        for key in MUST_AGREE:
            if card.get(key) != first.get(key):
                raise InputError(
                    f"{path} differs from {paths[0]} in {key!r}: members must be trained alike",
                    field="models",
                )
        if card["split"]["kind"] != first["split"]["kind"]:
            raise InputError(
                f"{path}: trained on the {card['split']['kind']} split, {paths[0]} on "
                f"{first['split']['kind']}",
                field="models",
            )
    kind = first["split"]["kind"]
    if kind == "random" and len({c["split"]["seed"] for _, c in members}) > 1:
        raise InputError(
            "random-split members with different seeds: each one's test set holds the others' "
            "training data; ensemble object-split models, or random-split models of one split seed",
            field="models",
        )
    model = build_model(first["config"], first["n_types"], "ensemble", members=len(members))
    for net, (member, _) in zip(model.nets, members, strict=True):
        net.load_state_dict(member.state_dict())
    model.eval()
    extra = {
        "split": first["split"],
        "shards": first["shards"],
        "trained_epochs": max(c.get("trained_epochs", 0) for _, c in members),
        "inference": first.get("inference", {}),
        "excluded": first.get("excluded", {}),
        "training": first.get("training", {}),
        "ensemble_of": [
            {
                "file": Path(p).name,
                "seed": c["training"]["seed"] if "training" in c else None,
                "trained_epochs": c.get("trained_epochs"),
                "metrics": {
                    k: {m: v[m] for m in ("avg_acc", "avg_auc")} for k, v in c.get("metrics", {}).items()
                },
            }
            for p, (_, c) in zip(paths, members, strict=True)
        ],
    }
    common = {
        "type_names": first["type_names"],
        "gripper_name": first["gripper_name"],
        "gripper_hash": first["gripper_hash"],
        "dataset_hash": first["dataset_hash"],
    }
    out = Path(out)
    save_model(out, model, **common, extra=extra)
    # the members' test split, rebuilt from the card just written (its shards, split and seed)
    metrics = evaluate_model_file(out, data, kind, cache_dir)
    if not metrics.pop("same_data_as_training"):
        raise InputError(f"the shards in {data} are not the ones the members were trained on", field="data")
    metrics.pop("dataset_hash")
    card = save_model(out, model, **common, metrics={kind: metrics}, extra=extra)
    write_json(out.with_suffix(".json"), summary(card))
    return card


__all__ = ["merge"]
