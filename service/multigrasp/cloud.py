"""Cloud assembly: N camera clouds + poses → one validated, table-free world cloud.

Order: every camera's valid points to the world (an organised cloud only its pixel lattice:
:mod:`multigrasp.organised`; after the cut, every pixel that survives it) → the table, found on
the *whole* cloud (a tight workspace never hides it) and cut, its inliers kept aside
(``SceneCloud.table_points``) → the workspace crop → voxels → with no workspace given, the
table's extent marks which points are graspable. The table and the crop are one compiled pass,
so finding the table before cropping costs one RANSAC on a sample and nothing per point beyond
that pass.

Normals are *not* computed for the whole cloud. GEN only needs them on the neighbourhoods
of its k/2 sampled points, so :meth:`SceneCloud.normals_at` estimates them there (PCA of
the neighbours within the normal radius, ``_kernels.radius_normals``) and flips each toward
a camera that saw the point, as GPD does. A point of an organised cloud gets its normal from the
pixel grid instead (the same ball, read from the pixels around the one it came from:
:func:`multigrasp.organised.grid_normals`).
"""

from __future__ import annotations

import time
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np
from scipy.spatial import cKDTree
from scipy.spatial.transform import Rotation

from multigrasp import _kernels as _k
from multigrasp import organised
from multigrasp.errors import InputError

MAX_EXTENT_M = 20.0  # a scene wider than this is almost certainly in millimetres
TABLE_THRESHOLD_M = 0.008  # points this close to (or below) the table plane are the table
NORMAL_RADIUS = 0.01  # GPD's normals radius range is 0.01–0.03 m; 1 cm ≈ 35 points at 3 mm voxels

# table="auto" accepts RANSAC's plane only if it looks like a table (see accept_table):
TABLE_MIN_EXTENT_M = 0.2  # it spans this much both ways: more than any object the hand can grasp
TABLE_MIN_OUTSIDE = 0.25  # this share of it lies outside the footprint of what stands on it
TABLE_MAX_FAR_SIDE = 0.2  # at most this share of the off-plane points lies on its far side from the cameras
TABLE_OFF_PLANE_M = 0.015  # "off the plane": beyond sensor noise (so table noise cannot widen the footprint)
INVALID_WARN_FRACTION = 0.5  # warn when more than half of a cloud's points are invalid
OCCUPANCY_M = 0.01  # the table rule and the table's extent count 1 cm cells, not points
OCCUPANCY_SAMPLE = 100_000  # occupancy reads at most this many points (a 3 mm voxel cloud: all)
TABLE_PLANES = 3  # table="auto" tries this many planes, largest first (see _find_table)
PARALLEL_COS = 0.985  # a plane above the table within 10° of parallel could be the real support…
UPPER_SHARE = 0.5  # …if it has at least half the table's area
AUTO_WORKSPACE_MARGIN_M = 0.02  # grasps reach this far past the table's inliers (its edge, a lip)


@dataclass
class SceneCloud:
    """The assembled scene. ``table_plane`` is (a, b, c, d) with a unit normal pointing
    toward the cameras (so signed distance > 0 means "above the table")."""

    points: np.ndarray  # N×3 float64, world
    camera_index: np.ndarray  # N int, which camera saw the point
    camera_positions: np.ndarray  # C×3
    table_plane: np.ndarray | None
    counts: dict[str, int]
    target_mask: np.ndarray | None = None  # N bool, carried from per-input-point masks
    # the support plane's inliers as the frame gave them (world points and which of them lie
    # within the table threshold; None: all of them), kept aside when the table is removed; read
    # through ``table_points``, which voxelises them only when something asks (a model that sees
    # the table)
    _table_source: tuple[np.ndarray, np.ndarray | None] | None = field(default=None, repr=False)
    _table_points: np.ndarray | None = field(default=None, repr=False)
    voxel_size: float = 0.0
    # N bool: points GEN may sample (inside the table's extent under the auto workspace); None = all
    graspable: np.ndarray | None = None
    timings: dict[str, float] = field(default_factory=dict)
    warnings: list[dict[str, str]] = field(default_factory=list)  # {"code", "message"}: what was assumed
    _tree: cKDTree | None = field(default=None, repr=False)
    _grid: tuple | None = field(default=None, repr=False)
    # organised clouds: per point the flat pixel (of its camera's grid) of its voxel's first
    # pixel, -1 where its camera is unorganised; per camera its frame (None: unorganised)
    pixel_index: np.ndarray | None = None
    pixel_frames: list[organised.PixelFrame | None] | None = None

    def __len__(self) -> int:
        return len(self.points)

    @property
    def table_points(self) -> np.ndarray:
        """M×3 world: the support plane's inliers, voxelised like the scene — what a finger or
        palm may touch but must not pass through; empty when no table is used. Made on first
        use: most requests never need them, and a frame's table holds most of its points."""
        if self._table_points is None:
            if self._table_source is None:
                self._table_points = np.zeros((0, 3))
            else:
                pts = _inliers(self._table_source)
                self._table_points = _voxelise(pts, np.zeros(len(pts), np.int64), None, self.voxel_size)[0]
                self._table_source = None
        return self._table_points

    def neighbours(self, index: np.ndarray, k: int, radius: float) -> tuple[np.ndarray, np.ndarray]:
        """(distances m×k, indices m×k) of the k nearest points closer than ``radius`` to
        ``points[index]``, nearest first; inf / N where fewer — ``kdtree.query``'s answer
        (``_kernels.grid_knn`` on the normals' cell grid)."""
        index = np.asarray(index, dtype=np.int64)
        if len(self.points):
            sorted_pts, starts, dims, lo, cell, order = self._normal_grid()
            return _k.grid_knn(
                self.points, sorted_pts, order, starts, dims, lo, cell, index, int(k), float(radius)
            )
        # not a twin: an empty cloud has no cell grid to build
        dist, nn = self.kdtree.query(self.points[index], k=k, distance_upper_bound=radius)
        return dist.reshape(len(index), k), nn.reshape(len(index), k)

    @property
    def kdtree(self) -> cKDTree:
        """scipy's cKDTree: batched C queries (open3d's KDTreeFlann answers one point
        per Python call, ~50× slower for the thousands of queries GEN makes)."""
        if self._tree is None:
            self._tree = cKDTree(
                self.points, balanced_tree=False
            )  # median-of-range splits: 40 % faster build
        return self._tree

    def _normal_grid(self):
        """Points bucketed in cells of the normal radius (the points in cell order + cell
        starts, …, and the order itself), so a radius search looks at 27 cells, reading
        contiguous memory."""
        if self._grid is None:
            cell = NORMAL_RADIUS
            lo = np.array([self.points[:, j].min() for j in range(3)]) - 1e-9  # per column: fast
            q = np.floor((self.points - lo) / cell).astype(np.int64)
            dims = (
                np.floor((np.array([self.points[:, j].max() for j in range(3)]) - lo) / cell).astype(np.int64)
                + 1
            )
            key = (q[:, 0] * dims[1] + q[:, 1]) * dims[2] + q[:, 2]
            order = np.argsort(key, kind="stable")
            starts = np.r_[0, np.cumsum(np.bincount(key, minlength=int(np.prod(dims))))]
            self._grid = (np.ascontiguousarray(self.points[order]), starts, dims, lo, cell, order)
        return self._grid

    def normals_at(self, index: np.ndarray, radius: float = NORMAL_RADIUS) -> np.ndarray:
        """Unit normals (len(index)×3) at the given points, flipped toward the camera that
        saw each point: PCA of all points within ``radius`` (the smallest-eigenvalue
        eigenvector of their covariance), as PCL/GPD estimate them. Where that is undefined
        — fewer than 3 neighbours, or all on a line (a sparse silhouette) — the normal is
        zero, so it adds nothing to GEN's M = Σ n nᵀ (the camera direction, the obvious
        stand-in, is 90° off exactly at silhouettes). Computed only where asked: GEN needs
        them on the neighbourhoods of its samples, not everywhere. A point of an organised
        camera takes the same ball from its frame's pixels (:func:`organised.grid_normals`: the
        raw pixels, no cell grid); the others, and a frame whose focal length the grid does not
        show, the cell grid's points (``_kernels.radius_normals``)."""
        index = np.asarray(index, dtype=np.int64)
        if len(index) == 0:
            return np.zeros((0, 3))
        radius = min(radius, NORMAL_RADIUS)
        out = np.zeros((len(index), 3))
        rest = np.ones(len(index), bool)  # the points no pixel grid answers for
        if self.pixel_index is not None and self.pixel_frames is not None:
            pix, cam = self.pixel_index[index], self.camera_index[index]
            for c, frame in enumerate(self.pixel_frames):
                on = (cam == c) & (pix >= 0) if frame is not None and frame.focal > 0 else None
                if on is not None and on.any():
                    out[on] = organised.grid_normals(frame, self.points[index[on]], pix[on], radius)
                    rest &= ~on
        if rest.any():
            cams = self.camera_positions[self.camera_index[index[rest]]]
            sorted_pts, starts, dims, lo, cell, _ = self._normal_grid()
            out[rest] = _k.radius_normals(
                self.points, sorted_pts, starts, dims, lo, cell, index[rest], radius, cams
            )
        return out


# ---- validation ------------------------------------------------------------------------
def pose_to_matrix(position: Sequence[float], quaternion_xyzw: Sequence[float], field_name: str = "pose"):
    """Position + quaternion (x, y, z, w) → 4×4 camera→world. The quaternion is
    normalised; zero-norm and non-finite ones are rejected (scipy would accept garbage)."""
    pos = _finite_array(position, f"{field_name}.position", (3,))
    quat = _finite_array(quaternion_xyzw, f"{field_name}.quaternion", (4,))
    norm = np.linalg.norm(quat)
    if norm < 1e-6:
        raise InputError(
            "quaternion has zero norm; give a unit quaternion x, y, z, w", f"{field_name}.quaternion"
        )
    out = np.eye(4)
    out[:3, :3] = Rotation.from_quat(quat / norm).as_matrix()
    out[:3, 3] = pos
    return out


def _finite_array(value, field_name: str, shape: tuple[int, ...]) -> np.ndarray:
    try:
        arr = np.asarray(value, dtype=np.float64)
    except (TypeError, ValueError) as exc:
        raise InputError(f"must be numbers of shape {shape}", field_name) from exc
    if arr.shape != shape:
        raise InputError(f"has shape {arr.shape}, expected {shape}", field_name)
    if not np.all(np.isfinite(arr)):
        raise InputError("contains NaN or inf", field_name)
    return arr


def as_pose(pose, field_name: str, frame: str = "camera→world") -> np.ndarray:
    """Accept a 4×4 rigid transform (``frame`` names it in errors: a camera pose is
    camera→world, a failed grasp's pose palm→world), a (position, quaternion) pair, a dict with
    ``position``/``quaternion`` keys, or a flat 7-vector x y z qx qy qz qw."""
    if isinstance(pose, dict):
        if "position" not in pose or "quaternion" not in pose:
            raise InputError("a pose dict needs 'position' and 'quaternion' (x, y, z, w)", field_name)
        return pose_to_matrix(pose["position"], pose["quaternion"], field_name)
    if isinstance(pose, (tuple, list)) and len(pose) == 2:
        return pose_to_matrix(pose[0], pose[1], field_name)
    try:
        arr = np.asarray(pose, dtype=np.float64)
    except (TypeError, ValueError) as exc:
        raise InputError(f"a {frame} pose is a 4×4 matrix or position + quaternion xyzw", field_name) from exc
    if arr.shape == (7,):
        return pose_to_matrix(arr[:3], arr[3:], field_name)
    if arr.shape != (4, 4):
        raise InputError(
            f"has shape {arr.shape}; give a 4×4 {frame} matrix or position + quaternion xyzw", field_name
        )
    if not np.all(np.isfinite(arr)):
        raise InputError("contains NaN or inf", field_name)
    if not np.allclose(arr[3], [0, 0, 0, 1], atol=1e-6):
        raise InputError(f"last row must be 0 0 0 1 (a rigid {frame} transform)", field_name)
    rot = arr[:3, :3]
    if not np.allclose(rot.T @ rot, np.eye(3), atol=1e-4) or np.linalg.det(rot) < 0:
        raise InputError(
            "rotation part is not a rotation (must be orthonormal with det +1; no scale or mirror)",
            field_name,
        )
    return arr


def _as_cloud(cloud, index: int) -> np.ndarray:
    name = f"clouds[{index}].points"
    if cloud is None:
        raise InputError("is missing", name)
    try:
        arr = np.asarray(cloud)
    except (TypeError, ValueError) as exc:
        raise InputError("must be an N×3 array of numbers (metres)", name) from exc
    if arr.dtype == object or not (
        np.issubdtype(arr.dtype, np.floating) or np.issubdtype(arr.dtype, np.integer)
    ):
        raise InputError(f"has dtype {arr.dtype}; give an N×3 float array (metres)", name)
    if arr.ndim == 3 and arr.shape[2] == 3:  # an organised H×W×3 cloud: its rows, in pixel order
        arr = arr.reshape(-1, 3)
    if arr.ndim != 2 or arr.shape[1] != 3:
        raise InputError(
            f"has shape {arr.shape}; give an N×3 (or organised H×W×3) array of x, y, z in metres", name
        )
    if len(arr) == 0:
        raise InputError("is empty; every camera needs at least some points", name)
    # float32 (what depth cameras give) stays float32: the compiled pass reads either
    return np.ascontiguousarray(arr if arr.dtype in (np.float32, np.float64) else arr.astype(np.float64))


def valid_rows(arr: np.ndarray) -> np.ndarray | None:
    """The one rule for invalid points, whatever the encoding: a point is invalid when a
    coordinate is NaN or ±inf, or it is exactly (0, 0, 0) — the "no return" marker of depth
    drivers (a depth pixel of 0 back-projects there). Bool mask of the valid rows, or None when
    all are valid (the common case, answered by whole-array checks without a row-wise pass)."""
    finite = bool(np.isfinite(arr).all())
    z0 = arr[:, 2] == 0
    zero = None
    if z0.any():
        zero = z0 & (arr[:, 0] == 0) & (arr[:, 1] == 0)
        if not zero.any():
            zero = None
    if finite and zero is None:
        return None
    keep = np.isfinite(arr).all(axis=1) if not finite else np.ones(len(arr), bool)
    if zero is not None:
        keep &= ~zero
    return keep


def _as_plane(table, field_name: str = "table") -> np.ndarray:
    try:
        plane = np.asarray(table, dtype=np.float64).reshape(-1)
    except (TypeError, ValueError) as exc:
        raise InputError(
            "give None, 'auto' or a plane (a, b, c, d) with a·x + b·y + c·z + d = 0", field_name
        ) from exc
    if plane.shape != (4,) or not np.all(np.isfinite(plane)):
        raise InputError(
            "a plane is four finite numbers (a, b, c, d) with a·x + b·y + c·z + d = 0", field_name
        )
    norm = np.linalg.norm(plane[:3])
    if norm < 1e-9:
        raise InputError("plane normal (a, b, c) has zero length", field_name)
    return plane / norm


def _as_workspace(workspace) -> np.ndarray:
    try:
        box = np.asarray(workspace, dtype=np.float64)
    except (TypeError, ValueError) as exc:
        raise InputError("give [[xmin, ymin, zmin], [xmax, ymax, zmax]] in metres", "workspace") from exc
    if box.shape != (2, 3) or not np.all(np.isfinite(box)):
        raise InputError("give [[xmin, ymin, zmin], [xmax, ymax, zmax]] in metres", "workspace")
    if np.any(box[0] >= box[1]):
        raise InputError("every min must be below its max", "workspace")
    return box


# ---- steps -------------------------------------------------------------------------------
def voxel_downsample(points: np.ndarray, voxel: float, *extra: np.ndarray) -> tuple[np.ndarray, ...]:
    """Centroid per occupied voxel; ``extra`` per-point arrays keep the value of the voxel's
    first point (camera index) or are OR-ed when boolean (target masks).

    Compiled: one hash-table pass (no sort of the points), then a sort of the voxel keys so
    the order is the numpy reference's (a sort on one int64 key per point). open3d's
    ``voxel_down_sample`` loses the camera index and its ``_and_trace`` variant that keeps
    it is ~10× slower here (bench/pipeline.py)."""
    if len(points) == 0 or voxel <= 0:
        return (points, *extra)
    if 1 <= len(extra) <= 2 and extra[0].dtype != bool and (len(extra) == 1 or extra[1].dtype == bool):
        mask = extra[1] if len(extra) == 2 else np.zeros(0, bool)
        sums, counts, cam, anym, keys = _k.voxel_hash(points, voxel, extra[0], mask, len(extra) == 2)
        order = np.argsort(keys)  # the same (sorted-key) order as the numpy path
        out = [sums[order] / counts[order, None], cam[order]]
        if len(extra) == 2:
            out.append(anym[order])
        return tuple(out)
    return _voxel_by_sort(points, voxel, extra)


def _voxel_by_sort(points: np.ndarray, voxel: float, extra: Sequence[np.ndarray]) -> tuple[np.ndarray, ...]:
    """``voxel_downsample`` by a sort of the voxel keys, for any ``extra`` arrays. Not a twin:
    it serves the extras ``_kernels.voxel_hash`` does not take (and is its test reference)."""
    lo = points.min(axis=0)
    q = np.floor((points - lo) / voxel).astype(np.int64)
    dims = q.max(axis=0) + 1
    key = (q[:, 0] * dims[1] + q[:, 1]) * dims[2] + q[:, 2]
    order = np.argsort(key, kind="stable")
    sk = key[order]
    starts = np.flatnonzero(np.r_[True, sk[1:] != sk[:-1]])
    counts = np.diff(np.r_[starts, len(sk)])
    sums = np.add.reduceat(points[order], starts, axis=0)
    out = [sums / counts[:, None]]
    for arr in extra:
        if arr.dtype == bool:
            out.append(np.logical_or.reduceat(arr[order], starts))
        else:
            out.append(arr[order][starts])
    return tuple(out)


def fit_table_ransac(
    points: np.ndarray,
    seed: int = 0,
    threshold: float = 0.005,
    sample: int = 20000,
    iterations: int = 256,
    score_points: int = 4000,
) -> np.ndarray:
    """Dominant plane: RANSAC on a seeded random sample of the points, refined by a
    least-squares fit (SVD) to that sample's inliers. A sample of 20 k points fixes a table to
    well under a millimetre at a fraction of the full cloud's cost.

    Why not open3d's ``segment_plane``: with the same seed it returns different planes from
    run to run (its sampler is shared between threads: isl-org/Open3D#7270; measured here on a
    noisy rendered table, 2 planes in 20 runs), and the service promises the same grasps for the
    same request and seed. This one is vectorised numpy: ``iterations`` candidate planes from
    seeded point triples, each scored by its inliers among ``score_points`` of the sample (the
    most wins, the first on ties; a plane's share of 4 000 random points estimates its share of
    all of them to ±1.5 %), then refined on all of the sample's inliers — a few milliseconds.
    Broadcast arithmetic rather than a matrix product: BLAS threads on a busy 2-core machine made
    the (20 000 × 3) @ (3 × 64) products 10× slower than the arithmetic itself."""
    rng = np.random.default_rng(seed)
    sub = points if len(points) <= sample else points[rng.integers(0, len(points), sample)]
    sub = np.asarray(sub, dtype=np.float64)
    if len(sub) < 3:
        raise InputError("too few points to find a table plane; give the plane or table=None", "table")
    tri = sub[rng.integers(0, len(sub), (iterations, 3))]
    normals = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    norm = np.linalg.norm(normals, axis=1)
    ok = norm > 1e-12  # degenerate triples (repeated or collinear points) are skipped
    if not ok.any():
        raise InputError("the points are all on a line or a point; give the plane or table=None", "table")
    normals = normals[ok] / norm[ok, None]
    offsets = -np.einsum("ij,ij->i", normals, tri[ok, 0])
    probe = sub[:score_points]  # already a random sample (or the whole, small, cloud)
    counts = np.empty(len(normals), np.int64)
    for s in range(0, len(normals), 64):
        n, o = normals[s : s + 64], offsets[s : s + 64]
        d = probe[:, 0:1] * n[:, 0] + probe[:, 1:2] * n[:, 1] + probe[:, 2:3] * n[:, 2] + o
        counts[s : s + 64] = np.count_nonzero(np.abs(d) <= threshold, axis=0)
    best = int(np.argmax(counts))
    plane = np.r_[normals[best], offsets[best]]
    pts = sub[np.abs(_along(sub, plane[:3]) + plane[3]) <= threshold]
    if len(pts) >= 3:
        centroid = pts.mean(axis=0)
        _, _, vt = np.linalg.svd(pts - centroid, full_matrices=False)
        normal = vt[-1] * (1.0 if vt[-1] @ plane[:3] >= 0 else -1.0)
        plane = np.r_[normal, -normal @ centroid]
    return plane


def _orient(plane: np.ndarray, cam_pos: np.ndarray) -> np.ndarray:
    """Flip the plane so its normal points toward the cameras (positive side = above)."""
    return -plane if np.mean(cam_pos @ plane[:3] + plane[3]) < 0 else plane


def _fmt_plane(plane: np.ndarray) -> str:
    return "(" + ", ".join(f"{v:.3f}" for v in plane) + ")"


def _along(points: np.ndarray, directions: np.ndarray) -> np.ndarray:
    """``points @ directions`` (N×d by d×K, or by d) as broadcast arithmetic: BLAS's threads
    contend for the cores of a busy machine on such thin products; plain arithmetic does not."""
    directions = np.asarray(directions, dtype=np.float64)
    vec = directions.ndim == 1
    m = directions[:, None] if vec else directions
    out = points[:, 0:1] * m[0]
    for j in range(1, m.shape[0]):
        out = out + points[:, j : j + 1] * m[j]
    return out[:, 0] if vec else out


def _plane_basis(normal: np.ndarray) -> np.ndarray:
    """3×2: two orthonormal directions along a plane with unit ``normal`` (in-plane coordinates
    are ``points @ basis``)."""
    a = np.cross(normal, [1.0, 0.0, 0.0] if abs(normal[0]) < 0.9 else [0.0, 1.0, 0.0])
    a /= np.linalg.norm(a)
    return np.stack([a, np.cross(normal, a)], axis=1)


def occupancy(points: np.ndarray, cell: float = OCCUPANCY_M) -> np.ndarray:
    """One point (the centroid) per occupied ``cell``-sized voxel: the cloud with its density
    taken out, so rules that weigh shares of it answer the same for a raw frame and its
    voxelised copy (any voxel up to the cell size). A compiled hash pass, no sort."""
    if len(points) == 0:
        return np.zeros((0, 3))
    if len(points) > OCCUPANCY_SAMPLE:  # even steps through the cloud: seedless, and no cell is missed
        points = points[:: int(np.ceil(len(points) / OCCUPANCY_SAMPLE))]
    pts = np.ascontiguousarray(points, dtype=np.float64)
    sums, counts, _, _, _ = _k.voxel_hash(pts, cell, np.zeros(len(pts), np.int8), np.zeros(0, bool), False)
    return sums / counts[:, None]


def accept_table(
    points: np.ndarray,
    plane: np.ndarray,
    cam_pos: np.ndarray,
    threshold: float = TABLE_THRESHOLD_M,
    seed: int = 0,
) -> tuple[np.ndarray | None, str | None]:
    """(oriented plane, None) when RANSAC's plane looks like a table, else (None, why not).

    Judged on the cloud's :func:`occupancy` (one point per occupied 1 cm voxel), so every share
    below is a share of *area*, not of points: a raw frame, dense near the camera, and its
    voxelised copy (2–8 mm) get the same answer. The largest plane of a scene is a table only if

    1. it is **large**: its cells span ≥ ``TABLE_MIN_EXTENT_M`` (0.2 m) in both directions
       along it (2nd–98th percentiles) — more than any object the hand can grasp, so the face
       of a segmented object is never taken for a table;
    2. it **shows around what stands on it**: ≥ ``TABLE_MIN_OUTSIDE`` (25 %) of its cells lie
       outside the footprint (1st–99th percentile rectangle, in the plane) of the cells more
       than ``TABLE_OFF_PLANE_M`` (1.5 cm) off it over the plane's own extent — an object's face
       or cross-section lies inside the object's own footprint;
    3. **most of what is over it is on one side**: ≤ ``TABLE_MAX_FAR_SIDE`` (20 %) of those
       off-plane cells lie on its far side — objects stand on a table, a plane through an
       object has them on both sides.

    "Over the plane's extent" (its cells' 1st–99th percentile rectangle) leaves out what the
    cameras see past the table's edges — the floor below it, a wall behind it. "Up" (the side
    the objects are on) is the cameras' side when every camera is more than 1.5 cm off the plane
    on the same side, else (a cloud in some world frame sent with the identity pose) the side
    most off-plane cells are on. ``seed`` is unused (kept for callers: the rule is not sampled)."""
    del seed
    plane, why, _ = _judge_table(occupancy(points), plane, cam_pos, threshold)
    return plane, why


def _judge_table(
    occ: np.ndarray, plane: np.ndarray, cam_pos: np.ndarray, threshold: float
) -> tuple[np.ndarray | None, str | None, np.ndarray]:
    """:func:`accept_table` on a cloud's occupancy ``occ``; also returns the plane's inlier cells."""
    d = _along(occ, plane[:3]) + plane[3]
    cam_d = cam_pos @ plane[:3] + plane[3]
    off_m = TABLE_OFF_PLANE_M
    on = np.abs(d) <= threshold
    basis = _plane_basis(plane[:3])
    flat_all = _along(occ, basis)
    flat = flat_all[on]
    what = f"the largest plane {_fmt_plane(plane)} (RANSAC) is not taken for a table"
    keep = "all points kept (send table: null if there is none, or the plane if you know it)"
    if len(flat) < 3:
        return None, f"{what}: it holds fewer than 3 points; {keep}", occ[on]
    lo_t, hi_t = np.percentile(flat, 1, axis=0), np.percentile(flat, 99, axis=0)
    over = np.all((flat_all >= lo_t) & (flat_all <= hi_t), axis=1)
    by_camera = bool(np.all(cam_d > off_m) or np.all(cam_d < -off_m))
    if (cam_d.mean() < 0) if by_camera else ((over & (d < -off_m)).sum() > (over & (d > off_m)).sum()):
        plane, d = -plane, -d
    above, below = over & (d > off_m), over & (d < -off_m)
    extent = np.percentile(flat, 98, axis=0) - np.percentile(flat, 2, axis=0)
    if extent.min() < TABLE_MIN_EXTENT_M:
        return (
            None,
            (
                f"{what}: it spans only {extent[0]:.2f} × {extent[1]:.2f} m, less than a table "
                f"({TABLE_MIN_EXTENT_M:.1f} m both ways) — the face of an object?; {keep}"
            ),
            occ[on],
        )
    off = above | below
    if off.any():
        far = float(below.sum() / off.sum())
        if far > TABLE_MAX_FAR_SIDE:
            side = " from the cameras" if by_camera else ""
            return (
                None,
                (
                    f"{what}: {far:.0%} of what lies over it is on its far side{side} — it would cut through an "
                    f"object (or the camera pose is wrong); {keep}"
                ),
                occ[on],
            )
        foot = flat_all[off]
        lo, hi = np.percentile(foot, 1, axis=0), np.percentile(foot, 99, axis=0)
        outside = 1.0 - float(np.all((flat >= lo) & (flat <= hi), axis=1).mean())
        if outside < TABLE_MIN_OUTSIDE:
            return (
                None,
                (
                    f"{what}: only {outside:.0%} of it lies outside the footprint of what stands on it (a table shows "
                    f"around the objects) — the face of an object?; {keep}"
                ),
                occ[on],
            )
    return plane, None, occ[on]


def assemble(
    clouds: Sequence[np.ndarray],
    camera_poses: Sequence,
    workspace=None,
    table=None,
    voxel_size: float = 0.003,
    table_threshold: float = TABLE_THRESHOLD_M,
    masks: Sequence[np.ndarray] | None = None,
    seed: int = 0,
    auto_workspace: bool = True,
) -> SceneCloud:
    """Validate and merge clouds (each in its camera frame) into one world cloud.

    ``table``: None / False / ``"none"`` (keep everything), ``"auto"`` (RANSAC, seeded, on the
    whole cloud before any workspace crop, kept only if it looks like a table:
    :func:`accept_table`, else a ``table_not_found`` warning) or a plane (a, b, c, d); points
    within ``table_threshold`` of it, or below it, are removed and its inliers kept aside,
    voxelised, as ``SceneCloud.table_points``. ``auto_workspace``: with no ``workspace`` and a
    table, points outside the table's extent (its inliers' convex hull in the plane, plus
    ``AUTO_WORKSPACE_MARGIN_M``) stay in the cloud (they still collide) but are not graspable
    (``SceneCloud.graspable``), counted in ``counts["outside_table_extent"]`` and warned about.
    ``masks``: optional per-input-point booleans (e.g. one object's pixels) carried to
    ``SceneCloud.target_mask``. Invalid points (:func:`valid_rows`) are dropped first and
    counted in ``counts["invalid_points"]``; a cloud with no valid point is an error.

    Organised clouds (a :class:`multigrasp.organised.GridCloud`, or an H×W×3 array) take the
    pixel-grid fast path: the table is found and cut on a lattice of pixels no coarser than the
    voxel grid (:func:`multigrasp.organised.lattice`), then every pixel above it and inside the
    workspace is kept (:func:`multigrasp.organised.survivors`: the points the unorganised path
    keeps), and their normals come from the pixel grid; the others take the unorganised path
    (every valid row).
    """
    t0 = time.perf_counter()
    clouds, camera_poses = _as_inputs(clouds, camera_poses, masks)
    poses = [as_pose(p, f"clouds[{i}].camera_pose") for i, p in enumerate(camera_poses)]
    grids = [organised.grid_of(c) for c in clouds]
    arrays = [_as_cloud(c, i) for i, c in enumerate(clouds)]
    mask_arrays = _as_masks(masks, arrays) if masks is not None else None
    _check_voxel_size(voxel_size)
    warnings: list[dict[str, str]] = []
    cam_pos = np.array([p[:3, 3] for p in poses])
    box = _as_workspace(workspace) if workspace is not None else None
    auto, plane = _table_option(table, cam_pos)
    table_cells = None  # the table's occupancy, where finding it measured it
    # with the plane known and every cloud unorganised, the cut rides along with the transform
    cut = (plane, table_threshold, box) if not auto and all(g is None for g in grids) else None
    world, cam_index, mask, counts, strides, cut_inliers = _to_world(
        arrays, grids, poses, mask_arrays, voxel_size, warnings, cut
    )
    t1 = time.perf_counter()
    if auto:  # on the whole cloud: a tight workspace never hides the table
        plane, table_cells = _find_table(world, cam_pos, table_threshold, seed, warnings)
    if cut is not None:  # already cut: every point in ``world`` is kept
        keep = inlier = None
    else:
        keep, inlier, counts["after_workspace"] = _split(
            world, plane if plane is not None else np.zeros(4), table_threshold, plane is not None, box
        )
    if auto and box is not None and counts["after_workspace"] < 3:
        raise InputError(
            f"holds {counts['after_workspace']} of the {len(world)} valid points: nothing to grasp (is it in "
            "the world frame the camera poses give, in metres?)",
            "workspace",
        )
    if plane is None:
        table_source = None
    else:
        table_source = (cut_inliers, None) if cut is not None else (world, inlier)
    frames, pixel = None, None
    if any(g is not None for g in grids):  # what survives the table and the crop, at every pixel
        inputs = (arrays, grids, poses, strides)
        world, cam_index, mask, pixel, more_in_box = _survivors(
            world, cam_index, mask, keep, inputs, mask_arrays, plane, table_threshold, box
        )
        counts["after_workspace"] = (
            counts["points_in"] if box is None else counts["after_workspace"] + more_in_box
        )
        frames = [organised.PixelFrame.of(a, g, p) if g else None for a, g, p in zip(arrays, grids, poses)]
    elif cut is None:
        world, cam_index = world[keep], cam_index[keep]
        mask = mask[keep] if mask is not None else None
    counts["after_table"] = len(world)
    t2 = time.perf_counter()

    if pixel is not None:  # the voxel's first pixel rides along with its camera in one code
        code = (pixel + 1) * len(poses) + cam_index
        world, code, mask = _voxelise(world, code, mask, voxel_size)
        cam_index, pixel = code % len(poses), code // len(poses) - 1
    else:
        world, cam_index, mask = _voxelise(world, cam_index, mask, voxel_size)
    counts["after_voxel"] = len(world)
    t3 = time.perf_counter()
    graspable = None
    if auto_workspace and box is None and table_source is not None and len(world):
        cells = occupancy(_inliers(table_source)) if table_cells is None else table_cells
        graspable = _table_extent_mask(world, cells, plane)
        _report_extent(graspable, counts, warnings)
    t3b = time.perf_counter()
    scene = SceneCloud(
        points=np.ascontiguousarray(world),
        camera_index=cam_index.astype(np.int64),
        camera_positions=cam_pos,
        table_plane=plane,
        counts=counts,
        target_mask=mask,
        warnings=warnings,
        _table_source=table_source,
        voxel_size=voxel_size,
        graspable=graspable,
        pixel_index=pixel,
        pixel_frames=frames,
    )
    if len(world):
        # the neighbour index, built now so its cost is accounted to assembly: the cell grid
        # GEN's queries and the normals use
        _ = scene._normal_grid()
    t4 = time.perf_counter()
    scene.timings = {
        "merge_crop_ms": (t1 - t0) * 1e3,
        "table_ms": (t2 - t1) * 1e3,
        "voxel_ms": (t3 - t2) * 1e3,
        "kdtree_ms": (t4 - t3b) * 1e3,
        "table_extent_ms": (t3b - t3) * 1e3,
    }
    return scene


# ---- assemble's steps -----------------------------------------------------------------------
def _as_inputs(clouds, camera_poses, masks) -> tuple[Sequence, Sequence]:
    """(clouds, camera poses) as sequences of one per camera, their counts checked against each other."""
    if isinstance(clouds, np.ndarray) and (clouds.ndim == 2 or organised.grid_of(clouds) is not None):
        clouds = [clouds]
    if clouds is None or len(clouds) == 0:
        raise InputError("no clouds given; send at least one N×3 cloud", "clouds")
    if camera_poses is None:
        raise InputError("give one camera pose per cloud", "camera_poses")
    if isinstance(camera_poses, np.ndarray) and camera_poses.shape == (4, 4):
        camera_poses = [camera_poses]
    if len(camera_poses) != len(clouds):
        raise InputError(
            f"{len(camera_poses)} camera poses for {len(clouds)} clouds; give exactly one pose per cloud",
            "camera_poses",
        )
    if masks is not None and len(masks) != len(clouds):
        raise InputError(f"{len(masks)} masks for {len(clouds)} clouds; give one per cloud", "target.mask")
    return clouds, camera_poses


def _as_masks(masks: Sequence, arrays: list[np.ndarray]) -> list[np.ndarray]:
    """The target masks as arrays, each one bool per point of its (validated) cloud (an
    organised cloud's mask may be H×W)."""
    mask_arrays = []
    for i, (m, c) in enumerate(zip(masks, arrays)):
        m = np.asarray(m)
        if m.ndim == 2 and m.size == len(c):
            m = m.reshape(-1)
        if m.shape != (len(c),) or m.dtype != bool:
            got = (
                f"dtype {m.dtype}"
                if m.shape == (len(c),)
                else f"{len(m)} flags"
                if m.ndim == 1
                else f"shape {m.shape}"
            )
            raise InputError(
                f"has {got} for {len(c)} points; give one bool per point of cloud {i}", f"target.mask[{i}]"
            )
        mask_arrays.append(m)
    return mask_arrays


def _check_voxel_size(voxel_size) -> None:
    """Refuse a voxel size that is missing, not finite, negative or coarser than 5 cm."""
    if voxel_size is None or not np.isfinite(voxel_size) or voxel_size < 0 or voxel_size > 0.05:
        raise InputError("voxel size must be between 0 and 0.05 m", "voxel_size")


def _no_valid_points(i: int, n: int) -> InputError:
    return InputError(
        f"holds no valid point: all {n} are NaN, inf or (0, 0, 0) (invalid depth pixels); check "
        "the camera (range, exposure) and that this is the right cloud",
        f"clouds[{i}].points",
        code="no_valid_points",
    )


def _warn_invalid(i: int, bad: int, n: int, warnings: list) -> None:
    if bad > INVALID_WARN_FRACTION * n:
        warnings.append(
            {
                "code": "many_invalid_points",
                "message": f"clouds[{i}]: {bad} of {n} points ({bad / n:.0%}) are invalid (NaN, inf or "
                "zero depth) and were dropped; the camera may be out of range or blinded",
            }
        )


def _inliers(source: tuple[np.ndarray, np.ndarray | None]) -> np.ndarray:
    """The table's inlier points of a ``SceneCloud._table_source``."""
    points, inlier = source
    return points if inlier is None else points[inlier]


def _world_unorganised(
    c: np.ndarray, pose: np.ndarray, keep: np.ndarray | None, cut: tuple | None
) -> tuple[np.ndarray, float, np.ndarray | None, int, np.ndarray]:
    """(world points of the rows ``keep`` (None: all) that survive ``cut`` (plane or None,
    threshold, workspace box or None; None: no cut), their camera-frame extent, which of those
    rows survive (None without a cut), how many lie inside the box, the plane's inliers)."""
    if keep is not None:
        c = np.ascontiguousarray(c[keep])
    plane, threshold, box = cut if cut is not None else (None, 0.0, None)
    lo, hi = box if box is not None else np.zeros((2, 3))
    pts, kept, in_box, extent, inliers = _k.transform_filter(
        c,
        pose[:3, :3].copy(),
        pose[:3, 3].copy(),
        np.ascontiguousarray(lo, dtype=np.float64),
        np.ascontiguousarray(hi, dtype=np.float64),
        box is not None,
        plane if plane is not None else np.zeros(4),
        float(threshold),
        plane is not None,
    )
    return pts, extent, kept if cut is not None else None, int(in_box), inliers


def _to_world(
    arrays: list[np.ndarray],
    grids: list[tuple[int, int] | None],
    poses: list[np.ndarray],
    mask_arrays: list[np.ndarray] | None,
    voxel_size: float,
    warnings: list,
    cut: tuple | None = None,
) -> tuple[np.ndarray, np.ndarray, np.ndarray | None, dict[str, int], list[int], np.ndarray | None]:
    """(world points, camera index, mask, counts, lattice stride per camera (0: unorganised),
    the table plane's inliers (None without ``cut``)) of every camera's valid points: an
    organised cloud's pixel lattice, or every valid row of an unorganised one — with ``cut``
    (plane, threshold, box; unorganised clouds only) just those above the plane and inside the
    box, cut in the transform's own pass (``counts["after_workspace"]`` set)."""
    parts, cams, masks_kept, strides, inlier_parts = [], [], [], [], []
    received = invalid = lattice_clouds = in_box = 0
    for i, (c, pose) in enumerate(zip(arrays, poses)):
        n = len(c)
        received += n
        if grids[i] is not None:
            pts, index, bad, extent, stride = organised.lattice(c, grids[i], pose, voxel_size)
            if not len(pts) and bad < n:  # a sparse frame whose lattice misses every valid pixel
                pts, index, bad, extent, stride = organised.lattice(c, grids[i], pose, 0.0)
            keep: np.ndarray | None = index
            lattice_clouds += 1
        else:
            keep, stride = valid_rows(c), 0
            bad = 0 if keep is None else n - int(keep.sum())
            if bad == n:
                raise _no_valid_points(i, n)
            pts, extent, kept, inside, inliers = _world_unorganised(c, pose, keep, cut)
            if kept is not None:  # mask rows: valid rows first, then the cut's survivors among them
                keep = kept if keep is None else np.flatnonzero(keep)[kept]
                in_box += inside
                inlier_parts.append(inliers)
        if bad == n:
            raise _no_valid_points(i, n)
        _warn_invalid(i, bad, n, warnings)
        _check_units(i, extent)
        invalid += bad
        strides.append(stride)
        parts.append(pts)
        cams.append(np.full(len(pts), i, np.int16))
        if mask_arrays is not None:
            masks_kept.append(mask_arrays[i] if keep is None else mask_arrays[i][keep])
    counts = {"points_in": received - invalid, "points_received": received, "invalid_points": invalid}
    if lattice_clouds:
        counts["organised_clouds"] = lattice_clouds
    mask = np.concatenate(masks_kept) if mask_arrays is not None else None
    cut_inliers = None
    if cut is not None:
        counts["after_workspace"] = in_box
        cut_inliers = np.concatenate(inlier_parts)
    return np.concatenate(parts), np.concatenate(cams), mask, counts, strides, cut_inliers


def _survivors(
    world: np.ndarray,
    cam_index: np.ndarray,
    mask: np.ndarray | None,
    keep: np.ndarray,
    inputs: tuple[list, list, list, list],
    mask_arrays: list[np.ndarray] | None,
    plane: np.ndarray | None,
    threshold: float,
    box: np.ndarray | None,
) -> tuple[np.ndarray, np.ndarray, np.ndarray | None, np.ndarray, int]:
    """(world points, camera index, mask, flat pixel index (-1: unorganised camera), valid points
    inside the workspace off the lattices (0 without a workspace)) of what survives the table
    cut and the crop: an unorganised camera's kept points, and every surviving pixel of an
    organised camera (:func:`multigrasp.organised.survivors`), so the filters see the same
    scene either way."""
    arrays, grids, poses, strides = inputs
    parts, cams, masks, pixels = [], [], [], []
    more_in_box = 0
    for i, grid in enumerate(grids):
        if grid is None:
            sel = keep & (cam_index == i)
            pts, pix = world[sel], np.full(int(sel.sum()), -1, np.int64)
            m = mask[sel] if mask is not None else None
        else:
            pts, pix, off_lattice = organised.survivors(
                arrays[i], grid, poses[i], plane, threshold, box, strides[i]
            )
            more_in_box += off_lattice
            m = mask_arrays[i][pix] if mask_arrays is not None else None
        parts.append(pts)
        pixels.append(pix)
        cams.append(np.full(len(pts), i, np.int64))
        masks.append(m)
    out_mask = np.concatenate(masks) if mask is not None else None
    return np.concatenate(parts), np.concatenate(cams), out_mask, np.concatenate(pixels), more_in_box


def _table_option(table, cam_pos: np.ndarray) -> tuple[bool, np.ndarray | None]:
    """(whether the table is "auto", the given plane oriented toward the cameras or None) from ``table``."""
    if table is None or table is False or (isinstance(table, str) and table.lower() == "none"):
        return False, None
    if isinstance(table, str):
        if table != "auto":
            raise InputError(f"unknown table {table!r}; give None, 'auto' or a plane (a, b, c, d)", "table")
        return True, None
    return False, _orient(_as_plane(table), cam_pos)


def _check_units(i: int, extent: float) -> None:
    """Refuse a cloud wider than ``MAX_EXTENT_M``: it is almost certainly not in metres."""
    if extent > MAX_EXTENT_M:
        raise InputError(
            f"cloud spans {extent:.0f} units; clouds must be in metres (millimetres? divide by 1000)",
            f"clouds[{i}].points",
            code="wrong_units",
        )


@_k._njit()
def _split_pass(world, plane, threshold, use_plane, lo, hi, use_box):  # pragma: no cover - compiled
    """One pass over the world points: (kept: inside the box and more than ``threshold`` above
    the plane, the plane's inliers: within ``threshold`` of it, how many lie inside the box)."""
    n = world.shape[0]
    keep = np.zeros(n, np.bool_)
    inlier = np.zeros(n, np.bool_)
    in_box = 0
    for j in range(n):
        x, y, z = world[j, 0], world[j, 1], world[j, 2]
        above = True
        if use_plane:
            d = plane[0] * x + plane[1] * y + plane[2] * z + plane[3]
            inlier[j] = abs(d) <= threshold
            above = d > threshold
        if use_box and (x < lo[0] or x > hi[0] or y < lo[1] or y > hi[1] or z < lo[2] or z > hi[2]):
            continue
        in_box += 1
        keep[j] = above
    return keep, inlier, in_box


def _split(
    world: np.ndarray, plane: np.ndarray, threshold: float, use_plane: bool, box: np.ndarray | None
) -> tuple[np.ndarray, np.ndarray, int]:
    """(points kept, the table's inliers, points inside the workspace) — see ``_split_pass``."""
    lo, hi = box if box is not None else np.zeros((2, 3))
    keep, inlier, in_box = _split_pass(world, plane, float(threshold), use_plane, lo, hi, box is not None)
    return keep, inlier, int(in_box)


def _find_table(
    world: np.ndarray, cam_pos: np.ndarray, table_threshold: float, seed: int, warnings: list
) -> tuple[np.ndarray | None, np.ndarray | None]:
    """For table="auto": (the support plane, its inlier cells), else (None, None) and a
    ``table_not_found`` warning saying why the largest plane was refused.

    The largest plane is not always the table: past a table's edges the cameras see the floor,
    which in a voxelised (even-density) cloud can hold more points. So up to ``TABLE_PLANES``
    planes are tried, each RANSAC's best on what the planes before left: a refused one
    (:func:`accept_table`) makes way for the next, and an accepted one for a parallel plane
    above it that is also accepted (the table above the floor: objects stand on the top one)."""
    if len(world) < 3:
        raise InputError("too few valid points to find a table in; give the plane or table=None", "table")
    occ = occupancy(world)
    rest = world  # the first fit reads the cloud itself; later ones its occupancy (area, not density)
    best: tuple[np.ndarray, np.ndarray] | None = None
    first_why = None
    for attempt in range(TABLE_PLANES):
        if len(rest) < 3:
            break
        try:
            fitted = fit_table_ransac(rest, seed=seed + attempt, threshold=min(0.005, table_threshold))
        except InputError:
            if attempt == 0:
                raise
            break  # what the planes before left is a line or a point: no further plane
        plane, why, cells = _judge_table(occ, fitted, cam_pos, table_threshold)
        first_why = first_why or why
        if plane is not None and (best is None or _supports_instead(plane, cells, best)):
            best = (plane, cells)
        d = _along(occ, fitted[:3]) + fitted[3]
        keep = np.abs(d) > table_threshold
        if best is not None:  # look only above the accepted plane from now on
            keep &= _along(occ, best[0][:3]) + best[0][3] > table_threshold
            if keep.sum() < UPPER_SHARE * len(best[1]):  # too little above it to hold a larger support
                break
        occ = occ[keep]
        rest = occ
    if best is None:
        warnings.append({"code": "table_not_found", "message": first_why})
        return None, None
    return best


def _supports_instead(plane: np.ndarray, cells: np.ndarray, best: tuple[np.ndarray, np.ndarray]) -> bool:
    """Whether an accepted plane above the accepted ``best`` is the real support: parallel to it
    and with at least ``UPPER_SHARE`` of its area (the table over the floor — not a mounting
    plate or a large box standing beside or on the table)."""
    return abs(plane[:3] @ best[0][:3]) > PARALLEL_COS and len(cells) >= UPPER_SHARE * len(best[1])


def _table_cells(occ: np.ndarray, basis: np.ndarray) -> np.ndarray:
    """In-plane centres (m×2) of the table's occupied cells (``occ``: its inliers' occupancy)
    that belong to the table itself:
    the largest connected region of its occupancy after a morphological opening, which drops
    the thin strips of inlier-height points that are not table — flying pixels where a ray
    from an object's edge to the floor behind it crosses the table's height."""
    from scipy import ndimage

    flat = _along(occ, basis)
    q = np.floor(flat / (2 * OCCUPANCY_M)).astype(np.int64)  # 2 cells a side: no gaps between cell centroids
    q -= q.min(axis=0)
    image = np.zeros(q.max(axis=0) + 1, bool)
    image[q[:, 0], q[:, 1]] = True
    opened = ndimage.binary_opening(image, structure=np.ones((3, 3), bool))
    labels, n = ndimage.label(opened if opened.any() else image, structure=np.ones((3, 3), bool))
    if n == 0:
        return flat
    sizes = np.bincount(labels.ravel())[1:]
    biggest = labels[q[:, 0], q[:, 1]] == 1 + int(np.argmax(sizes))
    return flat[biggest]


def _table_extent_mask(points: np.ndarray, table_occ: np.ndarray, plane: np.ndarray) -> np.ndarray:
    """Which points lie over the table: inside the convex hull of its cells (``table_occ``: the
    occupancy of its inliers)
    (:func:`_table_cells`, projected into the plane) grown by ``AUTO_WORKSPACE_MARGIN_M``. On
    1 cm cells, so its cost does not grow with the frame."""
    from scipy.spatial import ConvexHull, QhullError

    if len(table_occ) < 3:  # no table seen (a given plane out of view): nothing to judge by
        return np.ones(len(points), bool)
    basis = _plane_basis(plane[:3])
    cells = _table_cells(table_occ, basis)
    if len(cells) < 3:
        return np.ones(len(points), bool)
    try:
        hull = ConvexHull(cells)
    except QhullError:  # a degenerate (collinear) table: no extent to judge by
        return np.ones(len(points), bool)
    eq = hull.equations  # a·p + b ≤ 0 inside; grown by the margin and half a cell
    dist = _along(_along(points, basis), eq[:, :2].T) + eq[:, 2]
    return np.all(dist <= AUTO_WORKSPACE_MARGIN_M + OCCUPANCY_M / 2, axis=1)


def _report_extent(graspable: np.ndarray, counts: dict[str, int], warnings: list) -> None:
    """Count (and warn about) the points the table's extent leaves out of grasping."""
    outside = int((~graspable).sum())
    counts["outside_table_extent"] = outside
    if outside:
        warnings.append(
            {
                "code": "outside_table_extent",
                "message": f"{outside} of {len(graspable)} points lie beyond the table's extent (its inliers' hull + "
                f"{AUTO_WORKSPACE_MARGIN_M * 100:.0f} cm) and are not grasped; send a workspace, or "
                "auto_workspace: false, to grasp there",
            }
        )


def _voxelise(
    world: np.ndarray, cam_index: np.ndarray, mask: np.ndarray | None, voxel_size: float
) -> tuple[np.ndarray, np.ndarray, np.ndarray | None]:
    """(points, camera index, mask) voxel-downsampled, the mask OR-ed per voxel."""
    extra = (cam_index,) if mask is None else (cam_index, mask)
    out = voxel_downsample(world, voxel_size, *extra)
    return out[0], out[1], (out[2] if mask is not None else None)


def look_at(eye, target=(0.0, 0.0, 0.0), up=(0.0, 0.0, 1.0)) -> np.ndarray:
    """camera→world pose (OpenCV optical axes) of a camera at ``eye`` looking at ``target``."""
    eye, target, up = np.asarray(eye, float), np.asarray(target, float), np.asarray(up, float)
    z = target - eye
    z /= np.linalg.norm(z)
    x = np.cross(z, up)
    if np.linalg.norm(x) < 1e-6:  # looking straight down: any x
        x = np.cross(z, [0.0, 1.0, 0.0])
    x /= np.linalg.norm(x)
    y = np.cross(z, x)
    pose = np.eye(4)
    pose[:3, :3] = np.stack([x, y, z], axis=1)
    pose[:3, 3] = eye
    return pose


__all__ = [
    "SceneCloud",
    "accept_table",
    "as_pose",
    "assemble",
    "fit_table_ransac",
    "look_at",
    "occupancy",
    "pose_to_matrix",
    "valid_rows",
    "voxel_downsample",
]
