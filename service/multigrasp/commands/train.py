"""``multigrasp train``: train a grasp-type network on the simulation shards.

Writes the model file (``--out``), a resumable checkpoint beside it (``<out>.ckpt``, one per
epoch; rerunning the same command resumes) and ``<out stem>.json`` with the test metrics of
the split it was trained for.
"""

from __future__ import annotations

import argparse
import os
import sys


def configure(parser: argparse.ArgumentParser) -> None:
    # recipe options default to None = TrainOptions' defaults (no torch import at CLI start-up)
    parser.add_argument("--config", choices=["compact", "paper"], default="compact", help="network size")
    parser.add_argument(
        "--arch",
        choices=["combined", "separate"],
        default="combined",
        help="one network for all types (the paper's) or one per type (baseline)",
    )
    parser.add_argument(
        "--split",
        choices=["random", "object"],
        default="object",
        help="hold out 15%% of candidates (random) or all candidates of the test objects",
    )
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--data", default="data/shards", help="shard folder or one shard file")
    parser.add_argument("--out", default="models/model.pt")
    parser.add_argument("--types", help="comma-separated grasp types (2Type: basic_power,basic_precision)")
    parser.add_argument("--epochs", type=int, help="default 100 (10 with --init)")
    parser.add_argument("--batch-size", type=int, help="default 32 (16 with --init)")
    parser.add_argument("--lr", type=float, help="Adam learning rate (default 1e-3 compact, 3e-4 paper)")
    parser.add_argument(
        "--patience", type=int, default=8, help="early stop after this many epochs without gain"
    )
    parser.add_argument(
        "--mirror",
        type=float,
        help="probability of the y → −y mirror of a training crop (label-preserving: the hand is "
        "symmetric about its x–z plane; default 0.5); 0 turns it off",
    )
    parser.add_argument("--weight-decay", type=float, help="AdamW weight decay (default 0)")
    parser.add_argument(
        "--balance",
        action="store_true",
        help="per-type class weights (rarer class up-weighted; default off: it costs accuracy)",
    )
    parser.add_argument("--dropout", type=float, help="dropout before the logits (default: the config's)")
    parser.add_argument(
        "--select",
        choices=["acc", "auc", "acc+auc"],
        help="validation score for keeping the best epoch, LR plateaus and early stop",
    )
    parser.add_argument("--n-points", type=int, help="input points per crop (default: the config's)")
    parser.add_argument(
        "--table-in-crop",
        action="store_true",
        default=None,
        help="crops hold the support plane's points too (the service then crops its table's inliers "
        "for this model); shards without stored table points get them synthesized from the plane "
        "and each sample's cameras (multigrasp.train.table_synth)",
    )
    parser.add_argument(
        "--gripper",
        help="gripper spec name or .toml path the shards were simulated with (default: the bundled spec whose hash the shards record)",
    )
    parser.add_argument("--threads", type=int, help="torch CPU threads (default: every core)")
    parser.add_argument("--max-minutes", type=float, help="stop (and save the best epoch) after this long")
    parser.add_argument("--no-resume", action="store_true", help="ignore an existing checkpoint")
    parser.add_argument("--checkpoint", help="checkpoint file (default: OUT.ckpt beside the model)")
    parser.add_argument("--device", default="auto", help="auto (CUDA when present), cpu or cuda")
    parser.add_argument(
        "--warm-start",
        metavar="MODEL",
        help="start from this model file's weights instead of random ones (same config and types; "
        "an ensemble gives member SEED mod members; the gripper may differ: a model of an "
        "earlier hand version carries over what it learned from crops) and train as usual",
    )
    parser.add_argument(
        "--init",
        help="fine-tune this model file instead of training from scratch (e.g. on "
        "`multigrasp outcomes export` output: --init models/default.pt --data DIR; default 10 epochs, "
        "lr 1e-4, batch 16, batch-norm frozen)",
    )


def main(args: argparse.Namespace) -> int:
    os.environ.setdefault("OMP_WAIT_POLICY", "PASSIVE")
    from multigrasp.errors import InputError

    if args.init:
        return _finetune(args)
    from multigrasp.train.trainer import TrainOptions, train

    recipe = {
        "mirror": args.mirror,
        "weight_decay": args.weight_decay,
        "dropout": args.dropout,
        "select": args.select,
        "n_points": args.n_points,
        "table_in_crop": args.table_in_crop,
        "gripper": args.gripper,
    }
    opts = TrainOptions(
        **{k: v for k, v in recipe.items() if v is not None},
        balance=args.balance,
        config=args.config,
        arch=args.arch,
        split=args.split,
        seed=args.seed,
        data=args.data,
        out=args.out,
        types=[t.strip() for t in args.types.split(",")] if args.types else None,
        epochs=100 if args.epochs is None else args.epochs,
        batch_size=args.batch_size or 32,
        lr=args.lr,
        patience=args.patience,
        threads=args.threads,
        resume=not args.no_resume,
        device=args.device,
        max_minutes=args.max_minutes,
        checkpoint=args.checkpoint,
        warm_start=args.warm_start,
    )
    try:
        card = train(opts)
    except InputError as exc:
        print(f"multigrasp train: {exc}", file=sys.stderr)
        return 2
    m = card["metrics"][args.split]
    print(
        f"wrote {args.out}: {card['params']:,} parameters, {card['trained_epochs']} epochs "
        f"({card['stop_reason']}); {args.split} split test: avg acc {m['avg_acc']:.3f}, "
        f"avg AUC {m['avg_auc']:.3f}, majority {m['majority_acc']:.3f} (n={m['n']})"
    )
    return 0


def _finetune(args: argparse.Namespace) -> int:
    """``--init``: fine-tune a model file on ``--data`` (outcome examples or shards)."""
    from multigrasp.errors import InputError
    from multigrasp.train.finetune import FinetuneOptions, finetune

    out = args.out if args.out != "models/model.pt" else "models/finetuned.pt"
    opts = FinetuneOptions(
        init=args.init,
        data=args.data,
        out=out,
        epochs=10 if args.epochs is None else args.epochs,
        lr=args.lr or 1e-4,
        batch_size=args.batch_size or 16,
        seed=args.seed,
        threads=args.threads,
        **({"mirror": args.mirror} if args.mirror is not None else {}),
        **({"weight_decay": args.weight_decay} if args.weight_decay is not None else {}),
    )
    try:
        card = finetune(opts)
    except InputError as exc:
        print(f"multigrasp train: {exc}", file=sys.stderr)
        return 2
    ft = card["finetune"]
    print(
        f"wrote {out}: fine-tuned {card['finetuned_from']['file']} on {ft['examples']} outcomes of "
        f"{ft['requests']} requests ({args.data}), {len(ft['history'])} epochs"
    )
    hold = ft.get("holdout") or {}
    if hold.get("base") and hold.get("finetuned") and "brier" in hold["base"]:
        print(
            f"held-out outcomes ({hold['base']['n']}): Brier {hold['base']['brier']:.3f} → "
            f"{hold['finetuned']['brier']:.3f}, accuracy {hold['base']['accuracy']:.3f} → "
            f"{hold['finetuned']['accuracy']:.3f}"
        )
    return 0
