"""Calibration of the served probabilities against reported outcomes, per grasp type.

Why these figures: a success rate alone cannot say whether the model is *right* about its
grasps; the Brier score (mean (p − y)²) and the 10-bin reliability table (mean predicted
probability against the observed success rate in each bin) show whether "0.8" means 80 %.
The interval is Wilson's score interval (:func:`multigrasp.intervals.wilson`), which stays
inside [0, 1] and is honest for the handful of outcomes a new type has.
"""

from __future__ import annotations

from typing import Any

from multigrasp.intervals import wilson
from multigrasp.outcomes.store import BINS


def _type_block(bins: dict[int, dict]) -> dict[str, Any]:
    n = sum(b["n"] for b in bins.values())
    k = sum(b["k"] for b in bins.values())
    sum_p = sum(b["sum_p"] for b in bins.values())
    sum_sq = sum(b["sum_sq"] for b in bins.values())
    table = []
    for b in range(BINS):
        cell = bins.get(b, {"n": 0, "k": 0, "sum_p": 0.0})
        m = int(cell["n"])
        table.append(
            {
                "bin": [b / BINS, (b + 1) / BINS],
                "n": m,
                "mean_predicted": cell["sum_p"] / m if m else None,
                "observed": cell["k"] / m if m else None,
                "ci95": wilson(int(cell["k"]), m),
            }
        )
    return {
        "executed": int(n),
        "succeeded": int(k),
        "success_rate": k / n if n else None,
        "ci95": wilson(int(k), int(n)),
        "mean_predicted": sum_p / n if n else None,
        "brier": sum_sq / n if n else None,
        "reliability": table,
    }


def summarise(rows: list[dict], causes: list[dict], type_order: list[str] | None = None) -> dict[str, Any]:
    """The ``GET /outcomes/summary`` body from :meth:`OutcomeStore.calibration_rows` rows."""
    per: dict[str, dict[int, dict]] = {}
    index: dict[str, int] = {}
    for r in rows:
        cell = per.setdefault(r["type"], {}).setdefault(
            int(r["bin"]), {"n": 0, "k": 0, "sum_p": 0.0, "sum_sq": 0.0}
        )
        cell["n"] += int(r["n"])
        cell["k"] += round(float(r["k"] or 0))
        cell["sum_p"] += float(r["sum_p"] or 0)
        cell["sum_sq"] += float(r["sum_sq"] or 0)
        index[r["type"]] = int(r["type_index"])
    order = list(type_order or [])
    names = [t for t in order if t in per] + sorted(
        (t for t in per if t not in order), key=lambda t: index[t]
    )
    types = {t: _type_block(per[t]) for t in names}
    for t, block in types.items():
        block["failures_by_cause"] = {
            (c["cause"] or "unspecified"): int(c["n"]) for c in causes if c["type"] == t
        }
    merged: dict[int, dict] = {}
    for bins in per.values():
        for b, cell in bins.items():
            m = merged.setdefault(b, {"n": 0, "k": 0, "sum_p": 0.0, "sum_sq": 0.0})
            for key in m:
                m[key] += cell[key]
    return {"all": _type_block(merged), "types": types, "bins": BINS, "interval": "wilson 95%"}
