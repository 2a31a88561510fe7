"""What the scoring budget (``DetectOptions.max_scored``) costs in grasp quality, and saves in time.

    .venv/bin/python bench/scoring_budget.py [--seeds 5] [--budgets 0,32,48,64,96,128]

In process, with the shipped model (``models/default.pt``) and default options otherwise
(k = 400, no retries): for each scene — the bench frames of ``bench/realframe.py`` (1280×720
and 640×480 depth frames of a cluttered table, :func:`multigrasp.testing.scenes.render_frame`,
sent as organised clouds) and the two-view tabletop scene of the tests
(``tests/helpers/scenes.py``) — and each seed, ``detect`` runs once per budget (0 = score
every feasible candidate). Per (scene, budget), means over the seeds: the best probability
returned, the mean probability of the top 10, distinct poses in the top 10 under the service's
rule (:func:`multigrasp.ranking.pose_conflicts`: 2 cm *and* 20° of the whole hand frame),
distinct contact points (≥ 2 cm apart), crops scored and the p50 of EVAL's time; and the
difference of each quality figure from scoring all, paired by seed. Also the scorer's cost per
crop at a few batch sizes (is a smaller batch dearer per crop?). Prints tables, writes
``bench/results/scoring_budget.json``. Runs under the service's OpenMP and malloc settings
(``multigrasp serve``'s ``CPU_ENV``), re-executing itself to get them.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import sys
import time
from pathlib import Path

import numpy as np
from _machine import cpu_name  # bench/ is on sys.path when run as a script
from multigrasp.commands.serve import CPU_ENV
from multigrasp.detect import DetectOptions, detect
from multigrasp.gripper import load_gripper
from multigrasp.network import load_model
from multigrasp.ranking import Suppression, pose_conflicts
from multigrasp.testing.scenes import HD, VGA, render_frame

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "tests"))
from helpers.scenes import tabletop_scene  # the tests' scene, one definition

RESULTS = ROOT / "bench" / "results" / "scoring_budget.json"
QUALITY = ("best_probability", "mean_top10_probability", "distinct_poses_top10", "distinct_points_top10")


def scenes() -> dict[str, tuple[list, list]]:
    """name → (clouds, camera poses)."""
    out = {}
    for cam in (HD, VGA):
        frame = render_frame(cam, seed=0)
        out[f"frame_{cam.width}x{cam.height}"] = ([frame.organised()], [frame.pose])
    table = tabletop_scene(0)
    out["tests_tabletop"] = (table["clouds"], table["poses"])
    return out


def distinct_points(points: np.ndarray, radius: float = 0.02) -> int:
    """Greedy count of contact points at least ``radius`` from every one counted before."""
    kept: list[np.ndarray] = []
    for p in points:
        if all(np.linalg.norm(p - q) >= radius for q in kept):
            kept.append(p)
    return len(kept)


def distinct_poses(rotations: np.ndarray, points: np.ndarray, rule: Suppression) -> int:
    """How many of the poses remain after greedy suppression under the service's rule: the
    list's length minus the poses that repeat an earlier one."""
    kept: list[int] = []
    for i in range(len(points)):
        if pose_conflicts(points[kept + [i]], rotations[kept + [i]], rule) == 0:
            kept.append(i)
    return len(kept)


def quality(result) -> dict:
    g = result.grasps[:10]
    probs = [x.probability for x in g]
    pts = np.array([x.position for x in g]).reshape(-1, 3)
    rots = np.array([x.rotation for x in g]).reshape(-1, 3, 3)
    return {
        "best_probability": max(probs, default=0.0),
        "mean_top10_probability": float(np.mean(probs)) if probs else 0.0,
        "distinct_poses_top10": distinct_poses(rots, pts, Suppression()),
        "distinct_points_top10": distinct_points(pts),
        "scored": result.counts["scored"],
        "not_scored_budget": result.counts.get("not_scored_budget", 0),
        "eval_ms": result.timings["eval_ms"],
        "total_ms": result.timings["total_ms"],
    }


def per_crop_cost(scorer, crops: np.ndarray, sizes=(16, 32, 64, 128), repeats: int = 5) -> dict:
    """Per batch size n: ms per crop when n crops are scored in one call, wall clock and CPU time
    of this process (all threads; what a busy neighbour stretches least), best of ``repeats``."""
    out = {}
    for n in sizes:
        n = min(n, len(crops))
        scorer(crops[:n])  # a new batch shape: not timed
        runs = [_timed(scorer, crops[:n]) for _ in range(repeats)]
        out[str(n)] = {"wall_ms": min(w for w, _ in runs) / n, "cpu_ms": min(c for _, c in runs) / n}
    return out


def _timed(fn, arg) -> tuple[float, float]:
    """(wall ms, process CPU ms) of one call."""
    t, c = time.perf_counter(), time.process_time()
    fn(arg)
    return (time.perf_counter() - t) * 1e3, (time.process_time() - c) * 1e3


def run(args) -> dict:
    spec = load_gripper()
    scorer = load_model(ROOT / "models" / "default.pt", spec)
    budgets = [int(b) for b in args.budgets.split(",")]
    out: dict = {"scenes": {}, "scorer": scorer.describe()}
    scorer.warm_up(64)  # allocator and kernel set-up: not any budget's cost
    for name, (clouds, poses) in scenes().items():
        rows: dict[int, list[dict]] = {b: [] for b in budgets}
        for seed in range(args.seeds):
            for b in budgets:
                opts = DetectOptions(
                    num_candidates=args.k, seed=seed, max_retries=0, max_scored=b, n_points=scorer.n_points
                )
                rows[b].append(quality(detect(clouds, poses, opts, spec, scorer)))
        full = rows.get(0)
        res = {}
        for b, got in rows.items():
            r = {
                key: float(np.mean([x[key] for x in got]))
                for key in QUALITY + ("scored", "not_scored_budget")
            }
            r["eval_ms_p50"] = float(statistics.median(x["eval_ms"] for x in got))
            r["total_ms_p50"] = float(statistics.median(x["total_ms"] for x in got))
            if full is not None:
                r["minus_all"] = {
                    key: float(np.mean([x[key] - f[key] for x, f in zip(got, full, strict=True)]))
                    for key in QUALITY
                }
                r["worst_best_probability_loss"] = float(
                    max(f["best_probability"] - x["best_probability"] for x, f in zip(got, full, strict=True))
                )
            res[str(b)] = r
            print_row(name, b, r)
        out["scenes"][name] = res
    every = DetectOptions(max_retries=0, max_scored=0, n_points=scorer.n_points)
    crops = detect(*scenes()["frame_1280x720"], every, spec, scorer).proposal.crops
    out["ms_per_crop_by_batch"] = per_crop_cost(scorer, crops)
    for n, cost in out["ms_per_crop_by_batch"].items():
        print(f"batch {n:>4s}: {cost['wall_ms']:.3f} ms per crop wall, {cost['cpu_ms']:.3f} ms CPU")
    return out


def print_row(name: str, budget: int, r: dict) -> None:
    d = r.get("minus_all", {})
    print(
        f"{name:18s} max_scored {budget:4d}  scored {r['scored']:6.1f}  eval p50 {r['eval_ms_p50']:6.1f} ms  "
        f"best {r['best_probability']:.3f} ({d.get('best_probability', 0):+.3f})  "
        f"mean top10 {r['mean_top10_probability']:.3f} ({d.get('mean_top10_probability', 0):+.3f})  "
        f"distinct poses {r['distinct_poses_top10']:4.1f}  points {r['distinct_points_top10']:4.1f}",
        flush=True,
    )


def main() -> int:
    if any(os.environ.get(k) != v for k, v in CPU_ENV.items()):
        # the service's OpenMP and malloc settings (read at process start), so EVAL costs what it does there
        os.execve(sys.executable, [sys.executable, *sys.argv], {**os.environ, **CPU_ENV})
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--seeds", type=int, default=5)
    ap.add_argument("--k", type=int, default=400)
    ap.add_argument("--budgets", default="0,32,48,64,96,128", help="comma-separated; 0 = score all")
    ap.add_argument("--out", default=str(RESULTS))
    args = ap.parse_args()
    t0 = time.perf_counter()
    load0 = os.getloadavg()
    out = run(args)
    out |= {
        "cpu": cpu_name(),
        "cores": os.cpu_count(),
        "loadavg_before_after": [load0[0], os.getloadavg()[0]],
        "k": args.k,
        "seeds": args.seeds,
        "options": "defaults, max_retries 0, organised clouds for the frames; 0 = score every feasible candidate",
        "wall_s": time.perf_counter() - t0,
    }
    Path(args.out).parent.mkdir(parents=True, exist_ok=True)
    Path(args.out).write_text(json.dumps(out, indent=1) + "\n")
    print(f"wrote {args.out} ({out['wall_s']:.0f} s, {out['cpu']})")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
