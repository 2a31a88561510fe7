"""The benchmark's outputs: the Table II summary (markdown + JSON, printed), a per-attempt
log (JSON lines) and one PNG per trial of the initial scene with the executed grasps.

Why pooled rates: the paper reports success rate = successful grasps / attempted grasps and
removal rate = objects removed / objects initially on the table over its ten trials; every
trial starts with the same number of objects, so pooling equals averaging the trials.

Why these intervals (95 %): Wilson's score interval (:func:`multigrasp.intervals.wilson`,
the one the outcome summary uses) for the success rate (successes / attempts) and the removal
rate (objects removed / objects placed, pooled over trials); a seeded percentile bootstrap over
trials for attempts per trial (a count, not a rate). Wilson treats the objects of one trial as
independent, which they are not quite (a trial that stops early loses several at once), so the
removal interval is if anything too narrow: "beyond the intervals" (non-overlapping) is the
conservative reading the report states for 5Type against each other system.
"""

from __future__ import annotations

import json
from collections import Counter
from pathlib import Path

import numpy as np
from scipy.stats import bootstrap

from multigrasp.atomic import write_text
from multigrasp.intervals import wilson
from multigrasp.sim.clearing import breakdown

# Paper Table II (real robot, 10 trials of 13 objects).
PAPER = {
    "5type": {
        "success_rate": 0.808,
        "attempts": 125,
        "removal_rate": 0.808,
        "types_executed": {
            "wide_power": 3,
            "wide_precision": 33,
            "basic_power": 6,
            "basic_precision": 38,
            "pincher": 45,
        },
    },
    "2type": {"success_rate": 0.692, "attempts": 120, "removal_rate": 0.654},
    "1type": {"success_rate": 0.825, "attempts": 114, "removal_rate": 0.723},
}
CAUSE_COLOURS = {
    "success": "#2ca02c",
    "missed": "#9467bd",
    "not_lifted": "#d62728",
    "dropped_in_transit": "#ff7f0e",
    "sim_failure": "#7f7f7f",
}
BOOTSTRAP_SEED = 0
BOOTSTRAP_RESAMPLES = 10_000


def bootstrap_mean_ci(values, level: float = 0.95, seed: int = BOOTSTRAP_SEED) -> list[float] | None:
    """Percentile bootstrap interval of the mean of per-trial ``values`` (seeded: the same
    trials give the same interval); one trial gives a zero-width interval, none gives None."""
    x = np.asarray(values, dtype=np.float64)
    if len(x) == 0:
        return None
    if len(x) == 1 or np.all(x == x[0]):
        return [float(x[0]), float(x[0])]
    res = bootstrap(
        (x,),
        np.mean,
        confidence_level=level,
        n_resamples=BOOTSTRAP_RESAMPLES,
        method="percentile",
        rng=np.random.default_rng(seed),
    )
    return [float(res.confidence_interval.low), float(res.confidence_interval.high)]


def removal_comparison(summary: dict[str, dict], reference: str = "5type") -> list[dict]:
    """``reference``'s removal rate against every other system's: ``beats`` / ``below`` when
    the 95 % intervals do not overlap, ``overlap`` (cannot tell apart) when they do."""
    ref = summary.get(reference)
    out = []
    if ref is None or ref.get("removal_ci") is None:
        return out
    lo, hi = ref["removal_ci"]
    for system, s in summary.items():
        if system == reference or s.get("removal_ci") is None:
            continue
        olo, ohi = s["removal_ci"]
        verdict = "beats" if lo > ohi else "below" if hi < olo else "overlap"
        out.append(
            {
                "system": system,
                "verdict": verdict,
                "reference": reference,
                "reference_removal": ref["removal_rate"],
                "removal": s["removal_rate"],
            }
        )
    return out


def comparison_markdown(summary: dict[str, dict], reference: str = "5type") -> str:
    """One sentence per other system: does ``reference``'s removal beat it beyond the intervals?"""
    lines = []
    for c in removal_comparison(summary, reference):
        s, r = summary[c["system"]], summary[reference]
        ri, si = _ci(r["removal_ci"]), _ci(s["removal_ci"])
        if c["verdict"] == "beats":
            text = f"beats {c['system']} beyond the 95 % intervals"
        elif c["verdict"] == "below":
            text = f"is below {c['system']} beyond the 95 % intervals"
        else:
            text = f"does not beat {c['system']} beyond the 95 % intervals (they overlap: within noise)"
        lines.append(
            f"- {reference} removal {r['removal_rate']:.3f} {ri} {text}: {c['system']} "
            f"{s['removal_rate']:.3f} {si}."
        )
    return "\n".join(lines) if lines else f"- no {reference} row, or no other system, to compare."


def _ci(ci: list[float] | None) -> str:
    return f"[{ci[0]:.2f}, {ci[1]:.2f}]" if ci else "[—]"


SHORT = {
    "wide_power": "WPw",
    "wide_precision": "WPr",
    "basic_power": "BPw",
    "basic_precision": "BPr",
    "pincher": "Pin",
}


def summarise(results: list[dict]) -> dict[str, dict]:
    """Per system: the Table II columns and the failure analysis, from trial results."""
    by_system: dict[str, list[dict]] = {}
    for r in results:
        by_system.setdefault(r["system"], []).append(r)
    out = {}
    for system, rs in by_system.items():
        attempts = sum(r["attempts"] for r in rs)
        successes = sum(r["successes"] for r in rs)
        initial = sum(r["initial_objects"] for r in rs)
        removed = sum(r["removed"] for r in rs)
        log = [a for r in rs for a in r["attempt_log"]]
        lat = [x for r in rs for x in r["latency_ms"]]
        srv = [x for r in rs for x in r["server_ms"] if np.isfinite(x)]
        out[system] = {
            "trials": len(rs),
            "success_rate": successes / attempts if attempts else 0.0,
            "attempts": attempts,
            "successes": successes,
            "failures": attempts - successes,
            "removal_rate": removed / initial if initial else 0.0,
            "success_ci": wilson(successes, attempts),
            "removal_ci": wilson(removed, initial),
            "attempts_per_trial": attempts / len(rs),
            "attempts_per_trial_ci": bootstrap_mean_ci([r["attempts"] for r in rs]),
            "removed": removed,
            "initial_objects": initial,
            "types_executed": dict(sorted(Counter(a["type"] for a in log).items())),
            "types_succeeded": dict(
                sorted(Counter(a["type"] for a in log if a["outcome"] == "success").items())
            ),
            "multi_object_picks": sum(a["multi_object"] for a in log),
            "multi_object_contacts": sum(len(a["touched"]) > 1 for a in log),
            "failures_by_cause": dict(
                sorted(Counter(a["cause"] for a in log if a["outcome"] != "success").items())
            ),
            "stop_reasons": dict(sorted(Counter(r["stop_reason"] for r in rs).items())),
            "planning_failures": sum(r["planning_failures"] for r in rs),
            "put_backs": sum(r["put_backs"] for r in rs),
            "service_requests": len(lat),
            "mean_service_latency_ms": float(np.mean(lat)) if lat else None,
            "p50_service_latency_ms": float(np.median(lat)) if lat else None,
            "mean_server_total_ms": float(np.mean(srv)) if srv else None,
            "model": rs[0].get("model"),
            "model_types": rs[0].get("model_types"),
            "masked": any(r.get("masked") for r in rs),
            "paper": PAPER.get(system),
        }
    return out


def table_markdown(summary: dict[str, dict]) -> str:
    lines = [
        (
            "| system | trials | success rate [95 % CI] | attempts (per trial [95 % CI]) | removal rate [95 % CI] | "
            "paper (success / attempts / removal, 10 trials) |"
        ),
        "|---|---|---|---|---|---|",
    ]
    for system, s in summary.items():
        p = s["paper"]
        ref = f"{p['success_rate']:.3f} / {p['attempts']} / {p['removal_rate']:.3f}" if p else "—"
        apt = s.get("attempts_per_trial_ci")
        per = f"{s['attempts_per_trial']:.1f} [{apt[0]:.1f}, {apt[1]:.1f}]" if apt else "—"
        lines.append(
            f"| {system} | {s['trials']} | {s['success_rate']:.3f} ({s['successes']}/{s['attempts']}) "
            f"{_ci(s.get('success_ci'))} | {s['attempts']} ({per}) | {s['removal_rate']:.3f} "
            f"({s['removed']}/{s['initial_objects']}) {_ci(s.get('removal_ci'))} | {ref} |"
        )
    return "\n".join(lines)


def details_markdown(summary: dict[str, dict]) -> str:
    lines = [
        (
            "| system | types executed (succeeded) | multi-object picks (grasps touching >1) | failures by cause | stops | "
            "planning failures | put back | mean latency (ms) | model |"
        ),
        "|---|---|---|---|---|---|---|---|---|",
    ]
    for system, s in summary.items():
        types = (
            ", ".join(f"{t} {n} ({s['types_succeeded'].get(t, 0)})" for t, n in s["types_executed"].items())
            or "—"
        )
        causes = ", ".join(f"{c} {n}" for c, n in s["failures_by_cause"].items()) or "—"
        stops = ", ".join(f"{c} {n}" for c, n in s["stop_reasons"].items())
        lat = f"{s['mean_service_latency_ms']:.0f}" if s["mean_service_latency_ms"] is not None else "—"
        model = f"{s['model']} ({'masked to ' + system if s['masked'] else 'own types'})"
        lines.append(
            f"| {system} | {types} | {s['multi_object_picks']} ({s['multi_object_contacts']}) | {causes} | {stops} | "
            f"{s['planning_failures']} | {s['put_backs']} | {lat} | {model} |"
        )
    return "\n".join(lines)


def scene_check(results: list[dict]) -> dict:
    """Did every system of each trial start from the same table? The comparison between
    systems is paired by trial, so a trial whose systems saw different scenes (a scene cache
    made by other code) would quietly compare unlike with unlike."""
    from multigrasp.sim.clearing.scene import scene_digest  # PyBullet: the readers start without it

    by_trial: dict[tuple[int, int], dict[str, str]] = {}
    for r in results:
        by_trial.setdefault((r["seed"], r["trial"]), {})[r["system"]] = scene_digest(r["scene"])
    differing = [
        {"seed": seed, "trial": trial, "digests": digests}
        for (seed, trial), digests in sorted(by_trial.items())
        if len(set(digests.values())) > 1
    ]
    return {"tables": len(by_trial), "identical_across_systems": not differing, "differing": differing}


def _scene_line(check: dict) -> str:
    if check["identical_across_systems"]:
        return (
            f"Every system started each of the {check['tables']} trials from the same table (`scene_digest`)."
        )
    where = ", ".join(f"seed {d['seed']} trial {d['trial']}" for d in check["differing"])
    return (
        f"**Warning: the systems did not start from the same table in {len(check['differing'])} of "
        f"{check['tables']} trials ({where}); the comparison is not paired there.**"
    )


def add_breakdown(summary: dict[str, dict], results: list[dict]) -> None:
    """Per system in ``summary``: removal by size and starting top height, and the calibration
    of its executed grasps (:mod:`multigrasp.sim.clearing.breakdown`); trials without their
    recorded scene give no removal breakdown."""
    tops: dict[str, list[float]] = {}
    for r in results:
        if r.get("scene") and r.get("scene_digest") and r["scene_digest"] not in tops:
            tops[r["scene_digest"]] = breakdown.starting_tops(r["scene"])
    for system, s in summary.items():
        rs = [r for r in results if r["system"] == system]
        if all(r.get("scene_digest") in tops for r in rs):
            s["removal_breakdown"] = breakdown.removal_breakdown(rs, tops)
        s["calibration"] = breakdown.calibration([a for r in rs for a in r["attempt_log"]])


def write(out: str | Path, results: list[dict], meta: dict) -> dict:
    """report.md, report.json and attempts.jsonl under ``out`` (each written atomically);
    returns the summary."""
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    summary = summarise(results)
    add_breakdown(summary, results)
    scenes = scene_check(results)
    write_text(
        out / "attempts.jsonl",
        "".join(
            json.dumps({**a, "scene_seed": r["scene_seed"], "scene_digest": r.get("scene_digest")}) + "\n"
            for r in results
            for a in r["attempt_log"]
        ),
    )
    per_trial = [
        {k: v for k, v in r.items() if k not in ("attempt_log", "scene", "latency_ms", "server_ms")}
        for r in results
    ]
    write_text(
        out / "report.json",
        json.dumps({"meta": meta, "summary": summary, "scenes": scenes, "trials": per_trial}, indent=1),
    )
    md = [
        "# Clearing benchmark (paper Table II protocol, simulated)",
        "",
        (
            f"{meta.get('trials')} trial(s) per system, seed(s) {', '.join(map(str, meta.get('seeds') or [meta.get('seed')]))}, "
            f"{meta.get('n_large')} large + {meta.get('n_pile')} pile objects from the test split."
        ),
        "",
        table_markdown(summary),
        "",
        _scene_line(scenes),
        "",
        (
            "Intervals: Wilson 95 % for the rates (removal pooled over trials), a seeded bootstrap over trials "
            "for attempts per trial. Does 5type's removal beat each other system beyond the intervals "
            "(non-overlapping)?"
        ),
        "",
        comparison_markdown(summary),
        "",
        "## Failure analysis",
        "",
        details_markdown(summary),
        "",
        breakdown.breakdown_markdown(summary),
        "",
        "Paper, 5Type over its 10 trials: "
        + ", ".join(f"{t} {n}" for t, n in PAPER["5type"]["types_executed"].items())
        + " grasps executed.",
        "",
        (
            "Per-attempt log: `attempts.jsonl`; per-trial pictures: "
            + ("`seed*/trials/*.png`" if len(meta.get("seeds") or []) > 1 else "`trials/*.png`")
            + " (initial scene, executed grasps "
            "coloured by outcome: green success, purple missed, red not lifted, orange dropped in transit, grey simulator failure; "
            "each marker is where that grasp was aimed, on the objects as they lay at the time, which may have moved "
            "since the picture)."
        ),
    ]
    write_text(out / "report.md", "\n".join(md) + "\n")
    return summary


def trial_png(path: Path, rgb: np.ndarray, pose: np.ndarray, result: dict, spec) -> Path:
    """The initial scene from above with every executed grasp: a dot at its candidate point,
    an arrow along its approach, its attempt number and type, coloured by outcome."""
    import matplotlib  # heavy, for the figures only

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.lines import Line2D

    from multigrasp.sim.clearing.cameras import project  # PyBullet

    fig, ax = plt.subplots(figsize=(8, 6.4), dpi=100)
    ax.imshow(rgb)
    for a in result["attempt_log"]:
        c = np.asarray(a["contact_point"])
        tail = c - 0.07 * np.asarray(a["approach"])
        (u, v), (ut, vt) = project(np.stack([c, tail]), pose)
        colour = CAUSE_COLOURS.get(a["cause"], "k")
        ax.annotate(
            "", xy=(u, v), xytext=(ut, vt), arrowprops={"arrowstyle": "->", "color": colour, "lw": 1.6}
        )
        ax.plot(u, v, "o", ms=5, color=colour, mec="k", mew=0.5)
        ax.text(
            u + 4,
            v - 4,
            f"{a['attempt']}:{SHORT.get(a['type'], a['type'])}",
            color=colour,
            fontsize=7,
            bbox={"facecolor": "white", "alpha": 0.6, "lw": 0, "pad": 0.5},
        )
    handles = [Line2D([0], [0], marker="o", color=c, lw=0, label=k) for k, c in CAUSE_COLOURS.items()]
    ax.legend(handles=handles, loc="lower right", fontsize=7, framealpha=0.8)
    ax.set_title(
        f"{result['system']} trial {result['trial']}: removed {result['removed']}/{result['initial_objects']}, "
        f"{result['successes']}/{result['attempts']} grasps succeeded, stop: {result['stop_reason']}",
        fontsize=9,
    )
    ax.axis("off")
    fig.tight_layout()
    path = Path(path)
    fig.savefig(path)
    plt.close(fig)
    return path


def print_summary(summary: dict[str, dict], file=None) -> None:
    print(table_markdown(summary), file=file)
    print(file=file)
    if len(summary) > 1:
        print(comparison_markdown(summary), file=file)
        print(file=file)
    print(details_markdown(summary), file=file)


__all__ = [
    "PAPER",
    "bootstrap_mean_ci",
    "comparison_markdown",
    "print_summary",
    "removal_comparison",
    "summarise",
    "table_markdown",
    "trial_png",
    "wilson",
    "write",
]
