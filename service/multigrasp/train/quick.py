"""A tiny real model in seconds, for tests of everything downstream of the network.

Why not random weights: a service test that checks ranking, type choice or probabilities
against random weights tests nothing. ``train_quick`` trains the ``compact`` network on a
shard (the fixture shard in tests) with the real loss, data path and model file, only for
few steps and without a held-out split — a model that has seen data, not a benchmark.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import torch

from ..gripper import load_gripper
from ..network import build_model, resolve_config, save_model, summed_cross_entropy
from ..network.loss import class_weights_from_labels
from .dataset import load_dataset
from .evaluate import evaluate_scorer
from .trainer import augment, recalibrate_batch_norm


def train_quick(
    shard_path: str | Path,
    out_path: str | Path,
    seed: int = 0,
    steps: int = 150,
    config: str = "compact",
    types: list[str] | None = None,
    cache_dir: str | Path | None = None,
) -> Path:
    """Train ``config`` on every candidate of ``shard_path`` for ``steps`` Adam steps (batch
    32, lr 3e-3) and write a model file to ``out_path``; its card's metrics are on the
    training data itself (``"train"``), stated as such."""
    torch.manual_seed(seed)
    spec = load_gripper()
    out_path = Path(out_path)
    n_points = resolve_config(config).n_points
    ds = load_dataset(
        shard_path, n_points, cache_dir=cache_dir or out_path.parent / ".crop-cache", progress=False
    )
    ds = ds.select_types(types or ds.type_names)
    model = build_model(config, len(ds.type_names))
    weights = class_weights_from_labels(torch.from_numpy(ds.labels))
    optim = torch.optim.Adam(model.parameters(), lr=3e-3)
    rng = np.random.default_rng(seed)
    gen = torch.Generator().manual_seed(seed)
    model.train()
    for _ in range(steps):
        sel = rng.choice(len(ds), min(32, len(ds)), replace=False)
        x = augment(torch.from_numpy(ds.crops[sel]), 0.001, gen)
        y = torch.from_numpy(ds.labels[sel].astype(np.int64))
        loss = summed_cross_entropy(model(x), y, weights)
        optim.zero_grad(set_to_none=True)
        loss.backward()
        optim.step()
    recalibrate_batch_norm(model, ds.crops[rng.permutation(len(ds))[:1024]], torch.device("cpu"))
    common = {
        "type_names": ds.type_names,
        "gripper_name": spec.name,
        "gripper_hash": spec.hash,
        "dataset_hash": ds.hash,
    }
    extra = {"quick": True, "trained_steps": steps, "trained_epochs": 0, "split": None}
    save_model(out_path, model, **common, extra=extra)
    from ..network import load_model

    metrics = evaluate_scorer(load_model(out_path, bf16=False), ds.crops, ds.labels, ds.type_names)
    save_model(out_path, model, **common, metrics={"train": metrics}, extra=extra)
    return out_path
