"""Where a clearing run leaves objects, and whether its probabilities mean what they say.

Two questions the success and removal rates cannot answer: *which* objects stay on the table
(by size class and by how high the object stood when the trial began — a low object is one the
fingertips must reach without touching the table), and whether a grasp the service scores p
holds about p of the time (calibration of the executed grasps, per type: a reliability table
and the expected calibration error, ECE = Σ_b n_b / N · |held_b − predicted_b| over equal-width
probability bins).

An object counts as removed when a successful attempt held it (``held`` in the attempt log,
which lists every object of a multi-object pick). Starting top heights come from the trial's
recorded scene: each object spawned at its recorded pose in a PyBullet ``DIRECT`` world, the
top of its axis-aligned bounding box above the table plane z = 0.
"""

from __future__ import annotations

from collections import Counter

import numpy as np

from multigrasp.intervals import wilson

TOP_HEIGHT_BINS = (
    ("< 1.5 cm", -np.inf, 0.015),
    ("1.5–3 cm", 0.015, 0.03),
    ("3–6 cm", 0.03, 0.06),
    ("> 6 cm", 0.06, np.inf),
)
CALIBRATION_BINS = 10  # equal-width bins of predicted probability
MIN_CALIBRATION_ATTEMPTS = 30  # fewer executed grasps of a type give no ECE worth reading


def starting_tops(scene: dict) -> list[float]:
    """The top (m above the table) of every object of a recorded clearing scene, in its order."""
    import pybullet
    from pybullet_utils import bullet_client

    from multigrasp.sim.objects import ObjectInstance, get_model, spawn

    p = bullet_client.BulletClient(connection_mode=pybullet.DIRECT)
    try:
        tops = []
        for obj, pos, quat in zip(scene["objects"], scene["positions"], scene["quaternions"]):
            inst = ObjectInstance(get_model(obj["object_id"]), obj["scale"], obj["mass"])
            body = spawn(p, inst, pos, quat)
            tops.append(float(p.getAABB(body)[1][2]))
        return tops
    finally:
        p.disconnect()


def _removed(trial: dict) -> set[int]:
    return {i for a in trial["attempt_log"] if a["outcome"] == "success" for i in a["held"]}


def _rates(removed: int, total: int) -> dict:
    return {
        "removed": removed,
        "objects": total,
        "rate": removed / total if total else None,
        "ci": wilson(removed, total) if total else None,
    }


def removal_breakdown(trials: list[dict], tops: dict[str, list[float]]) -> dict:
    """Removal by size class and by starting top height over ``trials`` (one system's);
    ``tops``: starting tops per scene digest (:func:`starting_tops`)."""
    size_all, size_gone, top_all, top_gone = Counter(), Counter(), Counter(), Counter()
    for t in trials:
        gone = _removed(t)
        heights = tops[t["scene_digest"]]
        for i, obj in enumerate(t["scene"]["objects"]):
            size_all[obj["size_class"]] += 1
            size_gone[obj["size_class"]] += i in gone
            name = next(n for n, lo, hi in TOP_HEIGHT_BINS if lo <= heights[i] < hi)
            top_all[name] += 1
            top_gone[name] += i in gone
    return {
        "by_size": {
            c: _rates(size_gone[c], size_all[c]) for c in ("small", "medium", "large") if size_all[c]
        },
        "by_top_height": {n: _rates(top_gone[n], top_all[n]) for n, _, _ in TOP_HEIGHT_BINS},
    }


def calibration(attempts: list[dict], bins: int = CALIBRATION_BINS) -> dict:
    """Per grasp type and over all: the reliability table of executed grasps (per bin: count,
    mean predicted probability, share held) and the ECE; simulator failures are left out."""
    rows = [a for a in attempts if not str(a["cause"]).startswith("sim_failure")]
    out = {}
    for name in sorted({a["type"] for a in rows}) + ["all"]:
        sel = [a for a in rows if name == "all" or a["type"] == name]
        p = np.array([a["probability"] for a in sel], float)
        held = np.array([a["outcome"] == "success" for a in sel], float)
        edges = np.minimum((p * bins).astype(int), bins - 1)
        table, ece = [], 0.0
        for b in range(bins):
            m = edges == b
            if not m.any():
                continue
            conf, acc = float(p[m].mean()), float(held[m].mean())
            ece += m.sum() / len(p) * abs(acc - conf)
            table.append(
                {"bin": [b / bins, (b + 1) / bins], "n": int(m.sum()), "predicted": conf, "held": acc}
            )
        out[name] = {
            "attempts": len(sel),
            "predicted": float(p.mean()) if len(p) else None,
            "held": float(held.mean()) if len(p) else None,
            "ece": float(ece) if len(p) >= MIN_CALIBRATION_ATTEMPTS else None,
            "reliability": table,
        }
    return out


def breakdown_markdown(summary: dict[str, dict]) -> str:
    """Removal by size and top height, then per-type calibration, one table each."""
    lines = ["## Where objects are left", ""]
    heads = [n for n, _, _ in TOP_HEIGHT_BINS]
    lines += [
        "| system | small | medium | large | " + " | ".join(f"top {h}" for h in heads) + " |",
        "|---|---|---|---|" + "---|" * len(heads),
    ]

    def cell(r: dict | None) -> str:
        return "–" if not r or not r["objects"] else f"{r['removed']}/{r['objects']} ({r['rate']:.2f})"

    for system, s in summary.items():
        b = s.get("removal_breakdown")
        if not b:
            continue
        sizes = [cell(b["by_size"].get(c)) for c in ("small", "medium", "large")]
        tops = [cell(b["by_top_height"].get(h)) for h in heads]
        lines.append(f"| {system} | " + " | ".join(sizes + tops) + " |")
    lines += [
        "",
        "## Calibration of the executed grasps",
        "",
        (
            f"ECE over {CALIBRATION_BINS} equal-width bins of predicted probability (– below "
            f"{MIN_CALIBRATION_ATTEMPTS} attempts); predicted / held are means over the type's executed grasps."
        ),
        "",
        "| system | type | attempts | predicted | held | ECE |",
        "|---|---|---|---|---|---|",
    ]
    for system, s in summary.items():
        for name, c in (s.get("calibration") or {}).items():
            ece = "–" if c["ece"] is None else f"{c['ece']:.3f}"
            lines.append(
                f"| {system} | {name} | {c['attempts']} | {c['predicted']:.2f} | {c['held']:.2f} | {ece} |"
            )
    return "\n".join(lines)


__all__ = [
    "CALIBRATION_BINS",
    "TOP_HEIGHT_BINS",
    "breakdown_markdown",
    "calibration",
    "removal_breakdown",
    "starting_tops",
]
