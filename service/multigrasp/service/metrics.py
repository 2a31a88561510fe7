"""Prometheus metrics of the service (prometheus-client, Prometheus naming conventions).

Why one object per app with its own registry: tests (and a process embedding two apps) can
create several apps without "duplicated timeseries" errors. With several worker processes
(``MULTIGRASP_WORKERS > 1``) ``multigrasp serve`` sets ``PROMETHEUS_MULTIPROC_DIR`` before
anything imports prometheus-client; every worker then writes its samples to that directory
and ``/metrics`` on any worker reports the sum over all of them, so a scrape that lands on
one worker still sees the whole service.

Exported series (all prefixed ``multigrasp_``):

=====================================  ==========  =================================================
name                                   type        labels / meaning
=====================================  ==========  =================================================
http_requests_total                    counter     route, method, status
http_request_duration_seconds          histogram   route — whole request, body read to response
http_requests_in_flight                gauge       requests being decoded, queued or processed
queue_depth                            gauge       admitted requests waiting for a processing slot
rejected_requests_total                counter     reason (overload, auth, too_large)
stage_duration_seconds                 histogram   stage: preprocess, gen, filters, encode, score
points                                 histogram   stage: points_in, after_preprocess
candidates                             histogram   stage: generated, after_collision,
                                                   after_point_count, after_scene, scored
detection_rounds                       histogram   rounds per request (1 + retries used)
grasps_returned_total                  counter     type — grasps sent back, by grasp type
batch_size_candidates                  histogram   candidates per model call (micro-batch)
batch_requests                         histogram   requests merged into one model call
model_info                             gauge       name, version, config, gripper, types = 1
model_ready                            gauge       1 once the model is loaded and warmed up
=====================================  ==========  =================================================
"""

from __future__ import annotations

import os
from collections.abc import Mapping

from prometheus_client import (
    CONTENT_TYPE_LATEST,
    CollectorRegistry,
    Counter,
    Gauge,
    Histogram,
    generate_latest,
)

PREFIX = "multigrasp"
STAGES = ("preprocess", "gen", "filters", "encode", "score")
LATENCY_BUCKETS = (0.005, 0.01, 0.025, 0.05, 0.075, 0.1, 0.15, 0.2, 0.3, 0.5, 0.75, 1.0, 2.0, 5.0, 10.0, 30.0)
STAGE_BUCKETS = (0.001, 0.0025, 0.005, 0.01, 0.02, 0.035, 0.05, 0.075, 0.1, 0.15, 0.25, 0.5, 1.0, 2.5, 10.0)
COUNT_BUCKETS = (0, 1, 5, 10, 25, 50, 100, 200, 400, 800, 1600, 3200, 6400)
POINT_BUCKETS = (0, 1e3, 5e3, 1e4, 2.5e4, 5e4, 1e5, 2e5, 4e5, 8e5, 1.6e6)
BATCH_BUCKETS = (1, 10, 50, 100, 200, 400, 800, 1200, 1600, 2048, 4096)


def multiprocess_dir() -> str | None:
    return os.environ.get("PROMETHEUS_MULTIPROC_DIR") or None


class Metrics:
    """All the service's metric objects, registered on one registry."""

    def __init__(self, registry: CollectorRegistry | None = None):
        self.registry = registry or CollectorRegistry(auto_describe=True)
        r = self.registry
        self.requests = Counter(
            f"{PREFIX}_http_requests_total",
            "HTTP requests answered",
            ["route", "method", "status"],
            registry=r,
        )
        self.latency = Histogram(
            f"{PREFIX}_http_request_duration_seconds",
            "HTTP request latency",
            ["route"],
            buckets=LATENCY_BUCKETS,
            registry=r,
        )
        self.in_flight = Gauge(
            f"{PREFIX}_http_requests_in_flight",
            "requests in progress",
            registry=r,
            multiprocess_mode="livesum",
        )
        self.queue_depth = Gauge(
            f"{PREFIX}_queue_depth",
            "admitted requests waiting for a processing slot",
            registry=r,
            multiprocess_mode="livesum",
        )
        self.rejected = Counter(
            f"{PREFIX}_rejected_requests_total", "requests refused before processing", ["reason"], registry=r
        )
        self.stage = Histogram(
            f"{PREFIX}_stage_duration_seconds",
            "time per pipeline stage and request",
            ["stage"],
            buckets=STAGE_BUCKETS,
            registry=r,
        )
        self.points = Histogram(
            f"{PREFIX}_points", "points per request by stage", ["stage"], buckets=POINT_BUCKETS, registry=r
        )
        self.candidates = Histogram(
            f"{PREFIX}_candidates",
            "candidate funnel: candidates per request surviving each stage",
            ["stage"],
            buckets=COUNT_BUCKETS,
            registry=r,
        )
        self.rounds = Histogram(
            f"{PREFIX}_detection_rounds", "detection rounds per request", buckets=(1, 2, 3, 4, 6), registry=r
        )
        self.grasps = Counter(
            f"{PREFIX}_grasps_returned_total", "grasps returned, by type", ["type"], registry=r
        )
        self.batch_size = Histogram(
            f"{PREFIX}_batch_size_candidates", "candidates per model call", buckets=BATCH_BUCKETS, registry=r
        )
        self.batch_requests = Histogram(
            f"{PREFIX}_batch_requests",
            "requests merged into one model call",
            buckets=(1, 2, 3, 4, 6, 8, 16),
            registry=r,
        )
        self.model_info = Gauge(
            f"{PREFIX}_model_info",
            "the loaded model (value 1)",
            ["name", "version", "config", "gripper", "types"],
            registry=r,
            multiprocess_mode="livemax",
        )
        self.model_ready = Gauge(
            f"{PREFIX}_model_ready",
            "1 once the model is loaded and warmed up",
            registry=r,
            multiprocess_mode="livemin",
        )

    def observe_detection(
        self,
        timings_ms: Mapping[str, float],
        counts: Mapping[str, int],
        rounds: int,
        grasp_types: list[str],
    ) -> None:
        """Record one finished detection: stage times, the funnel, and what was returned."""
        for stage in STAGES:
            if stage in timings_ms:
                self.stage.labels(stage).observe(timings_ms[stage] / 1000.0)
        for key in ("points_in", "after_preprocess"):
            if key in counts:
                self.points.labels(key).observe(counts[key])
        for key in (
            "generated",
            "after_collision",
            "after_point_count",
            "after_scene",
            "after_types",
            "scored",
        ):
            if key in counts:
                self.candidates.labels(key).observe(counts[key])
        self.rounds.observe(rounds)
        for name in grasp_types:
            self.grasps.labels(name).inc()

    def exposition(self) -> tuple[bytes, str]:
        """(body, content type) of a scrape; sums over worker processes in multiprocess mode."""
        if multiprocess_dir():
            from prometheus_client import multiprocess

            registry = CollectorRegistry()
            multiprocess.MultiProcessCollector(registry)
            return generate_latest(registry), CONTENT_TYPE_LATEST
        return generate_latest(self.registry), CONTENT_TYPE_LATEST
