"""Benchmark of the score stage (EVAL): a batch of crops through each network config (400 for
``compact``; 108 for ``paper``, what reaches the network on the analytic scene), against the
machine's own matmul peak measured in the same run (so the ratio holds on a noisy, shared
host — read ratios, not absolutes), with a split of one call into neighbourhood search,
linear layers (GEMMs), weighted sum and the rest.

    .venv/bin/python bench/score.py [--configs compact,paper] [--k 400] [--paper-k 108] [--threads 2]

Prints a table and writes ``bench/results/score.json``. Timings are medians of
``--repeats`` calls of ``Scorer.score`` (fused batch norm, inference mode, the Scorer's chunk
size), after warm-up. FLOPs are the network's matmul FLOPs counted by
``torch.utils.flop_counter`` (elementwise work, neighbour search and sampling are extra, so
the ratio to peak is a lower bound on how busy the cores are). Crops are
``scorer.probe_crops``: box-face point sets inside the crop box; timing does not depend on
the values.
"""

from __future__ import annotations

import os
import sys

# Settings that must exist before torch (OpenMP) and glibc (malloc) start: re-exec once.
_ENV = {
    "OMP_WAIT_POLICY": "PASSIVE",
    "MALLOC_MMAP_THRESHOLD_": str(1 << 30),
    "MALLOC_TRIM_THRESHOLD_": str(1 << 30),
}
if any(os.environ.get(k) != v for k, v in _ENV.items()) and not os.environ.get("_SCORE_BENCH_REEXEC"):
    os.environ.update(_ENV, _SCORE_BENCH_REEXEC="1")
    os.execv(sys.executable, [sys.executable, *sys.argv])

import argparse
import json
import time
from pathlib import Path

import numpy as np
import torch
from _machine import cpu_name, matmul_peak  # bench/ is on sys.path when run as a script
from multigrasp.network import build_model, count_parameters
from multigrasp.network.scorer import Scorer, cpu_has_amx, probe_crops
from torch.utils.flop_counter import FlopCounterMode

RESULTS = Path(__file__).parent / "results" / "score.json"


def make_scorer(config: str, bf16: bool) -> Scorer:
    """A network with realistic batch-norm statistics (a few train-mode passes), fused."""
    torch.manual_seed(0)
    model = build_model(config, 5)
    with torch.no_grad():
        x = torch.from_numpy(probe_crops(model.config.n_points, 32, seed=1))
        for _ in range(2):
            model(x)
    card = {
        "n_points": model.config.n_points,
        "type_names": [f"t{i}" for i in range(5)],
        "config": model.config.to_dict(),
        "arch": "combined",
        "params": count_parameters(model),
    }
    return Scorer(model, card, bf16=bf16)


def matmul_flops(scorer: Scorer, crops: np.ndarray) -> float:
    with FlopCounterMode(display=False) as fc, torch.inference_mode():
        scorer.model(torch.from_numpy(crops))
    return float(fc.get_total_flops())


def stage_split(scorer: Scorer, crops: np.ndarray) -> dict[str, float]:
    """ms per part of one ``score`` call: neighbourhood search + density (``group_knn`` /
    ``group_serial``), the linear layers (GEMMs: ``LinearBN``), the weighted sum (bmm), and
    the rest (gathers, centre subtraction, ReLU, density scale, head glue). Measured by
    wrapping those methods for one extra call, so it shows what holds the stage back."""
    from multigrasp.network import pointconv as pc

    spent: dict[str, float] = {"grouping": 0.0, "linear (GEMM)": 0.0, "weighted sum (bmm)": 0.0}
    saved = {}

    def wrap(owner, name, key):
        fn = getattr(owner, name)
        saved[(owner, name)] = fn

        def timed(*a, **kw):
            t = time.perf_counter()
            try:
                return fn(*a, **kw)
            finally:
                spent[key] += time.perf_counter() - t

        setattr(owner, name, timed)

    wrap(pc.PointConv, "group_knn", "grouping")
    wrap(pc.PointConv, "group_serial", "grouping")
    wrap(pc.LinearBN, "forward", "linear (GEMM)")
    wrap(pc.PointConv, "weighted_sum", "weighted sum (bmm)")
    try:
        t = time.perf_counter()
        scorer.score(crops)
        total = time.perf_counter() - t
    finally:
        for (owner, name), fn in saved.items():
            setattr(owner, name, fn)
    out = {k: v * 1e3 for k, v in spent.items()}
    out["other"] = total * 1e3 - sum(out.values())
    out["total"] = total * 1e3
    return out


def time_score(scorer: Scorer, crops: np.ndarray, repeats: int) -> tuple[list[float], list[float]]:
    """(wall seconds, process CPU seconds) per call. CPU time is the load-robust figure on a
    shared host: other processes stretch the wall clock, not the work this one does."""
    scorer.score(crops[: min(len(crops), 64)])
    scorer.score(crops)
    wall, cpu = [], []
    for _ in range(repeats):
        t, c = time.perf_counter(), time.process_time()
        scorer.score(crops)
        wall.append(time.perf_counter() - t)
        cpu.append(time.process_time() - c)
    return wall, cpu


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--configs", default="compact,paper")
    ap.add_argument("--k", type=int, default=400, help="crops per call")
    ap.add_argument(
        "--paper-k",
        type=int,
        default=108,
        help="crops per call for the paper config (108: what reaches the network on the "
        "analytic 2 × 640×480 scene, bench/latency.py --scene analytic)",
    )
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--paper-repeats", type=int, default=5)
    ap.add_argument("--out", default=str(RESULTS))
    args = ap.parse_args()
    torch.set_num_threads(args.threads)
    amx = cpu_has_amx()
    peak32 = matmul_peak(torch.float32, size=1024, repeats=8)
    peak16 = matmul_peak(torch.bfloat16, size=1024 if amx else 256, repeats=8 if amx else 2)
    rows = []
    for config in args.configs.split(","):
        modes = [False, True] if amx else [False]
        for bf16 in modes:
            scorer = make_scorer(config, bf16)
            k = args.paper_k if config == "paper" else args.k
            crops = probe_crops(scorer.n_points, k, seed=2)
            flops = matmul_flops(scorer, crops)
            reps = args.repeats if config == "compact" else args.paper_repeats
            ts, cpu = time_score(scorer, crops, reps)
            split = stage_split(scorer, crops)
            med = float(np.median(ts))
            peak = peak16 if bf16 else peak32
            rows.append(
                {
                    "config": config,
                    "dtype": "bf16" if bf16 else "fp32",
                    "k": k,
                    "n_points": scorer.n_points,
                    "params": scorer.card["params"],
                    "median_ms": med * 1000,
                    "min_ms": min(ts) * 1000,
                    "cpu_ms": float(np.median(cpu)) * 1000,
                    "gflops_per_cpu_s": flops / float(np.median(cpu)) / 1e9,
                    "us_per_crop": med / k * 1e6,
                    "gflop": flops / 1e9,
                    "gflops": flops / med / 1e9,
                    "peak_gflops": peak,
                    "fraction_of_peak": flops / med / 1e9 / peak,
                    "repeats": reps,
                    "chunk": scorer.chunk,
                    "split_ms": {key: round(v, 1) for key, v in split.items()},
                }
            )
    peak32_after = matmul_peak(torch.float32, size=1024, repeats=8)
    torch.set_num_threads(1)
    peak32_1t = matmul_peak(
        torch.float32, size=1024, repeats=8
    )  # one core: compare with GFLOP per CPU-second
    torch.set_num_threads(args.threads)
    print(
        f"threads {args.threads}; AMX {amx}; matmul peak fp32 {peak32:.0f} (after: {peak32_after:.0f}) "
        f"GFLOP/s, bf16 {peak16:.1f} GFLOP/s"
    )
    print(
        f"load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores; one-thread fp32 peak "
        f"{peak32_1t:.0f} GFLOP/s (compare with GFLOP per CPU-second, which other load does not stretch)"
    )
    print(
        "| config | dtype | params | input pts | k | median ms | CPU ms | µs/crop | GFLOP | GFLOP/s | of peak "
        "| GFLOP/CPU-s | of 1-core peak |"
    )
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        print(
            f"| {r['config']} | {r['dtype']} | {r['params']:,} | {r['n_points']} | {r['k']} | {r['median_ms']:.0f} | "
            f"{r['cpu_ms']:.0f} | "
            f"{r['us_per_crop']:.0f} | {r['gflop']:.2f} | {r['gflops']:.1f} | {r['fraction_of_peak']:.0%} | "
            f"{r['gflops_per_cpu_s']:.1f} | {r['gflops_per_cpu_s'] / peak32_1t:.0%} |"
        )
    result = {
        "machine": {
            "cpu": cpu_name(),
            "load_avg": os.getloadavg(),
            "threads": args.threads,
            "amx": amx,
            "torch": torch.__version__,
            "capability": torch.backends.cpu.get_cpu_capability(),
        },
        "peak_fp32_gflops": peak32,
        "peak_fp32_gflops_after": peak32_after,
        "peak_bf16_gflops": peak16,
        "peak_fp32_gflops_1thread": peak32_1t,
        "rows": rows,
    }
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps(result, indent=1) + "\n")
    for r in rows:
        print(
            f"{r['config']} {r['dtype']} ({r['k']} crops), one call split: "
            + ", ".join(f"{key} {v:.0f} ms" for key, v in r["split_ms"].items())
        )
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
