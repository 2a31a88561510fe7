"""``GET /stats``: the health numbers of ``/metrics`` as a small JSON object for the page.

Why parse our own Prometheus exposition instead of reading the metric objects: it is the
*same* text ``/metrics`` serves (summed over worker processes in multiprocess mode), so the
page and a Prometheus scrape can never disagree. Rates and the p50/p95 latency are taken
over a sliding window from snapshots kept between calls (the first call, with no earlier
snapshot, reports them over the process's life), with the quantile interpolated inside the
histogram bucket exactly as PromQL's ``histogram_quantile`` does.
"""

from __future__ import annotations

import math
import threading
import time
from collections import deque
from dataclasses import dataclass, field
from typing import Any

from prometheus_client.parser import text_string_to_metric_families

P = "multigrasp_"
GRASPS_ROUTE = "/grasps"


@dataclass
class Snapshot:
    """The counters the panel needs, at one moment."""

    t: float
    requests: dict[tuple[str, str], float] = field(default_factory=dict)  # (route, status) -> count
    buckets: dict[float, float] = field(default_factory=dict)  # le -> cumulative count, /grasps latency
    gauges: dict[str, float] = field(default_factory=dict)
    rejected: dict[str, float] = field(default_factory=dict)
    grasps_returned: dict[str, float] = field(default_factory=dict)
    model: dict[str, Any] = field(default_factory=dict)
    outcomes: dict[str, dict[str, float]] = field(default_factory=dict)  # type -> {success, failure}


def parse(text: str, t: float) -> Snapshot:
    """A :class:`Snapshot` of the exposition ``text`` (the body of ``/metrics``)."""
    snap = Snapshot(t)
    for family in text_string_to_metric_families(text):
        for s in family.samples:
            name, labels, value = s.name, s.labels, float(s.value)
            if name == f"{P}http_requests_total":
                key = (labels.get("route", ""), labels.get("status", ""))
                snap.requests[key] = snap.requests.get(key, 0.0) + value
            elif name == f"{P}http_request_duration_seconds_bucket" and labels.get("route") == GRASPS_ROUTE:
                le = float(labels["le"])
                snap.buckets[le] = snap.buckets.get(le, 0.0) + value
            elif name in (f"{P}queue_depth", f"{P}http_requests_in_flight", f"{P}model_ready"):
                snap.gauges[name.removeprefix(P)] = value
            elif name == f"{P}rejected_requests_total":
                snap.rejected[labels.get("reason", "")] = value
            elif name == f"{P}grasps_returned_total":
                snap.grasps_returned[labels.get("type", "")] = value
            elif name == f"{P}model_info" and value > 0:
                snap.model = {
                    "name": labels.get("name"),
                    "version": labels.get("version"),
                    "config": labels.get("config"),
                    "gripper": labels.get("gripper"),
                    "types": [t for t in labels.get("types", "").split(",") if t],
                }
            elif name == f"{P}grasp_outcomes_total":
                per = snap.outcomes.setdefault(labels.get("type", ""), {})
                per[labels.get("result", "")] = per.get(labels.get("result", ""), 0.0) + value
    return snap


def histogram_quantile(q: float, buckets: dict[float, float]) -> float | None:
    """PromQL's ``histogram_quantile`` on cumulative buckets ``le -> count`` (None: no data)."""
    items = sorted(buckets.items())
    if not items or items[-1][1] <= 0:
        return None
    total = items[-1][1]
    rank = q * total
    prev_le, prev_count = 0.0, 0.0
    for le, count in items:
        if count >= rank:
            if math.isinf(le):  # the +Inf bucket: the highest finite bound is the answer
                return prev_le
            if count == prev_count:
                return le
            return prev_le + (le - prev_le) * (rank - prev_count) / (count - prev_count)
        prev_le, prev_count = le, count
    return prev_le


def _status_classes(requests: dict[tuple[str, str], float], route: str | None = None) -> dict[str, float]:
    out = {"2xx": 0.0, "3xx": 0.0, "4xx": 0.0, "5xx": 0.0}
    for (r, status), n in requests.items():
        if route is not None and r != route:
            continue
        key = f"{status[:1]}xx"
        if key in out:
            out[key] += n
    return out


def _diff(now: dict, then: dict) -> dict:
    return {k: max(0.0, v - then.get(k, 0.0)) for k, v in now.items()}


class StatsTracker:
    """Keeps a few snapshots so each call can report rates over the last ``window_s``."""

    def __init__(self, window_s: float = 60.0, started: float | None = None):
        self.window_s = window_s
        self.started = time.monotonic() if started is None else started
        self._snaps: deque[Snapshot] = deque()
        self._lock = threading.Lock()

    def summary(self, text: str, now: float | None = None) -> dict[str, Any]:
        now = time.monotonic() if now is None else now
        snap = parse(text, now)
        with self._lock:
            # reference: the newest snapshot at least one window old, else the oldest kept
            older = [s for s in self._snaps if now - s.t >= self.window_s]
            ref = older[-1] if older else (self._snaps[0] if self._snaps else None)
            if not self._snaps or now - self._snaps[-1].t >= 1.0:
                self._snaps.append(snap)
            while len(self._snaps) > 1 and now - self._snaps[1].t >= self.window_s:
                self._snaps.popleft()  # keep one snapshot older than the window, no more
        if ref is None:  # first call: everything since the process started
            ref = Snapshot(self.started)
        span = max(now - ref.t, 1e-9)
        win_requests = _diff(snap.requests, ref.requests)
        win_buckets = _diff(snap.buckets, ref.buckets)
        over = "window" if win_buckets and max(win_buckets.values()) > 0 else "lifetime"
        lat = win_buckets if over == "window" else snap.buckets

        def ms(q: float) -> float | None:
            v = histogram_quantile(q, lat)
            return None if v is None else round(v * 1000, 3)

        grasps_total = _status_classes(snap.requests, GRASPS_ROUTE)
        grasps_window = _status_classes(win_requests, GRASPS_ROUTE)
        all_total = _status_classes(snap.requests)
        all_window = _status_classes(win_requests)
        return {
            "uptime_s": round(now - self.started, 3),
            "window_s": round(span, 3),
            "model": snap.model or None,
            "model_ready": bool(snap.gauges.get("model_ready", 0.0)),
            "queue_depth": snap.gauges.get("queue_depth", 0.0),
            "in_flight": snap.gauges.get("http_requests_in_flight", 0.0),
            "grasps": {  # POST /grasps only
                "total": sum(grasps_total.values()),
                "by_class": grasps_total,
                "window": grasps_window,
                "rate_per_s": round(sum(grasps_window.values()) / span, 4),
                "latency_ms": {
                    "p50": ms(0.5),
                    "p95": ms(0.95),
                    "count": max(lat.values()) if lat else 0.0,
                    "over": over,
                },
            },
            "requests": {  # every route, this page's own polling included
                "total": sum(all_total.values()),
                "by_class": all_total,
                "window": all_window,
                "rate_per_s": round(sum(all_window.values()) / span, 4),
            },
            "rejected": snap.rejected,
            "grasps_returned": snap.grasps_returned,
            "outcomes": snap.outcomes,
        }
