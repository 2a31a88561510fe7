"""The scoring budget: which feasible candidates EVAL scores when more are feasible than it may.

Stage between the filters and TF/EVAL (``detect._propose_once``). Why a budget: since the
candidates are sampled where they can succeed, about half of them survive the filters, and the
network's cost grows with every crop it scores while the ranked list needs only a spread of
good poses. Why a spread and not the first or a random ``budget``: scores are unknown before
EVAL, and good grasps cluster on objects, so covering every object and side keeps the best
grasp and a distinct top of the list.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    from multigrasp.gen import Candidates
    from multigrasp.placement import Placement

# crops EVAL scores per round at most (0 / None: every feasible candidate); the measurements
# behind the number: docs/decisions.md, "Scoring budget"
DEFAULT_MAX_SCORED = 64


def farthest_first(points: np.ndarray, count: int, seed: int) -> np.ndarray:
    """Indices of ``count`` of ``points`` (m×3) in farthest-point order from a seeded start:
    each next one the farthest from all chosen so far, so any prefix is spread over the points.
    Points that coincide with a chosen one come last (their distance is 0)."""
    n = len(points)
    count = min(int(count), n)
    order = np.empty(count, np.int64)
    if count == 0:
        return order
    order[0] = np.random.default_rng(seed).integers(n)
    dist = np.sum((points - points[order[0]]) ** 2, axis=1)
    for i in range(1, count):
        order[i] = int(np.argmax(dist))
        np.minimum(dist, np.sum((points - points[order[i]]) ** 2, axis=1), out=dist)
    return order


def within_budget(
    rows: np.ndarray,
    cands: Candidates,
    placed: Placement | None,
    budget: int | None,
    seed: int,
) -> np.ndarray:
    """The candidate ``rows`` (sorted) EVAL scores under a budget of ``budget`` crops: all of
    them when they fit (or ``budget`` is 0 / None), else a farthest-point spread of their
    *poses* over the scene (sampled points, seeded start), each pose with all the rows the
    finger placement split it into, cut at ``budget`` rows.

    Why a spread and not the first or a random ``budget``: scores are unknown before EVAL, and
    good grasps cluster on objects, so covering every object and side keeps the best grasp and
    a distinct top of the list; measured against scoring all in docs/decisions.md."""
    rows = np.asarray(rows, np.int64)
    if not budget or len(rows) <= budget:
        return rows
    pose = rows if placed is None else placed.source[rows]
    poses, first, inverse = np.unique(pose, return_index=True, return_inverse=True)
    order = farthest_first(cands.sampled_points[rows[first]], min(int(budget), len(poses)), seed)
    rank = np.full(len(poses), len(poses), np.int64)
    rank[order] = np.arange(len(order))
    by_rank = np.argsort(rank[inverse.reshape(-1)], kind="stable")[: int(budget)]
    return np.sort(rows[by_rank])


__all__ = ["DEFAULT_MAX_SCORED", "farthest_first", "within_budget"]
