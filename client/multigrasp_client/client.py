"""HTTP clients for the multigrasp service: :class:`GraspClient` and :class:`AsyncGraspClient`.

Why multipart ``.npy`` as the wire format: it needs nothing beyond numpy (``np.save`` is a
header plus a memcpy, and so is ``np.load`` on the server), it is 3–4× smaller than JSON
numbers, and it keeps the caller's dtype exactly. ``encoding="json"`` sends nested lists
instead (for debugging with a proxy that shows bodies).

Retries: connection errors, a connection dropped mid-request (a worker restarted) and 503
(overload, model still loading) are retried with exponential backoff, honouring the server's
``Retry-After``. A grasp request is idempotent (same seed, same grasps), so this is safe. 4xx
answers raise at once: retrying a wrong request cannot help.
"""

from __future__ import annotations

import asyncio
import base64
import io
import json
import time
from collections.abc import Mapping, Sequence
from typing import Any, Self
from urllib.parse import quote

import httpx
import numpy as np

from multigrasp_client.errors import (
    ConnectionFailed,
    GraspServiceError,
    InvalidRequest,
    ServerError,
    ServiceUnavailable,
    Unauthorized,
)
from multigrasp_client.inputs import DepthImage, PointCloud2, as_input
from multigrasp_client.types import GraspResult

# ``table=NO_TABLE`` (or False, or "none"): there is no table, keep every point (JSON null).
# ``table=None`` means "not given": the server's default, ``"auto"``.
NO_TABLE = "none"

# Failures where the request was not processed (or a worker died while processing it).
RETRY_EXCEPTIONS = (
    httpx.ConnectError,
    httpx.ConnectTimeout,
    httpx.RemoteProtocolError,
    httpx.ReadError,
    httpx.WriteError,
    httpx.PoolTimeout,
)


# ------------------------------------------------------------------------------ request body
def _pose_json(pose: Any) -> Any:
    """4×4 array → nested lists; (position, quaternion) or dict → {position, quaternion}."""
    if isinstance(pose, Mapping):
        return {
            "position": [float(v) for v in pose["position"]],
            "quaternion": [float(v) for v in pose["quaternion"]],
        }
    if isinstance(pose, (tuple, list)) and len(pose) == 2:
        return {"position": [float(v) for v in pose[0]], "quaternion": [float(v) for v in pose[1]]}
    arr = np.asarray(pose, dtype=np.float64)
    if arr.shape == (7,):
        return {"position": arr[:3].tolist(), "quaternion": arr[3:].tolist()}
    if arr.shape != (4, 4):
        raise ValueError(
            f"camera pose: give a 4×4 camera→world matrix or (position, quaternion xyzw), got {arr.shape}"
        )
    return arr.tolist()


def _box_json(box: Any) -> Any:
    if box is None or isinstance(box, Mapping):
        return box
    arr = np.asarray(box, dtype=np.float64)
    if arr.shape != (2, 3):
        raise ValueError("a box is (min xyz, max xyz)")
    return {"min": arr[0].tolist(), "max": arr[1].tolist()}


def _failure_json(item: Any, i: int) -> dict[str, Any]:
    """A failed grasp → ``{"pose", "type"}``: a :class:`Grasp` from an earlier result, a
    ``{"pose", "type"}`` mapping, or a ``(pose, type)`` pair (pose: 4×4 palm pose or (position,
    quaternion xyzw))."""
    if hasattr(item, "matrix") and hasattr(item, "type"):  # a Grasp the service returned
        pose, kind = item.matrix, item.type
    elif isinstance(item, Mapping):
        if "pose" not in item or "type" not in item:
            raise ValueError(
                f"failed_grasps[{i}]: give {{'pose': ..., 'type': ...}}, a Grasp or (pose, type)"
            )
        pose, kind = item["pose"], item["type"]
    elif isinstance(item, (tuple, list)) and len(item) == 2 and isinstance(item[1], str):
        pose, kind = item
    else:
        raise ValueError(
            f"failed_grasps[{i}]: give a Grasp, {{'pose': ..., 'type': ...}} or (pose, type name)"
        )
    try:
        return {"pose": _pose_json(pose), "type": str(kind)}
    except (ValueError, TypeError, KeyError) as exc:
        raise ValueError(
            f"failed_grasps[{i}].pose: give the grasp's 4×4 palm pose or (position, quaternion xyzw)"
        ) from exc


def _table_json(table: Any) -> dict[str, Any]:
    """``{"table": …}`` for :func:`build_options`' ``table`` argument ({} when None)."""
    if table is False or (isinstance(table, str) and table.lower() == "none"):
        return {"table": None}  # JSON null: keep every point
    if table is None:
        return {}
    if isinstance(table, (str, Mapping)):
        return {"table": table}
    a, b, c, d = (float(v) for v in table)
    return {"table": {"a": a, "b": b, "c": c, "d": d}}


def _target_json(target_box: Any, target_mask: Sequence[np.ndarray] | None) -> dict[str, Any]:
    if target_box is not None and target_mask is not None:
        raise ValueError("give target_box or target_mask, not both")
    if target_box is not None:
        return {"target": {"box": _box_json(target_box)}}
    if target_mask is not None:
        return {"target": {"mask": [np.asarray(m, dtype=bool).tolist() for m in target_mask]}}
    return {}


def _history_json(
    failed_grasps: Sequence[Any] | None,
    radius: float | None,
    angle_deg: float | None,
    factor: float | None,
) -> dict[str, Any]:
    history: dict[str, Any] = {}
    if failed_grasps:
        history["failures"] = [_failure_json(g, i) for i, g in enumerate(failed_grasps)]
    for name, value in (("radius", radius), ("angle_deg", angle_deg), ("factor", factor)):
        if value is not None:
            history[name] = float(value)
    return history


def build_options(
    *,
    workspace: Any = None,
    table: Any = None,
    target_box: Any = None,
    target_mask: Sequence[np.ndarray] | None = None,
    num_candidates: int | None = None,
    grasp_types: Sequence[str] | None = None,
    top_k: int | None = None,
    min_probability: float | None = None,
    max_retries: int | None = None,
    seed: int | None = None,
    voxel_size: float | None = None,
    auto_workspace: bool | None = None,
    max_scored: int | None = None,
    obstacles: Sequence[Mapping[str, Any]] | None = None,
    failed_grasps: Sequence[Any] | None = None,
    history_radius: float | None = None,
    history_angle_deg: float | None = None,
    history_factor: float | None = None,
    segments: bool | Mapping[str, Any] | None = None,
    ranking: str | None = None,
    distinct_radius: float | None = None,
    distinct_angle_deg: float | None = None,
    approach: Any = None,
    tool_frame: Any = None,
) -> dict[str, Any]:
    """The request's option fields from Pythonic arguments (boxes as (min, max) pairs, the
    table as ``"auto"``, (a, b, c, d), or ``False`` / ``"none"`` / :data:`NO_TABLE` for "there is
    no table"); options left as None take the server's defaults (the table's is ``"auto"``).
    ``auto_workspace``: False grasps anywhere; the server's default (True) grasps only over the
    table's extent when no ``workspace`` is given. ``max_scored``: the scoring budget, at most
    this many candidate crops scored per round (a spread of the feasible ones over the scene;
    server default 64); 0 scores every feasible candidate.

    ``failed_grasps``: recent attempts that failed — :class:`Grasp` objects from earlier results,
    ``{"pose", "type"}`` mappings or ``(pose, type)`` pairs, world frame — so the service
    down-weights the same grasp (``history_radius`` m, ``history_angle_deg``, ``history_factor``;
    server defaults 0.02, 20, 0.5). ``segments``: True (or ``{"eps", "min_points"}``) rejects
    grasps whose closing volume holds two objects (off by default).

    ``ranking``: ``"distinct"`` (the server's default: the best type of each pose, and no two
    poses within ``distinct_radius`` m and ``distinct_angle_deg`` of each other; defaults 0.02
    and 20) or ``"per_type"`` (every feasible (pose, type) pair). ``approach``: only approaches
    within a cone, as ``(direction, max_angle_deg)`` or ``{"direction", "max_angle_deg"}``
    (world frame; ``((0, 0, -1), 30)`` is top-down within 30°). ``tool_frame``: the robot's TCP
    in the palm frame (4×4 palm→tool, or (position, quaternion xyzw)), so each grasp's
    ``tool_matrix`` is the pose to command the arm to."""
    out: dict[str, Any] = {}
    if workspace is not None:
        out["workspace"] = _box_json(workspace)
    out.update(_table_json(table))
    out.update(_target_json(target_box, target_mask))
    for name, value in (
        ("num_candidates", num_candidates),
        ("top_k", top_k),
        ("min_probability", min_probability),
        ("max_retries", max_retries),
        ("seed", seed),
        ("voxel_size", voxel_size),
        ("auto_workspace", auto_workspace),
        ("max_scored", max_scored),
    ):
        if value is not None:
            out[name] = value
    if grasp_types is not None:
        out["grasp_types"] = list(grasp_types)
    if obstacles:
        out["obstacles"] = [dict(o) for o in obstacles]
    history = _history_json(failed_grasps, history_radius, history_angle_deg, history_factor)
    if history:
        out["history"] = history
    if segments is not None:
        out["segments"] = dict(segments) if isinstance(segments, Mapping) else bool(segments)
    out.update(_ranking_json(ranking, distinct_radius, distinct_angle_deg, approach, tool_frame))
    return out


def _ranking_json(
    ranking: str | None, radius: float | None, angle_deg: float | None, approach: Any, tool_frame: Any
) -> dict[str, Any]:
    """The ranking and robot options of :func:`build_options` as request fields."""
    out: dict[str, Any] = {}
    if ranking is not None:
        if ranking not in ("distinct", "per_type"):
            raise ValueError(f"ranking must be 'distinct' or 'per_type', not {ranking!r}")
        out["ranking"] = ranking
    suppression = {k: float(v) for k, v in (("radius", radius), ("angle_deg", angle_deg)) if v is not None}
    if suppression:
        out["suppression"] = suppression
    if approach is not None:
        if isinstance(approach, Mapping):
            out["approach"] = {
                k: (list(map(float, v)) if k == "direction" else v) for k, v in approach.items()
            }
        elif isinstance(approach, (tuple, list)) and len(approach) == 2 and np.ndim(approach[1]) == 0:
            out["approach"] = {
                "direction": [float(v) for v in approach[0]],
                "max_angle_deg": float(approach[1]),
            }
        else:
            raise ValueError(
                "approach: give (direction xyz, max_angle_deg) or {'direction', 'max_angle_deg'}"
            )
    if tool_frame is not None:
        try:
            out["tool_frame"] = _pose_json(tool_frame)
        except (ValueError, TypeError, KeyError) as exc:
            raise ValueError(
                "tool_frame: give a 4×4 palm→tool matrix or (position, quaternion xyzw)"
            ) from exc
    return out


def _as_cloud(cloud: Any, i: int) -> np.ndarray:
    arr = np.asarray(cloud)
    if arr.dtype not in (np.float32, np.float64):
        arr = arr.astype(np.float64)
    if arr.ndim == 3 and arr.shape[2] == 3:  # an organised H×W×3 cloud: its NaN holes travel too
        arr = arr.reshape(-1, 3)
    if arr.ndim != 2 or arr.shape[1] != 3:
        raise ValueError(f"clouds[{i}]: give an N×3 array of points in metres, got shape {arr.shape}")
    return np.ascontiguousarray(arr)


def _cloud_entry(item: Any, camera_pose: Any, frame_id: str | None) -> dict[str, Any]:
    """One ``clouds[i]`` object without its data (the encodings add it)."""
    entry: dict[str, Any] = {}
    if camera_pose is not None:
        entry["camera_pose"] = _pose_json(camera_pose)
    if frame_id is not None:
        entry["frame_id"] = frame_id
    if isinstance(item, DepthImage):
        entry.update(item.entry())
    elif isinstance(item, PointCloud2):
        entry["pointcloud2"] = item.layout()
    return entry


def _json_body(entries: list[dict[str, Any]], items: list[Any], options: Mapping[str, Any]) -> dict[str, Any]:
    """One JSON document: depth PNGs and PointCloud2 data as base64, points as lists."""
    for entry, item in zip(entries, items):
        if isinstance(item, DepthImage):
            entry["depth"] = {"data": base64.b64encode(item.file()[1]).decode()}
        elif isinstance(item, PointCloud2):
            entry["pointcloud2"]["data"] = base64.b64encode(item.data).decode()
        else:
            entry["points"] = item.tolist()
    body = json.dumps({"clouds": entries, **options}).encode()
    return {"content": body, "headers": {"Content-Type": "application/json"}}


def _multipart_body(
    entries: list[dict[str, Any]], items: list[Any], options: Mapping[str, Any]
) -> dict[str, Any]:
    """The request JSON as one part, then each cloud's data as a file part (.npy, PNG, bytes)."""
    files = [("request", ("request.json", json.dumps({"clouds": entries, **options}), "application/json"))]
    for i, item in enumerate(items):
        if isinstance(item, DepthImage):
            name, data, ctype = item.file()
            files.append(("depth", (f"depth_{i}{name[5:]}", data, ctype)))
        elif isinstance(item, PointCloud2):
            files.append(("pointcloud2", (f"cloud_{i}.bin", item.data, "application/octet-stream")))
        else:
            buf = io.BytesIO()
            np.save(buf, item, allow_pickle=False)
            files.append(("cloud", (f"cloud_{i}.npy", buf.getvalue(), "application/x-npy")))
    return {"files": files}


def encode_request(
    clouds: Sequence[Any],
    camera_poses: Sequence[Any] | None,
    options: Mapping[str, Any],
    encoding: str = "npy",
    frame_id: str | None = None,
) -> dict[str, Any]:
    """httpx keyword arguments (``content``/``files``/``data`` + headers) for ``POST /grasps``.

    Each cloud is an N×3 array, a :class:`DepthImage` or a :class:`PointCloud2` (or a
    PointCloud2-shaped message / dict). ``camera_poses`` None: no poses (camera frame only)."""
    if isinstance(clouds, (np.ndarray, DepthImage, PointCloud2)) and not (
        isinstance(clouds, np.ndarray) and clouds.ndim != 2
    ):
        clouds = [clouds]
    if camera_poses is not None and len(clouds) != len(camera_poses):
        raise ValueError(
            f"{len(clouds)} clouds but {len(camera_poses)} camera poses: give one pose per cloud"
        )
    items = [as_input(c) for c in clouds]
    items = [c if isinstance(c, (DepthImage, PointCloud2)) else _as_cloud(c, i) for i, c in enumerate(items)]
    entries = [
        _cloud_entry(item, None if camera_poses is None else camera_poses[i], frame_id)
        for i, item in enumerate(items)
    ]
    if encoding == "json":
        return _json_body(entries, items, options)
    if encoding == "npy":
        return _multipart_body(entries, items, options)
    raise ValueError("encoding must be 'npy' or 'json'")


# ------------------------------------------------------------------------------- responses
def _raise_for(response: httpx.Response) -> None:
    if response.status_code < 400:
        return
    rid = response.headers.get("x-request-id")
    try:
        err = response.json()["error"]
        message, code, field = str(err.get("message")), err.get("code"), err.get("field")
    except Exception:  # noqa: BLE001
        message, code, field = response.text[:500] or response.reason_phrase, None, None
    kwargs = {"status": response.status_code, "code": code, "field": field, "request_id": rid}
    if response.status_code == 401:
        raise Unauthorized(message, **kwargs)
    if response.status_code == 503:
        raise ServiceUnavailable(message, **kwargs)
    if response.status_code < 500:
        raise InvalidRequest(message, **kwargs)
    raise ServerError(message, **kwargs)


def _retry_delay(attempt: int, backoff: float, max_backoff: float, response: httpx.Response | None) -> float:
    delay = min(max_backoff, backoff * (2**attempt))
    if response is not None:
        try:
            delay = min(max_backoff, max(delay, float(response.headers.get("retry-after", 0))))
        except ValueError:
            pass
    return delay


OUTCOME_CAUSES = ("missed", "slipped", "dropped", "collision", "other")


def outcome_request(
    result: Any, grasp: Any, success: bool, cause: str | None, note: str | None
) -> tuple[str, dict]:
    """(path, JSON body) of ``POST /grasps/{outcome_id}/outcomes`` for one executed grasp.
    ``result``: the :class:`GraspResult` (or its ``outcome_id``); ``grasp``: one of its grasps
    (or its ``id``)."""
    if isinstance(result, GraspResult):
        key = result.raw.get("outcome_id")
        if not key:
            raise ValueError(
                "this response was not stored, so its outcome cannot be reported: outcome storage is off "
                "on the service (MULTIGRASP_OUTCOMES=true) or its write queue was full"
            )
    else:
        key = str(result)
    grasp_id = int(grasp.id if hasattr(grasp, "id") else grasp)
    if cause is not None and cause not in OUTCOME_CAUSES:
        raise ValueError(f"cause must be one of {', '.join(OUTCOME_CAUSES)}, got {cause!r}")
    entry: dict[str, Any] = {"grasp_id": grasp_id, "success": bool(success)}
    if cause is not None:
        entry["cause"] = cause
    if note is not None:
        entry["note"] = note
    # the id is a path segment: quoted, so "/", "?", "#" or ".." in it cannot reach another route
    return f"/grasps/{quote(str(key), safe='')}/outcomes", {"outcomes": [entry]}


class _Base:
    def __init__(
        self,
        url: str = "http://127.0.0.1:8000",
        api_key: str | None = None,
        timeout: float = 30.0,
        retries: int = 3,
        backoff: float = 0.2,
        max_backoff: float = 5.0,
        encoding: str = "npy",
    ):
        if encoding not in ("npy", "json"):
            raise ValueError("encoding must be 'npy' or 'json'")
        if isinstance(retries, bool) or not isinstance(retries, int) or retries < 0:
            raise ValueError(f"retries must be an integer ≥ 0 (more tries after the first), not {retries!r}")
        self.url = url.rstrip("/")
        self.retries = retries
        self.backoff = backoff
        self.max_backoff = max_backoff
        self.encoding = encoding
        self._headers = {"Accept": "application/json", "User-Agent": "multigrasp-client/0.1"}
        if api_key:
            self._headers["Authorization"] = f"Bearer {api_key}"
        self._timeout = httpx.Timeout(timeout, connect=min(timeout, 5.0))

    def _request_kwargs(self, clouds, camera_poses, frame_id, options) -> dict[str, Any]:
        return encode_request(clouds, camera_poses, build_options(**options), self.encoding, frame_id)

    def _answer(
        self, path: str, attempt: int, response: httpx.Response | None, error: httpx.HTTPError | None
    ) -> httpx.Response | None:
        """What one try of :meth:`_send` came to: the response to return (an error status
        raises), or None to try again after :meth:`_delay`. A failure that is not retried, or
        the last try's, raises :class:`ConnectionFailed`."""
        if error is not None:
            # not retried (e.g. a read timeout): the request may still be running
            if not isinstance(error, RETRY_EXCEPTIONS):
                raise ConnectionFailed(f"{self.url}{path}: {error!r}") from error
            if attempt >= self.retries:
                raise ConnectionFailed(
                    f"no answer from {self.url}{path} after {self.retries + 1} tries: {error!r}"
                )
            return None
        assert response is not None
        if response.status_code != 503 or attempt >= self.retries:
            _raise_for(response)
            return response
        return None

    def _delay(self, attempt: int, response: httpx.Response | None) -> float:
        return _retry_delay(attempt, self.backoff, self.max_backoff, response)


def _one_view(cloud: Any, camera_pose: Any) -> tuple[list[Any], list[Any] | None]:
    """(clouds, camera_poses) of a request with one cloud (``camera_pose`` None: camera frame)."""
    return [cloud], None if camera_pose is None else [camera_pose]


class GraspClient(_Base):
    """Blocking client. Use as a context manager, or call :meth:`close`.

    >>> from multigrasp_client import GraspClient
    >>> with GraspClient("http://127.0.0.1:8000") as client:           # doctest: +SKIP
    ...     result = client.detect([points], [camera_pose], top_k=5)
    ...     best = result.best                    # Grasp: .matrix, .pregrasp_matrix, .type
    """

    def __init__(
        self, url: str = "http://127.0.0.1:8000", api_key: str | None = None, timeout: float = 30.0, **kw
    ):
        super().__init__(url, api_key, timeout, **kw)
        self._http = httpx.Client(base_url=self.url, headers=self._headers, timeout=self._timeout)

    def __enter__(self) -> Self:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def close(self) -> None:
        self._http.close()

    def _send(self, method: str, path: str, **kwargs: Any) -> httpx.Response:
        attempt = 0
        while True:
            response, error = None, None
            try:
                response = self._http.request(method, path, **kwargs)
            except httpx.HTTPError as exc:
                error = exc
            if (answer := self._answer(path, attempt, response, error)) is not None:
                return answer
            time.sleep(self._delay(attempt, response))
            attempt += 1

    def detect(
        self,
        clouds: Sequence[Any],
        camera_poses: Sequence[Any] | None = None,
        frame_id: str | None = None,
        **options: Any,
    ) -> GraspResult:
        """Ranked grasps for clouds seen from camera poses (camera→world 4×4, or (position,
        quaternion xyzw); None: camera frame only, the identity). Each cloud is an N×3 array
        (metres, camera frame; NaN / (0, 0, 0) points are dropped by the server), a
        :class:`DepthImage` or a :class:`PointCloud2` (or a ROS PointCloud2 message / dict).
        Options: ``workspace``, ``table`` (``"auto"``, a plane, or ``False`` / ``"none"``: no
        table), ``target_box``, ``target_mask``, ``num_candidates``, ``grasp_types``, ``top_k``,
        ``min_probability``, ``max_retries``, ``seed``, ``voxel_size``, ``auto_workspace``, ``max_scored``, ``obstacles``, and beyond the
        paper ``failed_grasps`` (+ ``history_radius``, ``history_angle_deg``, ``history_factor``),
        ``segments``, ``ranking`` (+ ``distinct_radius``, ``distinct_angle_deg``), ``approach`` and
        ``tool_frame``: see :func:`build_options`."""
        kwargs = self._request_kwargs(clouds, camera_poses, frame_id, options)
        return GraspResult.from_json(self._send("POST", "/grasps", **kwargs).json())

    def detect_depth(
        self,
        depth: Any,
        intrinsics: Any,
        camera_pose: Any = None,
        depth_scale: float | None = None,
        frame_id: str | None = None,
        **options: Any,
    ) -> GraspResult:
        """Grasps from one depth image (H×W array, PNG/.npy bytes or path) and its intrinsics
        ({fx, fy, cx, cy, width, height}, a CameraInfo, or K): see :class:`DepthImage`."""
        clouds, poses = _one_view(DepthImage(depth, intrinsics, depth_scale), camera_pose)
        return self.detect(clouds, poses, frame_id, **options)

    def detect_pointcloud2(
        self, msg: Any, camera_pose: Any = None, frame_id: str | None = None, **options: Any
    ) -> GraspResult:
        """Grasps from one ROS PointCloud2 (the message, a rosbridge dict, or a :class:`PointCloud2`)."""
        clouds, poses = _one_view(as_input(msg), camera_pose)
        return self.detect(clouds, poses, frame_id, **options)

    def health(self) -> bool:
        try:
            return self._http.get("/healthz").status_code == 200
        except httpx.HTTPError:
            return False

    def ready(self) -> bool:
        try:
            return self._http.get("/readyz").status_code == 200
        except httpx.HTTPError:
            return False

    def wait_ready(self, timeout: float = 60.0, interval: float = 0.2) -> None:
        deadline = time.monotonic() + timeout
        while not self.ready():
            if time.monotonic() > deadline:
                raise ServiceUnavailable(f"{self.url} not ready after {timeout:.0f} s")
            time.sleep(interval)

    def model_card(self) -> dict[str, Any]:
        return self._send("GET", "/model").json()

    def report_outcome(
        self,
        result: GraspResult | str,
        grasp: Any,
        *,
        success: bool,
        cause: str | None = None,
        note: str | None = None,
    ) -> dict[str, Any]:
        """Tell the service what happened when ``grasp`` of ``result`` was executed (``cause``:
        missed, slipped, dropped, collision or other, for failures). Safe to retry: the same
        report twice is stored once; a different one for the same grasp raises (409)."""
        path, body = outcome_request(result, grasp, success, cause, note)
        return self._send("POST", path, json=body).json()

    def outcome_summary(self, **filters: Any) -> dict[str, Any]:
        """``GET /outcomes/summary`` (filters: ``model``, ``since`` ISO 8601, ``hours``)."""
        params = {k: v for k, v in filters.items() if v is not None}
        return self._send("GET", "/outcomes/summary", params=params).json()


class AsyncGraspClient(_Base):
    """The same API for asyncio code: ``await client.detect(...)``."""

    def __init__(
        self, url: str = "http://127.0.0.1:8000", api_key: str | None = None, timeout: float = 30.0, **kw
    ):
        super().__init__(url, api_key, timeout, **kw)
        self._http = httpx.AsyncClient(base_url=self.url, headers=self._headers, timeout=self._timeout)

    async def __aenter__(self) -> Self:
        return self

    async def __aexit__(self, *exc: object) -> None:
        await self.aclose()

    async def aclose(self) -> None:
        await self._http.aclose()

    async def _send(self, method: str, path: str, **kwargs: Any) -> httpx.Response:
        attempt = 0
        while True:
            response, error = None, None
            try:
                response = await self._http.request(method, path, **kwargs)
            except httpx.HTTPError as exc:
                error = exc
            if (answer := self._answer(path, attempt, response, error)) is not None:
                return answer
            await asyncio.sleep(self._delay(attempt, response))
            attempt += 1

    async def detect(
        self,
        clouds: Sequence[Any],
        camera_poses: Sequence[Any] | None = None,
        frame_id: str | None = None,
        **options: Any,
    ) -> GraspResult:
        """See :meth:`GraspClient.detect`."""
        kwargs = self._request_kwargs(clouds, camera_poses, frame_id, options)
        return GraspResult.from_json((await self._send("POST", "/grasps", **kwargs)).json())

    async def detect_depth(
        self,
        depth: Any,
        intrinsics: Any,
        camera_pose: Any = None,
        depth_scale: float | None = None,
        frame_id: str | None = None,
        **options: Any,
    ) -> GraspResult:
        """See :meth:`GraspClient.detect_depth`."""
        clouds, poses = _one_view(DepthImage(depth, intrinsics, depth_scale), camera_pose)
        return await self.detect(clouds, poses, frame_id, **options)

    async def detect_pointcloud2(
        self, msg: Any, camera_pose: Any = None, frame_id: str | None = None, **options: Any
    ) -> GraspResult:
        """See :meth:`GraspClient.detect_pointcloud2`."""
        clouds, poses = _one_view(as_input(msg), camera_pose)
        return await self.detect(clouds, poses, frame_id, **options)

    async def health(self) -> bool:
        try:
            return (await self._http.get("/healthz")).status_code == 200
        except httpx.HTTPError:
            return False

    async def ready(self) -> bool:
        try:
            return (await self._http.get("/readyz")).status_code == 200
        except httpx.HTTPError:
            return False

    async def model_card(self) -> dict[str, Any]:
        return (await self._send("GET", "/model")).json()

    async def report_outcome(
        self,
        result: GraspResult | str,
        grasp: Any,
        *,
        success: bool,
        cause: str | None = None,
        note: str | None = None,
    ) -> dict[str, Any]:
        """See :meth:`GraspClient.report_outcome`."""
        path, body = outcome_request(result, grasp, success, cause, note)
        return (await self._send("POST", path, json=body)).json()

    async def outcome_summary(self, **filters: Any) -> dict[str, Any]:
        """See :meth:`GraspClient.outcome_summary`."""
        params = {k: v for k, v in filters.items() if v is not None}
        return (await self._send("GET", "/outcomes/summary", params=params)).json()


__all__ = [
    "NO_TABLE",
    "AsyncGraspClient",
    "DepthImage",
    "GraspClient",
    "GraspServiceError",
    "PointCloud2",
    "build_options",
    "encode_request",
]
