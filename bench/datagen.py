"""Benchmark of dataset generation: attempts per core-second, where the time goes, and what
the cheap trial saves against the slow, converged one (with their label agreement).

    .venv/bin/python bench/datagen.py [--samples 30] [--agreement-candidates 60]

Prints a table and writes ``bench/results/datagen.json``. All times are CPU seconds of this
single-threaded process (``time.process_time``), so the figures are per core and hold on a
shared host; a run with N workers makes ≈ N× as many attempts per wall-clock second.
"""

from __future__ import annotations

import argparse
import json
import os
import time
from pathlib import Path

os.environ.setdefault("OMP_NUM_THREADS", "1")

import numpy as np
from _machine import cpu_name  # bench/ is on sys.path when run as a script
from multigrasp.gripper import load_gripper
from multigrasp.sim.agreement import fixed_trials, label_trials
from multigrasp.sim.grasp import GraspWorld
from multigrasp.sim.label import LabelSettings, choose_object, label_sample
from multigrasp.sim.objects import catalogue_ids
from multigrasp.sim.world import SimParams

OUT = Path(__file__).parent / "results" / "datagen.json"


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--samples", type=int, default=30, help="labelled samples for the throughput figures")
    ap.add_argument(
        "--agreement-candidates", type=int, default=60, help="candidates in the fixed agreement set"
    )
    ap.add_argument("--seed", type=int, default=11)
    args = ap.parse_args()
    load_start = os.getloadavg()[0]
    spec = load_gripper()

    # 1. throughput of the production pipeline (what `multigrasp datagen` runs per worker)
    world = GraspWorld(spec, SimParams.fast())
    rng = np.random.default_rng(args.seed)
    pool = catalogue_ids()
    split = {"setup": 0.0, "render": 0.0, "gen": 0.0, "collision": 0.0, "physics": 0.0}
    cands = attempts = 0
    c0 = time.process_time()
    for _ in range(args.samples):
        s = label_sample(world, choose_object(rng, pool), rng, LabelSettings())
        for k in split:
            split[k] += s.timings[k]
        cands += len(s.labels)
        attempts += int((~s.collided).sum()) if s.collided is not None else 0
    total = time.process_time() - c0
    world.close()

    # 2. the cheap trial against the converged one, on one fixed set of trials
    trials = fixed_trials(spec, seed=args.seed, n_candidates=args.agreement_candidates)
    fast, fast_cost = label_trials(spec, trials, SimParams.fast())
    slow, slow_cost = label_trials(spec, trials, SimParams.converged())
    agreement = float((fast == slow).mean())

    result = {
        "machine": cpu_name(),
        "load_avg_1m": {"start": load_start, "end": os.getloadavg()[0]},  # a shared host: other jobs' load
        "samples": args.samples,
        "candidates": cands,
        "attempts": attempts,
        "cpu_seconds": total,
        "attempts_per_core_s": attempts / total,
        "candidates_per_core_s": cands / total,
        "time_split_s": split,
        "time_split_fraction": {k: v / total for k, v in split.items()},
        "trial_cpu_s": {"fast": fast_cost["cpu_s_per_attempt"], "converged": slow_cost["cpu_s_per_attempt"]},
        "trial_steps": {"fast": fast_cost["steps_per_attempt"], "converged": slow_cost["steps_per_attempt"]},
        "trial_speedup": slow_cost["cpu_s_per_attempt"] / fast_cost["cpu_s_per_attempt"],
        "agreement": agreement,
        "agreement_attempts": len(fast),
        "positive_rate_fast": float((fast == 1).mean()),
        "positive_rate_converged": float((slow == 1).mean()),
        "sim_fast": SimParams.fast().as_dict(),
        "sim_converged": SimParams.converged().as_dict(),
    }
    OUT.parent.mkdir(parents=True, exist_ok=True)
    OUT.write_text(json.dumps(result, indent=2) + "\n")
    print(f"{'figure':<34}{'value':>12}")
    print(f"{'attempts per core-second':<34}{result['attempts_per_core_s']:>12.2f}")
    print(f"{'candidates per core-second':<34}{result['candidates_per_core_s']:>12.3f}")
    for k, v in result["time_split_fraction"].items():
        print(f"{'  share ' + k:<34}{v:>12.1%}")
    print(f"{'trial CPU s, converged':<34}{result['trial_cpu_s']['converged']:>12.3f}")
    print(f"{'trial CPU s, fast':<34}{result['trial_cpu_s']['fast']:>12.3f}")
    print(f"{'speed-up':<34}{result['trial_speedup']:>12.2f}")
    print(f"{'label agreement (' + str(len(fast)) + ' attempts)':<34}{agreement:>12.1%}")
    print(f"wrote {OUT}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
