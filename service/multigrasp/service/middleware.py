"""Pure-ASGI middleware, outermost first: overload shedding (``limits.Shedder``), request id +
metrics + access log (:class:`RequestContext`), body-size limit (:class:`BodyLimit`), CORS.

Why pure ASGI and not ``BaseHTTPMiddleware``: no extra task per request, and the body limit
can refuse from the ``Content-Length`` header before a byte is read.
"""

from __future__ import annotations

import logging
import re
import time
import uuid
from collections.abc import Callable

from fastapi import FastAPI

from multigrasp.service.auth import scope_authorised
from multigrasp.service.decoding import TooLarge
from multigrasp.service.errors import error_response
from multigrasp.service.limits import Shedder
from multigrasp.service.logging import request_id_var
from multigrasp.service.metrics import Metrics
from multigrasp.service.state import ServiceState

access_log = logging.getLogger("multigrasp.access")

_RID_OK = re.compile(r"^[A-Za-z0-9._:-]{1,64}$")


def request_id_of(scope: dict) -> str:
    """The caller's ``X-Request-ID`` if it is a sane one, else a fresh id."""
    incoming = next((v.decode("latin-1") for k, v in scope["headers"] if k == b"x-request-id"), "")
    return incoming if _RID_OK.match(incoming) else uuid.uuid4().hex


class RequestContext:
    """Pure ASGI middleware: request id, in-flight gauge, per-route metrics, access log."""

    def __init__(self, app: Callable, metrics: Metrics):
        self.app = app
        self.metrics = metrics

    async def __call__(self, scope: dict, receive: Callable, send: Callable) -> None:
        if scope["type"] != "http":
            return await self.app(scope, receive, send)
        rid = request_id_of(scope)
        token = request_id_var.set(rid)
        status = [500]
        t0 = time.perf_counter()

        async def send_with_id(message: dict) -> None:
            if message["type"] == "http.response.start":
                status[0] = message["status"]
                message.setdefault("headers", [])
                message["headers"] = list(message["headers"]) + [(b"x-request-id", rid.encode())]
            await send(message)

        self.metrics.in_flight.inc()
        try:
            await self.app(scope, receive, send_with_id)
        finally:
            self.metrics.in_flight.dec()
            elapsed = time.perf_counter() - t0
            route = scope.get("route")
            route_name = getattr(route, "path", None) or "unmatched"
            self.metrics.requests.labels(route_name, scope["method"], str(status[0])).inc()
            self.metrics.latency.labels(route_name).observe(elapsed)
            client = scope.get("client")
            access_log.info(
                "request",
                extra={
                    "method": scope["method"],
                    "path": scope["path"],
                    "status": status[0],
                    "duration_ms": round(elapsed * 1000, 2),
                    "client": f"{client[0]}:{client[1]}" if client else None,
                },
            )
            request_id_var.reset(token)


class BodyLimit:
    """Pure ASGI middleware: refuse bodies over ``max_bytes`` without reading them."""

    def __init__(self, app: Callable, max_bytes: int):
        self.app = app
        self.max_bytes = max_bytes

    async def __call__(self, scope: dict, receive: Callable, send: Callable) -> None:
        if scope["type"] != "http":
            return await self.app(scope, receive, send)
        length = next((v for k, v in scope["headers"] if k == b"content-length"), None)
        if length is not None:
            try:
                too_big = int(length) > self.max_bytes
            except ValueError:
                too_big = False
            if too_big:
                response = error_response(
                    413,
                    "too_large",
                    f"body of {int(length)} bytes; the limit is {self.max_bytes} (MULTIGRASP_MAX_BODY_BYTES)",
                    "body",
                    headers={"Connection": "close"},
                )
                return await response(scope, receive, send)
        seen = [0]

        async def limited_receive() -> dict:
            message = await receive()
            if message["type"] == "http.request":
                seen[0] += len(message.get("body", b""))
                if seen[0] > self.max_bytes:
                    raise TooLarge(
                        f"body over {self.max_bytes} bytes (MULTIGRASP_MAX_BODY_BYTES)", field="body"
                    )
            return message

        await self.app(scope, limited_receive, send)


def add_middleware(app: FastAPI, state: ServiceState) -> None:
    """CORS (only with origins configured), the body limit, the request context outermost of
    the app's layers, and the shedder outside the whole stack (``limits.Shedder``)."""
    settings = state.settings
    if settings.cors_origins:
        from fastapi.middleware.cors import CORSMiddleware

        app.add_middleware(
            CORSMiddleware,
            allow_origins=settings.cors_origins,
            allow_methods=["GET", "POST"],
            allow_headers=["Authorization", "Content-Type", "X-Request-ID"],
            expose_headers=["X-Request-ID", "Retry-After"],
        )
    app.add_middleware(BodyLimit, max_bytes=settings.max_body_bytes)
    app.add_middleware(RequestContext, metrics=state.metrics)  # sees every response...
    # ...but for the overload 503s: those are answered outside the whole stack
    build_stack = app.build_middleware_stack
    authorised = scope_authorised(settings.api_key)
    app.build_middleware_stack = lambda: Shedder(build_stack(), state, authorised, request_id_of)  # type: ignore[method-assign]
