"""Reliability diagrams of served probabilities against reported outcomes, one panel per type.

Why a reliability diagram: it shows at a glance whether the network's "0.8" holds 80 % of
the time — points on the diagonal are calibrated, below it over-confident (the paper's
network "incorrectly predicted that unstable grasps would succeed" in clutter). Error bars
are each bin's Wilson 95 % interval; the grey bars how many outcomes fell in the bin.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any


def reliability_png(summary: dict[str, Any], path: str | Path, title: str = "") -> Path:
    """Draw ``summary`` (the ``GET /outcomes/summary`` body) to ``path``; one panel per grasp
    type with outcomes, and one for all types together."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    panels = [(t, b) for t, b in summary["types"].items() if b["executed"]]
    panels.append(("all types", summary["all"]))
    cols = min(3, len(panels))
    rows = (len(panels) + cols - 1) // cols
    fig, axes = plt.subplots(rows, cols, figsize=(4.2 * cols, 4.0 * rows), squeeze=False)
    for ax in axes.flat[len(panels) :]:
        ax.axis("off")
    for ax, (name, block) in zip(axes.flat, panels):
        ax.plot([0, 1], [0, 1], ls="--", c="0.6", lw=1, label="calibrated")
        cells = [c for c in block["reliability"] if c["n"]]
        counts = ax.twinx()
        counts.bar(
            [(c["bin"][0] + c["bin"][1]) / 2 for c in block["reliability"]],
            [c["n"] for c in block["reliability"]],
            width=0.09,
            color="0.85",
            zorder=0,
        )
        counts.set_ylabel("outcomes in bin", color="0.5")
        counts.tick_params(axis="y", colors="0.5")
        ax.set_zorder(counts.get_zorder() + 1)
        ax.patch.set_visible(False)
        if cells:
            x = [c["mean_predicted"] for c in cells]
            y = [c["observed"] for c in cells]
            lo = [c["observed"] - c["ci95"][0] for c in cells]
            hi = [c["ci95"][1] - c["observed"] for c in cells]
            ax.errorbar(x, y, yerr=[lo, hi], fmt="o-", c="tab:blue", capsize=3, label="observed (95 % CI)")
        rate = block["success_rate"]
        ci = block["ci95"] or [0, 0]
        ax.set_title(
            f"{name}: n={block['executed']}, success {rate:.0%} [{ci[0]:.0%}, {ci[1]:.0%}]\n"
            f"mean predicted {block['mean_predicted']:.2f}, Brier {block['brier']:.3f}",
            fontsize=9,
        )
        ax.set_xlim(0, 1)
        ax.set_ylim(0, 1)
        ax.set_xlabel("predicted probability")
        ax.set_ylabel("observed success rate")
        ax.legend(loc="upper left", fontsize=7)
    if title:
        fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path
