"""Compiled hot loops (numba, a pinned dependency) for the proposal side and the network's grouping.

Why: the filters and the crop look at every (candidate, point) pair — 400 × ~10 k here.
In numpy that is ~10⁶ surviving pairs, each materialised, gathered and reduced several
times (≈ 300 ms). One fused loop per candidate that transforms a point, drops it when it
is outside the gripper's region, and answers all grasp types from the rasterised grid
does the same work in a few milliseconds. There is no numpy fallback: the numpy references
live in ``tests/oracles.py`` (or stay in the callers where they also serve inputs a kernel
cannot take), and the tests check every kernel against its reference.

Also here: GEN's neighbour query on the normals' cell grid (``grid_knn``, the answer of
``cKDTree.query``) and, for the network's ``knn`` grouping, farthest point sampling with the
k-nearest selection (``fps_knn``) and the grouped pre-activations (``gather_sub_relu``); the
torch ops they replace stay in ``network/pointconv.py`` for autograd and other devices.
"""

from __future__ import annotations

import os

import numpy as np


def _cache_dir() -> None:
    """Compiled kernels are cached next to this file; where that is read-only (an installed
    package in a container) use ``$XDG_CACHE_HOME/multigrasp/numba`` instead, so a process
    loads them in ~1 s instead of compiling for ~20 s."""
    if "NUMBA_CACHE_DIR" in os.environ:
        return
    here = os.path.dirname(os.path.abspath(__file__))
    if os.access(here, os.W_OK):
        return
    base = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    os.environ["NUMBA_CACHE_DIR"] = os.path.join(base, "multigrasp", "numba")


_cache_dir()

import numba as nb  # after _cache_dir: numba reads NUMBA_CACHE_DIR when imported


def _njit(parallel=False):
    return nb.njit(cache=True, parallel=parallel, fastmath=False, nogil=True)


_prange = nb.prange

# Serial by default: on the shared 2-core machine OpenMP worker threads spin-wait against
# other processes and cost more than they gain (bench/pipeline.py measured it);
# MULTIGRASP_PARALLEL=1 compiles the per-candidate loops with prange threads instead.
PARALLEL = os.environ.get("MULTIGRASP_PARALLEL", "") == "1"
DEGENERATE = 1e-3  # middle/largest covariance eigenvalue below this: the neighbours lie on a line


@_njit()
def _exact_bits(bits, boxes, x, y, z, cen, rot, half, typ):  # pragma: no cover - compiled
    """Add the type bits of the listed boxes that contain (x, y, z), skipping boxes of
    types already known to contain it."""
    for g in boxes:
        t = np.uint32(1) << np.uint32(typ[g])
        if bits & t:
            continue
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
            bits |= t
    return bits


@_njit()
def _bucket_near(r, px, py, pz, bx, by, bz, lo0, lo1, lo2, hi0, hi1, hi2, rad):  # pragma: no cover
    """Whether a bucket (centre b, circumscribed radius rad) can touch the box [lo, hi] of
    the frame (R, c): the bucket centre in the frame, against the box grown by rad."""
    dx, dy, dz = bx - px, by - py, bz - pz
    x = dx * r[0, 0] + dy * r[1, 0] + dz * r[2, 0]
    if x < lo0 - rad or x > hi0 + rad:
        return False
    y = dx * r[0, 1] + dy * r[1, 1] + dz * r[2, 1]
    if y < lo1 - rad or y > hi1 + rad:
        return False
    z = dx * r[0, 2] + dy * r[1, 2] + dz * r[2, 2]
    return not (z < lo2 - rad or z > hi2 + rad)


PROBE_STRIDE = 32  # gripper_bits' first pass looks at every 32nd point (bench/pipeline.py: A/B)


# One loop nest on purpose: numba does not reliably inline a call from a jitted inner loop.
@_njit(parallel=PARALLEL)
def gripper_bits(  # noqa: C901
    xs,
    ys,
    zs,
    origin,
    points,
    b_center,
    b_start,
    b_half,
    positions,
    rotations,
    lo,
    cell,
    dims,
    packed,
    sh_sw,
    sh_ic,
    sh_is,
    m_t,
    m_ic,
    pal_c,
    pal_c_start,
    pal_s,
    pal_s_start,
    cen_c,
    rot_c,
    half_c,
    type_c,
    cen_s,
    rot_s,
    half_s,
    type_s,
    n_types,
    stride,
):  # pragma: no cover - compiled
    """Per candidate: OR of the collision type bits of all points (k uint32) and, per type,
    the number of points inside its swept boxes (k×n int64; −1 for every type when all
    types collide — the scan stops there, the candidate is infeasible whatever the count).

    ``points`` (float64, for the exact box tests) and ``xs/ys/zs`` (the same points minus
    ``origin``, float32, for the grid lookup) are sorted into coarse cubic buckets
    (``b_start``, centres ``b_center``, half size ``b_half``); a
    bucket whose box cannot reach the grid's box in the candidate's frame is skipped whole.
    ``packed`` holds one word per grid cell plus a trailing zero word (the lookup of every
    point outside the grid): bits [0, n) types certainly colliding, [sh_sw, sh_sw + n)
    types certainly swept, then the palette indices at ``sh_ic`` and ``sh_is``: palette
    entry e lists, in ``pal[pal_start[e]:pal_start[e+1]]``, the boxes whose boundary
    crosses the cell — so each point costs one memory read; points in boundary cells are
    then tested exactly (float64) against just those boxes.

    Why two passes: ~90 % of candidates collide for every type, but a scan in spatial order
    meets the last type's colliding points only after half the points. A first pass over
    every ``stride``-th point (collision bits only) finds "all types collide" for almost all
    of them at 1/stride of the cost; the rest get the full scan. Either way the result is
    the same: all-colliding gives (full, −1), anything else is counted over every point.
    The grid lookup in float32 is exact too: the rasteriser's certainty margin has 10 µm of
    slack, ~100× the float32 rounding of a point's grid coordinates."""
    k = positions.shape[0]
    nb_ = b_center.shape[0]
    collide = np.zeros(k, np.uint32)
    between = np.zeros((k, n_types), np.int64)
    d0, d1, d2 = dims[0], dims[1], dims[2]
    sentinel = d0 * d1 * d2
    inv = 1.0 / cell
    full = np.uint32((1 << n_types) - 1)
    hi0, hi1, hi2 = lo[0] + d0 * cell, lo[1] + d1 * cell, lo[2] + d2 * cell
    fd0, fd1, fd2 = np.float32(d0), np.float32(d1), np.float32(d2)
    maxb = 1
    for bk in range(nb_):
        maxb = max(maxb, b_start[bk + 1] - b_start[bk])
    for c in _prange(k):
        idx = np.empty(maxb, np.int64)
        near = np.empty(nb_, np.int64)
        r = rotations[c]
        px, py, pz = positions[c, 0], positions[c, 1], positions[c, 2]
        # grid coordinates as one affine map of the bucket-relative point: (Rᵀ(p − c) − lo) / cell
        a00, a01, a02 = np.float32(r[0, 0] * inv), np.float32(r[1, 0] * inv), np.float32(r[2, 0] * inv)
        a10, a11, a12 = np.float32(r[0, 1] * inv), np.float32(r[1, 1] * inv), np.float32(r[2, 1] * inv)
        a20, a21, a22 = np.float32(r[0, 2] * inv), np.float32(r[1, 2] * inv), np.float32(r[2, 2] * inv)
        qx, qy, qz = px - origin[0], py - origin[1], pz - origin[2]
        b0 = np.float32(-(r[0, 0] * qx + r[1, 0] * qy + r[2, 0] * qz) * inv - lo[0] * inv)
        b1 = np.float32(-(r[0, 1] * qx + r[1, 1] * qy + r[2, 1] * qz) * inv - lo[1] * inv)
        b2 = np.float32(-(r[0, 2] * qx + r[1, 2] * qy + r[2, 2] * qz) * inv - lo[2] * inv)
        # a bucket's half-width projected on each gripper axis (box against box, not a ball)
        e0 = b_half * (abs(r[0, 0]) + abs(r[1, 0]) + abs(r[2, 0]))
        e1 = b_half * (abs(r[0, 1]) + abs(r[1, 1]) + abs(r[2, 1]))
        e2 = b_half * (abs(r[0, 2]) + abs(r[1, 2]) + abs(r[2, 2]))
        nn = 0
        for bk in range(nb_):
            dx, dy, dz = b_center[bk, 0] - px, b_center[bk, 1] - py, b_center[bk, 2] - pz
            x = dx * r[0, 0] + dy * r[1, 0] + dz * r[2, 0]
            if x < lo[0] - e0 or x > hi0 + e0:
                continue
            y = dx * r[0, 1] + dy * r[1, 1] + dz * r[2, 1]
            if y < lo[1] - e1 or y > hi1 + e1:
                continue
            z = dx * r[0, 2] + dy * r[1, 2] + dz * r[2, 2]
            if z < lo[2] - e2 or z > hi2 + e2:
                continue
            near[nn] = bk
            nn += 1
        acc = np.uint32(0)
        if stride > 1:  # first pass: every stride-th point, collision bits only
            for q in range(nn):
                bk = near[q]
                s0 = b_start[bk]
                for j in range(s0 + (stride - s0 % stride) % stride, b_start[bk + 1], stride):
                    X, Y, Z = xs[j], ys[j], zs[j]
                    fx = a00 * X + a01 * Y + a02 * Z + b0
                    if fx < 0 or fx >= fd0:
                        continue
                    fy = a10 * X + a11 * Y + a12 * Z + b1
                    if fy < 0 or fy >= fd1:
                        continue
                    fz = a20 * X + a21 * Y + a22 * Z + b2
                    if fz < 0 or fz >= fd2:
                        continue
                    word = np.uint64(packed[(np.int64(fx) * d1 + np.int64(fy)) * d2 + np.int64(fz)])
                    bits = np.uint32(word & m_t)
                    ic = (word >> sh_ic) & m_ic
                    if ic != 0 and (acc | bits) != full:
                        dx, dy, dz = points[j, 0] - px, points[j, 1] - py, points[j, 2] - pz
                        x = dx * r[0, 0] + dy * r[1, 0] + dz * r[2, 0]
                        y = dx * r[0, 1] + dy * r[1, 1] + dz * r[2, 1]
                        z = dx * r[0, 2] + dy * r[1, 2] + dz * r[2, 2]
                        bits = _exact_bits(
                            bits | acc,
                            pal_c[pal_c_start[ic] : pal_c_start[ic + 1]],
                            x,
                            y,
                            z,
                            cen_c,
                            rot_c,
                            half_c,
                            type_c,
                        )
                    acc |= bits
                if acc == full:
                    break
        hist = np.zeros(256, np.int64)  # points per swept-bits value: one add per point
        for q in range(nn):
            if acc == full:
                break
            bk = near[q]
            s0 = b_start[bk]
            n = b_start[bk + 1] - s0
            for t in range(n):  # cell of every point, branch-free (vectorises)
                X, Y, Z = xs[s0 + t], ys[s0 + t], zs[s0 + t]
                fx = a00 * X + a01 * Y + a02 * Z + b0
                fy = a10 * X + a11 * Y + a12 * Z + b1
                fz = a20 * X + a21 * Y + a22 * Z + b2
                ok = (fx >= 0) & (fx < fd0) & (fy >= 0) & (fy < fd1) & (fz >= 0) & (fz < fd2)
                cell_i = (np.int64(fx) * d1 + np.int64(fy)) * d2 + np.int64(fz)
                idx[t] = cell_i if ok else sentinel
            for t in range(n):
                word = np.uint64(packed[idx[t]])
                if word == 0:
                    continue
                bits = np.uint32(word & m_t)
                sb = np.uint32((word >> sh_sw) & m_t)
                ic = (word >> sh_ic) & m_ic
                isw = word >> sh_is
                if ic != 0 or isw != 0:
                    # exact coordinates in the gripper frame for the boundary test
                    j = s0 + t
                    dx, dy, dz = points[j, 0] - px, points[j, 1] - py, points[j, 2] - pz
                    x = dx * r[0, 0] + dy * r[1, 0] + dz * r[2, 0]
                    y = dx * r[0, 1] + dy * r[1, 1] + dz * r[2, 1]
                    z = dx * r[0, 2] + dy * r[1, 2] + dz * r[2, 2]
                    if ic != 0 and (acc | bits) != full:
                        bits = _exact_bits(
                            bits | acc,
                            pal_c[pal_c_start[ic] : pal_c_start[ic + 1]],
                            x,
                            y,
                            z,
                            cen_c,
                            rot_c,
                            half_c,
                            type_c,
                        )
                    if isw != 0:
                        sb = _exact_bits(
                            sb,
                            pal_s[pal_s_start[isw] : pal_s_start[isw + 1]],
                            x,
                            y,
                            z,
                            cen_s,
                            rot_s,
                            half_s,
                            type_s,
                        )
                acc |= bits
                hist[sb] += 1
        collide[c] = acc
        for i in range(n_types):
            if acc == full:
                between[c, i] = -1
                continue
            total = 0
            for v in range(1, 256):
                if (v >> i) & 1:
                    total += hist[v]
            between[c, i] = total
    return collide, between


@_njit(parallel=PARALLEL)
def crop_resample(
    points, b_center, b_start, b_radius, positions, rotations, lo, hi, phases, n_out
):  # pragma: no cover
    """Per candidate: points strictly inside the box [lo, hi] of its gripper frame, in
    (bucketed) point order, resampled to n_out exactly as ``encode.resample`` does."""
    k = positions.shape[0]
    npts = points.shape[0]
    nb_ = b_center.shape[0]
    out = np.zeros((k, n_out, 3), np.float32)
    counts = np.zeros(k, np.int64)
    for c in _prange(k):
        r = rotations[c]
        px, py, pz = positions[c, 0], positions[c, 1], positions[c, 2]
        buf = np.empty((npts, 3), np.float64)
        m = 0
        for bk in range(nb_):
            if not _bucket_near(
                r,
                px,
                py,
                pz,
                b_center[bk, 0],
                b_center[bk, 1],
                b_center[bk, 2],
                lo[0],
                lo[1],
                lo[2],
                hi[0],
                hi[1],
                hi[2],
                b_radius,
            ):
                continue
            for j in range(b_start[bk], b_start[bk + 1]):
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
    """World = R p + t for one camera's cloud, cut in the same pass: kept are the points inside
    the workspace box and more than ``threshold`` above the plane; the plane's inliers (within
    ``threshold`` of it, inside the box or not) are set aside for the table's own points.
    Returns (kept world points, keep mask, number inside the box, the cloud's own extent: max
    over axes of max − min, the inliers' world points)."""
    n = points.shape[0]
    out = np.empty((n, 3), np.float64)
    inl = np.empty((n if use_plane else 0, 3), np.float64)
    keep = np.zeros(n, np.bool_)
    in_box = 0
    m = 0
    q = 0
    mn = np.full(3, np.inf)
    mx = np.full(3, -np.inf)
    for j in range(n):
        a, b, c = points[j, 0], points[j, 1], points[j, 2]
        mn[0], mx[0] = min(mn[0], a), max(mx[0], a)
        mn[1], mx[1] = min(mn[1], b), max(mx[1], b)
        mn[2], mx[2] = min(mn[2], c), max(mx[2], c)
        x = rot[0, 0] * a + rot[0, 1] * b + rot[0, 2] * c + trans[0]
        y = rot[1, 0] * a + rot[1, 1] * b + rot[1, 2] * c + trans[1]
        z = rot[2, 0] * a + rot[2, 1] * b + rot[2, 2] * c + trans[2]
        above = True
        if use_plane:
            d = plane[0] * x + plane[1] * y + plane[2] * z + plane[3]
            if abs(d) <= threshold:
                inl[q, 0] = x
                inl[q, 1] = y
                inl[q, 2] = z
                q += 1
            above = d > threshold
        if use_box and (x < lo[0] or x > hi[0] or y < lo[1] or y > hi[1] or z < lo[2] or z > hi[2]):
            continue
        in_box += 1
        if not above:
            continue
        keep[j] = True
        out[m, 0] = x
        out[m, 1] = y
        out[m, 2] = z
        m += 1
    extent = max(mx[0] - mn[0], max(mx[1] - mn[1], mx[2] - mn[2]))
    return out[:m], keep, in_box, extent, inl[:q]


@_njit()
def _eigvals3(a00, a01, a02, a11, a12, a22):  # pragma: no cover - compiled
    """Eigenvalues (ascending) of a symmetric 3×3 matrix, closed form (trigonometric)."""
    p1 = a01 * a01 + a02 * a02 + a12 * a12
    q = (a00 + a11 + a22) / 3.0
    p2 = (a00 - q) ** 2 + (a11 - q) ** 2 + (a22 - q) ** 2 + 2.0 * p1
    if p2 <= 1e-300:
        return q, q, q
    p = np.sqrt(p2 / 6.0)
    b00, b11, b22 = (a00 - q) / p, (a11 - q) / p, (a22 - q) / p
    b01, b02, b12 = a01 / p, a02 / p, a12 / p
    r = (b00 * (b11 * b22 - b12 * b12) - b01 * (b01 * b22 - b12 * b02) + b02 * (b01 * b12 - b11 * b02)) / 2.0
    r = min(1.0, max(-1.0, r))
    phi = np.arccos(r) / 3.0
    big = q + 2.0 * p * np.cos(phi)
    small = q + 2.0 * p * np.cos(phi + 2.0 * np.pi / 3.0)
    return small, 3.0 * q - big - small, big


@_njit()
def _eigvec3(a00, a01, a02, a11, a12, a22, lam):  # pragma: no cover - compiled
    """Unit eigenvector for eigenvalue ``lam``: the largest cross product of two rows of
    A − λI (robust unless λ is (nearly) repeated — callers treat that case themselves)."""
    r0 = (a00 - lam, a01, a02)
    r1 = (a01, a11 - lam, a12)
    r2 = (a02, a12, a22 - lam)
    best, bx, by, bz = -1.0, 0.0, 0.0, 1.0
    for u, v in ((r0, r1), (r0, r2), (r1, r2)):
        cx = u[1] * v[2] - u[2] * v[1]
        cy = u[2] * v[0] - u[0] * v[2]
        cz = u[0] * v[1] - u[1] * v[0]
        n2 = cx * cx + cy * cy + cz * cz
        if n2 > best:
            best, bx, by, bz = n2, cx, cy, cz
    if best <= 1e-300:
        return 0.0, 0.0, 1.0
    s = 1.0 / np.sqrt(best)
    return bx * s, by * s, bz * s


@_njit()
def _normal_from_sums(n, sx, sy, sz, sxx, sxy, sxz, syy, syz, szz):  # pragma: no cover - compiled
    """Unit normal (smallest-eigenvalue eigenvector of the covariance about the mean) from the
    running sums of n neighbour offsets, or (0, 0, 0) when undefined: fewer than 3 neighbours,
    or all of them on a line. The one finish of both normal estimators (radius, pixel grid)."""
    if n < 3:
        return 0.0, 0.0, 0.0
    mx, my, mz = sx / n, sy / n, sz / n
    c00, c01, c02 = sxx / n - mx * mx, sxy / n - mx * my, sxz / n - mx * mz
    c11, c12, c22 = syy / n - my * my, syz / n - my * mz, szz / n - mz * mz
    small, mid, big = _eigvals3(c00, c01, c02, c11, c12, c22)
    if mid <= DEGENERATE * big:
        return 0.0, 0.0, 0.0
    return _eigvec3(c00, c01, c02, c11, c12, c22, small)


@_njit(parallel=PARALLEL)
def radius_normals(points, sorted_pts, starts, dims, lo, cell, index, radius, cam_pos):  # pragma: no cover
    """PCA normals at ``points[index]`` from all points within ``radius`` (a grid of
    ``cell`` ≥ radius: the 27 cells around a point hold its whole ball), flipped toward
    ``cam_pos`` (one row per index). Zero where undefined (fewer than 3 neighbours, or
    neighbours on a line, as at a sparse silhouette). ``sorted_pts`` are the points in
    cell order (cell c holds ``sorted_pts[starts[c]:starts[c+1]]``): contiguous reads.
    Cells whose box lies farther than ``radius`` from the query are skipped — they hold no
    neighbour, so the sums (and their order) are those of the plain 27-cell scan."""
    m = index.shape[0]
    out = np.empty((m, 3))
    r2 = radius * radius
    reach = (radius + 1e-9) * (radius + 1e-9)  # slack for the cell assignment's rounding
    d0, d1, d2 = dims[0], dims[1], dims[2]
    for i in _prange(m):
        q = index[i]
        qx, qy, qz = points[q, 0], points[q, 1], points[q, 2]
        cx = int((qx - lo[0]) / cell)
        cy = int((qy - lo[1]) / cell)
        cz = int((qz - lo[2]) / cell)
        n = 0.0
        sx = sy = sz = 0.0
        sxx = sxy = sxz = syy = syz = szz = 0.0
        for ix in range(max(cx - 1, 0), min(cx + 2, d0)):
            gx = max(lo[0] + ix * cell - qx, 0.0, qx - lo[0] - (ix + 1) * cell)
            for iy in range(max(cy - 1, 0), min(cy + 2, d1)):
                gy = max(lo[1] + iy * cell - qy, 0.0, qy - lo[1] - (iy + 1) * cell)
                gxy = gx * gx + gy * gy
                if gxy > reach:
                    continue
                base = (ix * d1 + iy) * d2
                for iz in range(max(cz - 1, 0), min(cz + 2, d2)):
                    gz = max(lo[2] + iz * cell - qz, 0.0, qz - lo[2] - (iz + 1) * cell)
                    if gxy + gz * gz > reach:
                        continue
                    c = base + iz
                    for t in range(starts[c], starts[c + 1]):
                        # branch-free: w·d adds exactly d or exactly 0, so the sums are those
                        # of an if — without a mispredicted branch for every third point
                        dx, dy, dz = sorted_pts[t, 0] - qx, sorted_pts[t, 1] - qy, sorted_pts[t, 2] - qz
                        w = 1.0 if dx * dx + dy * dy + dz * dz <= r2 else 0.0
                        n += w
                        wx, wy, wz = w * dx, w * dy, w * dz
                        sx += wx
                        sy += wy
                        sz += wz
                        sxx += wx * dx
                        sxy += wx * dy
                        sxz += wx * dz
                        syy += wy * dy
                        syz += wy * dz
                        szz += wz * dz
        vx, vy, vz = cam_pos[i, 0] - qx, cam_pos[i, 1] - qy, cam_pos[i, 2] - qz
        x, y, z = _normal_from_sums(n, sx, sy, sz, sxx, sxy, sxz, syy, syz, szz)  # 0: undefined
        if x * vx + y * vy + z * vz < 0:
            x, y, z = -x, -y, -z
        out[i, 0], out[i, 1], out[i, 2] = x, y, z
    return out


@_njit(parallel=False)
def voxel_hash(points, voxel, cam, mask, use_mask):  # pragma: no cover - compiled
    """Voxel centroids with an open-addressing hash of the voxel keys (O(N), no sort):
    (sums per voxel in first-seen order, counts, camera of the voxel's first point, OR of
    the mask, voxel keys). Keys are those of ``cloud.voxel_downsample``'s numpy path: the
    grid starts at the cloud's minimum corner."""
    n = points.shape[0]
    lo = np.full(3, np.inf)
    hi = np.full(3, -np.inf)
    for j in range(n):
        for a in range(3):
            lo[a] = min(lo[a], points[j, a])
            hi[a] = max(hi[a], points[j, a])
    dims = np.empty(3, np.int64)
    for a in range(3):
        dims[a] = int(np.floor((hi[a] - lo[a]) / voxel)) + 1
    size = 1
    while size < 2 * n:
        size *= 2
    table = np.full(size, -1, np.int64)  # slot → voxel id
    keys = np.empty(n, np.int64)
    sums = np.zeros((n, 3))
    counts = np.zeros(n, np.int64)
    first_cam = np.empty(n, cam.dtype)
    any_mask = np.zeros(n, np.bool_)
    nv = 0
    for j in range(n):
        qx = int(np.floor((points[j, 0] - lo[0]) / voxel))
        qy = int(np.floor((points[j, 1] - lo[1]) / voxel))
        qz = int(np.floor((points[j, 2] - lo[2]) / voxel))
        key = (qx * dims[1] + qy) * dims[2] + qz
        h = (key * 0x9E3779B97F4A7C15) & (size - 1)
        while True:
            v = table[h]
            if v == -1:
                v = nv
                table[h] = v
                keys[v] = key
                first_cam[v] = cam[j]
                nv += 1
                break
            if keys[v] == key:
                break
            h = (h + 1) & (size - 1)
        sums[v, 0] += points[j, 0]
        sums[v, 1] += points[j, 1]
        sums[v, 2] += points[j, 2]
        counts[v] += 1
        if use_mask and mask[j]:
            any_mask[v] = True
    return sums[:nv], counts[:nv], first_cam[:nv], any_mask[:nv], keys[:nv]


@_njit(parallel=False)
def lzf_decompress(src, out_len):  # pragma: no cover - compiled
    """LZF (liblzf) decompression, as PCL's ``DATA binary_compressed`` uses. Returns the
    output, or an empty array when the stream is corrupt or does not fill ``out_len``."""
    out = np.empty(out_len, np.uint8)
    ip, op, n = 0, 0, src.shape[0]
    while ip < n:
        ctrl = np.int64(src[ip])
        ip += 1
        if ctrl < 32:  # literal run of ctrl + 1 bytes
            run = ctrl + 1
            if ip + run > n or op + run > out_len:
                return np.empty(0, np.uint8)
            out[op : op + run] = src[ip : ip + run]
            ip += run
            op += run
        else:  # back reference
            length = ctrl >> 5
            ref = op - ((ctrl & 0x1F) << 8) - 1
            if length == 7:
                if ip >= n:
                    return np.empty(0, np.uint8)
                length += np.int64(src[ip])
                ip += 1
            if ip >= n:
                return np.empty(0, np.uint8)
            ref -= np.int64(src[ip])
            ip += 1
            length += 2
            if ref < 0 or op + length > out_len:
                return np.empty(0, np.uint8)
            for t in range(length):  # byte by byte: the source may overlap the output
                out[op + t] = out[ref + t]
            op += length
    if op != out_len:
        return np.empty(0, np.uint8)
    return out


# ---- PointConv grouping (network/pointconv.py, "knn") -----------------------------------------
# One loop nest on purpose: numba does not reliably inline a call from a jitted inner loop.
@_njit()
def fps_knn(sq, m, k, centres, nbr):  # noqa: C901  # pragma: no cover - compiled
    """Farthest point sampling and k nearest neighbours of the samples, per crop, from the
    crops' squared-distance matrices ``sq`` (B×N×N float32, torch's own, so every choice is
    made on the same numbers as the torch reference). Writes ``centres`` (B×m: FPS from
    point 0, the first maximum on ties, as ``argmax``) and ``nbr`` (B×m×k: the k smallest of
    each centre's row, unordered, as ``topk(sorted=False)``; of equal distances the lower
    index is kept).

    Why compiled: in torch, FPS is m sequential steps of 3–4 small ops over the batch and
    top-k over 1024-wide rows runs at ~20 ns an element. Here a crop's matrix is walked while
    it is in cache; the running minimum and the next argmax are one pass; the k smallest of
    a row are found by radix selection on the float bits (non-negative floats order as
    their bit patterns): a histogram of the exponents, then of the next 8 bits among the
    boundary octave, then a sort of the few values left in the boundary bin."""
    bsz, n = sq.shape[0], sq.shape[1]
    mind = np.empty(n, np.float32)
    h1 = np.zeros(256, np.int64)
    h2 = np.zeros(256, np.int64)
    cb = np.empty(n, np.int32)
    ci = np.empty(n, np.int64)
    for b in range(bsz):
        best = np.float32(-1.0)
        far = 0
        for j in range(n):
            v = sq[b, 0, j]
            mind[j] = v
            if v > best:
                best = v
                far = j
        centres[b, 0] = 0
        for i in range(1, m):
            centres[b, i] = far
            row = sq[b, far]
            best = np.float32(-1.0)
            for j in range(n):  # the new running minimum and its first maximum, one pass
                v = min(mind[j], row[j])
                mind[j] = v
                if v > best:
                    best = v
                    far = j
        bits = sq[b].view(np.int32)
        for i in range(m):
            rb = bits[centres[b, i]]
            h1[:] = 0
            for j in range(n):
                h1[(rb[j] & 0x7FFFFFFF) >> 23] += 1
            below, e = 0, 0
            while below + h1[e] < k:
                below += h1[e]
                e += 1
            out, nc = 0, 0
            for j in range(n):  # exponent below e: in; equal: a candidate
                x = rb[j] & 0x7FFFFFFF
                if (x >> 23) < e:
                    nbr[b, i, out] = j
                    out += 1
                elif (x >> 23) == e:
                    cb[nc] = x
                    ci[nc] = j
                    nc += 1
            need = k - out
            h2[:] = 0
            for u in range(nc):
                h2[(cb[u] >> 15) & 0xFF] += 1
            below, s = 0, 0
            while below + h2[s] < need:
                below += h2[s]
                s += 1
            nt = 0
            for u in range(nc):
                x = (cb[u] >> 15) & 0xFF
                if x < s:
                    nbr[b, i, out] = ci[u]
                    out += 1
                elif x == s:
                    cb[nt] = cb[u]
                    ci[nt] = ci[u]
                    nt += 1
            for u in range(1, nt):  # stable insertion sort of the boundary bin (index order kept)
                v, w, p = cb[u], ci[u], u
                while p > 0 and cb[p - 1] > v:
                    cb[p] = cb[p - 1]
                    ci[p] = ci[p - 1]
                    p -= 1
                cb[p] = v
                ci[p] = w
            u = 0
            while out < k:
                nbr[b, i, out] = ci[u]
                out += 1
                u += 1


@_njit()
def gather_sub_relu(per_point, nbr, shift, out):  # pragma: no cover - compiled
    """``out[b, m, j] = max(per_point[b, nbr[b, m, j]] − shift[b, m], 0)`` (float32, the
    same arithmetic as gather, ``sub_``, ``relu_`` in torch): one pass writing the grouped
    pre-activations instead of three over a tensor far larger than the caches."""
    bsz, m, k = nbr.shape
    c = per_point.shape[2]
    for b in range(bsz):
        for i in range(m):
            for j in range(k):
                src = per_point[b, nbr[b, i, j]]
                dst = out[b, i, j]
                sh = shift[b, i]
                for t in range(c):
                    v = src[t] - sh[t]
                    dst[t] = v if v > 0 else np.float32(0.0)


@_njit()
def grid_knn(points, sorted_pts, order, starts, dims, lo, cell, index, k, radius):  # pragma: no cover
    """The k nearest points closer than ``radius`` to each ``points[index]``, nearest first,
    from the cell grid of ``SceneCloud._normal_grid`` (cells of edge ``cell``; the cells
    within ⌈radius / cell⌉ of the query's): (distances m×k, inf where fewer than k; indices
    m×k, N there) — the output of ``cKDTree.query(…, k, distance_upper_bound=radius)``.
    Equal distances: the lower point index first. Why: GEN's 200 queries cost less than
    building the KD-tree, and the grid is built for the normals anyway."""
    m = index.shape[0]
    n = points.shape[0]
    dist = np.full((m, k), np.inf)
    out = np.full((m, k), n, np.int64)
    r2 = radius * radius
    reach = int(np.ceil(radius / cell))
    d0, d1, d2 = dims[0], dims[1], dims[2]
    hv = np.empty(k)
    hi = np.empty(k, np.int64)
    for i in range(m):
        q = index[i]
        qx, qy, qz = points[q, 0], points[q, 1], points[q, 2]
        cx = int((qx - lo[0]) / cell)
        cy = int((qy - lo[1]) / cell)
        cz = int((qz - lo[2]) / cell)
        cnt = 0
        for ix in range(max(cx - reach, 0), min(cx + reach + 1, d0)):
            for iy in range(max(cy - reach, 0), min(cy + reach + 1, d1)):
                base = (ix * d1 + iy) * d2
                for c in range(base + max(cz - reach, 0), base + min(cz + reach + 1, d2)):
                    for t in range(starts[c], starts[c + 1]):
                        dx, dy, dz = sorted_pts[t, 0] - qx, sorted_pts[t, 1] - qy, sorted_pts[t, 2] - qz
                        d = dx * dx + dy * dy + dz * dz
                        if d >= r2:
                            continue
                        j = order[t]
                        if cnt < k:
                            p = cnt
                            cnt += 1
                        elif d < hv[k - 1] or (d == hv[k - 1] and j < hi[k - 1]):
                            p = k - 1
                        else:
                            continue
                        # insertion into the sorted list by (distance, index)
                        while p > 0 and (hv[p - 1] > d or (hv[p - 1] == d and hi[p - 1] > j)):
                            hv[p] = hv[p - 1]
                            hi[p] = hi[p - 1]
                            p -= 1
                        hv[p] = d
                        hi[p] = j
        for j in range(cnt):
            dist[i, j] = np.sqrt(hv[j])
            out[i, j] = hi[j]
    return dist, out
