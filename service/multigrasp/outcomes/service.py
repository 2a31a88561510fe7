"""The outcome store inside a running service: remember what was served, accept reports.

Why a writer thread: ``POST /grasps`` must not wait for a database (a commit with fsync, a
PostgreSQL round trip, or a database that is down and answers only after its timeout). The
request thread only gathers references to what it already has — the returned grasps, their
crops cast to float16 — and queues them (tens of µs, ``timings_ms.store``); the writer commits
batches a few ms later. What is queued while the database is down stays queued (bounded by
``MULTIGRASP_OUTCOMES_QUEUE``; beyond it the response's ``outcome_id`` is null and a metric
counts the drop) and is written when the database is back.

An outcome report is the opposite: it is committed before it is acknowledged, so an
acknowledged outcome survives ``kill -9``. A served record still in the queue when the
process is killed is lost — its request can then no longer be reported on (404), which the
robot learns at once; nothing it was told was stored is ever missing.

Why a thread pool of its own (``MULTIGRASP_OUTCOMES_THREADS``) for the routes' database work,
and an awaited grace instead of a sleeping thread: a flood of reports to unknown ids must
cost the rest of the service a few short queries, not the event loop's shared threads.
"""

from __future__ import annotations

import asyncio
import contextvars
import hashlib
import io
import logging
import re
import threading
import time
import uuid
from collections import deque
from collections.abc import Callable
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any, TypeVar

import numpy as np
import sqlalchemy as sa
from prometheus_client import Counter, Gauge, Histogram
from scipy.spatial.transform import Rotation

from multigrasp.outcomes.settings import OutcomeSettings
from multigrasp.outcomes.store import (
    NotFound,
    OutcomeStore,
    ReportResult,
    ServedGrasp,
    ServedRecord,
    StoreUnavailable,
    utcnow,
)

if TYPE_CHECKING:
    from multigrasp.service.engine import Served

log = logging.getLogger("multigrasp.outcomes")
T = TypeVar("T")

# True while the request being handled brought its own X-Request-ID (set by api.TraceOrigin):
# then the stored id is a fresh UUID4, because a caller-chosen id may be guessable
client_chose_id: contextvars.ContextVar[bool] = contextvars.ContextVar("client_chose_id", default=False)
_HEX32 = re.compile(r"^[0-9a-f]{32}$")
BATCH = 64
GRACE_S = 0.25  # another worker's writer commits a served record within milliseconds
POSE_KEYS = ("pose", "pregrasp", "contact_point", "approach", "closing", "axis", "candidate_index")


def file_sha256(path: str | Path) -> str:
    h = hashlib.sha256()
    with open(path, "rb") as fh:
        for block in iter(lambda: fh.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


@dataclass
class _Job:
    """What the request thread hands over: references, converted in the writer thread."""

    id: str
    created_at: Any
    served: Served
    grasps: list[dict]  # the response's grasps (the engine moves them out of the response after)
    crops: np.ndarray | None
    store_clouds: bool
    record: ServedRecord | None = None


class OutcomeMetrics:
    """The outcome series, on the service's registry (summed over workers like the rest)."""

    def __init__(self, registry) -> None:
        self.outcomes = Counter(
            "multigrasp_grasp_outcomes_total",
            "outcomes reported, by grasp type",
            ["type", "result"],
            registry=registry,
        )
        self.predicted = Histogram(
            "multigrasp_grasp_outcome_predicted_probability",
            "served probability of each reported grasp, by type and result (sum/count = mean predicted)",
            ["type", "result"],
            buckets=tuple(b / 10 for b in range(1, 11)),
            registry=registry,
        )
        self.up = Gauge(
            "multigrasp_outcome_store_up",
            "1 while the outcome database answers",
            registry=registry,
            multiprocess_mode="livemin",
        )
        self.errors = Counter(
            "multigrasp_outcome_store_errors_total",
            "failed outcome-store operations",
            ["op"],
            registry=registry,
        )
        self.records = Counter(
            "multigrasp_outcome_served_records_total",
            "served requests, stored or dropped",
            ["result"],
            registry=registry,
        )
        self.queue = Gauge(
            "multigrasp_outcome_store_queue",
            "served records waiting for the database",
            registry=registry,
            multiprocess_mode="livesum",
        )

    def preset(self, type_names: list[str]) -> None:
        """Zero-valued series for every type and result, so a dashboard's ratios exist (and
        read 0 / no data, not "no such metric") before the first outcome."""
        for t in type_names:
            for result in ("success", "failure"):
                self.outcomes.labels(t, result)
                self.predicted.labels(t, result)
        for op in ("migrate", "write"):
            self.errors.labels(op)
        for result in ("stored", "dropped"):
            self.records.labels(result)


class OutcomeService:
    """One worker's outcome storage: the store, the writer thread, the request hook."""

    def __init__(self, settings: OutcomeSettings, model_path: str | Path, registry) -> None:
        self.settings = settings
        self.metrics = OutcomeMetrics(registry)
        self.model_path = Path(model_path)
        self.model_hash = ""
        self.store: OutcomeStore | None = None
        self.ready = False  # migrated and answering
        self._up: bool | None = None
        self._queue: deque[_Job] = deque()
        self._pending: set[str] = set()
        self._cv = threading.Condition()
        self._stop = False
        self._thread: threading.Thread | None = None
        self._ready_lock = threading.Lock()
        self._next_prune = 0.0
        self._io: ThreadPoolExecutor | None = None

    async def call(self, fn: Callable[..., T], *args: Any) -> T:
        """``fn(*args)`` in the outcome routes' own bounded pool (database work off the loop)."""
        if self._io is None:
            self._io = ThreadPoolExecutor(
                self.settings.outcomes_threads, thread_name_prefix="multigrasp-outcomes-io"
            )
        return await asyncio.get_running_loop().run_in_executor(self._io, fn, *args)

    @property
    def enabled(self) -> bool:
        return self.settings.enabled

    # ---------------------------------------------------------------------- life cycle
    def start(self) -> None:
        if not self.enabled or self._thread is not None:
            return
        self.store = OutcomeStore(self.settings.url, self.settings.outcomes_db_timeout_s)
        self.model_hash = file_sha256(self.model_path) if self.model_path.is_file() else ""
        self.metrics.up.set(0)
        self._thread = threading.Thread(target=self._run, name="multigrasp-outcomes", daemon=True)
        self._thread.start()
        log.info(
            "outcome storage on",
            extra={"store": self.store.describe(), "store_clouds": self.settings.store_clouds},
        )

    def close(self, timeout: float = 10.0) -> None:
        """Stop the writer after it has written what is queued (up to ``timeout``)."""
        if self._io is not None:
            self._io.shutdown(wait=True)
        if self._thread is None:
            return
        self.flush(timeout)
        with self._cv:
            self._stop = True
            self._cv.notify_all()
        self._thread.join(timeout)
        if self._queue:
            log.warning("served records not written at shutdown", extra={"records": len(self._queue)})
        if self.store is not None:
            self.store.close()

    def _mark(self, up: bool, error: BaseException | None = None, op: str = "") -> None:
        if not up:
            self.metrics.errors.labels(op or "unknown").inc()
        if up != self._up:
            if up:
                log.info(
                    "outcome store available", extra={"store": self.store.describe() if self.store else None}
                )
            else:
                log.warning(
                    "outcome store unavailable: grasps are still served, their records queue",
                    extra={
                        "store": self.store.describe() if self.store else None,
                        "error": str(error),
                        "queued": len(self._queue),
                    },
                )
            self._up = up
        self.metrics.up.set(1 if up else 0)

    def ensure_ready(self) -> None:
        """Migrate on first use; :class:`StoreUnavailable` while the database is down."""
        if self.ready:
            return
        if self.store is None:
            raise StoreUnavailable("outcome storage has not started")
        with self._ready_lock:
            if self.ready:
                return
            try:
                rev = self.store.migrate()
            except StoreUnavailable as exc:
                self._mark(False, exc, "migrate")
                raise
            self.ready = True
            self._mark(True)
            log.info("outcome store schema ready", extra={"revision": rev})

    # ---------------------------------------------------------- the answered-request subscriber
    def on_served(self, served: Served) -> dict[str, str | None]:
        """A subscriber of answered requests (request thread): queue the record and return
        the response's ``outcome_id`` (``None`` when the queue is full)."""
        trace = served.request_id or None
        rid = trace if trace and _HEX32.match(trace) and not client_chose_id.get() else uuid.uuid4().hex
        job = _Job(
            rid,
            utcnow(),
            served,
            served.response["grasps"],
            _served_crops(served.result),
            self.settings.store_clouds,
        )
        with self._cv:
            accepted = len(self._queue) < self.settings.outcomes_queue
            if accepted:
                self._queue.append(job)
                self._pending.add(rid)
                self._cv.notify()
        if accepted:
            self.metrics.queue.inc()
        else:
            self.metrics.records.labels("dropped").inc()
            log.warning(
                "outcome record queue full: this request cannot be reported on",
                extra={"queued": len(self._queue)},
            )
        return {"outcome_id": rid if accepted else None}

    def _to_record(self, job: _Job) -> ServedRecord:
        served = job.served
        options = _request_options(served)
        n_points = served.n_points if job.crops is None else int(job.crops.shape[1])
        grasps = [
            ServedGrasp(
                grasp_id=int(g["id"]),
                type=g["type"],
                type_index=int(g["type_index"]),
                probability=float(g["probability"]),
                probabilities=dict(g["probabilities"]),
                pose=_compact_pose(g),
                crop=job.crops[i].tobytes() if job.crops is not None else None,
                crop_points=n_points,
            )
            for i, g in enumerate(job.grasps)
        ]
        clouds, n_cloud = None, 0
        if job.store_clouds:
            clouds, n_cloud = _clouds_npz(served.arrays, options["clouds"]), int(sum(map(len, served.arrays)))
        spec = served.spec
        return ServedRecord(
            id=job.id,
            created_at=job.created_at,
            trace_id=served.request_id or None,
            model_name=served.model["name"],
            model_version=served.model["version"],
            model_hash=self.model_hash,
            gripper_name=spec.name,
            gripper_hash=spec.hash,
            type_names=list(spec.type_names),
            options=options,
            grasps=grasps,
            clouds=clouds,
            cloud_points=n_cloud,
        )

    # -------------------------------------------------------------------- writer thread
    def _run(self) -> None:
        backoff = 0.2
        while True:
            with self._cv:
                while not self._queue and not self._stop and time.monotonic() < self._next_prune:
                    self._cv.wait(max(0.01, self._next_prune - time.monotonic()))
                if self._stop and (not self._queue or not self.ready):
                    return
                batch = [self._queue[i] for i in range(min(BATCH, len(self._queue)))]
            try:
                self.ensure_ready()
                if time.monotonic() >= self._next_prune:
                    self._prune()
                if batch:
                    self._write(batch)
                backoff = 0.2
            except StoreUnavailable as exc:
                self._mark(False, exc, "write")
                with self._cv:
                    if self._stop:
                        return
                    self._cv.wait(backoff)
                backoff = min(5.0, backoff * 2)
            except Exception:
                log.exception("outcome writer failed; dropping its batch")
                self.metrics.errors.labels("write").inc()
                self._done(batch, "dropped")

    def _write(self, batch: list[_Job]) -> None:
        records = []
        for job in batch:
            if job.record is None:
                job.record = self._to_record(job)
            records.append(job.record)
        try:
            self.store.record(records)
        except sa.exc.IntegrityError:
            # a batch whose commit reached the database before the connection broke: write
            # one by one, skipping what is already there
            for rec in records:
                if not self.store.has_request(rec.id):
                    self.store.record([rec])
        self._mark(True)
        self._done(batch, "stored")

    def _done(self, batch: list[_Job], result: str) -> None:
        with self._cv:
            for job in batch:
                if self._queue and self._queue[0] is job:
                    self._queue.popleft()
                self._pending.discard(job.id)
            self._cv.notify_all()
        self.metrics.queue.dec(len(batch))
        self.metrics.records.labels(result).inc(len(batch))

    def _prune(self) -> None:
        s = self.settings
        self._next_prune = time.monotonic() + s.outcomes_retention_interval_s
        if not (s.outcomes_retention_days or s.outcomes_retention_rows or s.outcomes_unreported_hours):
            return
        removed = self.store.prune(
            s.outcomes_retention_days, s.outcomes_retention_rows, s.outcomes_unreported_hours
        )
        if any(removed.values()):
            log.info("outcome retention", extra={"removed": removed})

    def flush(self, timeout: float = 5.0) -> bool:
        """Wait until everything queued so far is written (False on timeout)."""
        deadline = time.monotonic() + timeout
        with self._cv:
            while self._queue:
                left = deadline - time.monotonic()
                if left <= 0:
                    return False
                self._cv.wait(left)
        return True

    # -------------------------------------------------------------------------- reports
    async def report(self, request_id: str, entries: list[dict]) -> ReportResult:
        """Commit outcomes before answering, the database work in :meth:`call`'s pool. A
        request still in this worker's queue is written first; one served by another worker
        moments ago gets a short grace, awaited without holding a thread."""
        result = await self.call(self._report_here, request_id, entries)
        if result is None:
            await asyncio.sleep(GRACE_S)
            result = await self.call(self.store.report, request_id, entries)
        self._count(result)
        return result

    def _report_here(self, request_id: str, entries: list[dict]) -> ReportResult | None:
        """The report, if this worker's store knows the request (after writing it out of this
        worker's queue); ``None`` for a request this worker has not served."""
        self.ensure_ready()
        try:
            return self.store.report(request_id, entries)
        except NotFound:
            if request_id not in self._pending:
                return None
        if not self.flush(self.settings.outcomes_db_timeout_s):
            raise StoreUnavailable("the served request is still waiting for the database") from None
        return self.store.report(request_id, entries)

    def served(self, request_id: str) -> dict | None:
        """What was served and reported for one request (written out of the queue first)."""
        self.ensure_ready()
        if request_id in self._pending:
            self.flush(self.settings.outcomes_db_timeout_s)
        return self.store.served(request_id)

    def _count(self, result: ReportResult) -> None:
        for o in result.outcomes:
            if o["new"]:
                label = "success" if o["success"] else "failure"
                self.metrics.outcomes.labels(o["type"], label).inc()
                self.metrics.predicted.labels(o["type"], label).observe(o["probability"])


def _served_crops(result: Any) -> np.ndarray | None:
    """The returned grasps' crops (float16), or ``None`` when one of them has no crop."""
    prop = result.proposal
    if not result.grasps:
        return None
    want = np.fromiter((g.candidate_index for g in result.grasps), np.int64, len(result.grasps))
    rows = np.searchsorted(prop.crop_index, want)
    if (rows < len(prop.crop_index)).all() and (
        prop.crop_index[np.minimum(rows, len(prop.crop_index) - 1)] == want
    ).all():
        return prop.crops[rows].astype(np.float16)
    return None


def _request_options(served: Served) -> dict[str, Any]:
    """The request's options as stored: clouds by pose, frame and size, targets by extent."""
    req = served.request
    options = req.model_dump(mode="json", exclude={"clouds", "target"})
    options["clouds"] = [
        {
            "camera_pose": c.camera_pose
            if c.camera_pose is None or isinstance(c.camera_pose, list)
            else c.camera_pose.model_dump(),
            "frame_id": c.frame_id,
            "points": len(a),
        }
        for c, a in zip(req.clouds, served.arrays, strict=False)
    ]
    if req.target is None:
        options["target"] = None
    elif req.target.box is not None:
        options["target"] = {"box": req.target.box.model_dump()}
    else:
        options["target"] = {"mask_points": [int(sum(m)) for m in req.target.mask]}
    return options


def _clouds_npz(arrays: list[np.ndarray], clouds: list[dict]) -> bytes:
    """The request's clouds and camera poses as one compressed npz (``points_i``, ``camera_pose_i``)."""
    named = {f"points_{i}": np.asarray(a, np.float32) for i, a in enumerate(arrays)}
    for i, c in enumerate(clouds):
        pose = c["camera_pose"]
        if pose is None:
            named[f"camera_pose_{i}"] = np.eye(4)
        else:
            named[f"camera_pose_{i}"] = np.asarray(pose) if isinstance(pose, list) else _pose_matrix(pose)
    buf = io.BytesIO()
    np.savez_compressed(buf, **named)
    return buf.getvalue()


def _compact_pose(grasp: dict) -> dict:
    """The grasp's geometry without the 4×4 matrices (they follow from position + quaternion)."""
    out = {k: grasp[k] for k in POSE_KEYS if k in grasp}
    for key in ("pose", "pregrasp"):
        if isinstance(out.get(key), dict):
            out[key] = {k: v for k, v in out[key].items() if k != "matrix"}
    return out


def _pose_matrix(pose: dict) -> np.ndarray:
    m = np.eye(4)
    m[:3, :3] = Rotation.from_quat(pose["quaternion"]).as_matrix()
    m[:3, 3] = pose["position"]
    return m
