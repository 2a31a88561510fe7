"""``multigrasp clear-table``: the paper's Table II protocol in simulation, through the service.

Examples::

    # services already running, one per system model
    multigrasp clear-table --url 5type=http://127.0.0.1:8000 --url 2type=http://127.0.0.1:8001 \\
        --url 1type=http://127.0.0.1:8002 --trials 10 --seed 0 --out runs/clear/seed0
    # one service for every system (ablations masked to their types: say so when reporting)
    multigrasp clear-table --url http://127.0.0.1:8000 --trials 2 --out runs/clear/masked
    # start a local service per model file
    multigrasp clear-table --model 5type=models/default.pt --model 2type=models/2type.pt --trials 2
    # the two options beyond the paper on the same trials (one 5-type service), two seeds × 10
    multigrasp clear-table --url http://127.0.0.1:8000 --systems 5type,5type+history,5type+segments \
        --seeds 0,1 --trials 10 --out runs/clear/extras
    # 1 trial, 3 objects, one system: a smoke test of the whole path
    multigrasp clear-table --url http://127.0.0.1:8000 --smoke --out /tmp/clear-smoke

A run resumes: trials already written under ``OUT/trials`` with the same settings are kept.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from multigrasp.errors import InputError


def _pairs(values: list[str] | None, systems: list[str], what: str) -> dict[str, str]:
    """``SYSTEM=VALUE`` items (or one bare VALUE for every system) → system → value."""
    from multigrasp.sim.clearing.runner import SYSTEMS

    out: dict[str, str] = {}
    for item in values or []:
        if "=" in item and item.split("=", 1)[0] in SYSTEMS:
            system, value = item.split("=", 1)
            out[system] = value
        else:
            for s in systems:
                out.setdefault(s, item)
    return out


def configure(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--url", action="append", help="service URL for every system, or SYSTEM=URL (repeat)")
    parser.add_argument(
        "--model",
        action="append",
        help="start a local service: model file for every system, or SYSTEM=PATH (repeat)",
    )
    parser.add_argument(
        "--systems",
        default="5type,2type,1type",
        help="comma-separated: 5type,2type,1type and, beyond the paper, 5type+history,5type+segments",
    )
    parser.add_argument("--trials", type=int, default=10, help="trials per seed and system")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument(
        "--seeds", help="comma-separated seeds, each with --trials trials, pooled (OUT/seed{S})"
    )
    parser.add_argument("--out", default="runs/clear/default")
    parser.add_argument("--workers", type=int, default=1, help="trials in parallel processes")
    parser.add_argument("--large", type=int, default=3, help="large upright objects per scene")
    parser.add_argument("--pile", type=int, default=10, help="small/medium objects in the pile")
    parser.add_argument("--candidates", type=int, default=400, help="k of the first generation round")
    parser.add_argument("--max-attempts", type=int, default=60, help="safety cap per trial (reported if hit)")
    parser.add_argument("--api-key", help="bearer key of the service(s)")
    parser.add_argument(
        "--report-outcomes",
        action="store_true",
        help="report every executed grasp's outcome to the service (--url of a service started "
        "with MULTIGRASP_OUTCOMES=true)",
    )
    parser.add_argument(
        "--smoke",
        action="store_true",
        help="1 trial, 1 large + 2 pile objects, first system only, at most 15 attempts: checks the whole path",
    )
    parser.add_argument("--no-progress", action="store_true")


def main(args: argparse.Namespace) -> int:
    from multigrasp.sim.clearing import report
    from multigrasp.sim.clearing.runner import ClearConfig, run_meta, run_seeds
    from multigrasp.sim.clearing.servers import serving

    systems = [s.strip() for s in args.systems.split(",") if s.strip()]
    try:
        seeds = [int(v) for v in args.seeds.split(",") if v.strip()] if args.seeds else [args.seed]
    except ValueError:
        print(
            f"multigrasp clear-table: --seeds takes comma-separated integers, got {args.seeds!r}",
            file=sys.stderr,
        )
        return 2
    if args.smoke:
        systems, args.trials, args.large, args.pile = systems[:1], 1, 1, 2
        args.max_attempts = min(args.max_attempts, 15)
    urls = _pairs(args.url, systems, "url")
    models = _pairs(args.model, systems, "model")
    if urls and models:
        print("multigrasp clear-table: give --url or --model, not both", file=sys.stderr)
        return 2
    for path in models.values():
        if not Path(path).is_file():
            print(f"multigrasp clear-table: model file {path} does not exist", file=sys.stderr)
            return 2
    cfg = ClearConfig(
        urls=urls,
        out=args.out,
        systems=systems,
        trials=args.trials,
        seed=seeds[0],
        n_large=args.large,
        n_pile=args.pile,
        k=args.candidates,
        max_attempts=args.max_attempts,
        workers=args.workers,
        api_key=args.api_key,
        report_outcomes=args.report_outcomes,
    )
    try:
        if models:
            with serving(models, Path(args.out) / "logs") as served:
                cfg.urls = served
                results = run_seeds(cfg, seeds, progress=not args.no_progress)
        else:
            results = run_seeds(cfg, seeds, progress=not args.no_progress)
    except InputError as exc:
        print(f"multigrasp clear-table: {exc}", file=sys.stderr)
        return 2
    summary = report.write(args.out, results, run_meta(cfg, seeds))
    report.print_summary(summary)
    print(f"\nreport: {Path(args.out) / 'report.md'}")
    return 0
