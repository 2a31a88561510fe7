"""The last N answered ``POST /grasps`` requests, in memory, for the page's "recent" list.

Why in memory and bounded twice (count and points per request): the buffer exists so a
person can look at what the service just did, not to keep data. It holds at most
``capacity`` requests of at most ``max_points`` points each (the preprocessed world-frame
scene, downsampled at random with a fixed seed), ≈ 13 bytes a point: 20 × 20 000 points is
about 5 MB. It lives in one worker process: with ``MULTIGRASP_WORKERS > 1`` each worker
keeps (and shows) the requests it answered. Where outcome storage is on, the outcome store
is the durable record; this buffer is for display.
"""

from __future__ import annotations

import base64
import datetime as dt
import threading
from collections import deque
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

if TYPE_CHECKING:
    from multigrasp.service.engine import Served


@dataclass(frozen=True)
class RecentEntry:
    """One answered request: what the response said plus a display-sized cloud."""

    request_id: str
    outcome_id: str | None
    received_at: str
    response: dict[str, Any]  # the response's fields except the grasps (timings filled in later)
    grasps: list[dict[str, Any]]
    options: dict[str, Any]
    points: np.ndarray  # m×3 float32, world frame, after preprocessing
    camera: np.ndarray  # m uint8: which camera saw each point
    camera_positions: list[list[float]]
    points_total: int  # points in the preprocessed scene before display downsampling

    def summary(self) -> dict[str, Any]:
        r = self.response
        return {
            "request_id": self.request_id,
            "outcome_id": self.outcome_id,
            "received_at": self.received_at,
            "model": r.get("model"),
            "frame_id": r.get("frame_id"),
            "rounds": r.get("rounds"),
            "num_candidates": r.get("num_candidates"),
            "counts": dict(r.get("counts", {})),
            "timings_ms": dict(r.get("timings_ms", {})),  # a copy: handle() adds decode/serialise
            "warnings": list(r.get("warnings", [])),
            "checks": dict(r.get("checks", {})),
            "options": self.options,
            "grasps": self.grasps,
            "cloud": {"points": len(self.points), "points_total": self.points_total},
        }

    def detail(self) -> dict[str, Any]:
        """The summary plus the cloud: little-endian float32 xyz and uint8 camera index, base64."""
        out = self.summary()
        out["cloud"] |= {
            "points_b64": base64.b64encode(np.ascontiguousarray(self.points, "<f4").tobytes()).decode(),
            "camera_b64": base64.b64encode(self.camera.tobytes()).decode(),
            "camera_positions": self.camera_positions,
            "table_plane": (self.response.get("checks") or {}).get("table_plane"),
        }
        return out


class RecentRequests:
    """A thread-safe ring buffer of :class:`RecentEntry`, newest first when read."""

    def __init__(self, capacity: int, max_points: int, seed: int = 0):
        self.capacity = capacity
        self.max_points = max_points
        self.seed = seed
        self._entries: deque[RecentEntry] = deque(maxlen=capacity)
        self._lock = threading.Lock()

    def __len__(self) -> int:
        return len(self._entries)

    def record(self, served: Served) -> None:
        """A subscriber of answered requests (request thread): keep this answer for display.
        Runs after the outcome store's, so ``served.response`` carries its ``outcome_id``."""
        request, out = served.request, served.response
        scene = served.result.proposal.scene
        pts = np.asarray(scene.points)
        cam = np.asarray(scene.camera_index)
        total = len(pts)
        if total > self.max_points:
            keep = np.sort(np.random.default_rng(self.seed).choice(total, self.max_points, replace=False))
            pts, cam = pts[keep], cam[keep]
        options = request.model_dump(mode="json", exclude={"clouds", "target", "obstacles"})
        options["clouds"] = len(request.clouds)
        entry = RecentEntry(
            request_id=served.request_id or "",
            outcome_id=out.get("outcome_id"),
            received_at=dt.datetime.now(dt.UTC).isoformat(timespec="milliseconds"),
            response={k: v for k, v in out.items() if k != "grasps"},
            grasps=out["grasps"],
            options=options,
            points=pts.astype(np.float32),
            camera=np.clip(cam, 0, 255).astype(np.uint8),
            camera_positions=np.asarray(scene.camera_positions, float).reshape(-1, 3).tolist(),
            points_total=int(total),
        )
        with self._lock:
            self._entries.append(entry)

    def latest(self, limit: int | None = None) -> list[RecentEntry]:
        with self._lock:
            entries = list(self._entries)
        entries.reverse()
        return entries if limit is None else entries[:limit]

    def get(self, request_id: str) -> RecentEntry | None:
        with self._lock:
            return next((e for e in reversed(self._entries) if e.request_id == request_id), None)
