"""Dataset shards: one compressed npz per shard, written atomically, read with validation.

The contract between the simulator (``multigrasp.sim.datagen`` writes shards) and training
(``multigrasp.train.dataset`` reads them): it sits apart from both so that neither imports the
other, and it needs only numpy.

Format (ARCHITECTURE.md "Dataset shards"): per shard S samples and K candidates,
the points (ΣP×3, world; stored compactly, see below), ``point_offsets`` (S+1 int64), ``point_view`` (ΣP uint8),
``camera_poses`` (S×2×4×4 float32), ``object_id`` (S str), ``object_scale`` (S float32),
``object_mass`` (S float32), ``cand_positions`` (K×3 float32), ``cand_rotations``
(K×3×3 float32), ``cand_sample`` (K int32), ``labels`` (K×n int8: 1 held, 0 dropped,
−1 simulator failure), ``meta`` (JSON string). One extra key, ``cand_collided`` (K×n bool):
the type's open hand collided before execution, so its 0 was not simulated (readers that
want the paper's strict rule keep rows where it is all False).

Why atomic (temp file in the same directory + ``os.replace``): an interrupted run must
never leave a half-written shard that a resume would mistake for a finished one.

Why the points are stored as quantised deltas (``points_q``): they are
~90 % of a shard's bytes, and ``data/`` has a 60 MB budget. Float16 coordinates barely
compress (their low bits are sensor noise); coordinates on a 2⁻¹² m (0.24 mm) grid, each
sample's points sorted and stored as int16 differences from the previous point, column by
column, compress 1.85× better. The grid is finer than float16 itself at ≥ 0.5 m from the
origin and errs by ≤ 0.12 mm elsewhere, against millimetres of simulated depth noise and a
3 mm voxel filter. Point order within a sample carries no meaning (the points are a set).
Older shards keep float16 ``points``; :func:`load_shard` and :func:`shard_points` read both.
"""

from __future__ import annotations

import io
import json
import zipfile
from itertools import pairwise
from pathlib import Path

import numpy as np

from multigrasp import atomic
from multigrasp.errors import InputError

# The support plane the simulator rests every object on (``multigrasp.sim.label.TABLE_PLANE``,
# a·x + b·y + c·z + d = 0, unit normal up); a test checks the two agree. Not imported from
# sim: readers of shards must not pull in PyBullet.
SUPPORT_PLANE = (0.0, 0.0, 1.0, 0.0)
# A sample whose cloud's median height above the support plane is below this is an object
# that was NOT resting on the plane when it was photographed and grasped (see
# :func:`off_support_samples`).
OFF_SUPPORT_M = -0.01
POINT_QUANTUM = 2.0**-12  # m: the grid of the compact point encoding (module docstring)
INT16_MAX = np.iinfo(np.int16).max

REQUIRED = {
    "point_offsets": (np.int64, 1),
    "point_view": (np.uint8, 1),
    "camera_poses": (np.float32, 4),
    "object_id": (None, 1),
    "object_scale": (np.float32, 1),
    "object_mass": (np.float32, 1),
    "cand_positions": (np.float32, 2),
    "cand_rotations": (np.float32, 3),
    "cand_sample": (np.int32, 1),
    "labels": (np.int8, 2),
    "meta": (None, 0),
}
POINT_LAYOUTS = {  # one of these holds the points: compact (what datagen writes) or float16 (older shards)
    "compact": {"points_q": (np.int16, 2), "point_origin": (np.int32, 2), "point_quantum": (np.float64, 0)},
    "float16": {"points": (np.float16, 2)},
}


def encode_points(points: np.ndarray, offsets: np.ndarray, views: np.ndarray) -> dict[str, np.ndarray] | None:
    """The compact layout of a shard's points (module docstring): ``points_q`` (3×ΣP int16,
    per sample sorted, each point minus the previous one, the first minus itself),
    ``point_origin`` (S×3 int32: each sample's first sorted point), ``point_quantum``, and
    ``point_view`` permuted to the new order. None when a sample spans more than the int16
    range (±8 m), for which the caller keeps float16.

    The points are rounded to float16 first, so re-encoding an older float16 shard gives
    exactly what a fresh run writes."""
    q = np.round(np.asarray(points, np.float16).astype(np.float64) / POINT_QUANTUM).astype(np.int64)
    order = np.arange(len(q))
    delta = np.zeros_like(q)
    origin = np.zeros((len(offsets) - 1, 3), np.int64)
    for s, (a, b) in enumerate(pairwise(offsets)):
        if b > a:
            o = np.lexsort((q[a:b, 2], q[a:b, 1], q[a:b, 0]))
            order[a:b] = a + o
            qs = q[a:b][o]
            origin[s] = qs[0]
            delta[a:b] = np.diff(qs, axis=0, prepend=qs[:1])
    if np.abs(delta).max(initial=0) > INT16_MAX or np.abs(origin).max(initial=0) > np.iinfo(np.int32).max:
        return None
    return {
        "points_q": np.ascontiguousarray(delta.T.astype(np.int16)),
        "point_origin": origin.astype(np.int32),
        "point_quantum": np.array(POINT_QUANTUM, np.float64),
        "point_view": np.asarray(views, np.uint8)[order],
    }


def shard_points(data) -> np.ndarray:
    """ΣP×3 float32 world points of a shard's arrays (``load_shard``'s dict or an open npz),
    whichever layout it was written in."""
    if "points_q" not in data:
        return np.asarray(data["points"]).astype(np.float32)
    d = np.asarray(data["points_q"]).T.astype(np.int64)
    offsets, origin = np.asarray(data["point_offsets"]), np.asarray(data["point_origin"]).astype(np.int64)
    out = np.empty(d.shape, np.float32)
    for s, (a, b) in enumerate(pairwise(offsets)):
        if b > a:
            out[a:b] = (origin[s] + np.cumsum(d[a:b], axis=0)) * float(data["point_quantum"])
    return out


class ShardError(InputError):
    """A shard file that is missing, truncated or inconsistent; the message names the file."""


def shard_name(index: int) -> str:
    return f"shard-{index:05d}.npz"


def shard_index(path: Path) -> int | None:
    stem = Path(path).name
    if stem.startswith("shard-") and stem.endswith(".npz") and stem[6:-4].isdigit():
        return int(stem[6:-4])
    return None


def pack(samples: list, meta: dict, n_types: int, max_points: int, rng: np.random.Generator) -> bytes:
    """Serialize labelled samples (``multigrasp.sim.label.Sample``) into npz bytes.
    Clouds are subsampled to ``max_points`` per sample (seeded) to keep the data compact."""
    pts, views, offsets = [], [], [0]
    poses, oids, scales, masses = [], [], [], []
    cpos, crot, csmp, labels, coll = [], [], [], [], []
    for s_i, s in enumerate(samples):
        idx = np.arange(len(s.points))
        if len(idx) > max_points:
            idx = np.sort(rng.choice(len(idx), max_points, replace=False))
        pts.append(s.points[idx])
        views.append(s.point_view[idx])
        offsets.append(offsets[-1] + len(idx))
        poses.append(s.camera_poses)
        oids.append(s.object_id)
        scales.append(s.scale)
        masses.append(s.mass)
        cpos.append(s.cand_positions)
        crot.append(s.cand_rotations)
        csmp.append(np.full(len(s.labels), s_i))
        labels.append(s.labels)
        coll.append(s.collided if s.collided is not None else np.zeros(s.labels.shape, bool))
    cat = lambda xs, shape, dt: np.concatenate(xs).astype(dt) if xs else np.zeros(shape, dt)
    points, point_offsets, point_view = (
        cat(pts, (0, 3), np.float16),
        np.array(offsets, np.int64),
        cat(views, (0,), np.uint8),
    )
    arrays = {
        **(encode_points(points, point_offsets, point_view) or {"points": points, "point_view": point_view}),
        "point_offsets": point_offsets,
        "camera_poses": np.array(poses, np.float32).reshape(-1, 2, 4, 4),
        "object_id": np.array(oids, dtype=str),
        "object_scale": np.array(scales, np.float32),
        "object_mass": np.array(masses, np.float32),
        "cand_positions": cat(cpos, (0, 3), np.float32),
        "cand_rotations": cat(crot, (0, 3, 3), np.float32),
        "cand_sample": cat(csmp, (0,), np.int32),
        "labels": cat(labels, (0, n_types), np.int8),
        "cand_collided": cat(coll, (0, n_types), bool),
        "meta": np.array(json.dumps(meta, sort_keys=True)),
    }
    buf = io.BytesIO()
    np.savez_compressed(buf, **arrays)
    return buf.getvalue()


def write_atomic(path: Path, data: bytes) -> None:
    """Write a shard's bytes so a resume never mistakes half a shard for a whole one."""
    atomic.write_bytes(path, data)


def load_shard(path: str | Path) -> dict[str, np.ndarray]:
    """Read and validate one shard; :class:`ShardError` naming the file if it is bad."""
    path = Path(path)
    try:
        with np.load(path, allow_pickle=False) as z:
            data = {k: z[k] for k in z.files}
    except FileNotFoundError as exc:
        raise ShardError(f"shard {path} does not exist", field="shard") from exc
    except (zipfile.BadZipFile, ValueError, OSError, EOFError) as exc:
        raise ShardError(
            f"shard {path} is corrupt or truncated ({exc}); delete it and rerun datagen to regenerate",
            field="shard",
        ) from exc
    want = {**REQUIRED, **POINT_LAYOUTS["compact" if "points_q" in data else "float16"]}
    missing = [k for k in want if k not in data]
    if missing:
        raise ShardError(f"shard {path} lacks {', '.join(missing)}", field="shard")
    for key, (dtype, ndim) in want.items():
        if dtype is not None and (data[key].dtype != dtype or data[key].ndim != ndim):
            raise ShardError(
                f"shard {path}: {key} is {data[key].dtype}×{data[key].ndim}D, expected "
                f"{np.dtype(dtype)}×{ndim}D",
                field="shard",
            )
    s, k = len(data["object_id"]), len(data["labels"])
    off = data["point_offsets"]
    n_points = data["points_q"].shape[1] if "points_q" in data else len(data["points"])
    shapes_ok = "points_q" not in data or (
        len(data["points_q"]) == 3 and data["point_origin"].shape == (s, 3)
    )
    ok = (
        shapes_ok
        and len(off) == s + 1
        and off[0] == 0
        and off[-1] == n_points
        and len(data["point_view"]) == n_points
        and len(data["camera_poses"]) == s
        and len(data["cand_positions"]) == k
        and len(data["cand_rotations"]) == k
        and len(data["cand_sample"]) == k
        and (k == 0 or (data["cand_sample"].min() >= 0 and data["cand_sample"].max() < s))
    )
    if not ok:
        raise ShardError(f"shard {path}: array lengths are inconsistent", field="shard")
    try:
        data["meta_dict"] = json.loads(str(data["meta"]))
    except ValueError as exc:
        raise ShardError(f"shard {path}: meta is not JSON", field="shard") from exc
    data["points"] = shard_points(data)
    return data


def compact_shard(path: str | Path) -> bool:
    """Rewrite a float16-layout shard in the compact layout, atomically, every other array and
    the meta unchanged, after checking that each sample keeps the same (point, view) pairs to
    within the grid. False when it already is compact or cannot be (a sample beyond ±8 m)."""
    before = load_shard(path)
    if "points_q" in before:
        return False
    arrays = {k: v for k, v in before.items() if k not in ("points", "point_view", "meta_dict")}
    enc = encode_points(before["points"], before["point_offsets"], before["point_view"])
    if enc is None:
        return False
    buf = io.BytesIO()
    np.savez_compressed(buf, **enc, **arrays)
    after = dict(np.load(io.BytesIO(buf.getvalue()), allow_pickle=False))
    pairs = lambda pts, views: _sorted_rows(
        np.column_stack([np.round(pts / POINT_QUANTUM), views]), before["point_offsets"]
    )
    if not np.array_equal(
        pairs(before["points"].astype(np.float64), before["point_view"]),
        pairs(shard_points(after).astype(np.float64), after["point_view"]),
    ):
        raise ShardError(
            f"shard {path}: the compact encoding does not reproduce its points; left as it was", field="shard"
        )
    write_atomic(Path(path), buf.getvalue())
    return True


def _sorted_rows(rows: np.ndarray, offsets: np.ndarray) -> np.ndarray:
    """``rows`` sorted lexicographically within each sample (a sample's points are a set)."""
    out = rows.copy()
    for a, b in pairwise(offsets):
        out[a:b] = rows[a:b][np.lexsort(rows[a:b].T[::-1])]
    return out


def off_support_samples(points: np.ndarray, offsets: np.ndarray, plane=SUPPORT_PLANE) -> np.ndarray:
    """Boolean (S,): sample s's cloud lies below the support plane (median height <
    :data:`OFF_SUPPORT_M`), i.e. its object was not resting on the plane.

    Why: an object that fell through the plane while settling is photographed and "grasped"
    far below it with no support to remove, so its labels follow other physics; its crops look
    like any other (the crop is in the gripper frame), so only its height gives it away
    (``docs/decisions.md``, "Dataset card", has how many older shards held such samples). A
    resting object's table-cut cloud starts ≈ 0–1 cm above the plane."""
    n = np.asarray(plane[:3], float)
    h = points.astype(np.float64) @ n + float(plane[3])
    out = np.zeros(len(offsets) - 1, bool)
    for s in range(len(out)):
        if offsets[s + 1] > offsets[s]:
            out[s] = np.median(h[offsets[s] : offsets[s + 1]]) < OFF_SUPPORT_M
    return out


def list_shards(out_dir: Path) -> dict[int, Path]:
    """Finished shards in ``out_dir`` by index (temp files are ignored)."""
    out = {}
    for p in Path(out_dir).glob("shard-*.npz"):
        i = shard_index(p)
        if i is not None:
            out[i] = p
    return dict(sorted(out.items()))


__all__ = [
    "OFF_SUPPORT_M",
    "POINT_QUANTUM",
    "SUPPORT_PLANE",
    "ShardError",
    "compact_shard",
    "encode_points",
    "list_shards",
    "load_shard",
    "off_support_samples",
    "pack",
    "shard_index",
    "shard_name",
    "shard_points",
    "write_atomic",
]
