"""The simulator's one local process pool: ``fn(key, *args)`` for every key on N spawned
worker processes, each result handed to the driver as it finishes (datagen's shards, the
clearing benchmark's trials).

Why one module: a worker that dies (OOM killer, a segfault in PyBullet) breaks a
``ProcessPoolExecutor`` for good, and carrying on correctly is subtle. The
``BrokenProcessPool`` can surface from ``submit``, from ``wait`` or from a future's result;
wherever it does, that pool is done: results that finished before the crash are kept, every
task that was in flight goes back on the queue — charged against its retry budget only if
its own worker died, told apart by per-task track files and the workers' exit codes — and a
fresh pool carries on.
"""

from __future__ import annotations

import os
import signal
import tempfile
from collections.abc import Callable, Hashable, Iterable
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
from concurrent.futures.process import BrokenProcessPool
from multiprocessing import get_context
from pathlib import Path
from typing import Any

_TRACK: str | None = None  # in a worker: the track folder of the pool it belongs to


def current_track() -> str | None:
    """In a :class:`TaskPool` worker, its pool's track folder (file :func:`track_name` of a
    key holds the pid of the worker making it); None elsewhere (the driver, a Ray worker).
    For fault-injection hooks that must place a crash relative to other tasks."""
    return _TRACK


def track_name(key: Hashable) -> str:
    """The track file of ``key``: ``3`` → ``3``, ``("5type", 0)`` → ``5type-0``."""
    return "-".join(map(str, key)) if isinstance(key, tuple) else str(key)


def _tracked(key, fn, track: str, args: tuple):
    """A task in a worker: record which key this process is making, then make it."""
    global _TRACK
    _TRACK = track
    (Path(track) / track_name(key)).write_text(str(os.getpid()))
    return fn(key, *args)


class TaskPool:
    """Run ``fn(key, *args)`` for keys on ``workers`` spawned processes (``in_flight`` tasks
    per worker submitted at a time); ``on_result(key, result)`` runs in the driver as each
    finishes (write it, advance a progress bar), and an exception it raises counts as the
    task failing.

    A task whose worker died is retried (at most ``max_retries`` times each; then given up
    on, logged, and returned by :meth:`run`). A task that raised is retried the same way if
    ``retry_errors``; otherwise no further task starts, the ones in flight finish, and
    :meth:`run` raises the first such error. Ctrl-C / SIGTERM (as ``KeyboardInterrupt``)
    terminates the workers at once: what they were making is lost, nothing else.
    """

    def __init__(
        self,
        fn: Callable,
        args: tuple = (),
        *,
        workers: int,
        on_result: Callable[[Any, Any], None],
        max_retries: int = 3,
        noun: str = "task",
        label: Callable[[Any], str] | None = None,
        retry_errors: bool = True,
        log: Callable[[str], Any] = print,
        in_flight: int = 2,
        prefix: str = "multigrasp-pool-",
    ) -> None:
        if workers < 1:
            raise ValueError(f"TaskPool needs at least one worker, got {workers}")
        self.fn, self.args, self.workers, self.on_result = fn, tuple(args), workers, on_result
        self.max_retries, self.noun, self.retry_errors, self.log = max_retries, noun, retry_errors, log
        self.label = label or (lambda key: f"{noun} {key}")
        self.in_flight, self.prefix = in_flight, prefix
        self.queue: list = []
        self.retries: dict = {}
        self.failed: list = []
        self.error: BaseException | None = None

    def run(self, keys: Iterable[Hashable]) -> list:
        """Run every key until each has a result or is out of retries; returns the keys given
        up on, in that order. A pool that breaks is replaced by a fresh one."""
        self.queue = list(keys)
        self.retries = dict.fromkeys(self.queue, 0)
        self.failed, self.error = [], None
        while self.queue and self.error is None:
            with tempfile.TemporaryDirectory(prefix=self.prefix) as track:
                pool = ProcessPoolExecutor(max_workers=self.workers, mp_context=get_context("spawn"))
                try:
                    self._drain(pool, track)
                except BaseException:  # Ctrl-C / SIGTERM: stop now
                    stop_pool(pool)
                    raise
                pool.shutdown(wait=True)
        if self.error is not None:
            raise self.error
        return self.failed

    def _drain(self, pool: ProcessPoolExecutor, track: str) -> None:
        """Feed the queue to ``pool`` until it is empty or the pool breaks. A
        ``BrokenProcessPool`` can surface from ``submit`` (a worker died after the last
        ``wait``), from ``wait`` or from a future's result: wherever it does, this pool is
        done (:meth:`_recover`)."""
        futures: dict = {}
        procs: dict = {}  # pid -> Process: the pool forgets them on shutdown, _recover needs exit codes
        try:
            while futures or (self.queue and self.error is None):
                while self.queue and self.error is None and len(futures) < self.in_flight * self.workers:
                    fut = pool.submit(_tracked, self.queue[0], self.fn, track, self.args)
                    futures[fut] = self.queue.pop(
                        0
                    )  # popped only once submitted: a failed submit loses nothing
                    procs.update(getattr(pool, "_processes", None) or {})
                finished, _ = wait(futures, return_when=FIRST_COMPLETED)
                for fut in finished:
                    exc = fut.exception()
                    if isinstance(exc, BrokenProcessPool):
                        raise exc  # fut stays in `futures`: _recover handles it with the rest
                    self._finish(futures.pop(fut), fut)
        except BrokenProcessPool:
            procs.update(getattr(pool, "_processes", None) or {})
            self._recover(pool, track, futures, procs)

    def _finish(self, key, fut) -> None:
        """A done future that is not a casualty of a broken pool: its result, or its failure."""
        try:
            exc = fut.exception()
            if exc is not None:
                raise exc
            self.on_result(key, fut.result())
        except Exception as err:  # noqa: BLE001 — whatever failed one task, retry it (or stop: _failed)
            self._failed(key, err)

    def _recover(self, pool: ProcessPoolExecutor, track: str, futures: dict, procs: dict) -> None:
        """After a pool broke: let it fail every pending future and reap its workers, keep the
        results that had finished anyway, and put every other in-flight task back on the
        queue — charged against its retry budget only if its own worker died
        (:meth:`_crashed`)."""
        pool.shutdown(wait=True)
        lost = {}
        for fut, key in futures.items():
            if isinstance(fut.exception(), BrokenProcessPool):
                lost[key] = fut
            else:
                self._finish(key, fut)  # finished before the crash: keep it
        crashed = self._crashed(set(lost), procs, track)
        for key in sorted(lost):
            if key in crashed:
                self._retry(key, f"its worker process died ({crashed[key]})")
            else:
                self._retry(key, f"worker pool broke (another {self.noun}'s worker died)", count=False)

    def _crashed(self, lost: set, procs: dict, track: str) -> dict:
        """Which of the ``lost`` tasks' workers died, from the worker records in ``track`` and
        the exit codes: when one worker dies the pool SIGTERMs the others, so a worker that
        ended any other way (os._exit, SIGKILL from the OOM killer, SIGSEGV) is the one that
        crashed. When that cannot be told (none such, or it had not recorded a task yet) every
        lost task that had started is charged — or every lost task if none had: a task that
        kills its worker each time must still run out of retries."""
        for proc in procs.values():
            proc.join(timeout=10)
        code = {pid: proc.exitcode for pid, proc in procs.items()}
        started = {}
        for key in lost:
            try:
                started[key] = int((Path(track) / track_name(key)).read_text())
            except (OSError, ValueError):
                continue
        died = {
            key: f"exit code {code[pid]}"
            for key, pid in started.items()
            if code.get(pid) is not None and code[pid] != -signal.SIGTERM
        }
        if died:
            return died
        why = f"a worker died; which one cannot be told, so every {self.noun} that had started is charged"
        return dict.fromkeys(started or lost, why)

    def _failed(self, key, err: Exception) -> None:
        if self.retry_errors:
            self._retry(key, repr(err))
        elif self.error is None:
            self.error = err
        else:
            self.log(f"{self.label(key)}: failed too ({err!r})")

    def _retry(self, key, why: str, count: bool = True) -> None:
        if count:
            self.retries[key] += 1
        if self.retries[key] > self.max_retries:
            self.log(f"{self.label(key)}: giving up after {self.max_retries} retries ({why})")
            self.failed.append(key)
        else:
            self.log(f"{self.label(key)}: {why}; retrying ({self.retries[key]}/{self.max_retries})")
            self.queue.append(key)


def stop_pool(pool: ProcessPoolExecutor) -> None:
    """Stop the workers at once instead of letting the pool's ``__exit__`` wait for every
    submitted task (minutes each): the tasks they were making are lost, which is safe as
    long as only the driver, or an atomic write, makes a task's output — the next run makes
    them again."""
    procs = list((getattr(pool, "_processes", None) or {}).values())  # no public terminate()
    for proc in procs:
        proc.terminate()
    pool.shutdown(wait=False, cancel_futures=True)
    for proc in procs:
        proc.join(timeout=10)


__all__ = ["TaskPool", "current_track", "stop_pool", "track_name"]
