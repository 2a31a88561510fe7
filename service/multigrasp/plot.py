"""A PNG a person can read: the cloud from above and from the side, with grippers.

Each drawn gripper is its grasp type's simplified collision model (palm + open fingers,
``spec.collision_boxes``) placed at the candidate, as box outlines coloured by type; an
arrow marks the approach. Used by ``multigrasp propose --plot`` and ``detect --plot``.

The view frames the grippers, not the whole cloud: a real frame carries a few stray points a
metre away (sensor flyers, the floor, a wall), and axes set by them leave the grasps a speck.
:func:`view_bounds` is the drawn grippers' extent plus a margin (the points around them), or
without grippers the points' robust (1–99 %) extent plus the margin; points outside are not
drawn and the title says how many.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from multigrasp.gripper import GripperSpec

_EDGES = [(0, 1), (0, 2), (0, 4), (1, 3), (1, 5), (2, 3), (2, 6), (3, 7), (4, 5), (4, 6), (5, 7), (6, 7)]
VIEW_MARGIN = 0.08  # m around the grippers: the objects they grasp and what stands beside them
_COLOURS = ["#d62728", "#ff7f0e", "#1f77b4", "#17becf", "#2ca02c", "#9467bd", "#8c564b", "#e377c2"]


def _items(grasps_or_candidates, mask, max_grippers):
    """(position, rotation, type, label) rows to draw."""
    rows = []
    if hasattr(grasps_or_candidates, "positions"):  # Candidates (+ feasibility mask)
        cands = grasps_or_candidates
        m = np.ones((len(cands), 1), bool) if mask is None else np.asarray(mask)
        order = np.flatnonzero(m.any(axis=1))
        if len(order) > max_grippers:  # spread the drawn ones over the list, not the first few
            order = order[np.linspace(0, len(order) - 1, max_grippers).astype(int)]
        drawn = np.zeros(m.shape[1], int)
        for i in order:
            feasible = np.flatnonzero(m[i])
            t = int(feasible[np.argmin(drawn[feasible])])  # the least-drawn feasible type: show variety
            drawn[t] += 1
            rows.append((cands.positions[i], cands.rotations[i], t if mask is not None else 0, None))
    else:
        for g in list(grasps_or_candidates)[:max_grippers]:
            p = g.probability
            frame = np.asarray(g.position) - np.asarray(g.rotation)[:, 2] * getattr(g, "backoff", 0.0)
            rows.append((frame, g.rotation, g.type_index, None if p is None or np.isnan(p) else f"{p:.2f}"))
    return rows


def view_bounds(
    points: np.ndarray, focus: np.ndarray | None = None, margin: float = VIEW_MARGIN, quantile: float = 0.01
) -> tuple[np.ndarray, np.ndarray]:
    """(lo, hi) corners of the region to draw: ``focus`` (m×3: what the plot is about, e.g. the
    grippers' corners) plus ``margin``; with no focus, the ``quantile``…1 − ``quantile`` extent
    of ``points`` plus ``margin``, so a few far-away points do not set the axes."""
    focus = None if focus is None else np.asarray(focus, float).reshape(-1, 3)
    points = np.asarray(points, float).reshape(-1, 3)
    if focus is not None and len(focus):
        lo, hi = focus.min(axis=0), focus.max(axis=0)
    elif len(points):
        lo, hi = np.quantile(points, [quantile, 1.0 - quantile], axis=0)
    else:
        lo = hi = np.zeros(3)
    return lo - margin, hi + margin


def _gripper_corners(rows, spec: GripperSpec) -> np.ndarray:
    """(m×3) every drawn gripper box's corners and approach-arrow tail, world frame."""
    out = [np.zeros((0, 3))]
    for pos, rot, t, _ in rows:
        boxes = spec.collision_boxes(t)
        out.append((pos + np.einsum("ij,mkj->mki", rot, boxes.corners())).reshape(-1, 3))
        out.append(np.asarray([pos, pos - 0.06 * rot[:, 2]]))
    return np.concatenate(out)


class _Pose:
    def __init__(self, position, rotation, type_index, probability):
        self.position, self.rotation, self.type_index, self.probability = (
            position,
            rotation,
            type_index,
            probability,
        )


def plot_poses(
    points, positions, rotations, types, spec: GripperSpec, path, probabilities=None, **kw
) -> Path:
    """Array form: grippers at ``positions`` (m×3) / ``rotations`` (m×3×3) of ``types`` (m)."""
    probs = np.full(len(positions), np.nan) if probabilities is None else np.asarray(probabilities, float)
    items = [
        _Pose(np.asarray(c, float), np.asarray(r, float), int(t), p)
        for c, r, t, p in zip(positions, rotations, types, probs)
    ]
    return plot_grasps(points, items, spec, path, **kw)


def plot_grasps(points: np.ndarray, grasps_or_candidates, *args, **kwargs) -> Path:
    """Write a two-view PNG; see :func:`_plot`. Also accepts the array form
    ``plot_grasps(points, positions, rotations, types, spec, path, probabilities=...)``."""
    if isinstance(grasps_or_candidates, np.ndarray):
        return plot_poses(points, grasps_or_candidates, *args, **kwargs)
    return _plot(points, grasps_or_candidates, *args, **kwargs)


def _plot(
    points: np.ndarray,
    grasps_or_candidates,
    spec: GripperSpec,
    path: str | Path,
    title: str = "grasp candidates",
    mask: np.ndarray | None = None,
    max_grippers: int = 10,
) -> Path:
    """Write a two-view PNG (top: x–y, side: x–z) of ``points`` with grippers drawn.
    ``grasps_or_candidates``: a list of ``detect.Grasp`` (labelled with probabilities) or
    ``gen.Candidates`` with an optional k×n feasibility ``mask`` (each drawn with its first
    feasible type)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.lines import Line2D

    points = np.asarray(points, float).reshape(-1, 3)
    rows = _items(grasps_or_candidates, mask, max_grippers)
    lo, hi = view_bounds(points, _gripper_corners(rows, spec) if rows else None)
    inside = np.all((points >= lo) & (points <= hi), axis=1)
    total, points = len(points), points[inside]
    fig, axes = plt.subplots(1, 2, figsize=(14, 6.6), dpi=110)
    views = [("top view (x–y)", 0, 1), ("side view (x–z)", 0, 2)]
    shown = max(1, len(points) // 20000)
    used_types = set()
    for ax, (name, a, b) in zip(axes, views):
        if len(points):
            sel = points[::shown]
            depth = sel[:, 3 - a - b]  # shade by the coordinate the view looks along
            ax.scatter(
                sel[:, a],
                sel[:, b],
                s=1.0,
                c=depth,
                cmap="Greys",
                alpha=0.8,
                linewidths=0,
                vmin=depth.min() - 0.5 * np.ptp(depth),
                vmax=depth.max(),
            )
        for pos, rot, t, label in rows:
            colour = _COLOURS[t % len(_COLOURS)]
            used_types.add(t)
            boxes = spec.collision_boxes(t)
            corners = pos + np.einsum("ij,mkj->mki", rot, boxes.corners())
            for j, box in enumerate(corners):
                palm = j == 0  # box 0 is the palm: faint, so the fingers around the object stand out
                for e0, e1 in _EDGES:
                    ax.plot(
                        box[[e0, e1], a],
                        box[[e0, e1], b],
                        color=colour,
                        lw=0.7 if palm else 1.1,
                        alpha=0.3 if palm else 0.85,
                        ls="--" if palm else "-",
                    )
            tip = pos - 0.06 * rot[:, 2]
            ax.annotate(
                "",
                xy=(pos[a], pos[b]),
                xytext=(tip[a], tip[b]),
                arrowprops={"arrowstyle": "->", "color": colour, "lw": 1.2},
            )
            ax.plot(pos[a], pos[b], "o", ms=3, color=colour)
            if label:
                ax.text(pos[a], pos[b], f" {label}", fontsize=7, color=colour)
        ax.set_title(name)
        ax.set_xlabel("xyz"[a] + " (m)")
        ax.set_ylabel("xyz"[b] + " (m)")
        ax.set_xlim(lo[a], hi[a])
        ax.set_ylim(lo[b], hi[b])
        ax.set_aspect("equal", adjustable="box")
        ax.grid(alpha=0.3)
    handles = [
        Line2D([0], [0], color=_COLOURS[t % len(_COLOURS)], lw=2, label=spec.type_names[t])
        for t in sorted(used_types)
    ]
    if handles:
        fig.legend(handles=handles, loc="lower center", ncol=len(handles), frameon=False)
    outside = f" ({total - len(points)} outside the view)" if total > len(points) else ""
    fig.suptitle(
        f"{title}  —  {total} points{outside}, {len(rows)} grippers drawn "
        "(open fingers solid, palm dashed, arrow = approach)"
    )
    fig.tight_layout(rect=(0, 0.05, 1, 0.95))
    path = Path(path)
    fig.savefig(path)
    plt.close(fig)
    return path


__all__ = ["VIEW_MARGIN", "plot_grasps", "plot_poses", "view_bounds"]
