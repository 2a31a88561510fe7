"""Exact collision of the gripper's boxes with triangle-mesh obstacles, without PyBullet.

Why: a request may declare static mesh obstacles (a shelf, a bin) beside the table; the
scene check must answer for them wherever the service runs, and the serving install (the
container image) carries no simulator. A box and a triangle are both convex polytopes, so
the separating-axis theorem decides their intersection exactly with a finite set of axes:
the box's three face normals, the triangle's normal and the nine cross products of a box
edge with a triangle edge. The approach from the pre-grasp pose is a straight translation
by ``v``, so the swept box is the convex hull of the box at its two ends: its faces add the
axes ``v × box edge`` and its edges add ``v × triangle edge`` — 19 axes in all.

What is returned is the overlap depth, not only a yes/no: the smallest overlap of the two
projections over those axes, which for intersecting convex polytopes is the penetration
depth (the shortest translation that separates them, what PyBullet's contact reports). The
caller compares it with the same contact margin as for planes and boxes, so "touching" is
treated alike everywhere; the PyBullet check (``filters.scene_collision_pybullet``) stays as
the reference the tests compare with.

A mesh is a surface: a box wholly inside a closed mesh does not touch any triangle and is
not a collision (as in PyBullet's concave triangle meshes).

Cost: the triangles are listed in a uniform grid once per call; each placed box visits only
the cells its bounds touch, rejects triangles by their bounds, and gives the 19-axis test to
the few that remain, in one compiled loop.
"""

from __future__ import annotations

import numpy as np

from multigrasp import _kernels as _k
from multigrasp.gripper import Boxes

AXIS_EPS = 1e-9  # a cross product of (near) parallel unit directions defines no axis
GRID_CELL = 0.02  # m: the triangle grid's cell, about a finger box's size
GRID_MAX_DIM = 128  # cells per axis at most (a large mesh gets coarser cells)


def triangles(meshes) -> np.ndarray:
    """(T×3×3 float64) every triangle of ``meshes`` (a sequence of (vertices V×3, faces F×3))
    as its three world-frame vertices."""
    parts = [np.asarray(v, np.float64)[np.asarray(f, np.int64)] for v, f in meshes]
    return np.ascontiguousarray(np.concatenate(parts) if parts else np.zeros((0, 3, 3)))


@_k._njit()
def _axis(a, ax, tn, te, v, axis):  # pragma: no cover - compiled
    """Candidate separating axis ``a`` (0–18, unnormalised) into ``axis``."""
    if a < 3:
        axis[0], axis[1], axis[2] = ax[a, 0], ax[a, 1], ax[a, 2]
        return
    if a == 3:
        axis[0], axis[1], axis[2] = tn[0], tn[1], tn[2]
        return
    if a < 7:  # v × box edge: faces of the swept hull
        e0, e1, e2 = ax[a - 4, 0], ax[a - 4, 1], ax[a - 4, 2]
        f0, f1, f2 = v[0], v[1], v[2]
    elif a < 16:  # box edge × triangle edge
        i, j = (a - 7) // 3, (a - 7) % 3
        f0, f1, f2 = ax[i, 0], ax[i, 1], ax[i, 2]
        e0, e1, e2 = te[j, 0], te[j, 1], te[j, 2]
    else:  # v × triangle edge: the swept hull's edges along v
        e0, e1, e2 = te[a - 16, 0], te[a - 16, 1], te[a - 16, 2]
        f0, f1, f2 = v[0], v[1], v[2]
    axis[0] = f1 * e2 - f2 * e1
    axis[1] = f2 * e0 - f0 * e2
    axis[2] = f0 * e1 - f1 * e0


@_k._njit()
def _sat(c, ax, h, v, tri, tn, te, best, axis):  # pragma: no cover - compiled
    """Overlap depth of the box (centre c, axis rows ax, half extents h) swept from c − v to
    c and the triangle ``tri`` (normal tn, unit edge rows te); stops early, returning a
    value ≤ ``best``, once it cannot exceed ``best``. ``axis``: a scratch 3-vector."""
    out = np.inf
    swept = v[0] != 0.0 or v[1] != 0.0 or v[2] != 0.0
    for a in range(19):
        if not swept and (4 <= a < 7 or a >= 16):
            continue
        _axis(a, ax, tn, te, v, axis)
        norm = np.sqrt(axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2])
        if norm <= AXIS_EPS:
            continue
        lx, ly, lz = axis[0] / norm, axis[1] / norm, axis[2] / norm
        r = 0.0
        for i in range(3):
            r += abs(lx * ax[i, 0] + ly * ax[i, 1] + lz * ax[i, 2]) * h[i]
        p = lx * c[0] + ly * c[1] + lz * c[2]
        q = p - (lx * v[0] + ly * v[1] + lz * v[2])
        t0 = lx * tri[0, 0] + ly * tri[0, 1] + lz * tri[0, 2]
        t1 = lx * tri[1, 0] + ly * tri[1, 1] + lz * tri[1, 2]
        t2 = lx * tri[2, 0] + ly * tri[2, 1] + lz * tri[2, 2]
        o = min(max(p, q) + r - min(t0, min(t1, t2)), max(t0, max(t1, t2)) - (min(p, q) - r))
        if o < out:
            out = o
            if out <= best:
                return out
    return out


@_k._njit()
def _span(t_lo, t_hi, lo, cell, dims, i0, i1):  # pragma: no cover - compiled
    """The grid cells a triangle's bounds touch, into ``i0``–``i1`` (clipped to the grid)."""
    for d in range(3):
        i0[d] = min(max(int((t_lo[d] - lo[d]) / cell), 0), dims[d] - 1)
        i1[d] = min(max(int((t_hi[d] - lo[d]) / cell), 0), dims[d] - 1)


@_k._njit()
def _grid(t_lo, t_hi, lo, cell, dims):  # pragma: no cover - compiled
    """Triangles by grid cell (CSR: ``start`` per cell, ``index``): each triangle is listed in
    every cell its bounding box touches."""
    n_cells = dims[0] * dims[1] * dims[2]
    start = np.zeros(n_cells + 1, np.int64)
    i0, i1 = np.empty(3, np.int64), np.empty(3, np.int64)
    for j in range(t_lo.shape[0]):
        _span(t_lo[j], t_hi[j], lo, cell, dims, i0, i1)
        for x in range(i0[0], i1[0] + 1):
            for y in range(i0[1], i1[1] + 1):
                for z in range(i0[2], i1[2] + 1):
                    start[(x * dims[1] + y) * dims[2] + z + 1] += 1
    for g in range(n_cells):
        start[g + 1] += start[g]
    index = np.empty(start[n_cells], np.int64)
    fill = start[:-1].copy()
    for j in range(t_lo.shape[0]):
        _span(t_lo[j], t_hi[j], lo, cell, dims, i0, i1)
        for x in range(i0[0], i1[0] + 1):
            for y in range(i0[1], i1[1] + 1):
                for z in range(i0[2], i1[2] + 1):
                    g = (x * dims[1] + y) * dims[2] + z
                    index[fill[g]] = j
                    fill[g] += 1
    return start, index


@_k._njit()
def _near(c, ext, v, t_lo, t_hi, pad):  # pragma: no cover - compiled
    """(palm, sweep) whether the triangle's bounds come within ``pad`` of the box's bounds at
    the palm pose / of the bounds of its sweep from c − v to c."""
    palm, swept = True, True
    for d in range(3):
        lo, hi = c[d] - ext[d] - pad, c[d] + ext[d] + pad
        if t_lo[d] > hi or t_hi[d] < lo:
            palm = False
        if t_lo[d] > max(hi, hi - v[d]) or t_hi[d] < min(lo, lo - v[d]):
            swept = False
    return palm, swept


@_k._njit()
def _place(position, rot, center, box_rot, half, c, ax, ext):  # pragma: no cover - compiled
    """The box's world centre ``c``, axis rows ``ax`` and bounding half-extents ``ext``."""
    for d in range(3):
        c[d] = position[d] + rot[d, 0] * center[0] + rot[d, 1] * center[1] + rot[d, 2] * center[2]
        for i in range(3):  # row i = world direction of the box's axis i (a column of box_rot)
            ax[i, d] = rot[d, 0] * box_rot[0, i] + rot[d, 1] * box_rot[1, i] + rot[d, 2] * box_rot[2, i]
    for d in range(3):
        ext[d] = abs(ax[0, d]) * half[0] + abs(ax[1, d]) * half[1] + abs(ax[2, d]) * half[2]


@_k._njit()
def _cells(c, ext, v, pad, lo, cell, dims, i0, i1):  # pragma: no cover - compiled
    """The grid cells the swept box's bounds touch, into ``i0``–``i1``; False when none."""
    for d in range(3):
        a = min(c[d], c[d] - v[d]) - ext[d] - pad
        b = max(c[d], c[d] - v[d]) + ext[d] + pad
        i0[d] = max(int(np.floor((a - lo[d]) / cell)), 0)
        i1[d] = min(int(np.floor((b - lo[d]) / cell)), dims[d] - 1)
        if i0[d] > i1[d]:
            return False
    return True


@_k._njit()
def _depths(
    positions, rotations, centers, box_rot, halves, sweep, tris, frames, grid, pad, stop
):  # pragma: no cover
    """Per candidate: deepest overlap of any of its boxes with any triangle at the palm pose,
    and over the approach (the box swept by ``sweep`` along the candidate's −z); only the
    triangles listed in the grid cells a box's bounds touch are tested. A candidate's search
    ends once its answers exceed ``stop`` (they are then lower bounds)."""
    t_lo, t_hi, tn, te = frames
    lo, cell, dims, start, index = grid
    k, m = positions.shape[0], centers.shape[0]
    palm = np.full(k, -np.inf)
    app = np.full(k, -np.inf)
    seen = np.full(tris.shape[0], -1, np.int64)  # the last (candidate, box) that tested it
    zero, ext, c, v, axis = np.zeros(3), np.empty(3), np.empty(3), np.empty(3), np.empty(3)
    ax = np.empty((3, 3))
    i0, i1 = np.empty(3, np.int64), np.empty(3, np.int64)
    for q in range(k):
        rot = rotations[q]
        for d in range(3):
            v[d] = sweep * rot[d, 2]
        for b in range(m):
            if palm[q] > stop and (app[q] > stop or sweep == 0.0):
                break
            _place(positions[q], rot, centers[b], box_rot[b], halves[b], c, ax, ext)
            if not _cells(c, ext, v, pad, lo, cell, dims, i0, i1):
                continue
            stamp = q * m + b
            for x in range(i0[0], i1[0] + 1):
                for y in range(i0[1], i1[1] + 1):
                    for z in range(i0[2], i1[2] + 1):
                        g = (x * dims[1] + y) * dims[2] + z
                        for s in range(start[g], start[g + 1]):
                            j = index[s]
                            if seen[j] == stamp:
                                continue
                            seen[j] = stamp
                            near_palm, near_sweep = _near(c, ext, v, t_lo[j], t_hi[j], pad)
                            if near_palm:
                                o = _sat(c, ax, halves[b], zero, tris[j], tn[j], te[j], palm[q], axis)
                                palm[q] = max(palm[q], o)
                            if near_sweep and sweep != 0.0:
                                o = _sat(c, ax, halves[b], v, tris[j], tn[j], te[j], app[q], axis)
                                app[q] = max(app[q], o)
        if sweep == 0.0:
            app[q] = palm[q]
    return palm, app


def _triangle_frames(tris: np.ndarray):
    """Per triangle: bounds (lo, hi), unit normal (zero for a degenerate triangle) and unit edges."""
    edges = np.roll(tris, -1, axis=1) - tris  # edge e runs from vertex e to vertex e + 1
    length = np.linalg.norm(edges, axis=-1, keepdims=True)
    edges = edges / np.where(length > 0, length, 1.0)
    normal = np.cross(edges[:, 0], edges[:, 1])
    norm = np.linalg.norm(normal, axis=-1, keepdims=True)
    normal = np.where(norm > AXIS_EPS, normal / np.where(norm > AXIS_EPS, norm, 1.0), 0.0)
    lo, hi = tris.min(axis=1), tris.max(axis=1)
    return (
        np.ascontiguousarray(lo),
        np.ascontiguousarray(hi),
        np.ascontiguousarray(normal),
        np.ascontiguousarray(edges),
    )


def _triangle_grid(t_lo: np.ndarray, t_hi: np.ndarray):
    """A uniform grid over the triangles' bounds: cells of ``GRID_CELL`` (coarser where the
    meshes span more than ``GRID_MAX_DIM`` cells on an axis), so a box looks only at the
    triangles near it."""
    lo, hi = t_lo.min(axis=0), t_hi.max(axis=0)
    cell = max(GRID_CELL, float((hi - lo).max()) / GRID_MAX_DIM)
    dims = np.minimum(np.floor((hi - lo) / cell).astype(np.int64) + 1, GRID_MAX_DIM + 1)
    start, index = _grid(t_lo, t_hi, lo, cell, dims)
    return lo, cell, dims, start, index


def mesh_depth(
    boxes: Boxes,
    positions: np.ndarray,
    rotations: np.ndarray,
    tris: np.ndarray,
    sweep: float,
    pad: float = 0.0,
    stop: float = np.inf,
) -> tuple[np.ndarray, np.ndarray]:
    """(palm k, approach k) deepest overlap (m, > 0 = penetrating) of ``boxes`` (gripper
    frame) placed at each candidate pose with the triangles ``tris`` (T×3×3, world), at the
    palm pose and over the approach from ``sweep`` back along the candidate's +z. Pairs
    whose bounding boxes are further apart than ``pad`` are −inf: pass ``pad`` ≥ −margin
    when comparing against a negative margin. With ``stop`` (the margin, when only the
    comparison matters) a candidate's search ends once both answers exceed it: the values
    above ``stop`` are then lower bounds, which is all a collision test needs."""
    k = len(positions)
    if k == 0 or len(tris) == 0 or len(boxes) == 0:
        return np.full(k, -np.inf), np.full(k, -np.inf)
    tris = np.ascontiguousarray(tris, np.float64)
    frames = _triangle_frames(tris)
    return _depths(
        np.ascontiguousarray(positions, np.float64),
        np.ascontiguousarray(rotations, np.float64),
        np.ascontiguousarray(boxes.centers, np.float64),
        np.ascontiguousarray(boxes.rotations, np.float64),
        np.ascontiguousarray(boxes.half_extents, np.float64),
        float(sweep),
        tris,
        frames,
        _triangle_grid(frames[0], frames[1]),
        float(max(pad, 0.0)),
        float(stop),
    )


def warm_up() -> None:
    """Compile (or load from the cache) the kernel, so the first request with a mesh does not."""
    box = Boxes(np.zeros((1, 3)), np.eye(3)[None], np.full((1, 3), 0.01))
    tri = np.array([[[0.0, 0, 0], [0.05, 0, 0], [0, 0.05, 0]]])
    mesh_depth(box, np.zeros((1, 3)), np.eye(3)[None], tri, 0.05)


__all__ = ["mesh_depth", "triangles", "warm_up"]
