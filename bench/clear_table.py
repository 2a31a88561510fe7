"""Benchmark: the paper's Table II (clearing a cluttered table) in simulation, end to end.

    .venv/bin/python bench/clear_table.py [--trials 10] [--seeds 0] [--k 400]
                                          [--systems 5type,2type,1type,5type+history,5type+segments]
                                          [--workers 1] [--models-dir models] [--out runs/clear/bench]

    # the issue-18 protocol: two seeds × 10 trials = 20 trials per system, one command
    .venv/bin/python bench/clear_table.py --seeds 0,1 --trials 10 --publish bench/results/clear_table
    # more candidates: the same trials at k = 1000, in its own run folder
    .venv/bin/python bench/clear_table.py --seeds 0,1 --trials 10 --k 1000 --out runs/clear/bench-k1000 \
        --results bench/results/clear_table_k1000.json
    # a model of another hand version: that gripper simulated and served (MULTIGRASP_GRIPPER)
    .venv/bin/python bench/clear_table.py --seeds 0,1 --systems 5type --gripper robotiq_3f_v3 \
        --model 5type=runs/v3-interim/default.pt --out runs/v3-interim/clear \
        --results bench/results/clear_table_v3_interim.json

Starts one ``multigrasp serve`` per system model — ``models/default.pt`` (5type),
``models/2type.pt``, ``models/1type.pt`` — runs the trials through ``multigrasp_client``
(``multigrasp.sim.clearing``), prints the table next to the paper's and writes
``bench/results/clear_table.json``: per system ``success_rate``, ``attempts``,
``removal_rate``, ``types_executed``, each rate with its 95 % interval (``success_ci``,
``removal_ci``: Wilson, removal pooled over trials; ``attempts_per_trial_ci``: seeded bootstrap
over trials), plus multi-object picks, failures by cause and mean service latency;
``removal_comparison`` (and the report) says whether 5type's removal beats each other system
beyond the intervals. ``5type+history`` and ``5type+segments`` (the trial's failures
sent with each request; object-aware candidates) run on the 5-type model, on the same scenes.
``--seeds A,B`` runs each seed's ``--trials`` in ``OUT/seedA``, ``OUT/seedB`` (each resumable)
and pools them; ``--k`` is the first round's number of candidates (the protocol doubles it
twice, so k ≤ 1000 stays within the service's default ``MULTIGRASP_MAX_CANDIDATES`` of 4000) —
give each k its own ``--out``: the trials' file names do not carry k. Where an ablation's own model file is missing, that system is served by
``default.pt`` *masked* to its types (the request's ``grasp_types``), and the JSON says so:
a masked 5-type network is not the paper's separately trained ablation.

The paper's numbers are 10 trials per system; a run with fewer trials says how many in
``note`` — compare rates, not attempt counts, and mind the small sample.

The tables of seeds 0 and 1 (10 trials each, 3 large + 10 pile objects) are read from the
shipped set (``multigrasp/sim/clearing/scenes/``, checked against their digests), so every
machine starts each trial from the same table; other seeds and counts are settled here
(``bench/make_scenes.py`` remakes the shipped set).
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import shutil
import sys
import time
from pathlib import Path

os.environ.setdefault("OMP_NUM_THREADS", "1")

import httpx
from _machine import cpu_name  # bench/ is on sys.path when run as a script
from multigrasp.gripper import DEFAULT_GRIPPER, GripperSpec, load_gripper
from multigrasp.sim.clearing import report
from multigrasp.sim.clearing.runner import SYSTEMS, ClearConfig, base_system, run_meta, run_seeds
from multigrasp.sim.clearing.servers import serving

RESULTS = Path(__file__).parent / "results" / "clear_table.json"
OWN_MODEL = {"5type": "default.pt", "2type": "2type.pt", "1type": "1type.pt"}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--trials", type=int, default=10, help="trials per seed and system")
    ap.add_argument("--seed", type=int, default=0, help="one seed (see --seeds)")
    ap.add_argument(
        "--seeds", help="comma-separated seeds, each with --trials trials (e.g. 0,1: 20 per system)"
    )
    ap.add_argument(
        "--k", type=int, default=400, help="candidates in the first generation round (num_candidates)"
    )
    ap.add_argument("--systems", default=",".join(SYSTEMS))
    ap.add_argument("--workers", type=int, default=1)
    ap.add_argument("--models-dir", default="models")
    ap.add_argument("--model", action="append", help="SYSTEM=PATH overrides the models dir (repeat)")
    ap.add_argument("--server-threads", type=int, default=1)
    ap.add_argument(
        "--gripper",
        default=DEFAULT_GRIPPER,
        help="gripper spec of both the simulated hand and the served one (MULTIGRASP_GRIPPER), "
        "e.g. robotiq_3f_v3 for a model trained on the hand-v3 shards",
    )
    ap.add_argument("--out", default="runs/clear/bench")
    ap.add_argument("--results", default=str(RESULTS))
    ap.add_argument(
        "--publish",
        help="also copy the report, the per-attempt log and the trial pictures here (the folder "
        "committed beside the JSON, e.g. bench/results/clear_table; replaced, not merged)",
    )
    args = ap.parse_args()
    systems = [s.strip() for s in args.systems.split(",") if s.strip()]
    seeds = [int(v) for v in args.seeds.split(",") if v.strip()] if args.seeds else [args.seed]
    unknown = [s for s in systems if s not in SYSTEMS]
    if unknown:
        print(
            f"bench/clear_table.py: unknown system(s) {unknown}; choose from {', '.join(SYSTEMS)}",
            file=sys.stderr,
        )
        return 2
    mdir = Path(args.models_dir)
    overrides = dict(item.split("=", 1) for item in args.model or [])
    models, masked_by_file = {}, {}
    for s in systems:
        own = Path(overrides.get(s, mdir / OWN_MODEL[base_system(s)]))
        if own.is_file():
            models[s] = own
        elif (mdir / "default.pt").is_file():
            models[s], masked_by_file[s] = mdir / "default.pt", True
        else:
            print(
                f"bench/clear_table.py: no model for {s}: neither {own} nor {mdir / 'default.pt'} exists",
                file=sys.stderr,
            )
            return 2
    t0 = time.perf_counter()
    cfg = ClearConfig(
        urls={},
        out=args.out,
        systems=systems,
        trials=args.trials,
        seed=seeds[0],
        k=args.k,
        workers=args.workers,
        gripper=args.gripper,
    )
    spec = load_gripper(args.gripper)
    env = {"MULTIGRASP_GRIPPER": args.gripper}
    with serving(models, Path(args.out) / "logs", threads=args.server_threads, env=env) as urls:
        check_served_gripper(urls, spec)
        cfg.urls = urls
        results = run_seeds(cfg, seeds)
    wall = time.perf_counter() - t0
    n_trials = cfg.trials * len(seeds)
    meta = run_meta(cfg, seeds) | {"trials_per_seed": cfg.trials}
    summary = report.write(args.out, results, meta)
    report.print_summary(summary)
    keys = (
        "success_rate",
        "success_ci",
        "attempts",
        "attempts_per_trial",
        "attempts_per_trial_ci",
        "removal_rate",
        "removal_ci",
        "types_executed",
        "successes",
        "failures",
        "removed",
        "initial_objects",
        "types_succeeded",
        "multi_object_picks",
        "multi_object_contacts",
        "failures_by_cause",
        "stop_reasons",
        "planning_failures",
        "put_backs",
        "service_requests",
        "mean_service_latency_ms",
        "p50_service_latency_ms",
        "mean_server_total_ms",
        "model",
        "model_types",
        "masked",
    )
    out = {
        "note": f"{n_trials} trial(s) per system: {cfg.trials} on each of seed(s) {', '.join(map(str, seeds))} "
        "(the paper: 10 real-robot trials); simulated (PyBullet), objects from the test split, grasps "
        "from the live service over HTTP; 95 % intervals: Wilson for rates, bootstrap over trials for "
        "attempts per trial.",
        "trials": n_trials,
        "trials_per_seed": cfg.trials,
        "seed": seeds[0],
        "seeds": seeds,
        "k": cfg.k,
        "gripper": {"name": spec.name, "hash": spec.hash},
        "scene": f"{cfg.n_large} large upright + {cfg.n_pile} small/medium objects dumped from a box",
        "systems": {
            s: {k: summary[s][k] for k in keys}
            | {"model_file": str(models[s]), "masked_from_default": bool(masked_by_file.get(s))}
            for s in systems
        },
        "removal_comparison": report.removal_comparison(summary),
        "paper": report.PAPER,
        "wall_s": round(wall, 1),
        "workers": cfg.workers,
        "machine": {
            "cpu": cpu_name(),
            "cpus": os.cpu_count(),
            "platform": platform.platform(),
            "python": platform.python_version(),
        },
        "report": str(Path(args.publish or args.out) / "report.md"),
    }
    if args.publish:
        publish(Path(args.out), Path(args.publish))
    Path(args.results).parent.mkdir(parents=True, exist_ok=True)
    Path(args.results).write_text(json.dumps(out, indent=1) + "\n")
    print(f"\nwrote {args.results} ({wall:.0f} s)")
    return 0


def check_served_gripper(urls: dict[str, str], spec: GripperSpec) -> None:
    """Refuse to run when a service serves another hand than the one simulated: its grasps
    would be planned for fingers the trials do not have."""
    for system, url in urls.items():
        served = httpx.get(f"{url}/model", timeout=30).raise_for_status().json().get("gripper", {})
        if served.get("hash") != spec.hash:
            raise SystemExit(
                f"bench/clear_table.py: {system}'s service serves gripper {served.get('name')} "
                f"({served.get('hash')}), the trials simulate {spec.name} ({spec.hash}); pass --gripper"
            )


def publish(run: Path, dest: Path) -> None:
    """The part of a run folder worth committing: report, attempt log, one picture per trial
    (the trial JSONs and scenes stay in the run folder: they are what a resume reads)."""
    if dest.exists():
        shutil.rmtree(dest)
    dest.mkdir(parents=True)
    for name in ("report.md", "report.json", "attempts.jsonl"):
        shutil.copy2(run / name, dest / name)
    for png in sorted(run.glob("seed*/trials/*.png")):
        target = dest / png.relative_to(run)
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(png, target)
    print(f"published the report and {len(list(dest.rglob('*.png')))} pictures to {dest}")


if __name__ == "__main__":
    raise SystemExit(main())
