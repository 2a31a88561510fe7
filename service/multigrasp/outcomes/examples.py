"""Reported outcomes as training examples: ``multigrasp outcomes export --out DIR`` writes them,
``multigrasp train --data DIR`` reads them (:func:`read_examples`, via ``train.dataset.load_examples``).

One example per executed grasp: the crop the network scored (N×3, gripper frame, float16 as
stored), and a label row over the gripper's grasp types where the *executed* type is 1
(held) or 0 (failed) and every other type is −1 — unknown, which the loss
(:func:`multigrasp.network.loss.summed_cross_entropy`) leaves out of that type's term, exactly
as it does for a simulator failure. Crops of one served request share a ``sample`` index, so
a split by sample never puts two grasps of one scene on both sides.

File: ``DIR/outcomes-<hash>.examples.npz`` (``crops``, ``labels``, ``object_id`` = request id,
``sample``, ``probability`` = the served probability of the executed type, ``meta`` JSON:
format, type names, gripper, n_points, counts per type, the models that served them) plus
``DIR/examples.json`` with the same meta for people. The file name carries a hash of the
content, so a re-export of the same outcomes writes the same file.

This module needs numpy only (the trainer imports it; no database driver).
"""

from __future__ import annotations

import datetime as dt
import hashlib
import json
from collections import Counter
from pathlib import Path
from typing import Any

import numpy as np

from multigrasp import atomic
from multigrasp.errors import InputError

FORMAT = "multigrasp-outcome-examples"
FORMAT_VERSION = 1
SUFFIX = ".examples.npz"


def example_files(data: str | Path) -> list[Path]:
    """The example files of ``data`` (a folder or one file); [] when it holds none."""
    data = Path(data)
    if data.is_file():
        return [data] if data.name.endswith(SUFFIX) else []
    if not data.is_dir():
        return []
    return sorted(p for p in data.glob(f"*{SUFFIX}") if ".tmp" not in p.name)


def export_examples(
    rows: list[dict], out: str | Path, gripper_hash: str | None = None, source: str = ""
) -> dict[str, Any]:
    """Write ``rows`` (from :meth:`OutcomeStore.examples`) to ``out``; returns the meta.

    An export is a snapshot of the store: it replaces any earlier export in ``out`` (listed
    in ``meta["replaced"]``), since training reads every example file in a folder and two
    snapshots of one store would count each outcome they share twice. Only rows of one gripper (``gripper_hash``, default: the one with the most outcomes) and
    one crop size can go into one file; others are counted in ``meta["skipped"]``."""
    out = Path(out)
    skipped: Counter = Counter()
    usable = [r for r in rows if r["crop"] is not None]
    skipped["no_crop"] = len(rows) - len(usable)
    if not usable:
        raise InputError("no reported outcome with a stored crop to export", field="outcomes")
    if gripper_hash is None:
        gripper_hash = Counter(r["gripper_hash"] for r in usable).most_common(1)[0][0]
    mine = [r for r in usable if r["gripper_hash"] == gripper_hash]
    skipped["other_gripper"] = len(usable) - len(mine)
    if not mine:
        raise InputError(f"no outcome of gripper hash {gripper_hash}", field="gripper")
    n_points = Counter(r["crop_points"] for r in mine).most_common(1)[0][0]
    skipped["other_crop_size"] = sum(r["crop_points"] != n_points for r in mine)
    mine = [r for r in mine if r["crop_points"] == n_points]
    type_names = list(mine[0]["type_names"])
    samples: dict[str, int] = {}
    crops = np.zeros((len(mine), n_points, 3), np.float16)
    labels = np.full((len(mine), len(type_names)), -1, np.int8)
    sample = np.zeros(len(mine), np.int64)
    prob = np.zeros(len(mine), np.float32)
    per_type: dict[str, Counter] = {t: Counter() for t in type_names}
    for i, r in enumerate(mine):
        if list(r["type_names"]) != type_names:
            raise InputError("outcomes of one gripper hash name different grasp types", field="outcomes")
        crops[i] = np.frombuffer(r["crop"], np.float16).reshape(n_points, 3)
        labels[i, r["type_index"]] = 1 if r["success"] else 0
        sample[i] = samples.setdefault(r["request_id"], len(samples))
        prob[i] = r["probability"]
        per_type[r["type"]]["executed"] += 1
        per_type[r["type"]]["succeeded"] += int(r["success"])
    object_id = np.array([r["request_id"] for r in mine])
    digest = hashlib.sha256()
    for arr in (crops, labels, sample):
        digest.update(np.ascontiguousarray(arr).tobytes())
    content_hash = digest.hexdigest()[:16]
    meta = {
        "format": FORMAT,
        "format_version": FORMAT_VERSION,
        "hash": content_hash,
        "type_names": type_names,
        "gripper_name": mine[0]["gripper_name"],
        "gripper_hash": gripper_hash,
        "n_points": int(n_points),
        "examples": len(mine),
        "requests": len(samples),
        "per_type": {t: dict(c) for t, c in per_type.items() if c},
        "models": dict(
            Counter(f"{r['model_name']} {r['model_version']} ({r['model_hash'][:12]})" for r in mine)
        ),
        "reported": [
            min(r["reported_at"] for r in mine).isoformat(),
            max(r["reported_at"] for r in mine).isoformat(),
        ],
        "skipped": {k: v for k, v in skipped.items() if v},
        "source": source,
        "exported_at": dt.datetime.now(dt.UTC).isoformat(timespec="seconds"),
        "labels": "executed type: 1 held / 0 failed; every other type −1 (unknown, left out of the loss)",
    }
    out.mkdir(parents=True, exist_ok=True)
    path = out / f"outcomes-{content_hash}{SUFFIX}"
    with atomic.atomic_open(path) as fh:
        np.savez_compressed(
            fh,
            crops=crops,
            labels=labels,
            object_id=object_id,
            sample=sample,
            probability=prob,
            meta=json.dumps(meta),
        )
    replaced = [old for old in example_files(out) if old != path]
    for old in replaced:  # after the new file is in place: a crash here loses nothing
        old.unlink()
    meta["replaced"] = [old.name for old in replaced]
    atomic.write_json(out / "examples.json", {**meta, "file": path.name})
    meta["file"] = str(path)
    return meta


def read_examples(data: str | Path, n_points: int) -> dict[str, Any]:
    """Every example file in ``data``, concatenated: ``crops``, ``labels``, ``object_id``,
    ``sample`` (numbered apart per file), ``type_names``, ``gripper_hash``, ``hash`` (of
    the files' hashes) and ``files``. ``multigrasp.train.dataset.load_examples`` makes the
    trainer's dataset of it."""
    paths = example_files(data)
    if not paths:
        raise InputError(
            f"no outcome examples (*{SUFFIX}) in {data}; run `multigrasp outcomes export`", field="data"
        )
    parts, metas, base = [], [], 0
    for p in paths:
        part, meta = _read_example_file(p, n_points)
        part["sample"] = part["sample"] + base
        base = int(part["sample"].max(initial=base - 1)) + 1
        parts.append(part)
        metas.append(meta)
    first = metas[0]
    for p, m in zip(paths, metas, strict=True):
        if m["type_names"] != first["type_names"] or m["gripper_hash"] != first["gripper_hash"]:
            raise InputError(
                f"{p} was exported for another gripper or type list than {paths[0]}", field="data"
            )
    return {
        **{k: np.concatenate([q[k] for q in parts]) for k in ("crops", "labels", "object_id", "sample")},
        "type_names": list(first["type_names"]),
        "gripper_hash": str(first["gripper_hash"]),
        "hash": hashlib.sha256("".join(m["hash"] for m in metas).encode()).hexdigest()[:16],
        "files": [p.name for p in paths],
    }


def _read_example_file(path: Path, n_points: int) -> tuple[dict[str, np.ndarray], dict[str, Any]]:
    """One example file's arrays and meta, refused when of another format or crop size."""
    with np.load(path, allow_pickle=False) as z:
        meta = json.loads(str(z["meta"]))
        if meta.get("format") != FORMAT or meta.get("format_version") != FORMAT_VERSION:
            raise InputError(
                f"{path} is not a multigrasp outcome-example file of version {FORMAT_VERSION}", field="data"
            )
        if meta["n_points"] != n_points:
            raise InputError(
                f"{path} holds crops of {meta['n_points']} points; the model takes {n_points} "
                "(export outcomes served by a model of this input size)",
                field="data",
            )
        return {k: z[k] for k in ("crops", "labels", "object_id", "sample")}, meta
