"""The one atomic-write helper: readers see the old file or the new one, never half, and
two writers of one target never share a temp file."""

from __future__ import annotations

import multiprocessing as mp
import os
import stat

import numpy as np
import pytest
from multigrasp import atomic


def test_a_failed_write_leaves_the_old_file_and_no_temp(tmp_path):
    target = tmp_path / "model.json"
    atomic.write_json(target, {"v": 1})
    with pytest.raises(RuntimeError), atomic.atomic_open(target, "w") as fh:
        fh.write('{"v": 2, "half')
        raise RuntimeError("killed mid-write")
    assert target.read_text() == '{\n "v": 1\n}\n'
    assert sorted(p.name for p in tmp_path.iterdir()) == ["model.json"]


def test_numpy_writes_through_the_file_object_keep_the_final_name(tmp_path):
    target = tmp_path / "shard-00001.npz"
    with atomic.atomic_open(target) as fh:
        np.savez_compressed(fh, x=np.arange(5))
    assert [p.name for p in tmp_path.glob("*.npz")] == ["shard-00001.npz"]  # no ".npz.npz", no temp
    with np.load(target) as z:
        assert z["x"].tolist() == [0, 1, 2, 3, 4]


def test_the_temp_file_is_hidden_unique_and_swept(tmp_path):
    target = tmp_path / "shard-00002.npz"
    names = {atomic.temp_name(target).name for _ in range(50)}
    assert len(names) == 50
    assert all(n.startswith(".shard-00002.npz.") and n.endswith(".tmp") for n in names)
    for n in list(names)[:3]:
        (tmp_path / n).write_bytes(b"left by a killed writer")
    assert list(tmp_path.glob("*.npz")) == []
    assert atomic.sweep(tmp_path) == 3
    assert list(tmp_path.iterdir()) == []


def test_the_file_gets_the_umask_mode_not_mkstemp_0600(tmp_path):
    old = os.umask(0o022)
    try:
        atomic.write_text(tmp_path / "card.json", "{}")
    finally:
        os.umask(old)
    assert stat.S_IMODE((tmp_path / "card.json").stat().st_mode) == 0o644  # a container user can read it


def _writer(path: str, value: int) -> None:
    for _ in range(40):
        atomic.write_bytes(path, bytes([value]) * 200_000)


def test_concurrent_writers_of_one_target_never_mix_their_bytes(tmp_path):
    target = tmp_path / "cache.bin"
    ctx = mp.get_context("spawn")
    procs = [ctx.Process(target=_writer, args=(str(target), v)) for v in (1, 2)]
    for p in procs:
        p.start()
    while any(p.is_alive() for p in procs):
        if target.exists():
            data = target.read_bytes()
            assert len(data) == 200_000 and len(set(data)) == 1  # whole and from one writer
    for p in procs:
        p.join()
        assert p.exitcode == 0
    assert target.read_bytes()[0] in (1, 2)
    assert [p.name for p in tmp_path.iterdir()] == ["cache.bin"]


def test_only_whole_file_modes_are_accepted(tmp_path):
    with pytest.raises(ValueError, match="mode"), atomic.atomic_open(tmp_path / "x", "a"):
        pass
