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

Cost: one compiled loop over (candidate, box, triangle) with an axis-aligned bounding-box
rejection first, so only the triangles near a box get the 19-axis test.
"""

from __future__ import annotations

import numpy as np

from multigrasp import _kernels as _k
from multigrasp.gripper import Boxes

AXIS_EPS = 1e-9  # a cross product of (near) parallel unit directions defines no axis


def triangles(meshes) -> np.ndarray:
    """(T×3×3 float64) every triangle of ``meshes`` (a sequence of (vertices V×3, faces F×3))
    as its three world-frame vertices."""
    parts = [np.asarray(v, np.float64)[np.asarray(f, np.int64)] for v, f in meshes]
    return np.ascontiguousarray(np.concatenate(parts) if parts else np.zeros((0, 3, 3)))


@_k._njit()
def _sat(c, ax, h, v, tri, tn, te, best):  # pragma: no cover - compiled
    """Overlap depth of the box (centre c, axis rows ax, half extents h) swept from c − v to
    c and the triangle ``tri`` (normal tn, unit edge rows te); stops early, returning a
    value ≤ ``best``, once it cannot exceed ``best``."""
    out = np.inf
    axis = np.empty(3)
    for a in range(19):
        if a < 3:
            for d in range(3):
                axis[d] = ax[a, d]
        elif a == 3:
            for d in range(3):
                axis[d] = tn[d]
        elif a < 7:
            e = ax[a - 4]
            axis[0] = v[1] * e[2] - v[2] * e[1]
            axis[1] = v[2] * e[0] - v[0] * e[2]
            axis[2] = v[0] * e[1] - v[1] * e[0]
        elif a < 16:
            e = ax[(a - 7) // 3]
            f = te[(a - 7) % 3]
            axis[0] = e[1] * f[2] - e[2] * f[1]
            axis[1] = e[2] * f[0] - e[0] * f[2]
            axis[2] = e[0] * f[1] - e[1] * f[0]
        else:
            f = te[a - 16]
            axis[0] = v[1] * f[2] - v[2] * f[1]
            axis[1] = v[2] * f[0] - v[0] * f[2]
            axis[2] = v[0] * f[1] - v[1] * f[0]
        norm = np.sqrt(axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2])
        if norm <= AXIS_EPS:
            continue
        lx, ly, lz = axis[0] / norm, axis[1] / norm, axis[2] / norm
        r = 0.0
        for i in range(3):
            r += abs(lx * ax[i, 0] + ly * ax[i, 1] + lz * ax[i, 2]) * h[i]
        p = lx * c[0] + ly * c[1] + lz * c[2]
        q = p - (lx * v[0] + ly * v[1] + lz * v[2])
        a_lo = min(p, q) - r
        a_hi = max(p, q) + r
        t0 = lx * tri[0, 0] + ly * tri[0, 1] + lz * tri[0, 2]
        t1 = lx * tri[1, 0] + ly * tri[1, 1] + lz * tri[1, 2]
        t2 = lx * tri[2, 0] + ly * tri[2, 1] + lz * tri[2, 2]
        t_lo = min(t0, min(t1, t2))
        t_hi = max(t0, max(t1, t2))
        o = min(a_hi - t_lo, t_hi - a_lo)
        if o < out:
            out = o
            if out <= best:
                return out
    return out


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
def _depths(
    positions, rotations, centers, box_rot, halves, sweep, tris, t_lo, t_hi, tn, te, pad
):  # pragma: no cover
    """Per candidate: deepest overlap of any of its boxes with any triangle at the palm pose,
    and over the approach (the box swept by ``sweep`` along the candidate's −z)."""
    k, m, t = positions.shape[0], centers.shape[0], tris.shape[0]
    palm = np.full(k, -np.inf)
    app = np.full(k, -np.inf)
    zero = np.zeros(3)
    ext = np.empty(3)
    c = np.empty(3)
    v = np.empty(3)
    ax = np.empty((3, 3))
    for q in range(k):
        rot = rotations[q]
        for d in range(3):
            v[d] = sweep * rot[d, 2]
        for b in range(m):
            _place(positions[q], rot, centers[b], box_rot[b], halves[b], c, ax, ext)
            for j in range(t):
                near_palm, near_sweep = _near(c, ext, v, t_lo[j], t_hi[j], pad)
                if not near_sweep:
                    continue
                app[q] = max(app[q], _sat(c, ax, halves[b], v, tris[j], tn[j], te[j], app[q]))
                if near_palm:
                    palm[q] = max(palm[q], _sat(c, ax, halves[b], zero, tris[j], tn[j], te[j], palm[q]))
    return palm, app


def _triangle_frames(tris: np.ndarray):
    """Per triangle: bounds (lo, hi), unit normal (zero for a degenerate triangle) and unit edges."""
    edges = np.roll(tris, -1, axis=1) - tris  # edge e runs from vertex e to vertex e + 1
    length = np.linalg.norm(edges, axis=-1, keepdims=True)
    edges = edges / np.where(length > 0, length, 1.0)
    normal = np.cross(edges[:, 0], edges[:, 1])
    norm = np.linalg.norm(normal, axis=-1, keepdims=True)
    normal = np.where(norm > AXIS_EPS, normal / np.where(norm > AXIS_EPS, norm, 1.0), 0.0)
    return tris.min(axis=1), tris.max(axis=1), np.ascontiguousarray(normal), np.ascontiguousarray(edges)


def mesh_depth(
    boxes: Boxes,
    positions: np.ndarray,
    rotations: np.ndarray,
    tris: np.ndarray,
    sweep: float,
    pad: float = 0.0,
) -> tuple[np.ndarray, np.ndarray]:
    """(palm k, approach k) deepest overlap (m, > 0 = penetrating) of ``boxes`` (gripper
    frame) placed at each candidate pose with the triangles ``tris`` (T×3×3, world), at the
    palm pose and over the approach from ``sweep`` back along the candidate's +z. Pairs
    whose bounding boxes are further apart than ``pad`` are −inf: pass ``pad`` ≥ −margin
    when comparing against a negative margin."""
    k = len(positions)
    if k == 0 or len(tris) == 0 or len(boxes) == 0:
        return np.full(k, -np.inf), np.full(k, -np.inf)
    tris = np.ascontiguousarray(tris, np.float64)
    return _depths(
        np.ascontiguousarray(positions, np.float64),
        np.ascontiguousarray(rotations, np.float64),
        np.ascontiguousarray(boxes.centers, np.float64),
        np.ascontiguousarray(boxes.rotations, np.float64),
        np.ascontiguousarray(boxes.half_extents, np.float64),
        float(sweep),
        tris,
        *_triangle_frames(tris),
        float(max(pad, 0.0)),
    )


def warm_up() -> None:
    """Compile (or load from the cache) the kernel, so the first request with a mesh does not."""
    box = Boxes(np.zeros((1, 3)), np.eye(3)[None], np.full((1, 3), 0.01))
    tri = np.array([[[0.0, 0, 0], [0.05, 0, 0], [0, 0.05, 0]]])
    mesh_depth(box, np.zeros((1, 3)), np.eye(3)[None], tri, 0.05)


__all__ = ["mesh_depth", "triangles", "warm_up"]
