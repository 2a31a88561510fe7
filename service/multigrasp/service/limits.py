"""Per-request time budget: every ``POST /grasps`` is *answered* within ``request_timeout_s``.

Why answer instead of abandon: a robot cell's controller waits on the reply; a request that
silently outlives its caller's patience ties up the caller and, worse, looks like a hang. The
budget runs from the moment the request is admitted and covers the three places a request
can wait:

* reading the body (a client trickling bytes)        → 408 ``body_timeout``;
* waiting for a processing slot behind other requests → 503 ``overloaded`` + Retry-After;
* the pipeline itself (decode, detect, serialise)     → 504 ``timeout``.

A worker thread cannot be killed safely, so when the pipeline overruns, its thread finishes
in the background and the request's admission (its slot and its place in the bounded queue)
is held until it does — the overload bound keeps counting work that is really running, and a
burst of slow requests turns into 503s rather than into unbounded CPU debt.
"""

from __future__ import annotations

import asyncio
import logging
import time
from collections.abc import Awaitable, Callable
from typing import Any, TypeVar

log = logging.getLogger("multigrasp.service.limits")

T = TypeVar("T")


class BudgetExceeded(Exception):
    """The request's time budget ran out; ``status``/``code``/``message`` are the answer."""

    def __init__(self, status: int, code: str, message: str):
        super().__init__(message)
        self.status, self.code, self.message = status, code, message


class Budget:
    """The time left to one request, on the event loop's clock."""

    def __init__(self, seconds: float):
        self.seconds = seconds
        self.loop = asyncio.get_running_loop()
        self.deadline = self.loop.time() + seconds
        self.late = False  # True once the pipeline outlived the budget (its thread still runs)

    def left(self) -> float:
        return max(0.0, self.deadline - self.loop.time())

    async def wait(self, awaitable: Awaitable[T], status: int, code: str, what: str) -> T:
        """``awaitable`` if it completes within the budget, else :class:`BudgetExceeded`
        (the awaitable is cancelled: only for reads and queue waits, which cancel cleanly)."""
        try:
            return await asyncio.wait_for(awaitable, self.left())
        except TimeoutError:
            raise BudgetExceeded(
                status,
                code,
                f"{what} did not finish within the {self.seconds:g} s budget (MULTIGRASP_REQUEST_TIMEOUT_S)",
            ) from None

    async def finish(self, future: asyncio.Future[Any], on_late_done: Callable[[], None]) -> Any:
        """The worker thread's result if it comes within the budget. Otherwise answer 504 now,
        mark the request ``late`` and call ``on_late_done`` (on the loop) once the thread ends;
        its result or exception is then dropped (logged)."""
        try:
            return await asyncio.wait_for(asyncio.shield(future), self.left())
        except TimeoutError:
            pass
        self.late = True

        def done(f: asyncio.Future[Any]) -> None:
            if not f.cancelled() and f.exception() is not None:
                log.info("late request failed after its answer", extra={"error": repr(f.exception())})
            on_late_done()

        future.add_done_callback(done)
        raise BudgetExceeded(
            504,
            "timeout",
            f"detection did not finish within the {self.seconds:g} s budget (MULTIGRASP_REQUEST_TIMEOUT_S); "
            "ask for fewer candidates or retries, send fewer points, or raise the budget",
        )


class Shedder:
    """Pure ASGI, outside every other layer: a ``POST /grasps`` over the admission bound is
    answered 503 + ``Retry-After`` from the admission counter alone, before the app sees it.

    Why here: profiled under overload (``bench/load.py``, py-spy), the event loop spent its time
    on the requests it shed — the middleware stack and routing for each — CPU taken from the
    admitted requests. So the answer comes from the counter, and shed requests get no access
    line each (a summary line every ``log_every_s``) but are counted in the metrics.

    Why not simply close: closing with body bytes unread makes the kernel reset the
    connection under a client that is still uploading. A blocking client (httpx.Client,
    requests, curl) still reads the 503 from its socket after the failed write, but a client
    on asyncio (``httpx.AsyncClient``, the SDK's ``AsyncGraspClient``) does not: its transport
    closes on the write error and drops the answer it has not read. So when the upload's
    ``Content-Length`` is at most the linger size (``shed_linger_bytes``, by default
    ``max_body_bytes``: every upload the service would accept) the 503 is sent on a
    kept-alive connection: the HTTP parser skips the rest of the body in place (no copy, no
    app code) and the client reads the 503 once its upload is done, then may retry on the
    same connection. The cost is receiving the upload, which the client's link bounds. A
    chunked upload declares no size, so the shedder reads (and drops) it itself up to the
    linger size and answers once it has ended, on the kept-alive connection; one still going
    past that size, a declared upload over it, and a client waiting on
    ``Expect: 100-continue`` (it sends no body after a 503) get ``Connection: close`` at once.
    Not ready, wrong key and everything else go on to the app, which answers them as always."""

    def __init__(
        self,
        app: Callable,
        state: Any,
        authorised: Callable[[Any], bool],
        request_id: Callable[[Any], str],
        path: str = "/grasps",
        log_every_s: float = 10.0,
    ):
        self.app, self.state, self.authorised, self.request_id = app, state, authorised, request_id
        self.path, self.log_every_s = path, log_every_s
        s = state.settings
        self.linger_bytes = s.max_body_bytes if s.shed_linger_bytes is None else s.shed_linger_bytes
        self.limit = s.concurrency + s.max_queue
        self.retry_after = str(s.retry_after_s).encode()
        self.message = (
            f" requests in progress or queued (limit {self.limit}); retry after {s.retry_after_s} s".encode()
        )
        self.rejected = state.metrics.rejected.labels("overload")
        self.counted = state.metrics.requests.labels(path, "POST", "503")
        self.cors = bool(s.cors_origins)  # a browser's request needs the CORS layer's headers: not shed here
        self.shed_since_log, self.last_log = 0, 0.0

    async def __call__(self, scope: dict, receive: Callable, send: Callable) -> None:
        state = self.state
        if (
            scope["type"] != "http"
            or state.admitted < self.limit
            or scope["path"] != self.path
            or scope["method"] != "POST"
            or not state.ready.is_set()
            or not self.authorised(scope)
            or (self.cors and any(k == b"origin" for k, _ in scope["headers"]))
        ):
            return await self.app(scope, receive, send)
        self.rejected.inc()
        self.counted.inc()
        body = (
            b'{"error":{"code":"overloaded","message":"'
            + str(state.admitted).encode()
            + self.message
            + b'","field":null}}'
        )
        headers = [
            (b"content-type", b"application/json"),
            (b"content-length", str(len(body)).encode()),
            (b"retry-after", self.retry_after),
            (b"x-request-id", self.request_id(scope).encode()),
        ]
        linger = self.lingers(scope["headers"])
        if linger == "drain":
            linger = await self._drained(receive)
        if not linger:
            headers.append((b"connection", b"close"))
        await send({"type": "http.response.start", "status": 503, "headers": headers})
        await send({"type": "http.response.body", "body": body})
        self._log_shed()

    def lingers(self, headers: list[tuple[bytes, bytes]]) -> bool | str:
        """Whether the shed answer keeps the connection so that the upload is skipped, not
        reset: True for a declared body of at most the linger size from a client that is
        sending it, "drain" for a chunked one (its size shows only as it is read)."""
        length, expect, chunked = None, False, False
        for k, v in headers:
            if k == b"content-length":
                length = v
            elif k == b"expect":
                expect = v.lower() == b"100-continue"
            elif k == b"transfer-encoding":
                chunked = b"chunked" in v.lower()
        if expect or not self.linger_bytes:
            return False
        if chunked:
            return "drain"
        return length is not None and length.isdigit() and int(length) <= self.linger_bytes

    async def _drained(self, receive: Callable) -> bool:
        """Read and drop a chunked upload up to the linger size: True when it ended within it
        (the connection can be kept), False when it goes on or the client left."""
        received = 0
        while received <= self.linger_bytes:
            message = await receive()
            if message["type"] != "http.request":
                return False
            received += len(message.get("body", b""))
            if not message.get("more_body", False):
                return received <= self.linger_bytes
        return False

    def _log_shed(self) -> None:
        state = self.state
        self.shed_since_log += 1
        now = time.monotonic()
        if now - self.last_log >= self.log_every_s:
            log.warning(
                "overloaded: shedding",
                extra={
                    "shed": self.shed_since_log,
                    "limit": self.limit,
                    "retry_after_s": state.settings.retry_after_s,
                },
            )
            self.shed_since_log, self.last_log = 0, now
