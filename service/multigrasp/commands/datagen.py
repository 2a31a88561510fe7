"""``multigrasp datagen``: label grasp candidates in PyBullet and write dataset shards.

Resumable: rerunning the same command makes only the shards that are missing (shard i is a
pure function of ``--seed`` and i). ``--card`` writes the dataset card (``data/dataset.json``
and ``data/README.md``) from the shards instead of generating.
"""

from __future__ import annotations

import argparse
import json
import os
import signal
import sys
from pathlib import Path

from multigrasp.gripper import DEFAULT_GRIPPER


def configure(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--out", default="data/shards", help="shard directory")
    parser.add_argument("--workers", type=int, default=1, help="local worker processes (0 = in this process)")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument(
        "--shards", type=int, default=100, help="total shards wanted (existing ones are kept)"
    )
    parser.add_argument("--candidates-per-shard", type=int, default=64)
    parser.add_argument("--max-samples-per-shard", type=int, default=60)
    parser.add_argument("--max-points", type=int, default=3000, help="stored cloud points per sample")
    parser.add_argument("--objects", choices=["all", "train", "test"], default="all")
    parser.add_argument("--gripper", default=DEFAULT_GRIPPER, help="gripper spec name or .toml path")
    parser.add_argument(
        "--trial",
        choices=["fast", "fast-150"],
        default="fast",
        help="trial settings (multigrasp.sim.world.TRIALS): fast = the converged-agreeing "
        "300-iteration trial; fast-150 = the older one of data/fast-150 (the shipped models' data)",
    )
    parser.add_argument(
        "--no-placement",
        action="store_true",
        help="label GEN's frames at the fixed palm offsets (how data/shards was made) instead of "
        "the service's finger placement along the approach",
    )
    parser.add_argument(
        "--flat-fraction",
        type=float,
        default=0.25,
        help="share of objects dropped lying flat (0 for data/shards); the rest half upright, half at random",
    )
    parser.add_argument(
        "--ray", metavar="ADDRESS", help="run the shard tasks on a Ray cluster ('local' starts one)"
    )
    parser.add_argument("--card", action="store_true", help="write the dataset card from --out and exit")
    parser.add_argument("--card-json", default="data/dataset.json")
    parser.add_argument("--card-readme", default="data/README.md")
    parser.add_argument(
        "--card-strength",
        default="bench/results/hand_strength.json",
        help="bench/hand_strength.py results shown on the card (skipped if missing)",
    )
    parser.add_argument("--quiet", action="store_true", help="no progress bar")


def _interrupt(signum, frame) -> None:
    raise KeyboardInterrupt


def main(args: argparse.Namespace) -> int:
    os.environ.setdefault("OMP_NUM_THREADS", "1")
    from multigrasp.errors import InputError
    from multigrasp.sim.card import write_card
    from multigrasp.sim.datagen import DatagenConfig, run, trial_overrides

    log = lambda msg: print(msg, file=sys.stderr, flush=True)
    try:
        if args.card:
            card = write_card(args.out, args.card_json, args.card_readme, args.card_strength)
            print(
                json.dumps(
                    {
                        k: card[k]
                        for k in (
                            "shards",
                            "candidates",
                            "attempts",
                            "train_objects",
                            "test_objects",
                            "positive_rate",
                            "type_disagreement",
                        )
                    },
                    indent=2,
                )
            )
            return 0
        Path(args.out).mkdir(parents=True, exist_ok=True)
        cfg = DatagenConfig(
            out=args.out,
            seed=args.seed,
            shards=args.shards,
            candidates_per_shard=args.candidates_per_shard,
            max_samples_per_shard=args.max_samples_per_shard,
            max_points=args.max_points,
            objects=args.objects,
            gripper=args.gripper,
            placement=not args.no_placement,
            flat_fraction=args.flat_fraction,
            sim=trial_overrides(args.trial),
        )
        signal.signal(signal.SIGTERM, _interrupt)  # `kill PID` stops as promptly as Ctrl-C
        totals = run(cfg, workers=args.workers, ray_address=args.ray, progress=not args.quiet, log=log)
    except InputError as exc:
        log(f"error: {exc}")
        return 2
    except KeyboardInterrupt:
        n = len(list(Path(args.out).glob("shard-*.npz")))
        log(
            f"interrupted: {n} shards in {args.out} are whole and kept (writes are atomic); the shards "
            "being made were dropped. Run the same command again to resume."
        )
        return 130
    log(json.dumps(totals))
    return 1 if totals["failed_shards"] else 0
