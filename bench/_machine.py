"""What the benchmarks measure the machine with: its CPU name and its practical matmul peak.

Why in the same run: this machine is shared and noisy, so a stage's GFLOP/s only means
something as a fraction of a peak measured minutes apart on the same cores.
"""

from __future__ import annotations

import platform
import time


def cpu_name() -> str:
    try:
        with open("/proc/cpuinfo") as fh:
            for line in fh:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or platform.machine()


def matmul_peak(
    dtype, size: int = 2048, threads: int | None = None, repeats: int = 5, budget_s: float = 40.0
) -> float:
    """Best-of GFLOP/s of a size² matmul (on ``threads`` threads, default: torch's current
    setting). Stops early after ``budget_s`` (bf16 without AMX is emulated: seconds a call)."""
    import torch

    old = torch.get_num_threads()
    if threads:
        torch.set_num_threads(threads)
    try:
        a = torch.randn(size, size).to(dtype)
        b = torch.randn(size, size).to(dtype)
        t0 = time.perf_counter()
        a @ b  # warm-up
        best = time.perf_counter() - t0
        if best > budget_s / 2:  # emulated bf16 (no AMX): one call already took seconds
            return 2 * size**3 / best / 1e9
        start = time.perf_counter()
        for _ in range(repeats):
            t = time.perf_counter()
            a @ b
            best = min(best, time.perf_counter() - t)
            if time.perf_counter() - start > budget_s:
                break
        return 2 * size**3 / best / 1e9
    finally:
        torch.set_num_threads(old)
