"""Dataset shards: one compressed npz per shard, written atomically, read with validation.

Format (ARCHITECTURE.md "Dataset shards"): per shard S samples and K candidates,
``points`` (ΣP×3 float16, world), ``point_offsets`` (S+1 int64), ``point_view`` (ΣP uint8),
``camera_poses`` (S×2×4×4 float32), ``object_id`` (S str), ``object_scale`` (S float32),
``object_mass`` (S float32), ``cand_positions`` (K×3 float32), ``cand_rotations``
(K×3×3 float32), ``cand_sample`` (K int32), ``labels`` (K×n int8: 1 held, 0 dropped,
−1 simulator failure), ``meta`` (JSON string). One extra key, ``cand_collided`` (K×n bool):
the type's open hand collided before execution, so its 0 was not simulated (readers that
want the paper's strict rule keep rows where it is all False).

Why atomic (temp file in the same directory + ``os.replace``): an interrupted run must
never leave a half-written shard that a resume would mistake for a finished one.
"""

from __future__ import annotations

import io
import json
import os
import zipfile
from pathlib import Path

import numpy as np

from multigrasp.errors import InputError

REQUIRED = {
    "points": (np.float16, 2), "point_offsets": (np.int64, 1), "point_view": (np.uint8, 1),
    "camera_poses": (np.float32, 4), "object_id": (None, 1), "object_scale": (np.float32, 1),
    "object_mass": (np.float32, 1), "cand_positions": (np.float32, 2), "cand_rotations": (np.float32, 3),
    "cand_sample": (np.int32, 1), "labels": (np.int8, 2), "meta": (None, 0),
}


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
    arrays = {
        "points": cat(pts, (0, 3), np.float16),
        "point_offsets": np.array(offsets, np.int64),
        "point_view": cat(views, (0,), np.uint8),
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
    """Write ``data`` to ``path`` via a temp file in the same directory + rename."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.name}.{os.getpid()}.tmp")
    with open(tmp, "wb") as fh:
        fh.write(data)
        fh.flush()
        os.fsync(fh.fileno())
    os.replace(tmp, path)


def load_shard(path: str | Path) -> dict[str, np.ndarray]:
    """Read and validate one shard; :class:`ShardError` naming the file if it is bad."""
    path = Path(path)
    try:
        with np.load(path, allow_pickle=False) as z:
            data = {k: z[k] for k in z.files}
    except FileNotFoundError as exc:
        raise ShardError(f"shard {path} does not exist", field="shard") from exc
    except (zipfile.BadZipFile, ValueError, OSError, EOFError) as exc:
        raise ShardError(f"shard {path} is corrupt or truncated ({exc}); delete it and rerun datagen to regenerate",
                         field="shard") from exc
    missing = [k for k in REQUIRED if k not in data]
    if missing:
        raise ShardError(f"shard {path} lacks {', '.join(missing)}", field="shard")
    for key, (dtype, ndim) in REQUIRED.items():
        if dtype is not None and (data[key].dtype != dtype or data[key].ndim != ndim):
            raise ShardError(f"shard {path}: {key} is {data[key].dtype}×{data[key].ndim}D, expected "
                             f"{np.dtype(dtype)}×{ndim}D", field="shard")
    s, k = len(data["object_id"]), len(data["labels"])
    off = data["point_offsets"]
    ok = (len(off) == s + 1 and off[0] == 0 and off[-1] == len(data["points"]) and len(data["point_view"]) == len(data["points"])
          and len(data["camera_poses"]) == s and len(data["cand_positions"]) == k and len(data["cand_rotations"]) == k
          and len(data["cand_sample"]) == k and (k == 0 or (data["cand_sample"].min() >= 0 and data["cand_sample"].max() < s)))
    if not ok:
        raise ShardError(f"shard {path}: array lengths are inconsistent", field="shard")
    try:
        data["meta_dict"] = json.loads(str(data["meta"]))
    except ValueError as exc:
        raise ShardError(f"shard {path}: meta is not JSON", field="shard") from exc
    return data


def list_shards(out_dir: Path) -> dict[int, Path]:
    """Finished shards in ``out_dir`` by index (temp files are ignored)."""
    out = {}
    for p in Path(out_dir).glob("shard-*.npz"):
        i = shard_index(p)
        if i is not None:
            out[i] = p
    return dict(sorted(out.items()))


__all__ = ["ShardError", "list_shards", "load_shard", "pack", "shard_index", "shard_name", "write_atomic"]
