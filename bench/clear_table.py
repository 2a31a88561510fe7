"""Benchmark: the paper's Table II (clearing a cluttered table) in simulation, end to end.

    .venv/bin/python bench/clear_table.py [--trials 10] [--seed 0] [--systems 5type,2type,1type]
                                          [--workers 1] [--models-dir models] [--out runs/clear/bench]

Starts one ``multigrasp serve`` per system model — ``models/default.pt`` (5type),
``models/2type.pt``, ``models/1type.pt`` — runs the trials through ``multigrasp_client``
(``multigrasp.sim.clearing``), prints the table next to the paper's and writes
``bench/results/clear_table.json``: per system ``success_rate``, ``attempts``,
``removal_rate``, ``types_executed``, plus multi-object picks, failures by cause and mean
service latency. Where an ablation's own model file is missing, that system is served by
``default.pt`` *masked* to its types (the request's ``grasp_types``), and the JSON says so:
a masked 5-type network is not the paper's separately trained ablation.

The paper's numbers are 10 trials per system; a run with fewer trials says how many in
``note`` — compare rates, not attempt counts, and mind the small sample.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import sys
import time
from pathlib import Path

os.environ.setdefault("OMP_NUM_THREADS", "1")

from multigrasp.sim.clearing import report
from multigrasp.sim.clearing.runner import ClearConfig, run
from multigrasp.sim.clearing.servers import serving

RESULTS = Path(__file__).parent / "results" / "clear_table.json"
OWN_MODEL = {"5type": "default.pt", "2type": "2type.pt", "1type": "1type.pt"}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--trials", type=int, default=10)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--systems", default="5type,2type,1type")
    ap.add_argument("--workers", type=int, default=1)
    ap.add_argument("--models-dir", default="models")
    ap.add_argument("--model", action="append", help="SYSTEM=PATH overrides the models dir (repeat)")
    ap.add_argument("--server-threads", type=int, default=1)
    ap.add_argument("--out", default="runs/clear/bench")
    ap.add_argument("--results", default=str(RESULTS))
    args = ap.parse_args()
    systems = [s.strip() for s in args.systems.split(",") if s.strip()]
    mdir = Path(args.models_dir)
    overrides = dict(item.split("=", 1) for item in args.model or [])
    models, masked_by_file = {}, {}
    for s in systems:
        own = Path(overrides.get(s, mdir / OWN_MODEL[s]))
        if own.is_file():
            models[s] = own
        elif (mdir / "default.pt").is_file():
            models[s], masked_by_file[s] = mdir / "default.pt", True
        else:
            print(f"bench/clear_table.py: no model for {s}: neither {own} nor {mdir / 'default.pt'} exists",
                  file=sys.stderr)
            return 2
    t0 = time.perf_counter()
    cfg = ClearConfig(urls={}, out=args.out, systems=systems, trials=args.trials, seed=args.seed,
                      workers=args.workers)
    with serving(models, Path(args.out) / "logs", threads=args.server_threads) as urls:
        cfg.urls = urls
        results = run(cfg)
    wall = time.perf_counter() - t0
    meta = {"trials": cfg.trials, "seed": cfg.seed, "n_large": cfg.n_large, "n_pile": cfg.n_pile,
            "systems": systems, "k": cfg.k, "fingerprint": cfg.fingerprint()}
    summary = report.write(args.out, results, meta)
    report.print_summary(summary)
    keys = ("success_rate", "attempts", "removal_rate", "types_executed", "successes", "failures", "removed",
            "initial_objects", "types_succeeded", "multi_object_picks", "multi_object_contacts", "failures_by_cause", "stop_reasons",
            "planning_failures", "put_backs", "service_requests", "mean_service_latency_ms",
            "p50_service_latency_ms", "mean_server_total_ms", "model", "model_types", "masked")
    out = {
        "note": f"{cfg.trials} trial(s) per system on seed {cfg.seed} (the paper: 10 real-robot trials); "
                "simulated (PyBullet), objects from the test split, grasps from the live service over HTTP.",
        "trials": cfg.trials,
        "seed": cfg.seed,
        "scene": f"{cfg.n_large} large upright + {cfg.n_pile} small/medium objects dumped from a box",
        "systems": {s: {k: summary[s][k] for k in keys} | {"model_file": str(models[s]),
                                                            "masked_from_default": bool(masked_by_file.get(s))}
                    for s in systems},
        "paper": report.PAPER,
        "wall_s": round(wall, 1),
        "workers": cfg.workers,
        "machine": {"cpus": os.cpu_count(), "platform": platform.platform(), "python": platform.python_version()},
        "report": str(Path(args.out) / "report.md"),
    }
    Path(args.results).parent.mkdir(parents=True, exist_ok=True)
    Path(args.results).write_text(json.dumps(out, indent=1) + "\n")
    print(f"\nwrote {args.results} ({wall:.0f} s)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
