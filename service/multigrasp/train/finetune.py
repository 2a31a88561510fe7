"""Fine-tuning a trained model on reported outcomes: ``multigrasp train --init MODEL --data DIR``.

Why these choices for robot data: an outcome export holds a few to a few thousand examples,
each labelled for one grasp type only (the executed one; the rest −1, left out of the loss).
So the weights start from ``--init`` (any architecture, the shipped ensemble included: its
forward pass returns log p̄, on which the same cross-entropy trains every member towards the
averaged prediction), the learning rate is small (1e-4), and batch-norm statistics stay
frozen at the base model's (recomputing them from a handful of crops would move every
prediction more than the gradient steps do). Augmentation is the trainer's: point order,
1 mm jitter, the label-preserving y-mirror.

A held-out fifth of the served requests (when there are at least five) measures the base and
the fine-tuned model on outcomes neither trained on — Brier score and accuracy on the
executed types — and the card records both, with what the model was fine-tuned from and on.
"""

from __future__ import annotations

import os
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np
import torch

from ..errors import InputError
from ..gripper import load_gripper
from ..network import load_model, read_model_file, save_model, summed_cross_entropy
from ..network.io import check_card
from .dataset import CropDataset, load_dataset
from .evaluate import write_json
from .trainer import augment

# card keys save_model writes itself (everything else of the base card is carried over)
_OWN = {
    "format_version",
    "version",
    "config",
    "arch",
    "members",
    "n_types",
    "type_names",
    "gripper_name",
    "gripper_hash",
    "n_points",
    "crop_box",
    "dataset_hash",
    "metrics",
    "params",
    "weight_dtype",
    "created",
    "name",
}


@dataclass
class FinetuneOptions:
    init: str
    data: str
    out: str = "models/finetuned.pt"
    epochs: int = 10
    lr: float = 1e-4
    batch_size: int = 16
    seed: int = 0
    holdout: float = 0.2
    jitter: float = 0.001
    mirror: float = 0.5
    weight_decay: float = 0.0
    threads: int | None = None
    progress: bool = True


def _file_sha256(path: Path) -> str:
    import hashlib

    return hashlib.sha256(path.read_bytes()).hexdigest()


def outcome_metrics(probs: np.ndarray, labels: np.ndarray, type_names: list[str]) -> dict:
    """Brier score and accuracy (p > 0.5) over the labelled entries, per type and overall."""
    ok = labels >= 0
    out: dict = {"n": int(ok.sum()), "types": {}}
    if ok.any():
        y, p = labels[ok].astype(float), probs[ok]
        out |= {
            "brier": float(np.mean((p - y) ** 2)),
            "accuracy": float(np.mean((p > 0.5) == (y == 1))),
            "success_rate": float(y.mean()),
            "mean_predicted": float(p.mean()),
        }
    for t, name in enumerate(type_names):
        m = ok[:, t]
        if m.any():
            y, p = labels[m, t].astype(float), probs[m, t]
            out["types"][name] = {
                "n": int(m.sum()),
                "brier": float(np.mean((p - y) ** 2)),
                "accuracy": float(np.mean((p > 0.5) == (y == 1))),
            }
    return out


def _score(path: Path, ds: CropDataset, idx: np.ndarray) -> dict | None:
    if len(idx) == 0:
        return None
    scorer = load_model(path, bf16=False)
    probs = np.asarray(scorer(ds.crops[idx].astype(np.float32)), np.float64)
    return outcome_metrics(probs, ds.labels[idx], list(scorer.type_names))


def _freeze_batch_norm(model: torch.nn.Module) -> None:
    for m in model.modules():
        if isinstance(m, torch.nn.modules.batchnorm._BatchNorm):
            m.eval()


def finetune(opts: FinetuneOptions) -> dict:
    """Fine-tune ``opts.init`` on ``opts.data``; write ``opts.out`` (+ ``<out>.json``); returns the card."""
    torch.set_num_threads(opts.threads or os.cpu_count() or 1)
    init = Path(opts.init)
    model, card = read_model_file(init)
    spec = load_gripper()
    try:
        check_card(init, card, spec)
    except ValueError as exc:
        raise InputError(str(exc), field="init") from None
    table = bool(card.get("config", {}).get("table_in_crop", False))  # crop as the model was trained
    ds = load_dataset(opts.data, card["n_points"], progress=opts.progress, table_in_crop=table)
    if ds.gripper_hash and ds.gripper_hash != card["gripper_hash"]:
        raise InputError(
            f"the examples in {opts.data} are for gripper hash {ds.gripper_hash}, the model "
            f"{init} for {card['gripper_hash']}",
            field="data",
        )
    ds = ds.select_types(list(card["type_names"]))
    if len(ds) < 2:
        raise InputError(
            f"{len(ds)} usable examples in {opts.data} for the model's types "
            f"{', '.join(card['type_names'])}; fine-tuning needs at least 2",
            field="data",
        )
    rng = np.random.default_rng(opts.seed)
    samples = np.unique(ds.sample)
    n_hold = round(opts.holdout * len(samples)) if len(samples) >= 5 else 0
    held = rng.choice(samples, n_hold, replace=False) if n_hold else np.zeros(0, samples.dtype)
    test = np.isin(ds.sample, held)
    train_idx, test_idx = np.nonzero(~test)[0], np.nonzero(test)[0]
    base = _score(init, ds, test_idx)

    torch.manual_seed(opts.seed)
    gen = torch.Generator().manual_seed(opts.seed)
    optim = torch.optim.AdamW(model.parameters(), lr=opts.lr, weight_decay=opts.weight_decay)
    history = []
    for epoch in range(opts.epochs):
        model.train()
        _freeze_batch_norm(model)
        order = rng.permutation(train_idx)
        losses = []
        for s in range(0, len(order), opts.batch_size):
            sel = np.sort(order[s : s + opts.batch_size])
            x = augment(torch.from_numpy(ds.crops[sel]), opts.jitter, gen, opts.mirror)
            y = torch.from_numpy(ds.labels[sel].astype(np.int64))
            loss = summed_cross_entropy(model(x), y)
            optim.zero_grad(set_to_none=True)
            loss.backward()
            optim.step()
            losses.append(loss.item() * len(sel))
        history.append({"epoch": epoch + 1, "train_loss": float(np.sum(losses) / max(len(train_idx), 1))})
        if opts.progress:
            print(f"epoch {epoch + 1}/{opts.epochs}: train loss {history[-1]['train_loss']:.4f}")
    model.eval()

    labels = ds.labels[train_idx]
    data_info = {
        "data": str(opts.data),
        "files": ds.shards,
        "data_hash": ds.hash,
        "examples": len(ds),
        "requests": len(samples),
        "train_examples": len(train_idx),
        "holdout_examples": len(test_idx),
        "holdout_requests": int(n_hold),
        "per_type": {
            t: {"executed": int((labels[:, i] >= 0).sum()), "succeeded": int((labels[:, i] == 1).sum())}
            for i, t in enumerate(ds.type_names)
            if (labels[:, i] >= 0).any()
        },
    }
    extra = {k: v for k, v in card.items() if k not in _OWN}
    extra |= {
        "name": Path(opts.out).stem,
        "finetuned_from": {
            "file": init.name,
            "sha256": _file_sha256(init),
            "name": card.get("name") or init.stem,
            "version": card.get("version"),
            "created": card.get("created"),
            "dataset_hash": card.get("dataset_hash"),
            "metrics": card.get("metrics", {}),
        },
        "finetune": {
            **data_info,
            "options": {
                k: v for k, v in asdict(opts).items() if k not in ("init", "data", "out", "progress")
            },
            "history": history,
            "frozen_batch_norm": True,
        },
    }
    common = {
        "type_names": list(card["type_names"]),
        "gripper_name": card["gripper_name"],
        "gripper_hash": card["gripper_hash"],
        "dataset_hash": card.get("dataset_hash", ""),
    }
    out = Path(opts.out)
    save_model(out, model, **common, extra=extra)
    tuned = _score(out, ds, test_idx)  # from the saved (fp16) file, as the service will run it
    extra["finetune"]["holdout"] = {"base": base, "finetuned": tuned}
    metrics = {"outcomes_holdout": tuned} if tuned else {}
    card = save_model(out, model, **common, metrics=metrics, extra=extra)
    write_json(
        out.with_suffix(".json"),
        {
            "name": extra["name"],
            "finetuned_from": {k: v for k, v in extra["finetuned_from"].items() if k != "metrics"},
            "finetune": extra["finetune"],
        },
    )
    return card


__all__ = ["FinetuneOptions", "finetune", "outcome_metrics"]
