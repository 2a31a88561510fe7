"""Table I on our data: per-type accuracy, precision, F1 — plus ROC-AUC and the majority-class
accuracy, so nobody mistakes a base rate for skill.

A type's prediction is ``p > 0.5`` (the argmax of its two-way softmax, as in the paper);
averages are plain means over the types. Labels of −1 (simulator failure) are left out of
their type.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
from scipy.stats import rankdata

from .. import atomic
from ..errors import InputError


def roc_auc(scores: np.ndarray, labels: np.ndarray) -> float:
    """Area under the ROC curve (Mann–Whitney U with tie correction); NaN with one class."""
    pos = labels == 1
    n_pos, n_neg = int(pos.sum()), int((~pos).sum())
    if n_pos == 0 or n_neg == 0:
        return float("nan")
    ranks = rankdata(scores)
    return float((ranks[pos].sum() - n_pos * (n_pos + 1) / 2) / (n_pos * n_neg))


def type_metrics(probs: np.ndarray, labels: np.ndarray) -> dict:
    """Metrics of one grasp type from probabilities (m,) and labels (m,) in {−1, 0, 1}."""
    ok = labels >= 0
    p, y = probs[ok], labels[ok].astype(int)
    pred = (p > 0.5).astype(int)
    tp = int(((pred == 1) & (y == 1)).sum())
    fp = int(((pred == 1) & (y == 0)).sum())
    fn = int(((pred == 0) & (y == 1)).sum())
    n = len(y)
    prec = tp / (tp + fp) if tp + fp else 0.0
    rec = tp / (tp + fn) if tp + fn else 0.0
    pos_rate = float(y.mean()) if n else float("nan")
    return {
        "n": n,
        "pos_rate": pos_rate,
        "acc": float((pred == y).mean()) if n else float("nan"),
        "precision": prec,
        "recall": rec,
        "f1": 2 * prec * rec / (prec + rec) if prec + rec else 0.0,
        "auc": roc_auc(p, y),
        "majority_acc": max(pos_rate, 1 - pos_rate) if n else float("nan"),
    }


def metrics_table(probs: np.ndarray, labels: np.ndarray, type_names: list[str]) -> dict:
    """Per-type metrics and their means (``avg_acc``, ``avg_precision``, ``avg_f1``,
    ``avg_auc``, ``majority_acc``) for probabilities and labels (m×n)."""
    if probs.shape != labels.shape or probs.shape[1] != len(type_names):
        raise InputError(
            f"probs {probs.shape} and labels {labels.shape} disagree with {len(type_names)} types"
        )
    per = {t: type_metrics(probs[:, i], labels[:, i]) for i, t in enumerate(type_names)}

    def mean(key: str) -> float:
        vals = [m[key] for m in per.values() if not math.isnan(m[key])]
        return float(np.mean(vals)) if vals else float("nan")

    return {
        "n": len(labels),
        "avg_acc": mean("acc"),
        "avg_precision": mean("precision"),
        "avg_f1": mean("f1"),
        "avg_auc": mean("auc"),
        "majority_acc": mean("majority_acc"),
        "types": per,
    }


def _fmt(v: float) -> str:
    return "—" if v is None or (isinstance(v, float) and math.isnan(v)) else f"{v:.3f}"


def markdown_table(rows: list[tuple[str, dict]], type_names: list[str]) -> str:
    """Table I layout: one row per (label, metrics table), per-type accuracy (AUC) columns,
    and a majority-class row per split so base rates sit beside the skill."""
    head = ["model", "n test", "avg acc", "avg prec", "avg F1", "avg AUC", "majority"] + [
        f"{t} acc (AUC)" for t in type_names
    ]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for label, m in rows:
        cells = [label, str(m["n"]), _fmt(m["avg_acc"]), _fmt(m["avg_precision"]), _fmt(m["avg_f1"])]
        cells += [_fmt(m["avg_auc"]), _fmt(m["majority_acc"])]
        for t in type_names:
            tm = m["types"].get(t)
            cells.append(f"{_fmt(tm['acc'])} ({_fmt(tm['auc'])})" if tm else "—")
        lines.append("| " + " | ".join(cells) + " |")
    maj = rows[0][1] if rows else None
    if maj:
        cells = ["majority class", str(maj["n"]), _fmt(maj["majority_acc"]), "—", "—", "0.500", "—"]
        cells += [_fmt(maj["types"][t]["majority_acc"]) if t in maj["types"] else "—" for t in type_names]
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines)


def _jsonable(obj):
    if isinstance(obj, float) and math.isnan(obj):
        return None
    if isinstance(obj, dict):
        return {k: _jsonable(v) for k, v in obj.items()}
    if isinstance(obj, list | tuple):
        return [_jsonable(v) for v in obj]
    if isinstance(obj, np.generic):
        return obj.item()
    return obj


def write_json(path: str | Path, data: dict) -> None:
    atomic.write_json(path, _jsonable(data))


def evaluate_scorer(scorer, crops: np.ndarray, labels: np.ndarray, type_names: list[str]) -> dict:
    """Score cached crops (float16, the model's input size) with a Scorer and tabulate."""
    probs = (
        np.concatenate(
            [scorer.score(crops[s : s + 512].astype(np.float32)) for s in range(0, len(crops), 512)]
        )
        if len(crops)
        else np.zeros((0, len(type_names)), np.float32)
    )
    return metrics_table(probs, labels, type_names)


def evaluate_model_file(
    model_path: str | Path,
    data: str | Path,
    split: str | None = None,
    cache_dir=None,
    all_shards: bool = False,
) -> dict:
    """Metrics of a model file on the test set of the split it was trained with, rebuilt
    from its card (same data, same seed). Refuses another split than the model's (its test
    set would overlap the model's training data) and warns when the data changed.

    ``all_shards``: score on every shard in ``data``, not only the ones the model was trained
    on, so that models trained on different amounts of data are compared on the same test
    candidates. Only for a model of the fixed object split (``sim/object_split.json``): its
    test objects were never trained on, whichever shards they come from; a random split drawn
    from other shards would overlap the model's training candidates."""
    from ..network import load_model
    from .dataset import SPLIT_FILE, load_dataset, split_from_card

    scorer = load_model(model_path, bf16=False)
    card = scorer.card
    info = card.get("split")
    if info is None:
        raise InputError(f"{model_path}: the model card records no training split", field="model")
    if split is not None and split != info["kind"]:
        raise InputError(
            f"{model_path} was trained on the {info['kind']!r} split; evaluating it on the {split!r} "
            f"split would test on its training data — train a model with --split {split}",
            field="split",
        )
    if all_shards and not (info["kind"] == "object" and SPLIT_FILE.name in str(info.get("source", ""))):
        raise InputError(
            f"{model_path}: scoring on other shards than the model's needs a model of the fixed object "
            f"split (its test objects, from {SPLIT_FILE.name}, are never trained on); this one was "
            f"trained on the {info['kind']!r} split ({info.get('source', 'no source recorded')}): "
            "leave out --all-shards",
            field="all_shards",
        )
    names = card.get("shards") if Path(data).is_dir() and not all_shards else None
    table = bool(card.get("config", {}).get("table_in_crop", False))  # crop as the model was trained
    ds = load_dataset(
        data, card["n_points"], cache_dir=cache_dir, progress=False, names=names, table_in_crop=table
    )
    if card["type_names"] != ds.type_names:
        ds = ds.select_types(card["type_names"])
    sp = split_from_card(ds, info)
    result = evaluate_scorer(scorer, ds.crops[sp.test], ds.labels[sp.test], card["type_names"])
    result["split"] = sp.describe()
    result["dataset_hash"] = ds.hash
    result["same_data_as_training"] = ds.hash == card.get("dataset_hash")
    result["shards"] = {"scored": len(ds.shards), "trained_on": len(card.get("shards") or [])}
    return result
