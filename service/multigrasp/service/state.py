"""One worker process's state: the engine (model + scorer thread) and the admission counters.

Why apart from the app: the lifespan loads the engine in a worker thread while the app
already answers ``/healthz``; routes read the state through :mod:`.deps`.
"""

from __future__ import annotations

import asyncio
import logging
import threading
import time
from concurrent.futures import ThreadPoolExecutor

from multigrasp.service.engine import Engine, Subscriber
from multigrasp.service.metrics import Metrics
from multigrasp.service.settings import Settings

log = logging.getLogger("multigrasp.service")


class ServiceState:
    """The model, the scorer thread and the admission counters of one worker process."""

    def __init__(self, settings: Settings, metrics: Metrics, subscribers: tuple[Subscriber, ...] = ()):
        self.settings = settings
        self.metrics = metrics
        self.subscribers = subscribers  # handed to the engine: see Engine._publish
        self.engine: Engine | None = None  # once loaded
        self.ready = threading.Event()
        self.load_error: str | None = None
        self.admitted = 0
        self.slots = asyncio.Semaphore(settings.concurrency)
        self.executor = ThreadPoolExecutor(settings.concurrency, thread_name_prefix="multigrasp-request")

    def load(self) -> None:
        """Load the gripper spec and the model, start the scorer, warm up (worker thread)."""
        t0 = time.perf_counter()
        try:
            engine = Engine.load(self.settings, self.metrics, self.subscribers)
            log.info(
                "model loaded",
                extra={
                    "model_path": str(self.settings.model_path),
                    "load_s": round(time.perf_counter() - t0, 2),
                },
            )
            if self.settings.warmup:
                t1 = time.perf_counter()
                engine.warmup()
                log.info("warm-up done", extra={"warmup_s": round(time.perf_counter() - t1, 2)})
        except Exception as exc:  # noqa: BLE001
            self.load_error = f"cannot load model {str(self.settings.model_path)!r}: {exc}"
            log.error(
                "model load failed", extra={"model_path": str(self.settings.model_path), "error": str(exc)}
            )
            return
        self.engine = engine
        card = engine.model_ref
        self.metrics.model_info.labels(
            card["name"],
            card["version"],
            engine.config_name,
            engine.spec.name,
            ",".join(engine.spec.type_names),
        ).set(1)
        self.metrics.model_ready.set(1)
        self.ready.set()
        log.info(
            "model ready",
            extra={
                "model": card["name"],
                "version": card["version"],
                "ready_s": round(time.perf_counter() - t0, 2),
            },
        )

    def close(self) -> None:
        self.executor.shutdown(wait=True)
        if self.engine is not None:
            self.engine.close()
