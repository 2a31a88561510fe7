"""Feasibility of every (candidate, grasp type) pair: the paper's pruning before EVAL.

(a) ``cloud_collision``: a cloud point inside the type's palm or open-finger boxes.
(b) ``points_between_fingers``: fewer than ``spec.min_points_between_fingers`` points in the
    volume the fingers sweep while closing.
(c) ``scene_collision``: the table was removed from the cloud, so (a) cannot see it; the
    whole closing hand at the palm pose (palm and every pose of the type's closing sweep:
    the close dips deeper than the open hand), and the open hand swept along the straight
    approach from the pre-grasp pose, against the known static scene (table plane,
    declared boxes/meshes).
    Reference: PyBullet ``p.DIRECT`` (batched ``performCollisionDetection``). Fast path: an
    exact analytic test (plane: box corners; boxes and mesh triangles: separating axes of
    the swept box), tested to agree with PyBullet.
(d) ``approach_ok``: no approach from below the table.

Before them, :mod:`multigrasp.placement` chooses each (candidate, type)'s palm depth so that
the closing hand clears the table and the obstacles by a margin; ``feasibility`` then runs on
its rows (``placement=``) and counts over the sampled pairs.

Why a lookup grid for (a)/(b): 400 candidates × thousands of nearby points × 5 types ×
10 boxes is ~10⁸ box tests. Instead each type's geometry is rasterised once per spec into a
grid in the gripper frame (cell certainly inside / certainly outside / boundary); a point's
cell answers all types with one gather, and only points in boundary cells get the exact
box test, so the result is exactly "point inside a box" at grid cost.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np
from scipy.spatial.transform import Rotation

from multigrasp import _kernels as _k
from multigrasp import mesh_collision
from multigrasp.cloud import SceneCloud
from multigrasp.encode import LocalPoints, buckets, local_points
from multigrasp.errors import InputError
from multigrasp.gen import Candidates
from multigrasp.gripper import Boxes, GripperSpec

if TYPE_CHECKING:
    from multigrasp.placement import Placement

GRID_CELL = 0.0025
SCENE_MARGIN = 1e-4  # penetrations shallower than 0.1 mm are contact, not collision


# ---- obstacles -----------------------------------------------------------------------------
@dataclass(frozen=True)
class Obstacles:
    """Static scene besides the table: world-frame boxes and triangle meshes."""

    boxes: Boxes | None = None
    meshes: tuple[tuple[np.ndarray, np.ndarray], ...] = ()

    @property
    def empty(self) -> bool:
        return (self.boxes is None or len(self.boxes) == 0) and not self.meshes


def as_obstacles(obj) -> Obstacles:
    """None, :class:`Obstacles`, or a list of ``{"type": "box", "center", "half_extents",
    "quaternion" (xyzw, optional)}`` / ``{"type": "mesh", "vertices", "faces"}`` dicts."""
    if obj is None:
        return Obstacles()
    if isinstance(obj, Obstacles):
        return obj
    if isinstance(obj, Boxes):
        return Obstacles(boxes=obj)
    centers, rots, halves, meshes = [], [], [], []
    for i, item in enumerate(obj):
        name = f"obstacles[{i}]"
        if not isinstance(item, dict) or item.get("type") not in ("box", "mesh"):
            raise InputError("each obstacle is {'type': 'box'|'mesh', ...}", name)
        try:
            if item["type"] == "box":
                c = np.asarray(item["center"], float).reshape(3)
                h = np.asarray(item["half_extents"], float).reshape(3)
                q = np.asarray(item.get("quaternion", (0, 0, 0, 1)), float).reshape(4)
                if not (np.all(np.isfinite(c)) and np.all(np.isfinite(h)) and np.all(h > 0)):
                    raise ValueError
                if np.linalg.norm(q) < 1e-6 or not np.all(np.isfinite(q)):
                    raise InputError(
                        "quaternion must be non-zero and finite (x, y, z, w)", f"{name}.quaternion"
                    )
                q = q / np.linalg.norm(q)
                centers.append(c)
                halves.append(h)
                rots.append(Rotation.from_quat(q).as_matrix())
            else:
                v = np.asarray(item["vertices"], float)
                f = np.asarray(item["faces"], np.int64)
                if v.ndim != 2 or v.shape[1] != 3 or f.ndim != 2 or f.shape[1] != 3 or len(f) == 0:
                    raise ValueError
                if f.min() < 0 or f.max() >= len(v) or not np.all(np.isfinite(v)):
                    raise ValueError
                meshes.append((v, f))
        except InputError:
            raise
        except (KeyError, TypeError, ValueError) as exc:
            fix = (
                "center (3), half_extents (3, > 0), optional quaternion"
                if item["type"] == "box"
                else ("vertices (V×3) and faces (F×3 indices into vertices)")
            )
            raise InputError(f"bad {item['type']} obstacle; give {fix}", name) from exc
    boxes = Boxes(np.array(centers), np.array(rots), np.array(halves)) if centers else None
    return Obstacles(boxes, tuple(meshes))


# ---- rasterised gripper geometry ------------------------------------------------------------
@dataclass(frozen=True)
class _Grid:
    lo: np.ndarray  # (3,) float32, corner of cell (0, 0, 0)
    cell: float
    dims: tuple[int, int, int]
    # per kind ("coll", "swept"): type bits of cells certainly inside, and bits of the
    # individual boxes whose boundary crosses the cell (only where the type is not certain)
    sure: dict[str, np.ndarray]
    maybe: dict[str, np.ndarray]
    boxes: dict[str, Boxes]  # all types' boxes of that kind, concatenated
    box_type: dict[str, np.ndarray]  # type index of each of those boxes
    region: np.ndarray  # 2×3 box the grid covers (for local_points)
    # compiled path: one word per cell + a zero word (see _pack, _kernels.gripper_bits),
    # its bit layout, and the box-mask palettes
    packed: np.ndarray | None = None
    layout: tuple | None = None
    palette: dict[str, np.ndarray] | None = None


def _pack(sure: dict, maybe: dict, n_types: int):
    """One word per cell so the compiled loop reads memory once per point: bits [0, n) the
    types certainly colliding, [n, 2n) certainly swept, then the two palette indices, each
    as wide as it needs — a uint32 when that fits (the default gripper: 26 bits; half the
    cache footprint of uint64), else uint64. A trailing zero word is what every point
    outside the grid reads. Returns (words, layout (sh_sw, sh_ic, sh_is, m_t, m_ic) as
    uint64, palettes), or Nones where it does not fit 64 bits (or n > 8: the kernel counts
    swept points in a 256-entry histogram of the type bits)."""
    if n_types > 8:
        return None, None, None
    palettes, index, width = {}, {}, {}
    for kd in ("coll", "swept"):
        pal, idx = np.unique(maybe[kd], return_inverse=True)
        if pal[0] != 0:  # index 0 must mean "no boundary box"
            pal = np.r_[np.uint64(0), pal]
            idx = idx + 1
        index[kd] = idx.astype(np.uint64)
        width[kd] = max(1, int(len(pal) - 1).bit_length())
        # palette entry e → the list of box indices set in its bitmask
        lists = [[g for g in range(64) if (int(m) >> g) & 1] for m in pal]
        flat = np.array([g for lst in lists for g in lst], dtype=np.int64)
        start = np.r_[0, np.cumsum([len(lst) for lst in lists])].astype(np.int64)
        palettes[kd] = (flat, start)
    sh_sw, sh_ic = n_types, 2 * n_types
    sh_is = sh_ic + width["coll"]
    bits = sh_is + width["swept"]
    if bits > 64:
        return None, None, None
    u = np.uint64
    word = (
        sure["coll"].astype(u)
        | (sure["swept"].astype(u) << u(sh_sw))
        | (index["coll"] << u(sh_ic))
        | (index["swept"] << u(sh_is))
    )
    word = np.r_[word, u(0)].astype(np.uint32 if bits <= 32 else np.uint64)
    layout = (u(sh_sw), u(sh_ic), u(sh_is), u((1 << n_types) - 1), u((1 << width["coll"]) - 1))
    return word, layout, palettes


def _box_sdf(q: np.ndarray, boxes: Boxes, j: int) -> np.ndarray:
    local = (q - boxes.centers[j]) @ boxes.rotations[j]
    d = np.abs(local) - boxes.half_extents[j]
    outside = np.linalg.norm(np.maximum(d, 0.0), axis=-1)
    return outside + np.minimum(d.max(axis=-1), 0.0)


def _rasterise(boxes: Boxes, box_type: np.ndarray, n_types: int, lo, dims, cell, radius):
    """Cell states from each box's signed distance at the cell centre versus the cell's
    circumscribed radius: ≤ −r certainly inside, ≥ r certainly outside, else boundary."""
    sure = np.zeros(dims, np.uint32)
    maybe = np.zeros(dims, np.uint64)
    corners = boxes.corners()
    top = np.array(dims)
    for g in range(len(boxes)):
        a = np.floor((corners[g].min(0) - radius - lo) / cell).astype(int).clip(0, top - 1)
        b = np.ceil((corners[g].max(0) + radius - lo) / cell).astype(int).clip(1, top)
        axes = [lo[d] + (np.arange(a[d], b[d]) + 0.5) * cell for d in range(3)]
        q = np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1)
        sl = tuple(slice(a[d], b[d]) for d in range(3))
        sdf = _box_sdf(q, boxes, g)
        sure[sl] |= (sdf <= -radius).astype(np.uint32) << np.uint32(box_type[g])
        maybe[sl] |= (np.abs(sdf) < radius).astype(np.uint64) << np.uint64(g)
    # drop boundary bits of boxes whose type is already certain in that cell
    for g in range(len(boxes)):
        certain = (sure >> np.uint32(box_type[g])) & np.uint32(1)
        maybe &= ~(certain.astype(np.uint64) << np.uint64(g))
    return sure.ravel(), maybe.ravel()


_GRIDS: dict[tuple[str, float], _Grid] = {}


def _grid_for(spec_hash: str, spec: GripperSpec, cell: float) -> _Grid:
    """The rasterised geometry of a spec, built once per (spec hash, cell) and cached."""
    key = (spec_hash, float(cell))
    if key not in _GRIDS:
        _GRIDS[key] = _build_grid(spec, cell)
    return _GRIDS[key]


def _build_grid(spec: GripperSpec, cell: float) -> _Grid:
    n = spec.n_types
    kinds = {
        "coll": [spec.collision_boxes(i) for i in range(n)],
        "swept": [spec.swept_boxes(i) for i in range(n)],
    }
    boxes = {kd: Boxes.concat(v) for kd, v in kinds.items()}
    box_type = {kd: np.repeat(np.arange(n), [len(b) for b in v]) for kd, v in kinds.items()}
    if n > 32 or any(len(b) > 64 for b in boxes.values()):
        raise ValueError("the filters' bitmasks hold at most 32 grasp types and 64 boxes per kind")
    allc = np.concatenate([b.corners().reshape(-1, 3) for b in boxes.values()])
    lo = allc.min(0) - 2 * cell
    hi = allc.max(0) + 2 * cell
    dims = tuple(int(x) for x in np.ceil((hi - lo) / cell))
    hi = lo + np.array(dims) * cell
    radius = cell * math.sqrt(3) / 2 + 1e-5  # cell's circumscribed ball, plus float32 slack
    sure, maybe = {}, {}
    for kd in kinds:
        sure[kd], maybe[kd] = _rasterise(boxes[kd], box_type[kd], n, lo, dims, cell, radius)
    region = np.stack([lo + 0.5 * cell, hi - 0.5 * cell])  # keep lookups inside the grid
    packed, layout, palette = _pack(sure, maybe, n)
    return _Grid(
        lo.astype(np.float32), cell, dims, sure, maybe, boxes, box_type, region, packed, layout, palette
    )


def gripper_region(spec: GripperSpec, cell: float = GRID_CELL) -> np.ndarray:
    """The 2×3 box (gripper frame) that holds every type's collision and swept boxes."""
    return _grid_for(spec.hash, spec, cell).region


def _point_bits(xyz: np.ndarray, grid: _Grid) -> tuple[np.ndarray, np.ndarray]:
    """Per pair: bitmask of types whose collision boxes contain it, and of types whose
    swept boxes contain it. Grid answer; the exact box test only for boundary cells, and
    there only against the boxes whose boundary crosses the cell."""
    q = ((xyz - grid.lo) / np.float32(grid.cell)).astype(np.int32)
    np.clip(q, 0, np.array(grid.dims) - 1, out=q)
    flat = (q[:, 0] * grid.dims[1] + q[:, 1]) * grid.dims[2] + q[:, 2]
    out = []
    for kd in ("coll", "swept"):
        bits = grid.sure[kd][flat]
        maybe = grid.maybe[kd][flat]
        amb = np.flatnonzero(maybe)
        if len(amb):
            mb = maybe[amb]
            pts = xyz[amb].astype(np.float64)
            boxes, types = grid.boxes[kd], grid.box_type[kd]
            for g in range(len(boxes)):
                sel = np.flatnonzero(mb & np.uint64(1 << g))
                if len(sel) == 0:
                    continue
                local = (pts[sel] - boxes.centers[g]) @ boxes.rotations[g]
                inside = np.all(np.abs(local) <= boxes.half_extents[g], axis=1)
                bits[amb[sel[inside]]] |= np.uint32(1 << int(types[g]))
        out.append(bits)
    return out[0], out[1]


def _per_candidate(local: LocalPoints, spec: GripperSpec, cell: float):
    k, n = len(local.starts) - 1, spec.n_types
    grid = _grid_for(spec.hash, spec, cell)
    if np.any(local.box[0] > grid.region[0] + 1e-9) or np.any(local.box[1] < grid.region[1] - 1e-9):
        raise ValueError("local points must be cut to a box containing gripper_region(spec)")
    sub = local.within(grid.region) if not np.allclose(local.box, grid.region) else local
    coll_bits, swept_bits = _point_bits(sub.xyz, grid)
    counts = np.diff(sub.starts)
    nonempty = np.flatnonzero(counts)
    collide = np.zeros(k, np.uint32)
    between = np.zeros((k, n), np.int64)
    if len(nonempty):
        collide[nonempty] = np.bitwise_or.reduceat(coll_bits, sub.starts[nonempty])
        unpacked = ((swept_bits[:, None] >> np.arange(n, dtype=np.uint32)) & 1).astype(np.int32)
        between[nonempty] = np.add.reduceat(unpacked, sub.starts[nonempty], axis=0)
    collides = ((collide[:, None] >> np.arange(n, dtype=np.uint32)) & 1).astype(bool)
    between[collides.all(axis=1)] = -1  # as the compiled scan: not counted, infeasible anyway
    return collides, between


def _cloud_filters(
    points,
    candidates: Candidates,
    spec: GripperSpec,
    local=None,
    cell=GRID_CELL,
    probe_stride: int = _k.PROBE_STRIDE,
):
    """(collides k×n bool, between k×n int): the compiled kernel, or — for precomputed pairs
    or a grid that does not pack into 64 bits — the numpy path over (candidate, point) pairs."""
    points = np.ascontiguousarray(points, dtype=np.float64)
    k, n = len(candidates), spec.n_types
    g = _grid_for(spec.hash, spec, cell)
    if local is None and g.packed is not None:
        if k == 0 or len(points) == 0:
            return np.zeros((k, n), bool), np.zeros((k, n), np.int64)
        bc, bs = g.boxes["coll"], g.boxes["swept"]
        bk = buckets(points)
        collide, between = _k.gripper_bits(
            *bk.local32,
            bk.origin,
            bk.points,
            bk.centers,
            bk.starts,
            bk.half,
            np.ascontiguousarray(candidates.positions, np.float64),
            np.ascontiguousarray(candidates.rotations, np.float64),
            g.lo.astype(np.float64),
            float(g.cell),
            np.array(g.dims, np.int64),
            g.packed,
            *g.layout,
            *g.palette["coll"],
            *g.palette["swept"],
            bc.centers,
            bc.rotations,
            bc.half_extents,
            g.box_type["coll"],
            bs.centers,
            bs.rotations,
            bs.half_extents,
            g.box_type["swept"],
            n,
            probe_stride,
        )
        collides = ((collide[:, None] >> np.arange(n, dtype=np.uint32)) & 1).astype(bool)
        return collides, between
    # not a twin: it serves the inputs the kernel cannot (pairs given, grid not packed)
    if local is None:
        local = local_points(points, candidates.positions, candidates.rotations, gripper_region(spec, cell))
    return _per_candidate(local, spec, cell)


def cloud_collision(
    points, candidates: Candidates, spec: GripperSpec, local=None, cell=GRID_CELL
) -> np.ndarray:
    """(k×n bool) True where a cloud point lies inside type i's palm or finger boxes."""
    return _cloud_filters(points, candidates, spec, local, cell)[0]


def points_between_fingers(points, candidates: Candidates, spec: GripperSpec, local=None, cell=GRID_CELL):
    """(k×n int) number of cloud points inside the volume type i's fingers sweep."""
    return _cloud_filters(points, candidates, spec, local, cell)[1]


# ---- scene: analytic --------------------------------------------------------------------------
def _world_boxes(spec: GripperSpec, i: int, positions, rotations, closing: bool = False):
    """Type i's open-hand boxes (or, ``closing``, the whole closing hand's) at every
    candidate's palm pose: centres k×m×3, axes k×m×3×3 (columns), half extents m×3."""
    b = spec.closing_boxes(i) if closing else spec.collision_boxes(i)
    centers = positions[:, None] + np.einsum("kij,mj->kmi", rotations, b.centers)
    axes = np.einsum("kij,mjl->kmil", rotations, b.rotations)  # columns = box axes
    return centers, axes, b.half_extents


def _plane_depth(spec, i, positions, rotations, plane, sweep):
    """Deepest penetration (m, > 0 = below the plane) of type i's whole closing hand at the
    palm pose (its closest convex-hull vertex), and of the open hand over the approach (the
    approach is a translation, so the extremes are its ends)."""
    corners = spec.collision_boxes(i).corners().reshape(-1, 3)
    n, d = plane[:3], plane[3]
    base = positions @ n + d  # k
    rn = rotations.transpose(0, 2, 1) @ n  # k×3, plane normal in gripper frame
    dist = base[:, None] + rn @ corners.T  # k×(8m)
    palm = -(base[:, None] + rn @ spec.closing_hull(i).T).min(axis=1)
    approach = np.maximum(-dist.min(axis=1), -(dist - sweep * rn[:, 2:3]).min(axis=1))
    return palm, approach


def _sat_overlap(ca, axa, ha, cb, axb, hb, v):
    """Minimum overlap over the separating axes between box A swept by −v→0 and box B.

    ca (…,3), axa (…,3,3 columns), ha (…,3); cb, axb, hb likewise; v (…,3) sweep (A moves
    from ca − v to ca). > 0 means intersecting, by at least that much along every axis."""
    a_ax = np.moveaxis(axa, -1, -2)  # rows
    b_ax = np.moveaxis(axb, -1, -2)
    vv = np.broadcast_to(v[..., None, :], a_ax.shape[:-2] + (1, 3))
    cands = [a_ax, b_ax]
    for e in (a_ax, b_ax):
        cands.append(np.cross(vv, e))
    edges = np.cross(a_ax[..., :, None, :], b_ax[..., None, :, :])
    cands.append(edges.reshape(edges.shape[:-3] + (9, 3)))
    shape = np.broadcast_shapes(*(c.shape[:-2] for c in cands))
    axes = np.concatenate([np.broadcast_to(c, shape + c.shape[-2:]) for c in cands], axis=-2)  # …×21×3
    norm = np.linalg.norm(axes, axis=-1, keepdims=True)
    ok = norm[..., 0] > 1e-9
    axes = axes / np.where(norm > 1e-9, norm, 1.0)
    ra = np.einsum("...lj,...j->...l", np.abs(np.einsum("...li,...ji->...lj", axes, a_ax)), ha)
    rb = np.einsum("...lj,...j->...l", np.abs(np.einsum("...li,...ji->...lj", axes, b_ax)), hb)
    pa = np.einsum("...li,...i->...l", axes, ca)
    pv = np.einsum("...li,...i->...l", axes, v)
    pb = np.einsum("...li,...i->...l", axes, cb)
    lo, hi = np.minimum(pa - pv, pa), np.maximum(pa - pv, pa)
    gap = np.maximum(np.maximum(pb - hi, lo - pb), 0.0)
    overlap = np.where(ok, ra + rb - gap, np.inf)
    return overlap.min(axis=-1)


def _box_depth(spec, i, positions, rotations, boxes: Boxes, sweep):
    """Deepest separating-axis overlap with the declared boxes: of the whole closing hand
    at the palm pose, and of the open hand swept along the approach."""
    cb, axb, hb = boxes.centers[None, None], boxes.rotations[None, None], boxes.half_extents[None, None]
    centers, axes, halves = _world_boxes(spec, i, positions, rotations, closing=True)
    ca = centers[:, :, None]  # k×m×1×3
    palm = _sat_overlap(ca, axes[:, :, None], halves[None, :, None], cb, axb, hb, np.zeros_like(ca))
    centers, axes, halves = _world_boxes(spec, i, positions, rotations)
    ca = centers[:, :, None]
    v = np.broadcast_to((rotations[:, :, 2] * sweep)[:, None, None], ca.shape)
    approach = _sat_overlap(ca, axes[:, :, None], halves[None, :, None], cb, axb, hb, v)
    return palm.max(axis=(1, 2)), approach.max(axis=(1, 2))


def scene_collision(
    candidates: Candidates,
    spec: GripperSpec,
    table_plane=None,
    obstacles=None,
    method: str = "auto",
    margin: float = SCENE_MARGIN,
    approach_step: float = 0.005,
) -> tuple[np.ndarray, np.ndarray]:
    """(at_palm k×n bool, on_approach k×n bool): the whole closing hand (palm and every
    pose of the type's closing sweep, :meth:`GripperSpec.closing_boxes`) hits the table plane
    or a declared obstacle at the palm pose / the open hand hits one anywhere on the straight
    approach from the pre-grasp pose. ``method``: "analytic" (planes, boxes and meshes, exact; meshes by
    ``multigrasp.mesh_collision``), "pybullet" (the reference), "auto" (= "analytic")."""
    obst = as_obstacles(obstacles)
    if method == "auto":
        method = "analytic"
    if method == "pybullet":
        return scene_collision_pybullet(candidates, spec, table_plane, obst, margin, approach_step)
    if method != "analytic":
        raise ValueError(f"unknown scene collision method {method!r}")
    tris = mesh_collision.triangles(obst.meshes)
    k, n = len(candidates), spec.n_types
    at_palm = np.zeros((k, n), bool)
    on_app = np.zeros((k, n), bool)
    if k == 0:
        return at_palm, on_app
    sweep = spec.pregrasp_distance
    for i in range(n):
        palm = np.full(k, -np.inf)
        app = np.full(k, -np.inf)
        if table_plane is not None:
            p, a = _plane_depth(
                spec, i, candidates.positions, candidates.rotations, np.asarray(table_plane), sweep
            )
            palm, app = np.maximum(palm, p), np.maximum(app, a)
        if obst.boxes is not None and len(obst.boxes):
            p, a = _box_depth(spec, i, candidates.positions, candidates.rotations, obst.boxes, sweep)
            palm, app = np.maximum(palm, p), np.maximum(app, a)
        if len(tris):
            pos, rot = candidates.positions, candidates.rotations
            p = mesh_collision.mesh_depth(spec.closing_boxes(i), pos, rot, tris, 0.0, -margin, margin)[0]
            a = mesh_collision.mesh_depth(spec.collision_boxes(i), pos, rot, tris, sweep, -margin, margin)[1]
            palm, app = np.maximum(palm, p), np.maximum(app, a)
        at_palm[:, i] = palm > margin
        on_app[:, i] = app > margin
    return at_palm, on_app


# ---- scene: PyBullet reference ----------------------------------------------------------------
def _static_bodies(p, cid: int, table_plane, obst: Obstacles) -> None:
    """The table plane, declared boxes and meshes as static bodies in collision group 2."""
    static = []
    if table_plane is not None:
        plane = np.asarray(table_plane, float)
        shape = p.createCollisionShape(p.GEOM_PLANE, planeNormal=plane[:3].tolist(), physicsClientId=cid)
        static.append(
            p.createMultiBody(0, shape, basePosition=(-plane[3] * plane[:3]).tolist(), physicsClientId=cid)
        )
    if obst.boxes is not None:
        for c, r, h in zip(obst.boxes.centers, obst.boxes.rotations, obst.boxes.half_extents):
            shape = p.createCollisionShape(p.GEOM_BOX, halfExtents=h.tolist(), physicsClientId=cid)
            quat = Rotation.from_matrix(r).as_quat().tolist()
            static.append(
                p.createMultiBody(
                    0, shape, basePosition=c.tolist(), baseOrientation=quat, physicsClientId=cid
                )
            )
    for v, f in obst.meshes:
        shape = p.createCollisionShape(
            p.GEOM_MESH,
            vertices=v.tolist(),
            indices=f.reshape(-1).tolist(),
            flags=p.GEOM_FORCE_CONCAVE_TRIMESH,
            physicsClientId=cid,
        )
        static.append(p.createMultiBody(0, shape, physicsClientId=cid))
    for body in static:
        p.setCollisionFilterGroupMask(body, -1, 2, 1, physicsClientId=cid)


class _BoxPool:
    """The hand's boxes as PyBullet bodies (group 1), one shape per distinct half extent,
    created as a batch needs them and reused across batches; bodies a batch does not use wait
    far above the table along its normal, spread out sideways, so they touch nothing."""

    def __init__(self, p, cid: int, halves: set[tuple], table_plane) -> None:
        self.p, self.cid = p, cid
        self.up = np.asarray(table_plane, float)[:3] if table_plane is not None else np.array([0.0, 0.0, 1.0])
        side = np.cross(self.up, [1.0, 0, 0] if abs(self.up[0]) < 0.9 else [0, 1.0, 0])
        self.side = side / np.linalg.norm(side)
        self.shapes = {
            h: p.createCollisionShape(p.GEOM_BOX, halfExtents=list(h), physicsClientId=cid) for h in halves
        }
        self.bodies: dict[tuple, list[int]] = {h: [] for h in self.shapes}
        self.count = 0
        self.used: dict[tuple, int] = {}
        self.parked: set[int] = set()

    def park_position(self, b: int) -> list[float]:
        return (1000.0 * self.up + 10.0 * b * self.side).tolist()

    def start_batch(self) -> None:
        self.used = {h: 0 for h in self.shapes}

    def take(self, h: tuple) -> int:
        """The next unused body of half extents ``h`` in this batch."""
        lst = self.bodies[h]
        if len(lst) <= self.used[h]:
            b = self.p.createMultiBody(
                1.0, self.shapes[h], basePosition=self.park_position(self.count), physicsClientId=self.cid
            )
            self.p.setCollisionFilterGroupMask(b, -1, 1, 2, physicsClientId=self.cid)
            self.count += 1
            lst.append(b)
        b = lst[self.used[h]]
        self.used[h] += 1
        self.parked.discard(b)
        return b

    def park_unused(self) -> None:
        for h, lst in self.bodies.items():
            for b in lst[self.used[h] :]:
                if b not in self.parked:
                    self.p.resetBasePositionAndOrientation(
                        b, self.park_position(b), [0, 0, 0, 1], physicsClientId=self.cid
                    )
                    self.parked.add(b)


def _placements(spec: GripperSpec, candidates: Candidates) -> dict:
    """(type, closing) → world box centres (k×m×3), quaternions and half-extent keys, in bulk."""
    k = len(candidates)
    out = {}
    for i in range(spec.n_types):
        for closing in (False, True):
            centers, axes, halves = _world_boxes(spec, i, candidates.positions, candidates.rotations, closing)
            quats = Rotation.from_matrix(axes.reshape(-1, 3, 3)).as_quat().reshape(k, -1, 4)
            out[i, closing] = (centers, quats.tolist(), [tuple(np.round(h, 9)) for h in halves])
    return out


def _batch_hits(pool: _BoxPool, chunk, placements, steps, candidates: Candidates, margin: float) -> set[int]:
    """Slots of ``chunk`` — (candidate, type, approach step or None for the closing hand at the
    palm pose) — whose boxes penetrate a static body deeper than ``margin``."""
    p, cid = pool.p, pool.cid
    pool.start_batch()
    owner: dict[int, int] = {}
    for slot, (c, i, s) in enumerate(chunk):
        centers, quats, keys = placements[i, s is None]
        shift = (0.0 if s is None else steps[s]) * candidates.rotations[c][:, 2]
        for j, h in enumerate(keys):
            b = pool.take(h)
            p.resetBasePositionAndOrientation(
                b, (centers[c, j] + shift).tolist(), quats[c][j], physicsClientId=cid
            )
            owner[b] = slot
    pool.park_unused()
    p.performCollisionDetection(physicsClientId=cid)
    return {
        owner[body]
        for cp in p.getContactPoints(physicsClientId=cid)
        if cp[8] < -margin
        for body in (cp[1], cp[2])
        if body in owner
    }


def scene_collision_pybullet(
    candidates: Candidates,
    spec: GripperSpec,
    table_plane=None,
    obstacles=None,
    margin: float = SCENE_MARGIN,
    approach_step: float = 0.005,
    batch: int = 128,
) -> tuple[np.ndarray, np.ndarray]:
    """The reference scene check: the gripper's boxes as PyBullet bodies in ``p.DIRECT`` —
    the open hand at poses every ``approach_step`` along the approach (palm pose included),
    the whole closing hand at the palm pose — all placements of a batch tested by one
    ``performCollisionDetection``."""
    import pybullet as p

    obst = as_obstacles(obstacles)
    k, n = len(candidates), spec.n_types
    at_palm = np.zeros((k, n), bool)
    on_app = np.zeros((k, n), bool)
    if k == 0 or (table_plane is None and obst.empty):
        return at_palm, on_app
    steps = np.linspace(
        -spec.pregrasp_distance, 0.0, max(2, int(np.ceil(spec.pregrasp_distance / approach_step)) + 1)
    )
    cid = p.connect(p.DIRECT)
    try:
        _static_bodies(p, cid, table_plane, obst)
        halves = {tuple(np.round(h, 9)) for i in range(n) for h in spec.closing_boxes(i).half_extents}
        pool = _BoxPool(p, cid, halves, table_plane)
        placements = _placements(spec, candidates)
        jobs = [(c, i, s) for c in range(k) for i in range(n) for s in (*range(len(steps)), None)]
        for start in range(0, len(jobs), batch):
            chunk = jobs[start : start + batch]
            for slot in _batch_hits(pool, chunk, placements, steps, candidates, margin):
                c, i, s = chunk[slot]
                (at_palm if s is None else on_app)[c, i] = True
    finally:
        p.disconnect(physicsClientId=cid)
    return at_palm, on_app


# ---- approach sanity --------------------------------------------------------------------------
def approach_ok(candidates: Candidates, table_plane=None, max_up: float = 0.0) -> np.ndarray:
    """(k bool) False where the approach points up out of the table (z·n > ``max_up``),
    i.e. the hand would come from below the table."""
    if table_plane is None or len(candidates) == 0:
        return np.ones(len(candidates), bool)
    return candidates.rotations[:, :, 2] @ np.asarray(table_plane)[:3] <= max_up


# ---- all together ------------------------------------------------------------------------------
@dataclass
class Feasibility:
    """``mask`` (k×n) = no cloud collision ∧ enough points between the fingers ∧ approach
    from above ∧ no scene collision at the palm pose or on the approach."""

    mask: np.ndarray
    cloud_collision: np.ndarray  # k×n bool
    points_between: np.ndarray  # k×n int (−1 where every type collides: not counted)
    enough_points: np.ndarray  # k×n bool
    approach_ok: np.ndarray  # k bool
    scene_at_palm: np.ndarray  # k×n bool
    scene_on_approach: np.ndarray  # k×n bool
    counts: dict[str, int] = field(default_factory=dict)
    timings: dict[str, float] = field(default_factory=dict)


def feasibility(
    scene: SceneCloud,
    candidates: Candidates,
    spec: GripperSpec,
    obstacles=None,
    local: LocalPoints | None = None,
    scene_method: str = "auto",
    cell: float = GRID_CELL,
    placement: Placement | None = None,
) -> Feasibility:
    """Every filter on every (candidate, type); ``counts`` are (candidate, type) pairs still
    feasible after each stage, in the order (placement →) collision → point count → approach
    → scene. With ``placement`` (:func:`multigrasp.placement.place`), ``candidates`` are its
    rows and each row keeps only the types placed on it; the counts are still over the
    sampled (candidate, type) pairs."""
    import time

    k, n = len(candidates), spec.n_types
    types = np.ones((k, n), bool) if placement is None else placement.types
    if placement is not None and len(placement.types) != k:
        raise ValueError("feasibility with a placement takes the placement's rows as candidates")
    t1 = time.perf_counter()
    collides, between = _cloud_filters(scene.points, candidates, spec, local, cell)
    enough = between >= spec.min_points_between_fingers
    t2 = time.perf_counter()
    app = approach_ok(candidates, scene.table_plane)
    t2a = time.perf_counter()
    at_palm, on_app = scene_collision(candidates, spec, scene.table_plane, obstacles, method=scene_method)
    t3 = time.perf_counter()
    m1 = types & ~collides
    m2 = m1 & enough
    m3 = m2 & app[:, None]
    mask = m3 & ~at_palm & ~on_app
    counts = {
        "candidates": k,
        "generated": k * n,
    }
    feasible_rows = mask.any(axis=1)
    if placement is not None:
        counts = {
            "candidates": placement.pairs // max(n, 1),
            "generated": placement.pairs,
            **placement.counts,
        }
        feasible_rows = np.zeros(counts["candidates"], bool)
        feasible_rows[placement.source[mask.any(axis=1)]] = True
    counts |= {
        "after_collision": int(m1.sum()),
        "after_point_count": int(m2.sum()),
        "after_approach": int(m3.sum()),
        "after_scene": int(mask.sum()),
        "feasible_candidates": int(feasible_rows.sum()),
    }
    timings = {
        "cloud_filters_ms": (t2 - t1) * 1e3,  # collision + points between fingers: one fused pass
        "approach_ms": (t2a - t2) * 1e3,
        "scene_ms": (t3 - t2a) * 1e3,
    }
    return Feasibility(mask, collides, between, enough, app, at_palm, on_app, counts, timings)


__all__ = [
    "Feasibility",
    "Obstacles",
    "approach_ok",
    "as_obstacles",
    "cloud_collision",
    "feasibility",
    "gripper_region",
    "points_between_fingers",
    "scene_collision",
    "scene_collision_pybullet",
]
