"""Finger placement along the approach: how far behind its sampled point each grasp's palm sits.

Why: the candidate point is the observed surface, and at the paper's fixed palm offset the
fingers of every type reach a fixed distance past it — further at the deepest of the close than
open. On an object lower than that the hand meets the table: a fixed offset either rejects
every grasp of a flat object or lets its fingertips jam on the table while closing. GPD
searches the hand's depth along the approach instead of using one offset; this module does the
same against the known scene: per (candidate, type) it takes the deepest palm position, no
deeper than the type's nominal offset (the pose the labels were simulated at), at which the
whole hand — palm, open fingers and every pose of the type's closing sweep — stays at least
``margin`` from the table plane and from every declared obstacle. A pair for which no depth
works within the type's limits is rejected.

Limits per type: a fingertip grip may back off up to ``max_backoff_fingertip`` while its
fingers still reach ``min_bite`` past the sampled point at the deepest of the close (GPD's
"initial bite": some of the object must be between the pads); an encompassing grip holds with
its palm and proximal links at the object, so it backs off at most
``max_backoff_encompassing`` (default 0: the nominal pose or nothing).

Exact, not searched on a grid: the table is a plane, so the closest approach of the whole
closing hand is its closest convex-hull vertex (:meth:`GripperSpec.closing_hull`) and the
back-off that clears it is closed form. A declared box or mesh triangle is convex: moving a
box along a line meets it for one interval of the back-off, found with the separating axes of
the box and the obstacle (each axis gives an interval; the box meets the obstacle where all of
them overlap). The answer is the smallest back-off, on a ``step`` grid, outside every interval.

A placed (candidate, type) becomes a row of :class:`Placement.candidates` whose frame is moved
back by its back-off (``Candidates.backoff``), so that every later stage — filters, crop, EVAL,
the palm and pre-grasp poses, the simulator — sees the hand exactly where it will be with the
type's nominal offset from that frame. Types of one candidate that need the same back-off
share a row (one crop).
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field

import numpy as np

from multigrasp.errors import InputError
from multigrasp.filters import Obstacles, as_obstacles
from multigrasp.gen import Candidates
from multigrasp.gripper import GripperSpec

_EPS = 1e-12


@dataclass(frozen=True)
class PlacementOptions:
    """``margin``: least clearance (m) of the whole closing hand from the table and declared
    obstacles; ``min_bite``: how far past the sampled point a backed-off hand's fingers must
    still reach at the deepest of the close; ``max_backoff_fingertip`` /
    ``max_backoff_encompassing``: the farthest a type's palm moves back from its nominal offset;
    ``step``: back-offs are rounded up to multiples of it (types needing about the same share a
    row and a crop)."""

    margin: float = 0.002
    min_bite: float = 0.01
    max_backoff_fingertip: float = 0.04
    max_backoff_encompassing: float = 0.0
    step: float = 0.001

    def validated(self) -> PlacementOptions:
        checks = {
            "margin": (0.0, 0.05),
            "min_bite": (0.0, 0.1),
            "max_backoff_fingertip": (0.0, 0.2),
            "max_backoff_encompassing": (0.0, 0.2),
            "step": (1e-4, 0.02),
        }
        for name, (lo, hi) in checks.items():
            v = getattr(self, name)
            if not isinstance(v, (int, float)) or not math.isfinite(v) or not lo <= v <= hi:
                raise InputError(f"must be a number of metres between {lo} and {hi}", f"placement.{name}")
        return self

    def max_backoff(self, spec: GripperSpec) -> np.ndarray:
        """(n,) the largest back-off per type: its grip's limit, and for any back-off the
        fingers still biting ``min_bite`` past the sampled point."""
        out = np.zeros(spec.n_types)
        for t in spec.grasp_types:
            grip = self.max_backoff_fingertip if t.grip == "fingertip" else self.max_backoff_encompassing
            out[t.index] = max(0.0, min(grip, spec.closing_reach(t.index) - self.min_bite))
        return out


@dataclass
class Placement:
    """The placed rows: ``candidates`` (frames moved back by ``candidates.backoff``),
    ``types`` (rows × n bool: the types each row carries; every placed (candidate, type) pair
    is in exactly one row), ``source`` (rows: the sampled candidate of each row), ``backoff``
    (k × n: per sampled pair, NaN where no depth works), ``pairs`` (k·n) and ``counts``."""

    candidates: Candidates
    types: np.ndarray
    source: np.ndarray
    backoff: np.ndarray
    pairs: int
    counts: dict[str, int] = field(default_factory=dict)
    timings: dict[str, float] = field(default_factory=dict)


# ---- the table plane: closed form ---------------------------------------------------------------
def _plane_backoff(spec: GripperSpec, i: int, rotations, positions, plane, margin) -> np.ndarray:
    """(k,) the least back-off that keeps type i's closing hull ``margin`` above the plane
    (0 if it already is; inf where moving back cannot help: the approach runs along it)."""
    n, d = plane[:3], float(plane[3])
    rn = rotations.transpose(0, 2, 1) @ n  # the plane normal in each gripper frame
    dist = (positions @ n + d)[:, None] + rn @ spec.closing_hull(i).T  # k×H signed distances
    need = margin - dist.min(axis=1)
    rise = -rn[:, 2]  # clearance gained per metre moved back along −approach
    out = np.zeros(len(positions))
    short = need > 0
    with np.errstate(divide="ignore", invalid="ignore"):
        out[short] = np.where(rise[short] > 1e-9, need[short] / rise[short], np.inf)
    return out


# ---- convex obstacles: one interval per (hand box, obstacle) -----------------------------------
@dataclass(frozen=True)
class _Convex:
    """Convex obstacle pieces in the world: vertices (P×V×3), face normals (P×F×3), edge
    directions (P×E×3), bounding spheres (P×3, P)."""

    vertices: np.ndarray
    normals: np.ndarray
    edges: np.ndarray
    centre: np.ndarray
    radius: np.ndarray


def _convex_pieces(obst: Obstacles) -> list[_Convex]:
    out = []
    if obst.boxes is not None and len(obst.boxes):
        b = obst.boxes
        axes = np.moveaxis(b.rotations, -1, -2)  # rows = the box's axes
        out.append(_Convex(b.corners(), axes, axes, b.centers, np.linalg.norm(b.half_extents, axis=1)))
    if obst.meshes:
        tri = np.concatenate([v[f] for v, f in obst.meshes])  # T×3×3
        edges = tri[:, [1, 2, 0]] - tri
        normals = np.cross(edges[:, 0], edges[:, 1])[:, None]
        centre = tri.mean(axis=1)
        out.append(_Convex(tri, normals, edges, centre, np.linalg.norm(tri - centre[:, None], axis=2).max(1)))
    return out


def _unit(v: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    norm = np.linalg.norm(v, axis=-1, keepdims=True)
    ok = norm[..., 0] > 1e-9
    return v / np.where(ok[..., None], norm, 1.0), ok


def _axis_intervals(L, ok, a_ax, half, centre, verts, margin):
    """Per row, the back-off interval (lo, hi) on which the hand box (rows ``a_ax`` R×3×3,
    ``half`` R×3, ``centre`` R×3, moved by −δ·z) and the convex piece (``verts`` R×V×3) are
    closer than ``margin`` along every axis of ``L`` (R×nL×3 unit, ``ok`` where defined)."""
    ra = (np.abs(L @ a_ax.transpose(0, 2, 1)) @ half[:, :, None])[..., 0]
    pa = (L @ centre[:, :, None])[..., 0]
    proj = L @ verts.transpose(0, 2, 1)  # R×nL×V
    pmax, pmin = proj[..., 0].copy(), proj[..., 0].copy()
    for v in range(1, proj.shape[-1]):  # a short loop beats a reduction over a short last axis
        np.maximum(pmax, proj[..., v], out=pmax)
        np.minimum(pmin, proj[..., v], out=pmin)
    u1 = pa - ra - pmax - margin  # overlap ⇔ u1 < δ·w < u2 on every axis
    u2 = pa + ra - pmin + margin
    w = L[..., 2]
    flat = np.abs(w) < 1e-12
    safe = np.where(flat, 1.0, w)
    a, b = u1 / safe, u2 / safe
    lo = np.where(w > 0, a, b)
    hi = np.where(w > 0, b, a)
    always = (u1 < 0) & (u2 > 0)
    lo = np.where(flat, np.where(always, -np.inf, np.inf), lo)
    hi = np.where(flat, np.where(always, np.inf, -np.inf), hi)
    lo = np.where(ok, lo, -np.inf)  # a degenerate axis (parallel edges) separates nothing
    hi = np.where(ok, hi, np.inf)
    return lo.max(axis=1), hi.min(axis=1)


def _intervals(boxes, verts, normals, edges, margin):
    """Back-off intervals (lo, hi), each Q×m, where hand box a (gripper frame, moved by
    −δ·z) comes closer than ``margin`` to convex piece q (given in that candidate's gripper
    frame); lo ≥ hi where it never does. The face axes first; the edge–edge axes only for
    the pairs those leave overlapping (most are separated by a face)."""
    q, m = len(verts), len(boxes)
    a_ax = np.moveaxis(boxes.rotations, -1, -2)  # m×3×3 rows
    qi, mi = (g.ravel() for g in np.meshgrid(np.arange(q), np.arange(m), indexing="ij"))
    faces, ok = _unit(np.concatenate([a_ax[mi], normals[qi]], axis=1))
    args = (a_ax[mi], boxes.half_extents[mi], boxes.centers[mi], verts[qi], margin)
    lo, hi = _axis_intervals(faces, ok, *args)
    rest = np.flatnonzero(lo < hi)
    if len(rest):
        cross = np.cross(a_ax[mi[rest], :, None, :], edges[qi[rest], None, :, :]).reshape(len(rest), -1, 3)
        L, ok = _unit(cross)
        lo2, hi2 = _axis_intervals(L, ok, *(x[rest] for x in args[:4]), margin)
        lo[rest], hi[rest] = np.maximum(lo[rest], lo2), np.minimum(hi[rest], hi2)
    return lo.reshape(q, m), hi.reshape(q, m)


def _near_pairs(spec, i, positions, rotations, piece: _Convex, reach, margin):
    """(candidate, piece) pairs close enough to matter: the piece's bounding sphere meets
    the segment the hand's bounding sphere centre travels over the back-off range."""
    corners = spec.closing_boxes(i).corners().reshape(-1, 3)
    lo, hi = corners.min(0), corners.max(0)
    centre, radius = (lo + hi) / 2, float(np.linalg.norm(hi - lo) / 2)
    start = positions + rotations @ centre  # k×3, at δ = 0
    back = -rotations[:, :, 2]  # direction of motion as δ grows
    rel = piece.centre[None] - start[:, None]  # k×P×3
    t = np.clip(np.einsum("kpi,ki->kp", rel, back), 0.0, reach)
    gap = np.linalg.norm(rel - t[..., None] * back[:, None], axis=-1)
    return np.nonzero(gap < radius + piece.radius[None] + margin)


def _first_free(start, cand, lo, hi, step, limit) -> np.ndarray:
    """Per candidate the smallest back-off ≥ ``start`` on the ``step`` grid (or ``limit``
    itself) that lies in none of its intervals (``cand``: owner of each interval); inf where
    every one up to ``limit`` does."""
    v = _grid_up(start, step, limit)
    for _ in range(1000):
        inside = (lo < v[cand]) & (v[cand] < hi)
        if not inside.any():
            break
        jump = np.full(len(v), -np.inf)
        np.maximum.at(jump, cand[inside], hi[inside])
        v = np.where(jump > v, _grid_up(jump, step, limit), v)
    return v


def _grid_up(v: np.ndarray, step: float, limit: float) -> np.ndarray:
    """``v`` rounded up to the step grid, capped at ``limit``; inf beyond it."""
    with np.errstate(invalid="ignore", over="ignore"):
        up = np.where(v > 0, np.ceil(np.where(np.isfinite(v), v, 0.0) / step - 1e-9) * step, 0.0)
    return np.where(v <= limit + 1e-12, np.minimum(up, limit), np.inf)


def backoffs(
    candidates: Candidates,
    spec: GripperSpec,
    table_plane=None,
    obstacles=None,
    options: PlacementOptions | None = None,
) -> np.ndarray:
    """(k × n) per (candidate, type) the back-off (m) behind the nominal palm offset that
    keeps the whole closing hand ``margin`` clear of the table and the obstacles; NaN where
    none within the type's limit does."""
    opt = (options or PlacementOptions()).validated()
    obst = as_obstacles(obstacles)
    k, n = len(candidates), spec.n_types
    out = np.zeros((k, n))
    if k == 0:
        return out
    pos, rot = candidates.positions, candidates.rotations
    limit = opt.max_backoff(spec)
    pieces = _convex_pieces(obst)
    for i in range(n):
        start = np.zeros(k)
        if table_plane is not None:
            start = _plane_backoff(spec, i, rot, pos, np.asarray(table_plane, float), opt.margin)
        los, his, owners = [], [], []
        for piece in pieces:
            ci, pi = _near_pairs(spec, i, pos, rot, piece, limit[i], opt.margin)
            live = np.isfinite(start[ci])  # pairs the table already rejects need no more
            ci, pi = ci[live], pi[live]
            if not len(ci):
                continue
            r, c = rot[ci], pos[ci]  # the pieces in each candidate's gripper frame
            verts = np.einsum("qji,qvj->qvi", r, piece.vertices[pi] - c[:, None])
            normals = np.einsum("qji,qvj->qvi", r, piece.normals[pi])
            edges = np.einsum("qji,qvj->qvi", r, piece.edges[pi])
            lo, hi = _intervals(spec.closing_boxes(i), verts, normals, edges, opt.margin)
            los.append(lo.ravel())
            his.append(hi.ravel())
            owners.append(np.repeat(ci, lo.shape[1]))
        if los:
            lo, hi, own = np.concatenate(los), np.concatenate(his), np.concatenate(owners)
            live = lo < hi
            start = _first_free(start, own[live], lo[live], hi[live], opt.step, limit[i])
        else:
            start = _grid_up(start, opt.step, limit[i])
        out[:, i] = np.where(np.isfinite(start), start, np.nan)
    return out


def place(
    candidates: Candidates,
    spec: GripperSpec,
    table_plane=None,
    obstacles=None,
    options: PlacementOptions | None = None,
) -> Placement:
    """The placed rows of ``candidates``: row j < k is sampled candidate j at the nominal
    palm offset, carrying the types placed there (possibly none); after them, one row per
    (candidate, distinct back-off > 0), carrying the types placed at that back-off, in
    candidate then back-off order. So a scene whose hands all fit keeps exactly its k rows."""
    t0 = time.perf_counter()
    k, n = len(candidates), spec.n_types
    back = backoffs(candidates, spec, table_plane, obstacles, options)
    placed = np.isfinite(back)
    key = np.where(placed, np.round(back, 6), np.inf)
    src, bo, types = [np.arange(k)], [np.zeros(k)], [placed & (key == 0)]
    moved = placed & (key > 0)
    js, ts = np.nonzero(moved)
    if len(js):
        groups, first = np.unique(np.c_[js, key[js, ts]], axis=0, return_inverse=True)
        first = first.ravel()
        extra = np.zeros((len(groups), n), bool)
        extra[first, ts] = True
        src.append(groups[:, 0].astype(np.int64))
        bo.append(groups[:, 1])
        types.append(extra)
    src, bo, types = np.concatenate(src).astype(np.int64), np.concatenate(bo), np.concatenate(types)
    rot = candidates.rotations[src]
    prior = 0.0 if candidates.backoff is None else candidates.backoff[src]
    rows = Candidates(
        candidates.positions[src] - rot[:, :, 2] * bo[:, None],
        rot,
        candidates.point_index[src],
        bo + prior,
    )
    counts = {
        "after_placement": int(placed.sum()),
        "no_placement": int(k * n - placed.sum()),
        "backed_off": int(moved.sum()),
        "placed_rows": len(src),
    }
    timings = {"placement_ms": (time.perf_counter() - t0) * 1e3}
    return Placement(rows, types, src, back, k * n, counts, timings)


__all__ = ["Placement", "PlacementOptions", "backoffs", "place"]
