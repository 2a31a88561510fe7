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
import io
import json
import time
from collections.abc import Mapping, Sequence
from typing import Any, Self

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
from multigrasp_client.types import GraspResult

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
        return {"position": [float(v) for v in pose["position"]], "quaternion": [float(v) for v in pose["quaternion"]]}
    if isinstance(pose, (tuple, list)) and len(pose) == 2:
        return {"position": [float(v) for v in pose[0]], "quaternion": [float(v) for v in pose[1]]}
    arr = np.asarray(pose, dtype=np.float64)
    if arr.shape == (7,):
        return {"position": arr[:3].tolist(), "quaternion": arr[3:].tolist()}
    if arr.shape != (4, 4):
        raise ValueError(f"camera pose: give a 4×4 camera→world matrix or (position, quaternion xyzw), got {arr.shape}")
    return arr.tolist()


def _box_json(box: Any) -> Any:
    if box is None or isinstance(box, Mapping):
        return box
    arr = np.asarray(box, dtype=np.float64)
    if arr.shape != (2, 3):
        raise ValueError("a box is (min xyz, max xyz)")
    return {"min": arr[0].tolist(), "max": arr[1].tolist()}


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
    obstacles: Sequence[Mapping[str, Any]] | None = None,
) -> dict[str, Any]:
    """The request's option fields from Pythonic arguments (boxes as (min, max) pairs, the
    table as ``"auto"`` or (a, b, c, d)); options left as None take the server's defaults."""
    out: dict[str, Any] = {}
    if workspace is not None:
        out["workspace"] = _box_json(workspace)
    if table is not None:
        if isinstance(table, (str, Mapping)):
            out["table"] = table
        else:
            a, b, c, d = (float(v) for v in table)
            out["table"] = {"a": a, "b": b, "c": c, "d": d}
    if target_box is not None and target_mask is not None:
        raise ValueError("give target_box or target_mask, not both")
    if target_box is not None:
        out["target"] = {"box": _box_json(target_box)}
    if target_mask is not None:
        out["target"] = {"mask": [np.asarray(m, dtype=bool).tolist() for m in target_mask]}
    for name, value in (
        ("num_candidates", num_candidates),
        ("top_k", top_k),
        ("min_probability", min_probability),
        ("max_retries", max_retries),
        ("seed", seed),
        ("voxel_size", voxel_size),
    ):
        if value is not None:
            out[name] = value
    if grasp_types is not None:
        out["grasp_types"] = list(grasp_types)
    if obstacles:
        out["obstacles"] = [dict(o) for o in obstacles]
    return out


def _as_cloud(cloud: Any, i: int) -> np.ndarray:
    arr = np.asarray(cloud)
    if arr.dtype not in (np.float32, np.float64):
        arr = arr.astype(np.float64)
    if arr.ndim != 2 or arr.shape[1] != 3:
        raise ValueError(f"clouds[{i}]: give an N×3 array of points in metres, got shape {arr.shape}")
    return np.ascontiguousarray(arr)


def encode_request(
    clouds: Sequence[Any],
    camera_poses: Sequence[Any],
    options: Mapping[str, Any],
    encoding: str = "npy",
    frame_id: str | None = None,
) -> dict[str, Any]:
    """httpx keyword arguments (``content``/``files``/``data`` + headers) for ``POST /grasps``."""
    if isinstance(clouds, np.ndarray) and clouds.ndim == 2:
        clouds = [clouds]
    if len(clouds) != len(camera_poses):
        raise ValueError(f"{len(clouds)} clouds but {len(camera_poses)} camera poses: give one pose per cloud")
    arrays = [_as_cloud(c, i) for i, c in enumerate(clouds)]
    entries = []
    for pose in camera_poses:
        entry: dict[str, Any] = {"camera_pose": _pose_json(pose)}
        if frame_id is not None:
            entry["frame_id"] = frame_id
        entries.append(entry)
    if encoding == "json":
        for entry, arr in zip(entries, arrays):
            entry["points"] = arr.tolist()
        body = json.dumps({"clouds": entries, **options}).encode()
        return {"content": body, "headers": {"Content-Type": "application/json"}}
    if encoding == "npy":
        files = [("request", ("request.json", json.dumps({"clouds": entries, **options}), "application/json"))]
        for i, arr in enumerate(arrays):
            buf = io.BytesIO()
            np.save(buf, arr, allow_pickle=False)
            files.append(("cloud", (f"cloud_{i}.npy", buf.getvalue(), "application/x-npy")))
        return {"files": files}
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


class GraspClient(_Base):
    """Blocking client. Use as a context manager, or call :meth:`close`.

    >>> from multigrasp_client import GraspClient
    >>> with GraspClient("http://127.0.0.1:8000") as client:           # doctest: +SKIP
    ...     result = client.detect([points], [camera_pose], top_k=5)
    ...     best = result.best                    # Grasp: .matrix, .pregrasp_matrix, .type
    """

    def __init__(self, url: str = "http://127.0.0.1:8000", api_key: str | None = None, timeout: float = 30.0, **kw):
        super().__init__(url, api_key, timeout, **kw)
        self._http = httpx.Client(base_url=self.url, headers=self._headers, timeout=self._timeout)

    def __enter__(self) -> Self:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def close(self) -> None:
        self._http.close()

    def _send(self, method: str, path: str, **kwargs: Any) -> httpx.Response:
        last: Exception | None = None
        for attempt in range(self.retries + 1):
            response = None
            try:
                response = self._http.request(method, path, **kwargs)
                if response.status_code != 503 or attempt == self.retries:
                    _raise_for(response)
                    return response
            except RETRY_EXCEPTIONS as exc:
                last = exc
                if attempt == self.retries:
                    break
            except httpx.HTTPError as exc:  # e.g. a read timeout: the request may still be running
                raise ConnectionFailed(f"{self.url}{path}: {exc!r}") from exc
            time.sleep(_retry_delay(attempt, self.backoff, self.max_backoff, response))
        raise ConnectionFailed(f"no answer from {self.url}{path} after {self.retries + 1} tries: {last!r}")

    def detect(
        self,
        clouds: Sequence[np.ndarray],
        camera_poses: Sequence[Any],
        frame_id: str | None = None,
        **options: Any,
    ) -> GraspResult:
        """Ranked grasps for clouds (each N×3, metres, camera frame) seen from camera poses
        (camera→world 4×4, or (position, quaternion xyzw)). Options: ``workspace``, ``table``,
        ``target_box``, ``target_mask``, ``num_candidates``, ``grasp_types``, ``top_k``,
        ``min_probability``, ``max_retries``, ``seed``, ``voxel_size``, ``obstacles``."""
        kwargs = self._request_kwargs(clouds, camera_poses, frame_id, options)
        return GraspResult.from_json(self._send("POST", "/grasps", **kwargs).json())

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


class AsyncGraspClient(_Base):
    """The same API for asyncio code: ``await client.detect(...)``."""

    def __init__(self, url: str = "http://127.0.0.1:8000", api_key: str | None = None, timeout: float = 30.0, **kw):
        super().__init__(url, api_key, timeout, **kw)
        self._http = httpx.AsyncClient(base_url=self.url, headers=self._headers, timeout=self._timeout)

    async def __aenter__(self) -> Self:
        return self

    async def __aexit__(self, *exc: object) -> None:
        await self.aclose()

    async def aclose(self) -> None:
        await self._http.aclose()

    async def _send(self, method: str, path: str, **kwargs: Any) -> httpx.Response:
        last: Exception | None = None
        for attempt in range(self.retries + 1):
            response = None
            try:
                response = await self._http.request(method, path, **kwargs)
                if response.status_code != 503 or attempt == self.retries:
                    _raise_for(response)
                    return response
            except RETRY_EXCEPTIONS as exc:
                last = exc
                if attempt == self.retries:
                    break
            except httpx.HTTPError as exc:  # e.g. a read timeout: the request may still be running
                raise ConnectionFailed(f"{self.url}{path}: {exc!r}") from exc
            await asyncio.sleep(_retry_delay(attempt, self.backoff, self.max_backoff, response))
        raise ConnectionFailed(f"no answer from {self.url}{path} after {self.retries + 1} tries: {last!r}")

    async def detect(
        self,
        clouds: Sequence[np.ndarray],
        camera_poses: Sequence[Any],
        frame_id: str | None = None,
        **options: Any,
    ) -> GraspResult:
        """See :meth:`GraspClient.detect`."""
        kwargs = self._request_kwargs(clouds, camera_poses, frame_id, options)
        return GraspResult.from_json((await self._send("POST", "/grasps", **kwargs)).json())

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


__all__ = ["AsyncGraspClient", "GraspClient", "GraspServiceError", "build_options", "encode_request"]
