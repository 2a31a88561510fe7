"""The one way multigrasp writes a file that something else may be reading or resuming from.

Shards, model files, training checkpoints, benchmark trials and dataset caches are all
read back by a later run that trusts what it finds: a resumed job skips a shard that
exists, a service loads whatever ``models/default.pt`` holds. So a file is written to a
temp file beside its target and renamed over it (``os.replace`` is atomic on one file
system): a reader sees the old file or the new one, never half of one.

Why a unique temp name (pid + random token, created with ``O_EXCL``): two writers of the
same target (two trainings building one dataset cache, two workers retrying one shard)
must not write into each other's temp file. Why ``fsync`` before the rename: after a
power cut the rename may survive while unflushed data does not, leaving an empty file
under the final name. The temp name starts with ``.`` and ends ``.tmp`` so that globs for
``*.npz`` or ``*.json`` never pick it up, and a resumed job can sweep leftovers.
"""

from __future__ import annotations

import contextlib
import json
import os
import secrets
from collections.abc import Iterator
from pathlib import Path
from typing import IO, Any


def temp_name(path: Path) -> Path:
    """A fresh hidden name beside ``path``: ``.NAME.PID-TOKEN.tmp``."""
    return path.with_name(f".{path.name}.{os.getpid()}-{secrets.token_hex(4)}.tmp")


@contextlib.contextmanager
def atomic_open(path: str | Path, mode: str = "wb") -> Iterator[IO[Any]]:
    """Open a temp file beside ``path`` for writing; on a clean exit flush, fsync and rename
    it onto ``path``; on an exception delete it and leave ``path`` as it was."""
    if mode not in ("w", "wb"):
        raise ValueError(f"atomic_open writes whole files: mode must be 'w' or 'wb', not {mode!r}")
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = temp_name(path)
    fd = os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o666)  # the umask applies, as for open()
    try:
        with os.fdopen(fd, mode, **({"encoding": "utf-8"} if mode == "w" else {})) as fh:
            yield fh
            fh.flush()
            os.fsync(fh.fileno())
        os.replace(tmp, path)
    except BaseException:
        with contextlib.suppress(FileNotFoundError):
            os.unlink(tmp)
        raise


def write_bytes(path: str | Path, data: bytes) -> None:
    """Atomically replace ``path`` with ``data``."""
    with atomic_open(path, "wb") as fh:
        fh.write(data)


def write_text(path: str | Path, text: str) -> None:
    """Atomically replace ``path`` with ``text`` (UTF-8)."""
    with atomic_open(path, "w") as fh:
        fh.write(text)


def write_json(path: str | Path, data: Any, indent: int | None = 1) -> None:
    """Atomically replace ``path`` with ``data`` as JSON (a trailing newline when indented)."""
    write_text(path, json.dumps(data, indent=indent) + ("\n" if indent is not None else ""))


def sweep(directory: str | Path, pattern: str = ".*.tmp") -> int:
    """Delete temp files an interrupted writer left in ``directory``; how many went.
    Call only where no other writer is running (a job's start, after its lock)."""
    gone = 0
    for tmp in Path(directory).glob(pattern):
        with contextlib.suppress(FileNotFoundError):
            tmp.unlink()
            gone += 1
    return gone
