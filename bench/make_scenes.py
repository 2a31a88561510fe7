"""Make (or check) the clearing benchmark's shipped tables: seeds 0 and 1 × 10 trials.

Why shipped: settling a dumped pile is chaotic, so another CPU's floating point gives another
table for the same seed (``multigrasp.sim.clearing.scene``). The tables are made once, here,
and every machine reads them back from ``service/multigrasp/sim/clearing/scenes/``, each
checked against the digest ``manifest.json`` records. Remake them (and rerun the clearing
table) after a change to ``make_scene`` that bumps ``GENERATOR``; ``--check`` remakes them
without writing and says which ones this machine reproduces. Settling costs CPU: run it niced.

    nice -n 10 .venv/bin/python bench/make_scenes.py [--check]
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import time
from pathlib import Path

os.environ.setdefault("OMP_NUM_THREADS", "1")

from _machine import cpu_name  # bench/ is on sys.path when run as a script
from multigrasp.sim.clearing.runner import trial_seed
from multigrasp.sim.clearing.scene import SCENE_DIR, make_scene, shipped_digest, write_shipped

RESULTS = Path(__file__).parent / "results" / "make_scenes.json"


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", default="0,1")
    ap.add_argument("--trials", type=int, default=10)
    ap.add_argument("--n-large", type=int, default=3)
    ap.add_argument("--n-pile", type=int, default=10)
    ap.add_argument(
        "--check", action="store_true", help="remake and compare with the shipped set, write nothing"
    )
    ap.add_argument("--out", default=str(SCENE_DIR))
    args = ap.parse_args(argv)
    seeds = [int(v) for v in args.seeds.split(",") if v.strip()]
    made, rows = [], []
    t0 = time.perf_counter()
    print(f"{'seed':>4} {'trial':>5} {'scene seed':>11} {'digest':>13} {'shipped':>13} {'same':>5}")
    for seed in seeds:
        for trial in range(args.trials):
            s = trial_seed(seed, trial)
            scene = make_scene(s, args.n_large, args.n_pile)
            made.append((scene, args.n_large, args.n_pile, "test"))
            want = shipped_digest(s, args.n_large, args.n_pile, folder=Path(args.out))
            rows.append(
                {"seed": seed, "trial": trial, "scene_seed": s, "digest": scene.digest(), "shipped": want}
            )
            same = "-" if want is None else str(want == scene.digest())
            print(
                f"{seed:4d} {trial:5d} {s:11d} {scene.digest():>13} {want or '-':>13} {same:>5}", flush=True
            )
    if not args.check:
        path = write_shipped(made, Path(args.out), cpu_name())
        print(f"wrote {len(made)} scenes and {path}")
    result = {
        "check": args.check,
        "scenes": rows,
        "reproduced": sum(r["digest"] == r["shipped"] for r in rows),
        "seconds": round(time.perf_counter() - t0, 1),
        "cpu": cpu_name(),
    }
    RESULTS.write_text(json.dumps(result, indent=1) + "\n")
    print(f"{result['reproduced']} of {len(rows)} match the shipped digests ({result['seconds']} s)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
