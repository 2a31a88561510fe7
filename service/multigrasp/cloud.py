"""Cloud assembly: N camera clouds + poses → one validated, cropped, table-free world cloud.

Why this order (workspace → table → voxel): a 640×480 depth camera gives ~300 k points,
most of them on the table. Cropping and removing the table first leaves the voxel grid only
the objects, which is what keeps assembly inside the proposal budget.

Normals are *not* computed for the whole cloud. GEN only needs them on the neighbourhoods
of its k/2 sampled points, so :meth:`SceneCloud.normals_at` estimates them there (PCA of
the neighbours within the normal radius, ``_kernels.radius_normals``) and flips each toward
a camera that saw the point, as GPD does.
"""

from __future__ import annotations

import time
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np
from scipy.spatial import cKDTree
from scipy.spatial.transform import Rotation

from multigrasp import _kernels as _k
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
    timings: dict[str, float] = field(default_factory=dict)
    warnings: list[dict[str, str]] = field(default_factory=list)  # {"code", "message"}: what was assumed
    _tree: cKDTree | None = field(default=None, repr=False)
    _grid: tuple | None = field(default=None, repr=False)

    def __len__(self) -> int:
        return len(self.points)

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
        them on the neighbourhoods of its samples, not everywhere."""
        index = np.asarray(index, dtype=np.int64)
        if len(index) == 0:
            return np.zeros((0, 3))
        radius = min(radius, NORMAL_RADIUS)
        cams = self.camera_positions[self.camera_index[index]]
        sorted_pts, starts, dims, lo, cell, _ = self._normal_grid()
        return _k.radius_normals(self.points, sorted_pts, starts, dims, lo, cell, index, radius, cams)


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
    if arr.ndim != 2 or arr.shape[1] != 3:
        raise InputError(f"has shape {arr.shape}; give an N×3 array of x, y, z in metres", name)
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
    pts = sub[np.abs(sub @ plane[:3] + plane[3]) <= threshold]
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


def accept_table(
    points: np.ndarray,
    plane: np.ndarray,
    cam_pos: np.ndarray,
    threshold: float = TABLE_THRESHOLD_M,
    seed: int = 0,
) -> tuple[np.ndarray | None, str | None]:
    """(oriented plane, None) when RANSAC's plane looks like a table, else (None, why not).

    The largest plane of a scene is a table only if

    1. it is **large**: its points span ≥ ``TABLE_MIN_EXTENT_M`` (0.2 m) in both directions
       along it (2nd–98th percentiles) — more than any object the hand can grasp, so the face
       of a segmented object is never taken for a table;
    2. it **shows around what stands on it**: ≥ ``TABLE_MIN_OUTSIDE`` (25 %) of its points lie
       outside the footprint (1st–99th percentile rectangle, in the plane) of the points more
       than ``TABLE_OFF_PLANE_M`` (1.5 cm) off it — an object's face or cross-section lies
       inside the object's own footprint;
    3. **most points are on one side**: ≤ ``TABLE_MAX_FAR_SIDE`` (20 %) of those off-plane
       points lie on its far side — objects stand on a table, a plane through an object has
       them on both sides.

    "Up" (the side the objects are on) is the cameras' side when every camera is more than
    1.5 cm off the plane on the same side, else (a cloud in some world frame sent with the
    identity pose) the side most off-plane points are on. Measured on a seeded sample of at most
    50 000 points."""
    rng = np.random.default_rng(seed)
    sub = points if len(points) <= 50_000 else points[rng.integers(0, len(points), 50_000)]
    d = sub @ plane[:3] + plane[3]
    cam_d = cam_pos @ plane[:3] + plane[3]
    off_m = TABLE_OFF_PLANE_M
    by_camera = bool(np.all(cam_d > off_m) or np.all(cam_d < -off_m))
    if (cam_d.mean() < 0) if by_camera else ((d < -off_m).sum() > (d > off_m).sum()):
        plane, d = -plane, -d
    on = np.abs(d) <= threshold
    above, below = d > off_m, d < -off_m
    n = plane[:3]
    a = np.cross(n, [1.0, 0.0, 0.0] if abs(n[0]) < 0.9 else [0.0, 1.0, 0.0])
    a /= np.linalg.norm(a)
    basis = np.stack([a, np.cross(n, a)], axis=1)
    flat = sub[on] @ basis
    what = f"the largest plane {_fmt_plane(plane)} (RANSAC) is not taken for a table"
    keep = "all points kept (send table: null if there is none, or the plane if you know it)"
    if len(flat) < 3:
        return None, f"{what}: it holds fewer than 3 points; {keep}"
    extent = np.percentile(flat, 98, axis=0) - np.percentile(flat, 2, axis=0)
    if extent.min() < TABLE_MIN_EXTENT_M:
        return None, (
            f"{what}: it spans only {extent[0]:.2f} × {extent[1]:.2f} m, less than a table "
            f"({TABLE_MIN_EXTENT_M:.1f} m both ways) — the face of an object?; {keep}"
        )
    off = above | below
    if off.any():
        far = float(below.sum() / off.sum())
        if far > TABLE_MAX_FAR_SIDE:
            side = " from the cameras" if by_camera else ""
            return None, (
                f"{what}: {far:.0%} of the points off it lie on its far side{side} — it would cut through an "
                f"object (or the camera pose is wrong); {keep}"
            )
        foot = sub[off] @ basis
        lo, hi = np.percentile(foot, 1, axis=0), np.percentile(foot, 99, axis=0)
        outside = 1.0 - float(np.all((flat >= lo) & (flat <= hi), axis=1).mean())
        if outside < TABLE_MIN_OUTSIDE:
            return None, (
                f"{what}: only {outside:.0%} of it lies outside the footprint of what stands on it (a table shows "
                f"around the objects) — the face of an object?; {keep}"
            )
    return plane, None


def assemble(
    clouds: Sequence[np.ndarray],
    camera_poses: Sequence,
    workspace=None,
    table=None,
    voxel_size: float = 0.003,
    table_threshold: float = TABLE_THRESHOLD_M,
    masks: Sequence[np.ndarray] | None = None,
    seed: int = 0,
) -> SceneCloud:
    """Validate and merge clouds (each in its camera frame) into one world cloud.

    ``table``: None / False / ``"none"`` (keep everything), ``"auto"`` (RANSAC, seeded, kept
    only if it looks like a table: :func:`accept_table`, else a ``table_not_found`` warning) or
    a plane (a, b, c, d); points within ``table_threshold`` of it, or below it, are removed.
    ``masks``: optional per-input-point booleans (e.g. one object's pixels) carried to
    ``SceneCloud.target_mask``. Invalid points (:func:`valid_rows`) are dropped first and
    counted in ``counts["invalid_points"]``; a cloud with no valid point is an error.
    """
    t0 = time.perf_counter()
    clouds, camera_poses = _as_inputs(clouds, camera_poses, masks)
    poses = [as_pose(p, f"clouds[{i}].camera_pose") for i, p in enumerate(camera_poses)]
    arrays = [_as_cloud(c, i) for i, c in enumerate(clouds)]
    mask_arrays = _as_masks(masks, arrays) if masks is not None else None
    _check_voxel_size(voxel_size)
    warnings: list[dict[str, str]] = []
    received = int(sum(len(c) for c in arrays))
    invalid = _drop_invalid(arrays, mask_arrays, warnings)
    cam_pos = np.array([p[:3, 3] for p in poses])
    box = _as_workspace(workspace) if workspace is not None else None
    auto, plane = _table_option(table, cam_pos)
    counts = {"points_in": received - invalid, "points_received": received, "invalid_points": invalid}

    world, cam_index, mask, counts["after_workspace"] = _transform_crop(
        arrays, poses, mask_arrays, box, plane, table_threshold
    )
    t1 = time.perf_counter()
    if auto:  # the plane is fitted to what the crop left, then cut
        plane, world, cam_index, mask = _cut_auto_table(
            world, cam_index, mask, cam_pos, table_threshold, seed, warnings
        )
    t2 = time.perf_counter()
    counts["after_table"] = len(world)

    world, cam_index, mask = _voxelise(world, cam_index, mask, voxel_size)
    counts["after_voxel"] = len(world)
    t3 = time.perf_counter()
    scene = SceneCloud(
        points=np.ascontiguousarray(world),
        camera_index=cam_index.astype(np.int64),
        camera_positions=cam_pos,
        table_plane=plane,
        counts=counts,
        target_mask=mask,
        warnings=warnings,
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
        "kdtree_ms": (t4 - t3) * 1e3,
    }
    return scene


# ---- assemble's steps -----------------------------------------------------------------------
def _as_inputs(clouds, camera_poses, masks) -> tuple[Sequence, Sequence]:
    """(clouds, camera poses) as sequences of one per camera, their counts checked against each other."""
    if isinstance(clouds, np.ndarray) and clouds.ndim == 2:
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
    """The target masks as arrays, each one bool per point of its (validated) cloud."""
    mask_arrays = []
    for i, (m, c) in enumerate(zip(masks, arrays)):
        m = np.asarray(m)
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


def _drop_invalid(arrays: list[np.ndarray], mask_arrays: list[np.ndarray] | None, warnings: list) -> int:
    """Drop each cloud's invalid points (and their mask flags) in place, warning where most are; returns how many."""
    invalid = 0
    for i, c in enumerate(arrays):
        keep = valid_rows(c)
        if keep is None:
            continue
        bad = len(c) - int(keep.sum())
        if bad == len(c):
            raise InputError(
                f"holds no valid point: all {len(c)} are NaN, inf or (0, 0, 0) (invalid depth pixels); check "
                "the camera (range, exposure) and that this is the right cloud",
                f"clouds[{i}].points",
                code="no_valid_points",
            )
        if bad > INVALID_WARN_FRACTION * len(c):
            warnings.append(
                {
                    "code": "many_invalid_points",
                    "message": f"clouds[{i}]: {bad} of {len(c)} points ({bad / len(c):.0%}) are invalid (NaN, inf or "
                    "zero depth) and were dropped; the camera may be out of range or blinded",
                }
            )
        arrays[i] = np.ascontiguousarray(c[keep])
        if mask_arrays is not None:
            mask_arrays[i] = mask_arrays[i][keep]
        invalid += bad
    return invalid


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


def _transform_crop(
    arrays: list[np.ndarray],
    poses: list[np.ndarray],
    mask_arrays: list[np.ndarray] | None,
    box: np.ndarray | None,
    plane: np.ndarray | None,
    table_threshold: float,
) -> tuple[np.ndarray, np.ndarray, np.ndarray | None, int]:
    """(world points, camera index, mask, points in the workspace): one compiled pass per camera
    transforms, crops to ``box`` and cuts a known ``plane`` (``_kernels.transform_filter``)."""
    parts, cams, masks_kept, n_box = [], [], [], 0
    lo, hi = box if box is not None else np.zeros((2, 3))
    pl = plane if plane is not None else np.zeros(4)
    for i, (c, p) in enumerate(zip(arrays, poses)):
        pts, keep, in_box, extent = _k.transform_filter(
            c,
            p[:3, :3].copy(),
            p[:3, 3].copy(),
            lo,
            hi,
            box is not None,
            pl,
            table_threshold,
            plane is not None,
        )
        _check_units(i, extent)
        parts.append(pts)
        cams.append(np.full(len(pts), i, np.int16))
        n_box += in_box
        if mask_arrays is not None:
            masks_kept.append(mask_arrays[i][keep])
    mask = np.concatenate(masks_kept) if mask_arrays is not None else None
    return np.concatenate(parts), np.concatenate(cams), mask, n_box


def _cut_auto_table(
    world: np.ndarray,
    cam_index: np.ndarray,
    mask: np.ndarray | None,
    cam_pos: np.ndarray,
    table_threshold: float,
    seed: int,
    warnings: list,
) -> tuple[np.ndarray | None, np.ndarray, np.ndarray, np.ndarray | None]:
    """(plane, world, camera index, mask) for table="auto": RANSAC's plane, if it looks like a
    table, and the points above it; else None, the points kept and a ``table_not_found`` warning."""
    if len(world) < 3:
        raise InputError("no points left in the workspace to find a table in", "workspace")
    fitted = fit_table_ransac(world, seed=seed, threshold=min(0.005, table_threshold))
    plane, why = accept_table(world, fitted, cam_pos, table_threshold, seed)
    if plane is None:
        warnings.append({"code": "table_not_found", "message": why})
        return None, world, cam_index, mask
    keep = world @ plane[:3] + plane[3] > table_threshold
    return plane, world[keep], cam_index[keep], (mask[keep] if mask is not None else None)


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
    "pose_to_matrix",
    "valid_rows",
    "voxel_downsample",
]
