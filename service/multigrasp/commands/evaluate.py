"""``multigrasp evaluate``: Table I for one or more model files (e.g. COMBINED and SEPARATE).

Each model is scored on the test set of the split it was trained with (rebuilt from its card:
same shards, same seed; with ``--all-shards``, every shard of ``--data``, for object-split models
trained on fewer shards). Prints a markdown table and writes it with the full figures to
``--out`` (``.md`` and ``.json``).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path


def configure(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("models", nargs="+", help="model files (.pt)")
    parser.add_argument(
        "--split",
        choices=["random", "object"],
        help="the split to report; a model trained on another split is refused",
    )
    parser.add_argument("--data", default="data/shards", help="shard folder the models were trained on")
    parser.add_argument("--out", help="write OUT.md and OUT.json (default: beside the first model)")
    parser.add_argument(
        "--all-shards",
        action="store_true",
        help="score every shard in --data, not only those each model was trained on: models trained "
        "on less data are then scored on the same test candidates (object split only)",
    )


def main(args: argparse.Namespace) -> int:
    from multigrasp.errors import InputError
    from multigrasp.network import ModelFileError
    from multigrasp.train.evaluate import evaluate_model_file, markdown_table, write_json

    rows, results = [], {}
    for path in args.models:
        try:
            res = evaluate_model_file(path, args.data, args.split, all_shards=args.all_shards)
        except (InputError, ModelFileError) as exc:
            print(f"multigrasp evaluate: {exc}", file=sys.stderr)
            return 2
        from multigrasp.network import read_model_file

        _, card = read_model_file(path)
        label = f"{Path(path).stem} ({card['arch'].upper()}, {card['config']['name']}, {card['params'] / 1e6:.2f}M)"
        if args.all_shards and res["shards"]["trained_on"] != res["shards"]["scored"]:
            label += f" [trained on {res['shards']['trained_on']} of these {res['shards']['scored']} shards]"
        elif not res["same_data_as_training"]:
            label += " [data changed since training]"
        rows.append((label, res))
        results[path] = {
            "card": {
                k: card.get(k)
                for k in ("config", "arch", "params", "type_names", "trained_epochs", "dataset_hash")
            },
            **res,
        }
    types = rows[0][1]["types"].keys()
    split = rows[0][1]["split"]
    md = (
        f"Test split: {split['kind']} (seed {split['seed']}, {split['n_test']} candidates; {split['source']})\n\n"
        + markdown_table(rows, list(types))
    )
    print(md)
    out = (
        Path(args.out)
        if args.out
        else Path(args.models[0]).with_name(Path(args.models[0]).stem + f"-eval-{split['kind']}")
    )
    out.with_suffix(".md").write_text(md + "\n")
    write_json(out.with_suffix(".json"), results)
    print(f"\nwrote {out.with_suffix('.md')} and {out.with_suffix('.json')}")
    return 0
