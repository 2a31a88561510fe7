"""Reference implementations of the compiled kernels (``multigrasp._kernels``), for tests only.

Why: numba is a pinned dependency, so production code always runs the kernels; these plain
numpy (or scipy) versions are kept as independent references to check the compiled loops
against. Where a numpy path stays in production because it serves inputs a kernel cannot
take, the oracle here composes that path rather than copying it.
"""

from __future__ import annotations

import numpy as np
from multigrasp import cloud, encode, filters
from multigrasp._kernels import DEGENERATE
from scipy.spatial import cKDTree


def in_box(points: np.ndarray, lo, hi) -> np.ndarray:
    """Closed box test (lo ≤ p ≤ hi on every axis), the workspace crop's."""
    keep = (points[:, 0] >= lo[0]) & (points[:, 0] <= hi[0])
    for j in (1, 2):
        keep &= points[:, j] >= lo[j]
        keep &= points[:, j] <= hi[j]
    return keep


def transform_filter(points, rot, trans, lo, hi, use_box, plane, threshold, use_plane):
    """Mirrors ``_kernels.transform_filter`` (was ``cloud.assemble``'s numpy path): world =
    R p + t, kept inside the closed box and more than ``threshold`` above the plane. Returns
    (kept world points, keep mask, number inside the box, the cloud's own extent, the plane's
    inliers: within ``threshold`` of it, inside the box or not; none without the plane)."""
    world = points @ np.asarray(rot).T + np.asarray(trans)
    extent = max(float(points[:, j].max() - points[:, j].min()) for j in range(3)) if len(points) else -np.inf
    inside = in_box(world, lo, hi) if use_box else np.ones(len(points), bool)
    keep = inside.copy()
    inliers = np.zeros((0, 3))
    if use_plane:
        d = world @ np.asarray(plane)[:3] + plane[3]
        keep &= d > threshold
        inliers = world[np.abs(d) <= threshold]
    return world[keep], keep, int(inside.sum()), extent, inliers


def radius_normals(points, index, radius, cam_pos) -> np.ndarray:
    """Mirrors ``_kernels.radius_normals`` (was ``SceneCloud.normals_at``'s numpy path): PCA of
    all points within ``radius`` (ragged ball queries, covariance by bincount, ``eigh``), zero
    where undefined, flipped toward ``cam_pos`` (one row per index)."""
    index = np.asarray(index, dtype=np.int64)
    lists = cKDTree(points).query_ball_point(points[index], radius)
    counts = np.array([len(x) for x in lists])
    owner = np.repeat(np.arange(len(index)), counts)
    d = points[np.concatenate(lists).astype(np.int64)] - points[index][owner]
    n = np.maximum(counts, 1)[:, None]
    mean = np.stack([np.bincount(owner, d[:, j], len(index)) for j in range(3)], axis=1) / n
    prod = np.einsum("pi,pj->pij", d, d).reshape(-1, 9)
    second = np.stack([np.bincount(owner, prod[:, j], len(index)) for j in range(9)], axis=1) / n
    cov = second.reshape(-1, 3, 3) - np.einsum("pi,pj->pij", mean, mean)
    vals, vecs = np.linalg.eigh(cov)
    normals = vecs[:, :, 0]
    to_cam = cam_pos - points[index]
    undefined = (counts < 3) | ~(vals[:, 1] > DEGENERATE * vals[:, 2])
    normals[undefined] = 0.0
    flip = np.einsum("pi,pi->p", normals, to_cam) < 0
    normals[flip] *= -1
    return normals


def grid_knn(points, index, k, radius) -> tuple[np.ndarray, np.ndarray]:
    """Mirrors ``_kernels.grid_knn`` (was ``SceneCloud.neighbours``' path): scipy's
    ``cKDTree.query`` — (distances m×k, inf where fewer; indices m×k, N there)."""
    index = np.asarray(index, dtype=np.int64)
    dist, nn = cKDTree(points).query(points[index], k=k, distance_upper_bound=radius)
    return dist.reshape(len(index), k), nn.reshape(len(index), k)


def voxel_downsample(points, voxel, cam, mask=None) -> tuple[np.ndarray, ...]:
    """Mirrors ``_kernels.voxel_hash`` as ``cloud.voxel_downsample`` uses it: the sort-based
    path (kept in production for other extras), which it must equal voxel for voxel."""
    return cloud._voxel_by_sort(points, voxel, (cam,) if mask is None else (cam, mask))


def crop(points, candidates, n_points, seed=0) -> tuple[np.ndarray, np.ndarray]:
    """Mirrors ``_kernels.crop_resample`` as ``encode.crop`` uses it: ``local_points`` over the
    bucket-ordered points, then ``resample`` (encode's numpy path, kept for precomputed pairs)."""
    b = encode.buckets(points)
    local = encode.local_points(b.points, candidates.positions, candidates.rotations, encode.CROP_BOX)
    return encode.resample(local, n_points, seed)


def cloud_filters(points, candidates, spec, cell=filters.GRID_CELL) -> tuple[np.ndarray, np.ndarray]:
    """Mirrors ``_kernels.gripper_bits`` as ``filters._cloud_filters`` uses it: (collides k×n,
    between k×n) from all (candidate, point) pairs (the filters' numpy path, kept for
    precomputed pairs)."""
    points = np.ascontiguousarray(points, dtype=np.float64)
    local = encode.local_points(
        points, candidates.positions, candidates.rotations, filters.gripper_region(spec, cell)
    )
    return filters._per_candidate(local, spec, cell)


def fps_knn(sq: np.ndarray, m: int, k: int) -> tuple[np.ndarray, np.ndarray]:
    """Mirrors ``_kernels.fps_knn``: farthest point sampling from point 0 (first maximum on
    ties) on the B×N×N squared distances, and each centre's k nearest (a stable sort: of
    equal distances the lower index). Returns (centres B×m, neighbours B×m×k, ascending)."""
    bsz = sq.shape[0]
    centres = np.zeros((bsz, m), np.int64)
    nbr = np.zeros((bsz, m, k), np.int64)
    for b in range(bsz):
        mind = sq[b, 0].copy()
        for i in range(1, m):
            far = int(np.argmax(mind))
            centres[b, i] = far
            mind = np.minimum(mind, sq[b, far])
        nbr[b] = np.argsort(sq[b, centres[b]], axis=1, kind="stable")[:, :k]
    return centres, nbr


def gather_sub_relu(per_point: np.ndarray, nbr: np.ndarray, shift: np.ndarray) -> np.ndarray:
    """Mirrors ``_kernels.gather_sub_relu``: max(per_point[b, nbr[b, m, j]] − shift[b, m], 0)
    in float32 (the torch path's gather, ``sub_``, ``relu_``)."""
    g = per_point[np.arange(len(nbr))[:, None, None], nbr]
    return np.maximum(g - shift[:, :, None], np.float32(0.0))
