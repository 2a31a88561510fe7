"""GEN: sample centroid points and give each a GPD-style local frame (paper Sec. III).

For each sampled point c, the normals n of its neighbours within ``radius`` form
M = Σ n nᵀ. The eigenvector of M's largest eigenvalue is the surface normal (its sign
agreeing with the neighbours' camera-facing normals), that of the smallest the axis of
least curvature (a cylinder's axis), the middle one the direction of greatest curvature.
The candidate's approach is −normal (into the surface, away from the camera), its closing
direction x the greatest-curvature direction, y = z × x (∥ the least-curvature axis). A second
candidate turns that frame 90° about the approach. Everything is batched over candidates.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np

from multigrasp.cloud import SceneCloud
from multigrasp.errors import InputError

FRAME_RADIUS = 0.02  # GPD's default normals/frame radius range is 0.01–0.03 m
MAX_FRAME_NEIGHBOURS = 48

# Where candidates are sampled (see _sample_weights): every eligible point may be drawn, but
# points where the hand cannot fit are drawn less often.
LOW_M = (0.03, 0.05)  # below 3 cm over the table the open hand meets it for every type; full weight from 5 cm
LOW_WEIGHT = 0.05  # the weight at the bottom of that band (flat objects still get the odd candidate)
SPARSE_POINTS = 4  # fewer points than this in a point's 1 cm cell: a flying pixel or a silhouette fringe
SPARSE_WEIGHT = 0.25


@dataclass(frozen=True)
class Candidates:
    """k candidates: ``positions`` (k×3, world: the gripper frame's origin, which every type's
    nominal palm offset is measured from), ``rotations`` (k×3×3, columns = closing x, hand axis
    y, approach z), ``point_index`` (k, the sampled scene point). GEN puts the frame on the
    sampled point; the finger placement may move it back (``backoff``, ``sampled_points``)."""

    positions: np.ndarray
    rotations: np.ndarray
    point_index: np.ndarray
    # (k,) metres each frame was moved back along −approach from its sampled point by the
    # finger placement (multigrasp.placement); None = every frame sits on its sampled point
    backoff: np.ndarray | None = None

    def __len__(self) -> int:
        return len(self.positions)

    def subset(self, index) -> Candidates:
        back = None if self.backoff is None else self.backoff[index]
        return Candidates(self.positions[index], self.rotations[index], self.point_index[index], back)

    @property
    def sampled_points(self) -> np.ndarray:
        """(k×3) the scene points GEN sampled: ``positions`` moved forward by ``backoff``."""
        if self.backoff is None:
            return self.positions
        return self.positions + self.rotations[:, :, 2] * self.backoff[:, None]


def _eligible(scene: SceneCloud, target_box, target_mask) -> np.ndarray:
    ok = np.ones(len(scene.points), dtype=bool) if scene.graspable is None else scene.graspable.copy()
    if target_box is not None:
        try:
            box = np.asarray(target_box, dtype=np.float64)
        except (TypeError, ValueError) as exc:
            raise InputError("give [[xmin, ymin, zmin], [xmax, ymax, zmax]] in metres", "target.box") from exc
        if box.shape != (2, 3) or not np.all(np.isfinite(box)) or np.any(box[0] >= box[1]):
            raise InputError(
                "give [[xmin, ymin, zmin], [xmax, ymax, zmax]] with min < max, metres", "target.box"
            )
        ok &= np.all((scene.points >= box[0]) & (scene.points <= box[1]), axis=1)
    if target_mask is not None:
        mask = np.asarray(target_mask)
        if mask.shape != (len(scene.points),) or mask.dtype != bool:
            raise InputError(f"must be a bool array over the {len(scene.points)} scene points", "target.mask")
        ok &= mask
    return np.flatnonzero(ok)


def _sample_weights(scene: SceneCloud, pool: np.ndarray) -> np.ndarray | None:
    """Sampling probabilities over ``pool`` that favour points where a grasp can succeed:

    * **height over the table** — a point less than ``LOW_M[0]`` above the table plane is a
      candidate the open hand cannot reach without meeting the table, whatever the type (a side
      grasp's fingers or a top grasp's fingertips go below the plane): weight ``LOW_WEIGHT``,
      rising linearly to 1 at ``LOW_M[1]``;
    * **support** — a point with fewer than ``SPARSE_POINTS`` points in its 1 cm cell (the
      neighbour grid's) is a flying pixel, a silhouette fringe or noise, whose frame is
      ill-defined: weight × ``SPARSE_WEIGHT``.

    None (uniform) when neither applies."""
    pts = scene.points[pool]
    w = np.ones(len(pool))
    if scene.table_plane is not None:
        n = scene.table_plane
        h = pts[:, 0] * n[0] + pts[:, 1] * n[1] + pts[:, 2] * n[2] + n[3]  # no BLAS threads: see cloud._along
        lo, hi = LOW_M
        w *= LOW_WEIGHT + (1.0 - LOW_WEIGHT) * np.clip((h - lo) / (hi - lo), 0.0, 1.0)
    if len(scene.points):
        _, starts, dims, lo_corner, cell, _ = scene._normal_grid()
        q = np.floor((pts - lo_corner) / cell).astype(np.int64)
        key = (q[:, 0] * dims[1] + q[:, 1]) * dims[2] + q[:, 2]
        w *= np.where(starts[key + 1] - starts[key] < SPARSE_POINTS, SPARSE_WEIGHT, 1.0)
    if np.all(w == w[0]):
        return None
    return w / w.sum()


def local_frames(
    scene: SceneCloud, index: np.ndarray, radius: float = FRAME_RADIUS, timings: dict | None = None
) -> np.ndarray:
    """(m×3×3) GEN frames at scene points ``index`` (columns x closing, y axis, z approach)."""
    m = len(index)
    if m == 0:
        return np.zeros((0, 3, 3))
    k = min(MAX_FRAME_NEIGHBOURS, len(scene.points))
    dist, nn = scene.neighbours(index, k, radius)
    valid = np.isfinite(dist)  # missing neighbours come back as index N
    uniq, inverse = np.unique(nn[valid], return_inverse=True)
    normals = np.zeros((m, k, 3))
    t0 = time.perf_counter()
    normals[valid] = scene.normals_at(uniq)[inverse]  # normals only where GEN needs them
    if timings is not None:
        timings["normals_ms"] = (time.perf_counter() - t0) * 1e3
        timings["normals_points"] = len(uniq)
    big_m = np.einsum("pki,pkj->pij", normals, normals)
    vals, vecs = np.linalg.eigh(big_m)  # ascending eigenvalues
    normal, curv = vecs[:, :, 2], vecs[:, :, 1]
    mean_n = normals.sum(axis=1)
    normal *= np.where(np.einsum("pi,pi->p", normal, mean_n) < 0, -1.0, 1.0)[:, None]
    lost = vals[:, 2] < 1e-9  # no neighbour has a defined normal: approach along the view ray
    if np.any(lost):
        view = scene.camera_positions[scene.camera_index[index[lost]]] - scene.points[index[lost]]
        normal[lost] = view / np.maximum(np.linalg.norm(view, axis=1, keepdims=True), 1e-12)
    approach = -normal
    # closing x along greatest curvature, made exactly ⟂ approach. Its sign (which side the
    # thumb is on) is the eigen-solver's, as in GPD: deterministic, but not chosen.
    x = curv - np.einsum("pi,pi->p", curv, approach)[:, None] * approach
    bad = np.linalg.norm(x, axis=1) < 1e-9  # degenerate (isolated point): any ⟂ direction
    if np.any(bad):
        alt = np.cross(approach[bad], np.where(np.abs(approach[bad, :1]) < 0.9, [[1.0, 0, 0]], [[0, 1.0, 0]]))
        x[bad] = alt
    x /= np.linalg.norm(x, axis=1, keepdims=True)
    y = np.cross(approach, x)  # ∥ the least-curvature axis; det(x, y, z) = +1 by construction
    return np.stack([x, y, approach], axis=2)


def generate(
    scene: SceneCloud,
    k: int,
    seed: int = 0,
    target_box=None,
    target_mask=None,
    radius: float = FRAME_RADIUS,
    timings: dict | None = None,
    weighted: bool = True,
) -> Candidates:
    """k candidates in all: k/2 seeded sample points, each with its frame and the frame
    turned 90° about the approach. Sampling is without replacement while enough points
    exist, ``weighted`` toward the points where the hand can fit (:func:`_sample_weights`;
    False: uniform over the eligible points, the paper's GEN). An empty (or fully masked-out)
    scene gives zero candidates, not an error."""
    if not isinstance(k, (int, np.integer)) or k < 2:
        raise InputError("number of candidates must be an integer ≥ 2", "num_candidates")
    if target_mask is None and scene.target_mask is not None:
        target_mask = scene.target_mask
    pool = _eligible(scene, target_box, target_mask)
    if len(pool) == 0:
        return Candidates(np.zeros((0, 3)), np.zeros((0, 3, 3)), np.zeros(0, dtype=np.int64))
    half = (int(k) + 1) // 2
    rng = np.random.default_rng(seed)
    weights = _sample_weights(scene, pool) if weighted else None
    picked = pool[rng.choice(len(pool), size=half, replace=half > len(pool), p=weights)]
    frames = local_frames(scene, picked, radius, timings)
    turned = np.stack([frames[:, :, 1], -frames[:, :, 0], frames[:, :, 2]], axis=2)  # +90° about z
    rotations = np.stack([frames, turned], axis=1).reshape(-1, 3, 3)[:k]
    index = np.repeat(picked, 2)[:k]
    return Candidates(scene.points[index].copy(), rotations, index)


__all__ = ["FRAME_RADIUS", "Candidates", "generate", "local_frames"]
