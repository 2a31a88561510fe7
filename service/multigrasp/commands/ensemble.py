"""``multigrasp ensemble M1.pt M2.pt … --out E.pt``: one model file that averages trained
COMBINED models (e.g. the three seeds of Table I), with its own test metrics."""

from __future__ import annotations

import argparse
import sys


def configure(parser: argparse.ArgumentParser) -> None:
    parser.add_argument(
        "models", nargs="+", help="COMBINED model files trained alike (same data, split kind)"
    )
    parser.add_argument("--out", required=True, help="the ensemble model file to write (and OUT.json)")
    parser.add_argument("--data", default="data/shards", help="shard folder the models were trained on")


def main(args: argparse.Namespace) -> int:
    from multigrasp.errors import InputError
    from multigrasp.network import ModelFileError
    from multigrasp.train.ensemble import merge

    try:
        card = merge(args.models, args.out, args.data)
    except (InputError, ModelFileError) as exc:
        print(f"multigrasp ensemble: {exc}", file=sys.stderr)
        return 2
    (kind,) = card["metrics"]
    m = card["metrics"][kind]
    print(
        f"wrote {args.out}: {len(args.models)} members, {card['params']:,} parameters; {kind} split test: "
        f"avg acc {m['avg_acc']:.3f}, avg AUC {m['avg_auc']:.3f}, majority {m['majority_acc']:.3f} (n={m['n']})"
    )
    for member in card["ensemble_of"]:
        mm = member["metrics"].get(kind, {})
        print(
            f"  {member['file']} (seed {member['seed']}): avg acc {mm.get('avg_acc', float('nan')):.3f}, "
            f"avg AUC {mm.get('avg_auc', float('nan')):.3f}"
        )
    return 0
