"""Compiled hot loops (numba) for the proposal side; numpy equivalents stay the reference.

Why: the filters and the crop look at every (candidate, point) pair — 400 × ~10 k here.
In numpy that is ~10⁶ surviving pairs, each materialised, gathered and reduced several
times (≈ 300 ms). One fused loop per candidate that transforms a point, drops it when it
is outside the gripper's region, and answers all grasp types from the rasterised grid
does the same work in a few milliseconds. ``tests/test_filters.py`` and
``tests/test_encode.py`` check that both paths agree exactly.
"""

from __future__ import annotations

import os

import numpy as np

try:  # numba is a pinned dependency; the numpy paths still work without it
    import numba as nb

    HAVE_NUMBA = os.environ.get("MULTIGRASP_NO_NUMBA", "") == ""
except ImportError:  # pragma: no cover
    nb = None
    HAVE_NUMBA = False


def _njit(parallel=False):
    def wrap(fn):
        if nb is None:
            return fn
        return nb.njit(cache=True, parallel=parallel, fastmath=False, nogil=True)(fn)

    return wrap


_prange = nb.prange if nb is not None else range


@_njit()
def _exact_bits(bits, mb, x, y, z, cen, rot, half, typ):  # pragma: no cover - compiled
    """Add the type bits of the boxes in ``mb`` (box bitmask) that contain (x, y, z)."""
    g = 0
    while mb != 0:
        if mb & np.uint64(1):
            ex = x - cen[g, 0]
            ey = y - cen[g, 1]
            ez = z - cen[g, 2]
            inside = True
            for a in range(3):
                v = ex * rot[g, 0, a] + ey * rot[g, 1, a] + ez * rot[g, 2, a]
                if abs(v) > half[g, a]:
                    inside = False
                    break
            if inside:
                bits |= np.uint32(1) << np.uint32(typ[g])
        mb >>= np.uint64(1)
        g += 1
    return bits


@_njit(parallel=True)
def gripper_bits(
    points, positions, rotations, lo, cell, dims, packed, palette_c, palette_s,
    cen_c, rot_c, half_c, type_c, cen_s, rot_s, half_s, type_s, n_types,
):  # pragma: no cover - compiled
    """Per candidate: OR of the collision type bits of all points (k uint32) and, per type,
    the number of points inside its swept boxes (k×n int64).

    ``packed`` holds one uint64 per grid cell — bits 0–7 types certainly colliding,
    8–15 types certainly swept, 16–39 / 40–63 indices into ``palette_c`` / ``palette_s``
    (bitmasks of the boxes whose boundary crosses the cell) — so each point costs one
    memory read; points in boundary cells are then tested exactly against those boxes."""
    k = positions.shape[0]
    npts = points.shape[0]
    collide = np.zeros(k, np.uint32)
    between = np.zeros((k, n_types), np.int64)
    d0, d1, d2 = dims[0], dims[1], dims[2]
    inv = 1.0 / cell
    for c in _prange(k):
        r = rotations[c]
        px, py, pz = positions[c, 0], positions[c, 1], positions[c, 2]
        # grid coordinates as one affine map of the world point: (Rᵀ(p − c) − lo) / cell
        a00, a01, a02 = r[0, 0] * inv, r[1, 0] * inv, r[2, 0] * inv
        a10, a11, a12 = r[0, 1] * inv, r[1, 1] * inv, r[2, 1] * inv
        a20, a21, a22 = r[0, 2] * inv, r[1, 2] * inv, r[2, 2] * inv
        b0 = -(a00 * px + a01 * py + a02 * pz) - lo[0] * inv
        b1 = -(a10 * px + a11 * py + a12 * pz) - lo[1] * inv
        b2 = -(a20 * px + a21 * py + a22 * pz) - lo[2] * inv
        acc = np.uint32(0)
        cnt = np.zeros(n_types, np.int64)
        for j in range(npts):
            X, Y, Z = points[j, 0], points[j, 1], points[j, 2]
            fx = a00 * X + a01 * Y + a02 * Z + b0
            if fx < 0.0 or fx >= d0:
                continue
            fy = a10 * X + a11 * Y + a12 * Z + b1
            if fy < 0.0 or fy >= d1:
                continue
            fz = a20 * X + a21 * Y + a22 * Z + b2
            if fz < 0.0 or fz >= d2:
                continue
            word = packed[(int(fx) * d1 + int(fy)) * d2 + int(fz)]
            if word == 0:
                continue
            bits = np.uint32(word & np.uint64(0xFF))
            sb = np.uint32((word >> np.uint64(8)) & np.uint64(0xFF))
            ic = (word >> np.uint64(16)) & np.uint64(0xFFFFFF)
            isw = word >> np.uint64(40)
            if ic != 0 or isw != 0:
                # exact coordinates in the gripper frame for the boundary test
                dx, dy, dz = X - px, Y - py, Z - pz
                x = dx * r[0, 0] + dy * r[1, 0] + dz * r[2, 0]
                y = dx * r[0, 1] + dy * r[1, 1] + dz * r[2, 1]
                z = dx * r[0, 2] + dy * r[1, 2] + dz * r[2, 2]
                if ic != 0:
                    bits = _exact_bits(bits, palette_c[ic], x, y, z, cen_c, rot_c, half_c, type_c)
                if isw != 0:
                    sb = _exact_bits(sb, palette_s[isw], x, y, z, cen_s, rot_s, half_s, type_s)
            acc |= bits
            if sb != 0:
                for i in range(n_types):
                    if (sb >> np.uint32(i)) & np.uint32(1):
                        cnt[i] += 1
        collide[c] = acc
        for i in range(n_types):
            between[c, i] = cnt[i]
    return collide, between


@_njit(parallel=True)
def crop_resample(points, positions, rotations, lo, hi, phases, n_out):  # pragma: no cover
    """Per candidate: points strictly inside the box [lo, hi] of its gripper frame, in
    point order, resampled to n_out exactly as ``encode.resample`` does."""
    k = positions.shape[0]
    npts = points.shape[0]
    out = np.zeros((k, n_out, 3), np.float32)
    counts = np.zeros(k, np.int64)
    for c in _prange(k):
        r = rotations[c]
        px, py, pz = positions[c, 0], positions[c, 1], positions[c, 2]
        buf = np.empty((npts, 3), np.float64)
        m = 0
        for j in range(npts):
            dx = points[j, 0] - px
            dy = points[j, 1] - py
            dz = points[j, 2] - pz
            x = dx * r[0, 0] + dy * r[1, 0] + dz * r[2, 0]
            if not (x > lo[0] and x < hi[0]):
                continue
            y = dx * r[0, 1] + dy * r[1, 1] + dz * r[2, 1]
            if not (y > lo[1] and y < hi[1]):
                continue
            z = dx * r[0, 2] + dy * r[1, 2] + dz * r[2, 2]
            if not (z > lo[2] and z < hi[2]):
                continue
            buf[m, 0] = x
            buf[m, 1] = y
            buf[m, 2] = z
            m += 1
        counts[c] = m
        if m == 0:
            continue
        for jj in range(n_out):
            if m >= n_out:
                idx = int(np.floor((jj + phases[c]) * (m / n_out)))
            else:
                idx = jj % m
            out[c, jj, 0] = buf[idx, 0]
            out[c, jj, 1] = buf[idx, 1]
            out[c, jj, 2] = buf[idx, 2]
    return out, counts


@_njit(parallel=False)
def transform_filter(points, rot, trans, lo, hi, use_box, plane, threshold, use_plane):  # pragma: no cover
    """World = R p + t for one camera's cloud, keeping points inside the workspace box and
    more than ``threshold`` above the plane, in one pass: (kept points, kept mask count in
    the box before the plane test)."""
    n = points.shape[0]
    out = np.empty((n, 3), np.float64)
    keep = np.zeros(n, np.bool_)
    in_box = 0
    m = 0
    for j in range(n):
        a, b, c = points[j, 0], points[j, 1], points[j, 2]
        x = rot[0, 0] * a + rot[0, 1] * b + rot[0, 2] * c + trans[0]
        y = rot[1, 0] * a + rot[1, 1] * b + rot[1, 2] * c + trans[1]
        z = rot[2, 0] * a + rot[2, 1] * b + rot[2, 2] * c + trans[2]
        if use_box:
            if x < lo[0] or x > hi[0] or y < lo[1] or y > hi[1] or z < lo[2] or z > hi[2]:
                continue
        in_box += 1
        if use_plane:
            if plane[0] * x + plane[1] * y + plane[2] * z + plane[3] <= threshold:
                continue
        keep[j] = True
        out[m, 0] = x
        out[m, 1] = y
        out[m, 2] = z
        m += 1
    return out[:m], keep, in_box
