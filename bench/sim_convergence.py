"""Benchmark of label convergence: do the simulator's labels depend on the solver and on the
trial's shortcuts, and by how much?

    .venv/bin/python bench/sim_convergence.py [--workers 2] [--sets 11:60,7:30]

Why: a label is only worth training on if it is the physics' answer, not the solver's. The
feasibility notes found 150 solver iterations (dt 1/240) converged for their box gripper;
this measures it for ours. Every setting labels the same fixed, seeded trial sets
(``multigrasp.sim.agreement``: objects, resting poses, GEN candidates kept by the collision
rule, every collision-free type), and the benchmark reports each setting's CPU cost per
attempt, positive rate, and agreement with the references:

* ``converged_150`` / ``converged_300`` / ``converged_600``: the slow protocol (stepped
  approach, full-length close, 1 s hold, no shortcuts) at 150 / 300 / 600 iterations;
* ``converged_310``: 300 → 310 iterations, a perturbation too small to change converged
  physics, so ``converged_300`` vs ``converged_310`` is the floor set by chaotic trials
  (marginal grasps that any perturbation flips);
* ``fast_150``: the older production trial of ``data/fast-150`` (the shipped models' data)
  (``SimParams.fast_150()``: teleported approach, kinematic finger travel, 150 iterations);
* ``fast_150_at_300``: the same shortcuts at 300 iterations (the teleport and the kinematic
  finger jump change the trajectory, so they flip labels at any iteration count);
* ``fast``: today's production trial (``SimParams.fast()``: 300 iterations, stepped
  approach and finger travel, only the decided ends of the close and the hold cut).

Prints a table and writes ``bench/results/sim_convergence.json``. CPU seconds are
``time.process_time`` of each single-threaded worker (per core; they hold on a shared host).
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import os
from concurrent.futures import ProcessPoolExecutor, as_completed
from multiprocessing import get_context
from pathlib import Path

os.environ.setdefault("OMP_NUM_THREADS", "1")

import numpy as np
from _machine import cpu_name  # bench/ is on sys.path when run as a script

OUT = Path(__file__).parent / "results" / "sim_convergence.json"
REFERENCES = ("converged_150", "converged_300", "converged_600")


def settings() -> dict:
    from multigrasp.sim.world import SimParams

    conv, fast, r = SimParams.converged(), SimParams.fast(), dataclasses.replace
    return {
        "converged_150": SimParams.converged(150),
        "converged_300": conv,
        "converged_310": r(conv, solver_iterations=310),
        "converged_600": r(conv, solver_iterations=600),
        "fast_150": SimParams.fast_150(),
        "fast_150_at_300": r(SimParams.fast_150(), solver_iterations=300),
        "fast": fast,
    }


def _label(seed: int, n_candidates: int, name: str) -> tuple[int, str, list[int], dict]:
    from multigrasp.gripper import load_gripper
    from multigrasp.sim.agreement import fixed_trials, label_trials

    spec = load_gripper()
    trials = fixed_trials(spec, seed=seed, n_candidates=n_candidates)
    labels, cost = label_trials(spec, trials, settings()[name])
    return seed, name, labels.tolist(), cost


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--sets", default="11:60,7:30", help="fixed trial sets, SEED:CANDIDATES,…")
    args = ap.parse_args()
    load_start = os.getloadavg()[0]
    from tqdm import tqdm

    sets = [tuple(int(x) for x in s.split(":")) for s in args.sets.split(",")]
    names = list(settings())
    jobs = [(seed, n, name) for seed, n in sets for name in names]
    jobs.sort(key=lambda j: -("600" in j[2]))  # longest first, so the workers finish together
    labels: dict[str, dict[int, np.ndarray]] = {name: {} for name in names}
    cpu: dict[str, list[tuple[float, int]]] = {name: [] for name in names}
    with ProcessPoolExecutor(args.workers, mp_context=get_context("spawn")) as pool:
        futures = [pool.submit(_label, *job) for job in jobs]
        for fut in tqdm(as_completed(futures), total=len(futures), desc="settings × sets", unit="run"):
            seed, name, lab, cost = fut.result()
            labels[name][seed] = np.array(lab)
            cpu[name].append((cost["cpu_s_per_attempt"], cost["attempts"]))

    def joined(name: str) -> np.ndarray:
        return np.concatenate([labels[name][seed] for seed, _ in sets])

    all_labels = {name: joined(name) for name in names}
    rows = {}
    for name in names:
        lab = all_labels[name]
        rows[name] = {
            "cpu_s_per_attempt": sum(c * n for c, n in cpu[name]) / sum(n for _, n in cpu[name]),
            "positive_rate": float((lab == 1).mean()),
            "simulator_failures": int((lab == -1).sum()),
            "agreement": {ref: float((lab == all_labels[ref]).mean()) for ref in REFERENCES},
            "agreement_per_set": {
                str(seed): {
                    ref: float((labels[name][seed] == labels[ref][seed]).mean()) for ref in REFERENCES
                }
                for seed, _ in sets
            },
        }
    ref = rows["converged_300"]["cpu_s_per_attempt"]
    for name in names:
        rows[name]["speedup_vs_converged_300"] = ref / rows[name]["cpu_s_per_attempt"]
    result = {
        "machine": cpu_name(),
        "load_avg_1m": {"start": load_start, "end": os.getloadavg()[0]},  # a shared host: other jobs' load
        "trial_sets": [
            {"seed": seed, "candidates": n, "attempts": len(labels[names[0]][seed])} for seed, n in sets
        ],
        "attempts": len(all_labels[names[0]]),
        "chaos_floor": 1.0 - rows["converged_310"]["agreement"]["converged_300"],
        "converged_150_vs_300": rows["converged_150"]["agreement"]["converged_300"],
        "converged_300_vs_600": rows["converged_300"]["agreement"]["converged_600"],
        "settings": rows,
        "params": {name: p.as_dict() for name, p in settings().items()},
        # every label, in trial order per set, so other comparisons need no rerun
        "labels": {name: {str(seed): labels[name][seed].tolist() for seed, _ in sets} for name in names},
    }
    OUT.parent.mkdir(parents=True, exist_ok=True)
    OUT.write_text(json.dumps(result, indent=2) + "\n")

    print(f"{result['attempts']} attempts on trial sets {args.sets}")
    print(
        f"{'setting':<20}{'CPU s':>7}{'×conv300':>9}{'pos':>7}"
        + "".join(f"{'vs ' + r[10:]:>9}" for r in REFERENCES)
    )
    for name, row in rows.items():
        print(
            f"{name:<20}{row['cpu_s_per_attempt']:>7.3f}{row['speedup_vs_converged_300']:>9.2f}"
            f"{row['positive_rate']:>7.3f}" + "".join(f"{row['agreement'][r]:>9.1%}" for r in REFERENCES)
        )
    print(f"chaos floor (300 vs 310 iterations): {result['chaos_floor']:.1%} of labels flip")
    print(f"wrote {OUT}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
