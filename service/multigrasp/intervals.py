"""Confidence intervals of success rates, shared by the outcome summary and the clearing report.

Why Wilson's score interval (``scipy.stats.binomtest``): it stays inside [0, 1] and is honest
for the handful of attempts a new grasp type or a short clearing run has, where the normal
approximation is not.
"""

from __future__ import annotations

from scipy.stats import binomtest


def wilson(k: int, n: int, level: float = 0.95) -> list[float] | None:
    """Wilson score interval of k successes in n trials (None for n = 0)."""
    if n <= 0:
        return None
    ci = binomtest(int(k), int(n)).proportion_ci(confidence_level=level, method="wilson")
    return [float(ci.low), float(ci.high)]
