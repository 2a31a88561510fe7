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
    parser.add_argument("--arch", choices=["combined", "separate"], default="combined",
                        help="one network for all types (the paper's) or one per type (baseline)")
    parser.add_argument("--split", choices=["random", "object"], default="object",
                        help="hold out 15%% of candidates (random) or all candidates of the test objects")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--data", default="data/shards", help="shard folder or one shard file")
    parser.add_argument("--out", default="models/model.pt")
    parser.add_argument("--types", help="comma-separated grasp types (2Type: basic_power,basic_precision)")
    parser.add_argument("--epochs", type=int, default=100)
    parser.add_argument("--batch-size", type=int, default=32)
    parser.add_argument("--lr", type=float, help="Adam learning rate (default 1e-3 compact, 3e-4 paper)")
    parser.add_argument("--patience", type=int, default=8, help="early stop after this many epochs without gain")
    parser.add_argument("--mirror", type=float,
                        help="probability of the y → −y mirror of a training crop (label-preserving: the hand is "
                             "symmetric about its x–z plane; default 0.5); 0 turns it off")
    parser.add_argument("--weight-decay", type=float, help="AdamW weight decay (default 0)")
    parser.add_argument("--balance", action="store_true",
                        help="per-type class weights (rarer class up-weighted; default off: it costs accuracy)")
    parser.add_argument("--dropout", type=float, help="dropout before the logits (default: the config's)")
    parser.add_argument("--select", choices=["acc", "auc", "acc+auc"],
                        help="validation score for keeping the best epoch, LR plateaus and early stop")
    parser.add_argument("--n-points", type=int, help="input points per crop (default: the config's)")
    parser.add_argument("--threads", type=int, help="torch CPU threads (default: every core)")
    parser.add_argument("--max-minutes", type=float, help="stop (and save the best epoch) after this long")
    parser.add_argument("--no-resume", action="store_true", help="ignore an existing checkpoint")
    parser.add_argument("--checkpoint", help="checkpoint file (default: OUT.ckpt beside the model)")
    parser.add_argument("--device", default="auto", help="auto (CUDA when present), cpu or cuda")


def main(args: argparse.Namespace) -> int:
    os.environ.setdefault("OMP_WAIT_POLICY", "PASSIVE")
    from multigrasp.errors import InputError
    from multigrasp.train.trainer import TrainOptions, train

    recipe = {"mirror": args.mirror, "weight_decay": args.weight_decay, "dropout": args.dropout, "select": args.select,
              "n_points": args.n_points}
    opts = TrainOptions(
        **{k: v for k, v in recipe.items() if v is not None},
        balance=args.balance,
        config=args.config, arch=args.arch, split=args.split, seed=args.seed, data=args.data, out=args.out,
        types=[t.strip() for t in args.types.split(",")] if args.types else None, epochs=args.epochs,
        batch_size=args.batch_size, lr=args.lr, patience=args.patience, threads=args.threads,
        resume=not args.no_resume, device=args.device, max_minutes=args.max_minutes, checkpoint=args.checkpoint,
    )
    try:
        card = train(opts)
    except InputError as exc:
        print(f"multigrasp train: {exc}", file=sys.stderr)
        return 2
    m = card["metrics"][args.split]
    print(f"wrote {args.out}: {card['params']:,} parameters, {card['trained_epochs']} epochs "
          f"({card['stop_reason']}); {args.split} split test: avg acc {m['avg_acc']:.3f}, "
          f"avg AUC {m['avg_auc']:.3f}, majority {m['majority_acc']:.3f} (n={m['n']})")
    return 0
