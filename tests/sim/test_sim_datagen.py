"""Datagen: deterministic shards, atomic writes, resume after a kill, retry after a crash, card."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from concurrent.futures import ProcessPoolExecutor
from concurrent.futures.process import BrokenProcessPool
from pathlib import Path

import numpy as np
import pytest
from helpers.cli import run_cli
from helpers.paths import ROOT
from multigrasp.errors import InputError
from multigrasp.shards import (
    POINT_QUANTUM,
    ShardError,
    compact_shard,
    encode_points,
    list_shards,
    load_shard,
    shard_name,
)
from multigrasp.sim.card import dataset_card
from multigrasp.sim.datagen import CRASH_ENV, HOLD_ENV, DatagenConfig, make_shard, run

TINY = {"seed": 3, "shards": 3, "candidates_per_shard": 2, "max_samples_per_shard": 4, "k": 40, "max_kept": 2}
ARRAYS = (
    "points",
    "point_offsets",
    "point_view",
    "camera_poses",
    "object_id",
    "object_scale",
    "object_mass",
    "cand_positions",
    "cand_rotations",
    "cand_sample",
    "labels",
    "cand_collided",
)


def _same(a: dict, b: dict) -> bool:
    return all(np.array_equal(a[k], b[k]) for k in ARRAYS)


@pytest.fixture(scope="module")
def reference(tmp_path_factory):
    """Shards 0..2 of the tiny config, made in this process."""
    out = tmp_path_factory.mktemp("ref")
    cfg = DatagenConfig(out=str(out), **TINY)
    run(cfg, workers=0, progress=False, log=lambda m: None)
    return {i: load_shard(p) for i, p in list_shards(out).items()}


def test_shards_have_the_documented_format(reference):
    assert sorted(reference) == [0, 1, 2]
    for d in reference.values():
        n = len(d["meta_dict"]["type_names"])
        assert d["points"].dtype == np.float32 and d["labels"].shape[1] == n
        assert set(np.unique(d["labels"])) <= {-1, 0, 1}
        assert d["point_offsets"][-1] == len(d["points"])
        # a collided type is never labelled held
        assert not np.any(d["cand_collided"] & (d["labels"] == 1))
        rot = d["cand_rotations"].astype(float)
        np.testing.assert_allclose(
            rot @ rot.transpose(0, 2, 1), np.broadcast_to(np.eye(3), rot.shape), atol=1e-5
        )


def test_labelling_is_deterministic_for_a_seed(reference, tmp_path):
    cfg = DatagenConfig(out=str(tmp_path), **TINY)
    _, data, _ = make_shard(1, cfg, "test")
    path = tmp_path / "again.npz"
    path.write_bytes(data)
    assert _same(load_shard(path), reference[1])


def _datagen_cli(out: Path, shards: int) -> list[str]:
    """The ``multigrasp datagen`` command the interruption tests stop: one worker, seed 3, tiny
    shards (the settings of ``DatagenConfig(seed=3, candidates_per_shard=2, max_samples_per_shard=4)``)."""
    return [
        sys.executable,
        "-m",
        "multigrasp.cli",
        "datagen",
        "--out",
        str(out),
        "--workers",
        "1",
        "--quiet",
        "--seed",
        "3",
        "--shards",
        str(shards),
        "--candidates-per-shard",
        "2",
        "--max-samples-per-shard",
        "4",
    ]


def test_interrupted_datagen_resumes_without_duplicating_or_losing_a_shard(reference, tmp_path):
    out = tmp_path / "shards"
    cmd = _datagen_cli(out, shards=3)
    env = {**os.environ, "OMP_NUM_THREADS": "1"}
    proc = subprocess.Popen(
        cmd, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True
    )
    try:
        deadline = time.time() + 900
        while not list_shards(out) and time.time() < deadline:
            time.sleep(0.2)
        assert list_shards(out), "no shard appeared"
    finally:
        os.killpg(proc.pid, signal.SIGKILL)  # driver and worker die mid-run
        proc.wait()
    first = {i: p.stat().st_mtime_ns for i, p in list_shards(out).items()}
    for p in list_shards(out).values():
        load_shard(p)  # whatever landed is whole
    # resume (through the API, same settings as the CLI run)
    cfg = DatagenConfig(out=str(out), seed=3, shards=3, candidates_per_shard=2, max_samples_per_shard=4)
    run(cfg, workers=1, progress=False, log=lambda m: None)
    final = list_shards(out)
    assert sorted(final) == [0, 1, 2]
    assert not list(out.glob(".*.tmp"))
    for i, mtime in first.items():
        assert final[i].stat().st_mtime_ns == mtime  # finished shards are not redone
    # resuming gives exactly what an uninterrupted run gives
    ref_dir = tmp_path / "uninterrupted"
    run(
        DatagenConfig(out=str(ref_dir), seed=3, shards=3, candidates_per_shard=2, max_samples_per_shard=4),
        workers=0,
        progress=False,
        log=lambda m: None,
    )
    for i, path in list_shards(ref_dir).items():
        assert _same(load_shard(path), load_shard(final[i]))


def test_a_crashed_worker_loses_only_its_shard_and_it_is_retried(reference, tmp_path, monkeypatch):
    marker = tmp_path / "crashed"
    monkeypatch.setenv(CRASH_ENV, f"1:{marker}")
    logs: list[str] = []
    out = tmp_path / "shards"
    totals = run(DatagenConfig(out=str(out), **TINY), workers=1, progress=False, log=logs.append)
    assert marker.exists()  # the worker really died once
    assert any("retrying" in m for m in logs)
    assert totals["failed_shards"] == []
    got = list_shards(out)
    assert sorted(got) == [0, 1, 2]
    for i, path in got.items():
        assert _same(load_shard(path), reference[i])


def test_a_crash_while_the_other_worker_is_mid_shard_charges_only_the_crashed_shard(
    reference, tmp_path, monkeypatch
):
    """Two workers: shard 1's worker dies while shard 0's is mid-shard (held there by
    HOLD_ENV until its pool is gone, whatever the load). Shard 1 is charged a retry, shard
    0 and the not-yet-started ones go back uncharged, a fresh pool makes them all."""
    marker = tmp_path / "crashed"
    monkeypatch.setenv(CRASH_ENV, f"1:{marker}:after=0")
    monkeypatch.setenv(HOLD_ENV, f"0:{marker}")
    logs: list[str] = []
    out = tmp_path / "shards"
    totals = run(
        DatagenConfig(out=str(out), **{**TINY, "max_retries": 1}), workers=2, progress=False, log=logs.append
    )
    assert marker.exists()
    assert totals["failed_shards"] == [], logs
    assert "shard 1: its worker process died (exit code 17); retrying (1/1)" in logs, logs
    assert "shard 0: worker pool broke (another shard's worker died); retrying (0/1)" in logs, logs
    got = list_shards(out)
    assert sorted(got) == [0, 1, 2]
    for i, path in got.items():
        assert _same(load_shard(path), reference[i])


def test_a_crash_between_wait_and_submit_loses_nothing(reference, tmp_path, monkeypatch):
    """One worker: shard 1's worker dies right after the driver has written shard 0 and
    before it submits shard 2 — the driver is held in its write until the pool is marked
    broken, so that ``submit`` itself raises BrokenProcessPool (the job used to die of it)."""
    from multigrasp.sim import datagen, pool

    pools: list[ProcessPoolExecutor] = []

    class Recorded(ProcessPoolExecutor):  # the real pool, remembered so the test can watch it
        def __init__(self, *a, **kw):
            super().__init__(*a, **kw)
            pools.append(self)

        def submit(self, *a, **kw):
            try:
                return super().submit(*a, **kw)
            except BrokenProcessPool:
                refused.append(a[1])
                raise

    refused: list[int] = []

    writes: list[str] = []

    def write_then_wait_for_the_crash(path, data):
        real_write(path, data)
        writes.append(Path(path).name)
        if len(pools) == 1 and Path(path).name == shard_name(0):
            deadline = time.monotonic() + 300
            while not pools[0]._broken:  # set by the pool's manager thread once the worker died
                assert time.monotonic() < deadline, "the worker did not die"
                time.sleep(0.01)

    real_write = datagen.write_atomic
    monkeypatch.setattr(pool, "ProcessPoolExecutor", Recorded)
    monkeypatch.setattr(datagen, "write_atomic", write_then_wait_for_the_crash)
    out = tmp_path / "shards"
    marker = tmp_path / "crashed"
    monkeypatch.setenv(CRASH_ENV, f"1:{marker}:after={out / shard_name(0)}")
    logs: list[str] = []
    totals = run(DatagenConfig(out=str(out), **TINY), workers=1, progress=False, log=logs.append)
    assert marker.exists() and len(pools) == 2, logs
    assert refused == [2], logs  # the race was forced: submit met the broken pool
    assert totals["failed_shards"] == [] and totals["shards"] == 3, logs
    assert "shard 1: its worker process died (exit code 17); retrying (1/3)" in logs, logs
    assert sorted(writes) == [shard_name(i) for i in range(3)]  # shard 0 is not made twice
    got = list_shards(out)
    assert sorted(got) == [0, 1, 2]
    for i, path in got.items():
        assert _same(load_shard(path), reference[i])


def test_dataset_card_adds_up(reference, tmp_path):
    src = tmp_path / "card"
    run(DatagenConfig(out=str(src), **{**TINY, "shards": 2}), workers=0, progress=False, log=lambda m: None)
    card = dataset_card(src)
    assert card["shards"] == 2
    assert card["candidates"] == sum(len(load_shard(p)["labels"]) for p in list_shards(src).values())
    assert card["attempts"] <= 5 * card["candidates"]
    assert 0.0 <= card["type_disagreement"] <= 1.0
    assert set(card["positive_rate"]) == set(reference[0]["meta_dict"]["type_names"])
    assert card["train_objects"] + card["test_objects"] >= 1


def test_corrupt_shard_is_a_clear_error_naming_the_file(tmp_path):
    bad = tmp_path / shard_name(0)
    bad.write_bytes(b"PK\x03\x04 not really a zip")
    with pytest.raises(ShardError, match=str(bad)):
        load_shard(bad)
    with pytest.raises(ShardError, match=str(bad)):
        dataset_card(tmp_path)
    proc = run_cli(
        "datagen",
        "--card",
        "--out",
        str(tmp_path),
        "--card-json",
        str(tmp_path / "c.json"),
        "--card-readme",
        str(tmp_path / "c.md"),
        timeout=120,
    )
    assert proc.returncode == 2 and str(bad) in proc.stderr


def test_shard_missing_a_key_is_a_clear_error(tmp_path):
    path = tmp_path / shard_name(4)
    np.savez_compressed(path, points=np.zeros((0, 3), np.float16))
    with pytest.raises(ShardError, match="lacks"):
        load_shard(path)
    np.savez_compressed(path, points_q=np.zeros((3, 0), np.int16))
    with pytest.raises(ShardError, match=f"{path}.*lacks.*point_origin"):
        load_shard(path)


def test_points_are_stored_compactly_and_older_float16_shards_read_and_convert_unchanged(reference, tmp_path):
    """Datagen writes the points as quantised deltas (a third of the bytes of float16 saved);
    a shard in the older float16 layout (data/fast-150) must load to the same arrays, and
    `compact_shard` must turn it into the compact layout without changing what it holds."""
    from multigrasp.train.dataset import load_dataset

    src = list_shards(Path(reference[0]["meta_dict"]["out"]))[0]
    with np.load(src) as z:
        arrays = {k: z[k] for k in z.files}
    assert "points_q" in arrays and "points" not in arrays
    legacy = {k: v for k, v in arrays.items() if k not in ("points_q", "point_origin", "point_quantum")}
    legacy["points"] = reference[0]["points"].astype(np.float16)
    # the grid holds every float16 coordinate of this scale exactly
    assert np.array_equal(legacy["points"].astype(np.float32), reference[0]["points"])
    old = tmp_path / "old" / shard_name(0)
    old.parent.mkdir()
    np.savez_compressed(old, **legacy)
    assert _same(load_shard(old), reference[0])
    old_crops = load_dataset(old, 64, cache_dir=tmp_path / "cache", progress=False)
    new = tmp_path / "new" / shard_name(0)
    new.parent.mkdir()
    new.write_bytes(old.read_bytes())
    size = new.stat().st_size
    assert compact_shard(new) and not compact_shard(new)  # the second call finds it compact
    assert _same(load_shard(new), reference[0]) and new.stat().st_size < 0.9 * size
    new_crops = load_dataset(new, 64, cache_dir=tmp_path / "cache", progress=False)
    assert np.array_equal(new_crops.labels, old_crops.labels) and len(new_crops) == len(old_crops) > 0


def test_point_encoding_keeps_float16_where_the_grid_cannot_hold_a_sample():
    pts = np.array([[0.1, 0.2, 0.3], [0.1, 0.2, 0.3 + 9.0], [0.5, 0.5, 0.5]])
    assert encode_points(pts, np.array([0, 2, 3]), np.zeros(3, np.uint8)) is None  # a 9 m sample
    enc = encode_points(pts[[0, 2]], np.array([0, 1, 2]), np.array([0, 1], np.uint8))
    assert enc is not None and enc["points_q"].dtype == np.int16 and enc["point_quantum"] == POINT_QUANTUM


def test_unknown_object_id_names_the_catalogue():
    from multigrasp.sim.objects import UnknownObjectError, get_model

    with pytest.raises(UnknownObjectError, match="object_split.json") as info:
        get_model("random_1234")
    assert isinstance(info.value, InputError) and info.value.field == "object_id"
    with pytest.raises(UnknownObjectError):
        get_model("random_168")  # its mesh in pybullet_data is NaN


def test_shards_from_other_settings_are_refused(reference, tmp_path):
    import shutil

    out = tmp_path / "mixed"
    out.mkdir()
    shutil.copy(list_shards(Path(reference[0]["meta_dict"]["out"]))[0], out / shard_name(0))
    for change in (
        {"seed": 4},
        {"k": 30},
        {"placement": False},
        {"flat_fraction": 0.0},
        {"sim": {"close_static_rad": 0.02}},
    ):
        with pytest.raises(InputError, match=shard_name(0)):
            run(
                DatagenConfig(out=str(out), **{**TINY, **change}),
                workers=0,
                progress=False,
                log=lambda m: None,
            )


def test_the_shipped_dataset_resumes_with_the_default_command():
    """`data/shards` (the shipped models' data) is made with today's defaults — the default
    hand, finger placement, flat drops, the default trial — so a bare `multigrasp datagen
    --seed 0 --shards N` resumes it: only its missing shards are pending; the old hand's data
    settings refuse to mix into it."""
    from multigrasp.gripper import DEFAULT_GRIPPER
    from multigrasp.sim.datagen import pending
    from multigrasp.sim.world import SimParams

    data = ROOT / "data" / "shards"
    shards = list_shards(data)
    meta = load_shard(min(shards.values()))["meta_dict"]
    assert meta["sim"] == SimParams.fast().as_dict() and meta["gripper"] == DEFAULT_GRIPPER
    n = max(shards) + 1
    assert pending(
        DatagenConfig(out=str(data), shards=n, seed=meta["config"]["seed"]), log=lambda m: None
    ) == [i for i in range(n) if i not in shards]
    with pytest.raises(InputError, match=shard_name(min(shards))):
        pending(
            DatagenConfig(out=str(data), shards=n, placement=False, flat_fraction=0.0, gripper="robotiq_3f"),
            log=lambda m: None,
        )


def test_the_hand_v2_dataset_stays_resumable_with_its_own_settings():
    """The hand-v2 dataset (`data/shards-v2`) was made with the default trial at the fixed
    palm offsets, no flat drops, on spec v2: `--gripper robotiq_3f --no-placement
    --flat-fraction 0` resumes it, and neither placed labels nor the older 150-iteration trial
    (``--trial fast-150``) mix into it. A setting added later (``LATE_OPTIONS``) is in the
    record of every trial that has it."""
    from multigrasp.sim.datagen import pending, trial_overrides
    from multigrasp.sim.world import LATE_OPTIONS, SimParams

    data = ROOT / "data" / "shards-v2"
    shards = list_shards(data)
    meta = load_shard(min(shards.values()))["meta_dict"]
    assert meta["sim"] == SimParams.fast().as_dict()
    assert set(LATE_OPTIONS) <= set(meta["sim"])
    config = {k: v for k, v in meta["config"].items() if k not in ("sim",)}
    # made at the fixed palm offsets with no flat drops: `--no-placement --flat-fraction 0` resumes it
    assert "placement" not in config and "flat_fraction" not in config
    n = max(shards) + 1
    assert pending(
        DatagenConfig(out=str(data), shards=n, placement=False, flat_fraction=0.0, **config),
        log=lambda m: None,
    ) == [i for i in range(n) if i not in shards]
    with pytest.raises(InputError, match=shard_name(min(shards))):  # placed labels never mix in
        pending(DatagenConfig(out=str(data), shards=n, **config), log=lambda m: None)
    with pytest.raises(InputError, match=f"{shard_name(min(shards))}.*--trial"):
        pending(
            DatagenConfig(
                out=str(data), shards=n, placement=False, sim=trial_overrides("fast-150"), **config
            ),
            log=lambda m: None,
        )


def test_ray_runs_the_same_shard_tasks(reference, tmp_path):
    ray = pytest.importorskip("ray")
    out = tmp_path / "ray"
    try:
        totals = run(
            DatagenConfig(out=str(out), **{**TINY, "shards": 2}),
            workers=1,
            ray_address="local",
            progress=False,
            log=lambda m: None,
        )
    finally:
        ray.shutdown()
    assert totals["shards"] == 2 and totals["failed_shards"] == []
    for i, path in list_shards(out).items():
        assert _same(load_shard(path), reference[i])


def test_sigterm_stops_datagen_at_once_and_keeps_whole_shards(tmp_path):
    """`kill PID` (or Ctrl-C) must stop the job now — not after every submitted shard — leave
    no worker behind, and say how to resume; the shards already written stay whole."""
    import psutil

    out = tmp_path / "shards"
    cmd = _datagen_cli(out, shards=50)
    err_path = tmp_path / "stderr.txt"
    with open(err_path, "wb") as err:
        proc = subprocess.Popen(
            cmd,
            env={**os.environ, "OMP_NUM_THREADS": "1"},
            stdout=subprocess.DEVNULL,
            stderr=err,
            start_new_session=True,
        )
    try:
        deadline = time.time() + 900
        while not list_shards(out) and time.time() < deadline:
            time.sleep(0.2)
        assert list_shards(out), "no shard appeared"
        workers = psutil.Process(proc.pid).children(recursive=True)
        assert workers
        proc.send_signal(signal.SIGTERM)  # the driver only, as a supervisor's stop would
        rc = proc.wait(timeout=120)
    finally:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.wait()
    err = err_path.read_text(errors="replace")
    assert rc == 130, err[-2000:]
    assert "Run the same command again to resume" in err
    _, alive = psutil.wait_procs(workers, timeout=15)  # the resource tracker exits just after the driver
    assert not alive, [(w.pid, w.cmdline()) for w in alive]
    assert 1 <= len(list_shards(out)) < 50
    for path in list_shards(out).values():
        load_shard(path)
