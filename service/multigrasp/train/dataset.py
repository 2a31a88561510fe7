"""Training data from simulation shards: every labelled candidate cropped into its gripper
frame, cached on disk, and split by candidate (random) or by object.

Why crop once and cache: TF on thousands of candidates costs seconds to minutes and is the
same every epoch; the cache file is keyed by the shards' content hash, the crop size and
the crop code's version, so a changed shard or crop rebuilds it and nothing stale is ever
reused. Crops are made at the model's input size by ``encode.crop(n_points=N)`` — exactly
what the service feeds the model — and cached in float16 (≈0.1 mm resolution in the
0.24 m box). The cache lives where the caller says (``cache_dir``), by default in the user's
cache directory (:func:`default_cache_dir`), never inside the checkout.
"""

from __future__ import annotations

import hashlib
import json
import os
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from tqdm import tqdm

from .. import atomic, encode
from ..errors import InputError
from ..gen import Candidates
from ..outcomes.examples import example_files, read_examples
from ..shards import (  # the shard format: no PyBullet
    SUPPORT_PLANE,
    off_support_samples,
    shard_index,
    shard_points,
)
from . import table_synth

CROP_VERSION = 4  # bump when the way crops are made changes (4: off-support samples dropped)
SPLIT_FILE = Path(__file__).resolve().parent.parent / "sim" / "object_split.json"
TEST_FRACTION = 0.15


@dataclass
class CropDataset:
    """All usable candidates of a set of shards: ``crops`` (M×N×3 float16), ``labels``
    (M×n int8; 1 held, 0 dropped, −1 unknown: simulator failure or collided before execution),
    ``object_id`` (M str), ``sample`` (M int, a global cloud index: candidates of one cloud
    share it), the shards' type names, gripper hash and a content ``hash``."""

    crops: np.ndarray
    labels: np.ndarray
    object_id: np.ndarray
    sample: np.ndarray
    type_names: list[str]
    gripper_hash: str
    hash: str
    shards: list[str]
    excluded: dict = field(default_factory=dict)  # why candidates were left out, and how many

    def __len__(self) -> int:
        return len(self.labels)

    def select_types(self, names: list[str]) -> CropDataset:
        """The same candidates with only the named grasp types' labels (2Type, 1Type)."""
        missing = [t for t in names if t not in self.type_names]
        if missing:
            raise InputError(
                f"unknown grasp types {missing}; the shards have {self.type_names}", field="types"
            )
        cols = [self.type_names.index(t) for t in names]
        labels = self.labels[:, cols]
        keep = (labels >= 0).any(1)
        return CropDataset(
            self.crops[keep],
            labels[keep],
            self.object_id[keep],
            self.sample[keep],
            list(names),
            self.gripper_hash,
            self.hash,
            self.shards,
            dict(self.excluded),
        )

    def subset(self, idx: np.ndarray) -> CropDataset:
        return CropDataset(
            self.crops[idx],
            self.labels[idx],
            self.object_id[idx],
            self.sample[idx],
            self.type_names,
            self.gripper_hash,
            self.hash,
            self.shards,
            dict(self.excluded),
        )


def shard_paths(data: str | Path, names: list[str] | None = None) -> list[Path]:
    """The shard files of ``data`` (one ``.npz`` or a folder of them), sorted by name; with
    ``names``, exactly those files of the folder (a model's card lists the shards it was
    trained on, so evaluation rebuilds its split while datagen keeps adding shards)."""
    data = Path(data)
    if data.is_file():
        return [data]
    if names is not None:
        missing = [n for n in names if not (data / n).is_file()]
        if missing:
            raise InputError(f"shards {missing[:3]} (of {len(names)}) are missing from {data}", field="data")
        return [data / n for n in sorted(names)]
    paths = sorted(p for p in data.glob("*.npz") if not p.name.startswith(".") and ".tmp" not in p.name)
    if not paths:
        raise InputError(f"no shards (*.npz) in {data}; run `multigrasp datagen` first", field="data")
    return paths


def data_hash(paths: list[Path]) -> str:
    """sha256 over the shards' bytes (in name order): the dataset's identity in model cards."""
    h = hashlib.sha256()
    for p in paths:
        h.update(p.name.encode())
        with open(p, "rb") as fh:
            for block in iter(lambda: fh.read(1 << 20), b""):
                h.update(block)
    return h.hexdigest()[:16]


@dataclass
class _TableSource:
    """Where a shard's samples get the support plane's points for table-in-crop crops: the
    shard's own ``table_points`` when it stored them, else synthesized from the plane and the
    sample's cameras (:func:`table_synth.synthesize_table`, seeded by the shard's seed, its
    index and the sample, so a crop does not depend on which shards are loaded). A shard with
    no support plane (objects in free space, not from the simulator) has no table."""

    meta: dict
    path: Path
    camera_poses: np.ndarray  # S×C×4×4
    plane: tuple | list | None
    stored: tuple[np.ndarray, np.ndarray] | None

    def points(self, s: int, cloud: np.ndarray, centres: np.ndarray) -> np.ndarray:
        if self.stored is not None:
            return self.stored[0][self.stored[1][s] : self.stored[1][s + 1]]
        if self.plane is None:
            return np.zeros((0, 3))
        label = self.meta.get("label", {})
        index = self.meta.get("shard", shard_index(self.path) or 0)
        return table_synth.synthesize_table(
            cloud,
            self.camera_poses[s],
            centres,
            table_synth.DepthCamera.from_meta(self.meta),
            plane=self.plane,
            voxel_size=float(label.get("voxel_size", table_synth.DEFAULT_VOXEL_M)),
            seed=np.random.SeedSequence([int(self.meta.get("seed", 0)), int(index), s]),
        )


def _crop_shard(path: Path, sample_base: int, n_points: int, table_in_crop: bool = False) -> dict:
    with np.load(path, allow_pickle=False) as z:
        meta = json.loads(str(z["meta"]))
        pts = shard_points(z).astype(np.float64)  # either point layout (multigrasp.shards)
        offs = z["point_offsets"]
        stored = None
        if table_in_crop and "table_points" in z.files and "table_offsets" in z.files:
            stored = (z["table_points"].astype(np.float64), z["table_offsets"])  # a shard that kept them
        poses = z["camera_poses"].astype(np.float64)
        obj = z["object_id"].astype(str)
        pos, rot = z["cand_positions"].astype(np.float64), z["cand_rotations"].astype(np.float64)
        cs, labels = z["cand_sample"].astype(np.int64), z["labels"].astype(np.int8)
        if "cand_collided" in z.files:
            # a type whose open hand collided was labelled 0 without simulation; the service's
            # filters remove such (candidate, type) pairs before scoring, so the network
            # should not spend capacity on them: they count as unlabelled (−1) for that type
            labels[z["cand_collided"].astype(bool)] = -1
    plane = meta.get("support_plane", SUPPORT_PLANE if "sim" in meta else None)
    table = _TableSource(meta, path, poses, plane, stored) if table_in_crop else None
    crops = np.zeros((len(labels), n_points, 3), np.float16)
    valid = np.zeros(len(labels), bool)
    for s in np.unique(cs):
        sel = np.nonzero(cs == s)[0]
        cloud = pts[offs[s] : offs[s + 1]]
        if table is not None:  # the same points TF crops at serving time (encode.crop_points)
            cloud = np.concatenate([cloud, table.points(int(s), cloud, pos[sel])])
        # seed per cloud, so a candidate's crop does not depend on which shards are loaded
        got, ok = encode.crop(
            cloud,
            Candidates(pos[sel], rot[sel], np.full(len(sel), -1, np.int64)),
            n_points=n_points,
            seed=int(s),
        )
        crops[sel] = got.astype(np.float16)
        valid[sel] = ok
    # only simulator shards rest their objects on a plane (meta "sim"; a shard may name its
    # own "support_plane"); a hand-made shard of objects in free space is not filtered
    off = off_support_samples(pts, offs, plane) if plane is not None else np.zeros(len(offs) - 1, bool)
    keep = valid & (labels >= 0).any(1) & ~off[cs]
    return {
        "n_off_support": int((valid & (labels >= 0).any(1) & off[cs]).sum()),
        "crops": crops[keep],
        "labels": labels[keep],
        "object_id": obj[cs[keep]],
        "sample": cs[keep] + sample_base,
        "n_samples": len(offs) - 1,
        "meta": meta,
    }


def default_cache_dir() -> Path:
    """``$MULTIGRASP_CACHE_DIR``, else ``$XDG_CACHE_HOME/multigrasp``, else
    ``~/.cache/multigrasp`` (the XDG base-dir rule); crops go in its ``crop-cache``. One cache
    serves every data folder: files are keyed by the shards' content hash."""
    base = os.environ.get("MULTIGRASP_CACHE_DIR")
    if base:
        return Path(base)
    return Path(os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache") / "multigrasp"


def load_examples(data: str | Path, n_points: int) -> CropDataset:
    """A :class:`CropDataset` of every ``multigrasp outcomes export`` file in ``data``."""
    ex = read_examples(data, n_points)
    return CropDataset(
        ex["crops"],
        ex["labels"],
        ex["object_id"].astype(str),
        ex["sample"],
        ex["type_names"],
        ex["gripper_hash"],
        ex["hash"],
        ex["files"],
        {},
    )


def load_dataset(
    data: str | Path,
    n_points: int,
    cache_dir: str | Path | None = None,
    progress: bool = True,
    names: list[str] | None = None,
    table_in_crop: bool = False,
) -> CropDataset:
    """Crop every candidate of the shards in ``data`` to ``n_points`` (cached under
    ``cache_dir``, default ``default_cache_dir() / "crop-cache"``). ``table_in_crop``: the
    crops also hold the support plane's points, as the service crops them for such a model
    (a shard's stored ones, else synthesized: :class:`_TableSource`). A folder of
    ``multigrasp outcomes export`` files is read as it is (crops the service made, labelled
    by robots: :mod:`multigrasp.outcomes.examples`)."""
    if names is None and example_files(data):
        return load_examples(data, n_points)
    paths = shard_paths(data, names)
    dhash = data_hash(paths)
    cache_dir = Path(cache_dir) if cache_dir else default_cache_dir() / "crop-cache"
    table_tag = f"-table{table_synth.VERSION}" if table_in_crop else ""
    cache = cache_dir / f"crops-{dhash}-n{n_points}{table_tag}-v{CROP_VERSION}.npz"
    if cache.is_file():
        with np.load(cache, allow_pickle=False) as z:
            return CropDataset(
                z["crops"],
                z["labels"],
                z["object_id"].astype(str),
                z["sample"],
                json.loads(str(z["type_names"])),
                str(z["gripper_hash"]),
                dhash,
                [p.name for p in paths],
                json.loads(str(z["excluded"])),
            )
    parts, base, types, ghash = [], 0, None, None
    for p in tqdm(paths, desc="cropping shards", unit="shard", disable=not progress):
        part = _crop_shard(p, base, n_points, table_in_crop)
        base += part["n_samples"]
        meta = part["meta"]
        t, g = list(meta.get("type_names", [])), str(meta.get("gripper_hash", ""))
        if types is None:
            types, ghash = t, g
        elif t != types or g != ghash:
            raise InputError(
                f"shard {p} was made for another gripper or type list than {paths[0]}", field="data"
            )
        parts.append(part)
    ds = CropDataset(
        np.concatenate([q["crops"] for q in parts]),
        np.concatenate([q["labels"] for q in parts]),
        np.concatenate([q["object_id"] for q in parts]),
        np.concatenate([q["sample"] for q in parts]),
        types or [],
        ghash or "",
        dhash,
        [p.name for p in paths],
        {"off_support": int(sum(q["n_off_support"] for q in parts))},
    )
    with atomic.atomic_open(cache) as fh:  # concurrent trainings may build it side by side
        np.savez(
            fh,
            crops=ds.crops,
            labels=ds.labels,
            object_id=ds.object_id,
            sample=ds.sample,
            type_names=json.dumps(ds.type_names),
            gripper_hash=ds.gripper_hash,
            excluded=json.dumps(ds.excluded),
        )
    return ds


@dataclass
class Split:
    """Index arrays into a dataset, and how they were made (recorded in model cards)."""

    kind: str
    seed: int
    train: np.ndarray
    val: np.ndarray
    test: np.ndarray
    test_objects: list[str]
    source: str

    def describe(self) -> dict:
        return {
            "kind": self.kind,
            "seed": self.seed,
            "n_train": len(self.train),
            "n_val": len(self.val),
            "n_test": len(self.test),
            "test_objects": self.test_objects,
            "source": self.source,
        }


def _held_out_samples(samples: np.ndarray, fraction: float, rng: np.random.Generator) -> np.ndarray:
    """Boolean mask over candidates: whole clouds (samples) drawn with probability-free
    exact fraction, so near-identical candidates of one cloud never straddle the split."""
    uniq = np.unique(samples)
    n_out = max(1, round(fraction * len(uniq))) if len(uniq) > 1 else 0
    out = rng.choice(uniq, n_out, replace=False)
    return np.isin(samples, out)


def make_split(ds: CropDataset, kind: str, seed: int, val_fraction: float = 0.1) -> Split:
    """``random``: 15 % of candidates held out for test; ``object``: all candidates of the
    test objects of ``sim/object_split.json`` (those present in the data), or — when the
    data holds none of them — of a seeded 15 % of the objects present. Validation (early
    stopping) is ``val_fraction`` of the remaining clouds, never touching the test set."""
    rng = np.random.default_rng(seed)
    n = len(ds)
    if kind == "random":
        test_mask = np.zeros(n, bool)
        test_mask[rng.choice(n, round(TEST_FRACTION * n), replace=False)] = True
        test_objects, source = [], "15 % of candidates"
    elif kind == "object":
        present = sorted(set(ds.object_id.tolist()))
        fixed = []
        if SPLIT_FILE.is_file():
            fixed = [o for o in json.loads(SPLIT_FILE.read_text()).get("test", []) if o in present]
        if fixed and len(fixed) < len(present):
            test_objects, source = fixed, f"test objects of {SPLIT_FILE.name}"
        else:
            k = max(1, round(TEST_FRACTION * len(present)))
            if len(present) < 2:
                raise InputError("the object split needs at least 2 objects in the data", field="split")
            test_objects = sorted(rng.choice(present, k, replace=False).tolist())
            source = f"seeded {TEST_FRACTION:.0%} of the {len(present)} objects present"
        test_mask = np.isin(ds.object_id, test_objects)
    else:
        raise InputError(f"split must be 'random' or 'object', got {kind!r}", field="split")
    rest = np.nonzero(~test_mask)[0]
    val_mask = _held_out_samples(ds.sample[rest], val_fraction, rng)
    return Split(kind, seed, rest[~val_mask], rest[val_mask], np.nonzero(test_mask)[0], test_objects, source)


def split_from_card(ds: CropDataset, info: dict) -> Split:
    """Rebuild the split a model was trained with (from its card's ``split``)."""
    return make_split(ds, info["kind"], int(info["seed"]))
