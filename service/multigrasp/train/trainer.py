"""Training: Adam on the summed cross-entropy, with jitter and mirror augmentation, a
checkpoint every epoch (resumable), early stopping on the validation set, and the finished
model written as a self-describing model file with its test metrics.

The recipe departs from the paper's (learning rate and batch, fp32 only, no class weights by
default) because our data and hardware differ; the reasons and the measurements behind them
are in ``docs/decisions.md`` (Training).
"""

from __future__ import annotations

import dataclasses
import hashlib
import os
import time
from dataclasses import asdict, dataclass, field
from pathlib import Path

import numpy as np
import torch
from tqdm import tqdm

from .. import atomic
from ..errors import InputError
from ..gripper import GripperSpec, GripperSpecError, bundled_gripper, load_gripper
from ..network import (
    build_model,
    count_parameters,
    load_model,
    resolve_config,
    save_model,
    summed_cross_entropy,
)
from ..network.loss import class_weights_from_labels
from ..network.model import mirror_y
from .dataset import CropDataset, Split, load_dataset, make_split
from .evaluate import evaluate_scorer, roc_auc, write_json


@dataclass
class TrainOptions:
    config: str = "compact"
    arch: str = "combined"  # combined | separate
    split: str = "object"
    seed: int = 0
    data: str = "data/shards"
    out: str = "models/model.pt"
    types: list[str] | None = None
    epochs: int = 100
    batch_size: int = 32
    lr: float | None = None  # None: 1e-3 compact, 3e-4 paper
    patience: int = 8
    jitter: float = 0.001
    mirror: float = 0.5  # probability of the y → −y mirror of a training crop (the hand is symmetric)
    mirror_average: bool = True  # the shipped model averages each crop's and its mirror's predictions
    weight_decay: float = 0.0  # AdamW decoupled weight decay
    balance: bool = False  # per-type class weights (off: the goal metric is accuracy)
    dropout: float | None = None  # override the config's dropout before the logits
    n_points: int | None = None  # override the config's input size (the service crops what the card says)
    table_in_crop: bool | None = None  # override the config's: crops hold the support plane's points too
    gripper: str | None = None  # the gripper spec the shards were simulated with (None: the one they record)
    select: str = "acc"  # validation score for model selection / LR plateau / early stop: acc | auc | acc+auc
    threads: int | None = None
    resume: bool = True
    device: str = "auto"
    max_minutes: float | None = None
    max_steps: int | None = None
    bn_recal: int | None = None  # crops for precise BN before each validation (None: 1024 compact, 256 paper)
    cache_dir: str | None = None
    checkpoint: str | None = None  # default: <out>.ckpt beside the model file
    warm_start: str | None = None  # start from this model file's weights (warm_start_weights)
    progress: bool = True
    extra: dict = field(default_factory=dict)


def pick_device(name: str = "auto") -> torch.device:
    if name == "auto":
        return torch.device("cuda" if torch.cuda.is_available() else "cpu")
    return torch.device(name)


def augment(crops: torch.Tensor, jitter: float, gen: torch.Generator, mirror: float = 0.0) -> torch.Tensor:
    """Each crop's points in a fresh random order, plus clipped Gaussian jitter, and with
    probability ``mirror`` the y → −y mirror (:func:`mirror_y`) (float32)."""
    b, m, _ = crops.shape
    order = torch.rand(b, m, generator=gen).argsort(dim=1)
    crops = torch.gather(crops, 1, order.unsqueeze(-1).expand(-1, -1, 3))
    x = crops.float()
    if jitter > 0:
        x = x + (torch.randn(x.shape, generator=gen) * jitter).clamp_(-3 * jitter, 3 * jitter)
    if mirror > 0:
        flip = torch.rand(b, generator=gen) < mirror
        x = torch.where(flip[:, None, None], mirror_y(x), x)
    return x


@torch.no_grad()
def recalibrate_batch_norm(model, crops: np.ndarray, device, batch: int = 64) -> None:
    """Recompute every batch-norm layer's running statistics as exact averages over
    ``crops`` with the current weights ("precise BN").

    Why: with momentum 0.1 the running statistics trail the weights; early in training on
    a small dataset they lag so far that eval-mode predictions are near chance while the
    train-mode ones are 90 % right (measured on the test shard). Validation, early stopping
    and the saved model all use eval mode, so they get statistics that match their weights.
    """
    bns = [m for m in model.modules() if isinstance(m, torch.nn.modules.batchnorm._BatchNorm)]
    if not bns or len(crops) < 2:
        return
    saved = [m.momentum for m in bns]
    for m in bns:
        m.reset_running_stats()
        m.momentum = None  # cumulative average over the passes below
    model.train()
    for s in range(0, len(crops) - 1, batch):
        part = crops[s : s + batch]
        if len(part) >= 2:
            model(torch.from_numpy(part.astype(np.float32)).to(device))
    for m, mom in zip(bns, saved, strict=True):
        m.momentum = mom
    model.eval()


def _recal_crops(ds: CropDataset, idx: np.ndarray, n: int, rng: np.random.Generator) -> np.ndarray:
    pick = idx if len(idx) <= n else rng.choice(idx, n, replace=False)
    return ds.crops[np.sort(pick)]


def _batches(n: int, size: int, rng: np.random.Generator | None):
    order = rng.permutation(n) if rng is not None else np.arange(n)
    for s in range(0, n, size):
        yield order[s : s + size]


@torch.no_grad()
def _validate(model, ds: CropDataset, idx: np.ndarray, weights, device) -> tuple[float, float, float]:
    """(validation loss, label-weighted accuracy, mean per-type ROC-AUC) in eval mode."""
    model.eval()
    if len(idx) == 0:
        return float("nan"), float("nan"), float("nan")
    losses, correct, count, probs = [], 0.0, 0.0, []
    for b in _batches(len(idx), 256, None):
        sel = idx[b]
        x = torch.from_numpy(ds.crops[sel].astype(np.float32)).to(device)
        y = torch.from_numpy(ds.labels[sel].astype(np.int64)).to(device)
        logits = model(x)
        losses.append(summed_cross_entropy(logits, y, weights).item() * len(sel))
        ok = y >= 0
        correct += ((logits.argmax(-1) == y) & ok).sum().item()
        count += ok.sum().item()
        probs.append(torch.softmax(logits.float(), -1)[..., 1].cpu().numpy())
    p, labels = np.concatenate(probs), ds.labels[idx]
    aucs = [roc_auc(p[labels[:, t] >= 0, t], labels[labels[:, t] >= 0, t]) for t in range(labels.shape[1])]
    aucs = [a for a in aucs if not np.isnan(a)]
    return (
        float(np.sum(losses) / len(idx)),
        correct / max(count, 1),
        float(np.mean(aucs)) if aucs else float("nan"),
    )


def _selection_score(kind: str, acc: float, auc: float) -> float:
    if kind == "acc":
        return acc
    if kind == "auc":
        return auc
    if kind == "acc+auc":
        return acc + auc
    raise InputError(f"select must be acc, auc or acc+auc, got {kind!r}", field="select")


def _checkpoint_path(out: Path) -> Path:
    return out.with_name(out.name + ".ckpt")


def warm_start_weights(
    model: torch.nn.Module, path: str | Path, config: str, types: list[str], arch: str, seed: int
) -> dict:
    """Load a trained model file's weights into ``model`` (freshly built for this run) and
    return what the card records about it.

    Why: the crop a network sees is the cloud in the gripper frame and does not depend on
    the hand, so what a network learned about graspable shapes carries over when the hand's
    labels change (a new hand version) and the new labels are still few. The gripper hash may
    differ; the config, architecture and grasp types must not. From an ensemble, seed ``s``
    takes member ``s mod members``, so an ensemble of seeds 0, 1, 2 starts from its members."""
    from ..network import read_model_file
    from ..network.model import EnsembleNets

    path = Path(path)
    try:
        src, card = read_model_file(path)
    except (OSError, ValueError) as exc:
        raise InputError(f"--warm-start {path}: {exc}", field="warm_start") from None
    name = card["config"]["name"] if isinstance(card["config"], dict) else card["config"]
    if name != config or list(card["type_names"]) != list(types):
        raise InputError(
            f"--warm-start {path} is a {name!r} network for {', '.join(card['type_names'])}; "
            f"this run trains {config!r} for {', '.join(types)}",
            field="warm_start",
        )
    member = 0
    if isinstance(src, EnsembleNets):
        member = seed % len(src.nets)
        src = src.nets[member]
    elif card["arch"] != arch:
        raise InputError(f"--warm-start {path} is {card['arch']!r}, this run {arch!r}", field="warm_start")
    try:
        model.load_state_dict(src.state_dict())
    except RuntimeError as exc:  # same config name, other sizes (--n-points, --dropout …)
        raise InputError(
            f"--warm-start {path}: its network does not fit this run's ({exc})", field="warm_start"
        ) from None
    return {
        "file": path.name,
        "sha256": hashlib.sha256(path.read_bytes()).hexdigest()[:16],
        "member": member,
        "gripper_hash": card["gripper_hash"],
        "dataset_hash": card["dataset_hash"],
        "created": card.get("created"),
    }


def train(opts: TrainOptions) -> dict:
    """Train, write ``opts.out`` (model file) and ``<out>.json`` (metrics); returns the card."""
    threads = opts.threads or os.cpu_count() or 1
    torch.set_num_threads(threads)
    device = pick_device(opts.device)
    try:
        spec = load_gripper(opts.gripper) if opts.gripper else None
    except GripperSpecError as exc:
        raise InputError(str(exc), field="gripper") from None
    cfg = _network_config(opts)
    ds, types, split, spec = _training_data(opts, cfg, spec)
    model, warm = _build_model(opts, cfg, types, device)
    lr, optim, sched = _optimiser(opts, model)
    weights = (
        class_weights_from_labels(torch.from_numpy(ds.labels[split.train])).to(device)
        if opts.balance
        else None
    )
    run = _Run(opts, ds, split, model, optim, sched, weights, device, _prepare_checkpoint(opts))
    _resume(run)
    stop_reason = _fit(run)
    model = _best_model_on_cpu(run)
    extra = _card_extra(run, model, cfg, lr, threads, warm, stop_reason)
    common = {
        "type_names": list(types),
        "gripper_name": spec.name,
        "gripper_hash": spec.hash,
        "dataset_hash": ds.hash,
    }
    return _write_model(Path(opts.out), model, ds, split, common, extra)


@dataclass
class _Run:
    """What a training run carries from epoch to epoch, and into its checkpoint."""

    opts: TrainOptions
    ds: CropDataset
    split: Split
    model: torch.nn.Module
    optim: torch.optim.Optimizer
    sched: torch.optim.lr_scheduler.ReduceLROnPlateau
    weights: torch.Tensor | None  # class weights (--balance) or None
    device: torch.device
    ckpt_path: Path
    state: dict = field(
        default_factory=lambda: {
            "epoch": 0,
            "best_val": -float("inf"),
            "best_epoch": 0,
            "bad": 0,
            "history": [],
            "steps": 0,
        }
    )
    best_state: dict | None = None  # the best epoch's weights so far


def _network_config(opts: TrainOptions):
    """The named network config with this run's dropout and input-size overrides."""
    cfg = resolve_config(opts.config)
    if opts.dropout is not None:
        cfg = dataclasses.replace(cfg, dropout=opts.dropout)
    if opts.n_points is not None:
        cfg = dataclasses.replace(cfg, n_points=opts.n_points)
    if opts.table_in_crop is not None:
        cfg = dataclasses.replace(cfg, table_in_crop=opts.table_in_crop)
    return cfg


def _training_data(opts: TrainOptions, cfg, spec) -> tuple[CropDataset, list[str], Split, GripperSpec]:
    """(dataset, grasp types, split, gripper spec): the shards' crops, refused when simulated
    for another gripper than ``spec``; with ``spec`` None, the bundled spec the shards record
    (the default hand for shards that record none)."""
    ds = load_dataset(
        opts.data,
        cfg.n_points,
        cache_dir=opts.cache_dir,
        progress=opts.progress,
        table_in_crop=cfg.table_in_crop,
    )
    if spec is None:
        spec = (bundled_gripper(ds.gripper_hash) if ds.gripper_hash else None) or load_gripper()
    if ds.gripper_hash and ds.gripper_hash != spec.hash:
        raise InputError(
            f"the shards in {opts.data} were simulated for gripper hash {ds.gripper_hash}, "
            f"this code's spec {spec.name!r} has {spec.hash}",
            field="data",
        )
    types = opts.types or ds.type_names
    ds = ds.select_types(types)
    split = make_split(ds, opts.split, opts.seed)
    if len(split.train) == 0:
        raise InputError("no training candidates after the split", field="data")
    return ds, types, split, spec


def _build_model(opts: TrainOptions, cfg, types: list[str], device) -> tuple[torch.nn.Module, dict | None]:
    """(model on ``device``, warm-start record or None): built from the seeded torch RNG, so a seed fixes it."""
    torch.manual_seed(opts.seed)
    model = build_model(cfg, len(types), opts.arch)
    warm = (
        warm_start_weights(model, opts.warm_start, opts.config, types, opts.arch, opts.seed)
        if opts.warm_start
        else None
    )
    return model.to(device), warm


def _optimiser(opts: TrainOptions, model: torch.nn.Module):
    """(learning rate, AdamW, LR halving on a validation plateau); the default LR is per config."""
    lr = opts.lr or (1e-3 if opts.config == "compact" else 3e-4)
    optim = torch.optim.AdamW(model.parameters(), lr=lr, weight_decay=opts.weight_decay)
    sched = torch.optim.lr_scheduler.ReduceLROnPlateau(optim, mode="max", factor=0.5, patience=3)
    return lr, optim, sched


def _prepare_checkpoint(opts: TrainOptions) -> Path:
    """The checkpoint's path (default ``<out>.ckpt``), its folder created."""
    ckpt_path = Path(opts.checkpoint) if opts.checkpoint else _checkpoint_path(Path(opts.out))
    ckpt_path.parent.mkdir(parents=True, exist_ok=True)
    return ckpt_path


def _resume(run: _Run) -> None:
    """Continue from the checkpoint when there is one of this dataset and config (weights, optimiser, RNG)."""
    if not (run.opts.resume and run.ckpt_path.is_file()):
        return
    ck = torch.load(run.ckpt_path, map_location=run.device, weights_only=False)
    same_crops = ck["options"].get("table_in_crop") == run.opts.table_in_crop
    if ck["dataset_hash"] == run.ds.hash and ck["options"]["config"] == run.opts.config and same_crops:
        run.model.load_state_dict(ck["model"])
        run.optim.load_state_dict(ck["optim"])
        run.sched.load_state_dict(ck["sched"])
        run.state, run.best_state = ck["state"], ck["best_model"]
        torch.set_rng_state(ck["torch_rng"])
        print(f"resumed {run.ckpt_path} at epoch {run.state['epoch']}")


def _fit(run: _Run) -> str:
    """Epochs of training, validation and a checkpoint until a stop; returns why it stopped."""
    opts, state = run.opts, run.state
    n_recal = opts.bn_recal or (1024 if opts.config == "compact" else 256)
    # seeded per epoch, so a resumed run draws what an uninterrupted one would have
    rng = np.random.default_rng(opts.seed + 1000 * state["epoch"])
    gen = torch.Generator().manual_seed(opts.seed + 1000 * state["epoch"])
    start = time.monotonic()
    while state["epoch"] < opts.epochs:
        run_loss = _train_epoch(run, rng, gen)
        recalibrate_batch_norm(run.model, _recal_crops(run.ds, run.split.train, n_recal, rng), run.device)
        _validate_epoch(run, run_loss)
        _save_checkpoint(run)
        stop_reason = _stop_reason(opts, state, start)
        if stop_reason:
            return stop_reason
    return "epochs"


def _train_epoch(run: _Run, rng: np.random.Generator, gen: torch.Generator) -> float:
    """One pass over the shuffled, augmented training crops (or up to the step budget); returns the running loss."""
    opts, ds, state = run.opts, run.ds, run.state
    run.model.train()
    bar = tqdm(
        list(_batches(len(run.split.train), opts.batch_size, rng)),
        desc=f"epoch {state['epoch'] + 1}/{opts.epochs}",
        disable=not opts.progress,
        leave=False,
    )
    run_loss, run_acc = 0.0, 0.0
    for i, b in enumerate(bar):
        sel = run.split.train[b]
        if len(sel) < 2:
            continue  # batch norm needs two examples
        x = augment(torch.from_numpy(ds.crops[sel]), opts.jitter, gen, opts.mirror).to(run.device)
        y = torch.from_numpy(ds.labels[sel].astype(np.int64)).to(run.device)
        logits = run.model(x)
        loss = summed_cross_entropy(logits, y, run.weights)
        run.optim.zero_grad(set_to_none=True)
        loss.backward()
        run.optim.step()
        state["steps"] += 1
        ok = y >= 0
        acc = (((logits.argmax(-1) == y) & ok).sum() / ok.sum().clamp(min=1)).item()
        run_loss, run_acc = 0.9 * run_loss + 0.1 * loss.item(), 0.9 * run_acc + 0.1 * acc
        if i % 5 == 0:
            bar.set_postfix(
                loss=f"{run_loss / (1 - 0.9 ** (i + 1)):.3f}", acc=f"{run_acc / (1 - 0.9 ** (i + 1)):.3f}"
            )
        if opts.max_steps and state["steps"] >= opts.max_steps:
            break
    return run_loss


def _validate_epoch(run: _Run, run_loss: float) -> None:
    """Score the epoch on the validation set, record it, step the LR schedule and keep the best weights."""
    opts, state = run.opts, run.state
    val_loss, val_acc, val_auc = _validate(run.model, run.ds, run.split.val, run.weights, run.device)
    score = _selection_score(opts.select, val_acc, val_auc)
    state["epoch"] += 1
    state["history"].append(
        {
            "epoch": state["epoch"],
            "train_loss": run_loss,
            "val_loss": val_loss,
            "val_acc": val_acc,
            "val_auc": val_auc,
        }
    )
    # model selection on validation accuracy, not loss: on our small data the loss rises
    # (over-confidence) for epochs while accuracy still improves (measured: best loss
    # at epoch 2, best accuracy at epoch 7)
    if not np.isnan(score):
        run.sched.step(score)
    if np.isnan(score) or score > state["best_val"]:
        state["best_val"], state["best_epoch"], state["bad"] = score, state["epoch"], 0
        run.best_state = {k: v.detach().clone() for k, v in run.model.state_dict().items()}
    else:
        state["bad"] += 1
    if opts.progress:
        tqdm.write(
            f"epoch {state['epoch']}: val loss {val_loss:.4f} acc {val_acc:.3f} AUC {val_auc:.3f} "
            f"(best epoch {state['best_epoch']})"
        )


def _save_checkpoint(run: _Run) -> None:
    """Write everything a resume needs, atomically: a kill mid-save must leave the last checkpoint."""
    with atomic.atomic_open(run.ckpt_path) as fh:
        torch.save(
            {
                "model": run.model.state_dict(),
                "optim": run.optim.state_dict(),
                "sched": run.sched.state_dict(),
                "state": run.state,
                "best_model": run.best_state,
                "torch_rng": torch.get_rng_state(),
                "dataset_hash": run.ds.hash,
                "options": asdict(run.opts),
            },
            fh,
        )


def _stop_reason(opts: TrainOptions, state: dict, start: float) -> str | None:
    """Why training stops after this epoch (early stop, time or step budget), or None to go on."""
    if state["bad"] >= opts.patience:
        return "early stop"
    if opts.max_minutes and (time.monotonic() - start) / 60 > opts.max_minutes:
        return "time budget"
    if opts.max_steps and state["steps"] >= opts.max_steps:
        return "step budget"
    return None


def _best_model_on_cpu(run: _Run) -> torch.nn.Module:
    """The model with the best epoch's weights, on the CPU in eval mode: what ships."""
    if run.best_state is not None:
        run.model.load_state_dict(run.best_state)
    return run.model.cpu().eval()


def _card_extra(run: _Run, model, cfg, lr: float, threads: int, warm: dict | None, stop_reason: str) -> dict:
    """What the model card records about this run besides the network: data, recipe, history."""
    opts, ds, state, weights = run.opts, run.ds, run.state, run.weights
    return {
        "split": run.split.describe(),
        "shards": ds.shards,
        "arch_params": count_parameters(model),
        "trained_epochs": state["epoch"],
        "best_epoch": state["best_epoch"],
        "steps": state["steps"],
        "stop_reason": stop_reason,
        "training": {
            "lr": lr,
            "batch_size": opts.batch_size,
            "jitter_m": opts.jitter,
            "seed": opts.seed,
            "mirror": opts.mirror,
            "select": opts.select,
            "weight_decay": opts.weight_decay,
            "dropout": cfg.dropout,
            "class_weights": weights.cpu().tolist() if weights is not None else None,
            "threads": threads,
            "device": str(run.device),
        },
        "excluded": ds.excluded,
        "inference": {"mirror_average": opts.mirror_average},
        "history": state["history"],
        **({"warm_start": warm} if warm else {}),
        **opts.extra,
    }


def _write_model(out: Path, model, ds: CropDataset, split: Split, common: dict, extra: dict) -> dict:
    """Save the model file, then again with the test metrics of the saved file, and ``<out>.json``; returns the card."""
    save_model(out, model, **common, extra=extra)
    # metrics from the saved (fp16) file, so the card describes exactly what ships
    metrics = test_metrics(out, ds, split)
    card = save_model(out, model, **common, metrics={split.kind: metrics}, extra=extra)
    write_json(out.with_suffix(".json"), summary(card))
    return card


def test_metrics(model_path: Path, ds: CropDataset, split: Split) -> dict:
    scorer = load_model(model_path, bf16=False)
    m = evaluate_scorer(scorer, ds.crops[split.test], ds.labels[split.test], scorer.type_names)
    m["split"] = split.describe()
    return m


def summary(card: dict) -> dict:
    """The ``models/<name>.json`` figures: per split avg_acc, avg_precision, avg_f1, per-type
    acc and auc, majority_acc; plus params, trained_epochs, dataset_hash."""
    out = {
        "config": card["config"]["name"],
        "arch": card["arch"],
        "type_names": card["type_names"],
        "params": card["params"],
        "trained_epochs": card.get("trained_epochs"),
        "dataset_hash": card["dataset_hash"],
        "gripper_hash": card["gripper_hash"],
        "n_points": card["n_points"],
        "version": card["version"],
        "splits": {},
    }
    for kind, m in card.get("metrics", {}).items():
        out["splits"][kind] = {
            "n_test": m["n"],
            "avg_acc": m["avg_acc"],
            "avg_precision": m["avg_precision"],
            "avg_f1": m["avg_f1"],
            "avg_auc": m["avg_auc"],
            "majority_acc": m["majority_acc"],
            "types": {
                t: {"acc": v["acc"], "auc": v["auc"], "majority_acc": v["majority_acc"]}
                for t, v in m["types"].items()
            },
            "test_objects": m.get("split", {}).get("test_objects", []),
        }
    return out
