"""Micro-batching: one scorer thread merges the crops of concurrent requests into one model call.

Why: the network is far cheaper per candidate in one big batch than in several small ones,
and torch already uses every core for one call, so two requests scoring at once would only
fight over the cores. Each request's pipeline runs in a worker thread (never on the event
loop); when it reaches EVAL it hands its crops to :class:`MicroBatcher` and blocks on a future.
The scorer thread takes the first waiting job, waits up to ``wait_ms`` for more (up to
``max_candidates`` crops in all), scores the concatenation once and hands each job its rows.

A failing model call is retried job by job, so it fails only the request whose crops broke it;
the thread keeps serving.
"""

from __future__ import annotations

import logging
import queue
import threading
import time
from collections.abc import Callable
from concurrent.futures import Future

import numpy as np

log = logging.getLogger("multigrasp.service.batching")

ScoreFn = Callable[[np.ndarray], np.ndarray]


class _Job:
    __slots__ = ("crops", "future", "request_id")

    def __init__(self, crops: np.ndarray, request_id: str | None):
        self.crops = crops
        self.future: Future[np.ndarray] = Future()
        self.request_id = request_id


class MicroBatcher:
    """A callable ``crops (k×N×3) -> probabilities (k×n)`` shared by all requests."""

    def __init__(
        self,
        score: ScoreFn,
        max_candidates: int = 2048,
        wait_ms: float = 2.0,
        on_batch: Callable[[int, int], None] | None = None,
    ):
        self._score = score
        self.max_candidates = max_candidates
        self.wait_s = wait_ms / 1000.0
        self._on_batch = on_batch
        self._queue: queue.Queue[_Job | None] = queue.Queue()
        self._thread: threading.Thread | None = None
        self._stopped = threading.Event()

    # ---- lifecycle --------------------------------------------------------------------
    def start(self) -> MicroBatcher:
        if self._thread is None:
            self._thread = threading.Thread(target=self._run, name="multigrasp-scorer", daemon=True)
            self._thread.start()
        return self

    def stop(self, timeout: float = 10.0) -> None:
        """Finish queued jobs, then end the thread."""
        if self._thread is not None:
            self._stopped.set()
            self._queue.put(None)
            self._thread.join(timeout)
            self._thread = None

    @property
    def pending(self) -> int:
        return self._queue.qsize()

    # ---- the scorer callable -------------------------------------------------------------
    def __call__(self, crops: np.ndarray, request_id: str | None = None) -> np.ndarray:
        if self._thread is None or self._stopped.is_set():
            raise RuntimeError("the scorer is not running")
        if len(crops) == 0:
            return self._score(crops)
        if request_id is None:
            from multigrasp.service.logging import request_id_var

            request_id = request_id_var.get()
        job = _Job(np.ascontiguousarray(crops, dtype=np.float32), request_id)
        self._queue.put(job)
        return job.future.result()

    # ---- worker -----------------------------------------------------------------------
    def _collect(self, first: _Job) -> list[_Job]:
        jobs, total = [first], len(first.crops)
        deadline = time.monotonic() + self.wait_s
        while total < self.max_candidates:
            remaining = deadline - time.monotonic()
            try:
                job = self._queue.get(timeout=remaining) if remaining > 0 else self._queue.get_nowait()
            except queue.Empty:
                break
            if job is None:  # stop sentinel: score what we have, then leave
                self._queue.put(None)
                break
            if total + len(job.crops) > self.max_candidates:
                self._queue.put(job)  # goes into the next batch (FIFO order barely matters here)
                break
            jobs.append(job)
            total += len(job.crops)
        return jobs

    def _run(self) -> None:
        while True:
            first = self._queue.get()
            if first is None:
                if self._stopped.is_set() and self._queue.empty():
                    return
                continue
            jobs = self._collect(first)
            self._score_jobs(jobs)

    def _score_jobs(self, jobs: list[_Job]) -> None:
        sizes = [len(j.crops) for j in jobs]
        try:
            crops = jobs[0].crops if len(jobs) == 1 else np.concatenate([j.crops for j in jobs])
            out = []
            for start in range(0, len(crops), self.max_candidates):  # one oversized job: chunks
                out.append(np.asarray(self._score(crops[start : start + self.max_candidates])))
            probs = out[0] if len(out) == 1 else np.concatenate(out)
            if probs.shape[0] != len(crops):
                raise RuntimeError(f"scorer returned {probs.shape[0]} rows for {len(crops)} crops")
        except BaseException as exc:  # hand the failure to the waiting requests, keep serving
            if len(jobs) > 1:  # whose crops broke it? score each alone: only that request fails
                log.warning(
                    "model call failed; scoring the batch's requests one by one", extra={"error": repr(exc)}
                )
                for job in jobs:
                    self._score_jobs([job])
                return
            log.exception("model call failed", extra={"request_ids": [j.request_id for j in jobs]})
            for job in jobs:
                job.future.set_exception(exc)
            return
        if self._on_batch is not None:
            self._on_batch(len(crops), len(jobs))
        if len(jobs) > 1:
            log.debug("micro-batch", extra={"requests": len(jobs), "candidates": len(crops)})
        offset = 0
        for job, size in zip(jobs, sizes):
            job.future.set_result(probs[offset : offset + size])
            offset += size
