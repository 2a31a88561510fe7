"""The FastAPI application: ``create_app(settings) -> FastAPI``.

Request path of ``POST /grasps`` and why each step is where it is:

1. pure-ASGI middleware: request id (``X-Request-ID`` in and out, in every log line), metrics,
   one access-log line; body-size limit (413 from the ``Content-Length`` header before
   anything is read, or as soon as the streamed body passes the limit);
2. API key check (constant-time), then **admission**: at most ``concurrency + max_queue``
   requests are admitted; the next one gets 503 + ``Retry-After`` at once instead of waiting
   in an unbounded queue;
3. the admitted request waits for one of ``concurrency`` processing slots (``queue_depth``);
4. in a worker thread — never on the event loop — decode the body, validate it, run the
   pipeline, serialise the response. EVAL goes through the :class:`MicroBatcher`, which
   merges concurrent requests' crops into one model call.

Errors always have the body ``{"error": {"code", "message", "field"}}``: 400 unparseable body,
401 no/wrong key, 413 too large, 415 unsupported content type, 422 invalid values, 503
overloaded or not ready, 500 only for bugs (with the request id to report).
"""

from __future__ import annotations

import asyncio
import contextvars
import hmac
import logging
import os
import re
import threading
import time
import uuid
from collections.abc import Callable
from concurrent.futures import ThreadPoolExecutor
from contextlib import asynccontextmanager
from typing import Any

from fastapi import FastAPI, Request
from fastapi.exceptions import RequestValidationError
from fastapi.openapi.utils import get_openapi
from fastapi.responses import JSONResponse, Response
from pydantic import ValidationError
from starlette.exceptions import HTTPException as StarletteHTTPException

from multigrasp.errors import InputError
from multigrasp.service import schemas
from multigrasp.service.decoding import TooLarge
from multigrasp.service.limits import Budget, BudgetExceeded
from multigrasp.service.logging import request_id_var
from multigrasp.service.metrics import Metrics, multiprocess_dir
from multigrasp.service.settings import Settings, load_settings

log = logging.getLogger("multigrasp.service")
access_log = logging.getLogger("multigrasp.access")

API_VERSION = "1"
_RID_OK = re.compile(r"^[A-Za-z0-9._:-]{1,64}$")
ERROR_RESPONSES: dict[int | str, dict[str, Any]] = {
    400: {
        "model": schemas.ErrorResponse,
        "description": "the body cannot be parsed (bad JSON, base64, .npy, …)",
    },
    401: {"model": schemas.ErrorResponse, "description": "missing or wrong API key"},
    413: {"model": schemas.ErrorResponse, "description": "body or point count over the limit"},
    415: {"model": schemas.ErrorResponse, "description": "unsupported Content-Type or cloud file type"},
    422: {"model": schemas.ErrorResponse, "description": "a field has an invalid value"},
    503: {
        "model": schemas.ErrorResponse,
        "description": "overloaded or model not ready; retry after Retry-After s",
    },
    408: {"model": schemas.ErrorResponse, "description": "the body did not arrive within the time budget"},
    504: {
        "model": schemas.ErrorResponse,
        "description": "detection overran the time budget (request_timeout_s)",
    },
}


def error_response(
    status: int, code: str, message: str, field: str | None = None, headers=None
) -> JSONResponse:
    body = {"error": {"code": code, "message": message, "field": field}}
    return JSONResponse(body, status_code=status, headers=headers)


def _is_branch_label(part: Any) -> bool:
    """pydantic names union branches in ``loc`` (``PoseIn``, ``list[...]``, ``function-after[…]``);
    they are not fields of the request (all of which are lower_case)."""
    text = str(part)
    return bool(text) and (text[0].isupper() or "[" in text or "-" in text)


def _validation_field(loc: tuple[Any, ...]) -> tuple[str, bool]:
    """(dotted field path, whether a union branch label was dropped)."""
    out, branch = "", False
    for part in loc:
        if isinstance(part, int):
            if branch:
                break  # an index inside a failed union branch is noise
            out += f"[{part}]"
        elif part in ("body", "query", "path", "header") and not out:
            continue
        elif _is_branch_label(part):
            branch = True
            break
        else:
            out += f".{part}" if out else str(part)
    return out or "body", branch


def validation_error(exc: ValidationError | RequestValidationError) -> JSONResponse:
    errors = exc.errors()
    if not errors:
        return error_response(422, "invalid_input", "invalid request", "body")
    field, branch = _validation_field(tuple(errors[0].get("loc", ())))
    same = [e for e in errors if _validation_field(tuple(e.get("loc", ())))[0] == field]
    if branch and len(same) > 1:
        forms = []
        for e in same:
            label = next((str(p) for p in e.get("loc", ()) if _is_branch_label(p)), "value")
            forms.append(f"as {label}: {e.get('msg')}")
        msg = "matches none of the accepted forms (" + "; ".join(dict.fromkeys(forms)) + ")"
    else:
        msg = str(errors[0].get("msg", "invalid value")).removeprefix("Value error, ")
    others = len(errors) - len(same)
    more = f" (and {others} more problems)" if others > 0 else ""
    return error_response(422, "invalid_input", f"{msg}{more}", field)


# ------------------------------------------------------------------------------ middleware
class RequestContext:
    """Pure ASGI middleware: request id, in-flight gauge, per-route metrics, access log."""

    def __init__(self, app: Callable, metrics: Metrics):
        self.app = app
        self.metrics = metrics

    async def __call__(self, scope: dict, receive: Callable, send: Callable) -> None:
        if scope["type"] != "http":
            return await self.app(scope, receive, send)
        incoming = next((v.decode("latin-1") for k, v in scope["headers"] if k == b"x-request-id"), "")
        rid = incoming if _RID_OK.match(incoming) else uuid.uuid4().hex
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


# ----------------------------------------------------------------------------- app state
class ServiceState:
    """The model, the scorer thread and the admission counters of one worker process."""

    def __init__(self, settings: Settings, metrics: Metrics):
        self.settings = settings
        self.metrics = metrics
        self.engine: Any = None  # multigrasp.service.pipeline.Engine once loaded
        self.ready = threading.Event()
        self.load_error: str | None = None
        self.admitted = 0
        self.slots = asyncio.Semaphore(settings.concurrency)
        self.executor = ThreadPoolExecutor(settings.concurrency, thread_name_prefix="multigrasp-request")

    def load(self) -> None:
        """Load the gripper spec and the model, start the scorer, warm up (worker thread)."""
        from multigrasp.service.pipeline import Engine

        t0 = time.perf_counter()
        try:
            engine = Engine.load(self.settings, self.metrics)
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


# ------------------------------------------------------------------------------------- app
def create_app(settings: Settings | None = None) -> FastAPI:
    """The service. ``settings`` default to the environment (``MULTIGRASP_*``)."""
    settings = settings or load_settings()
    metrics = Metrics()
    state = ServiceState(settings, metrics)

    @asynccontextmanager
    async def lifespan(app: FastAPI):
        # Load in the background so /healthz answers at once and /readyz tells the truth.
        loader = asyncio.get_running_loop().run_in_executor(None, state.load)
        if settings.workers > 1:
            # Under the supervisor a worker that is still loading would take its share of the
            # shared socket's connections only to answer 503: a restarted worker must not
            # accept before it can serve (uvicorn listens once lifespan startup returns).
            await loader
        try:
            yield
        finally:
            await loader
            state.close()
            if multiprocess_dir():  # drop this worker's live gauges from the shared samples
                from prometheus_client import multiprocess

                multiprocess.mark_process_dead(os.getpid())

    from multigrasp import __version__ as package_version

    app = FastAPI(
        title="multigrasp",
        version=package_version,
        summary="Multi-modal grasp detection for the Robotiq 3-Finger gripper (Corsaro et al., IROS 2021)",
        lifespan=lifespan,
    )
    app.state.service = state
    app.state.settings = settings
    app.state.metrics = metrics

    # ---- errors: one JSON shape for everything ----------------------------------------
    @app.exception_handler(InputError)
    async def _input_error(request: Request, exc: InputError) -> JSONResponse:
        status = getattr(exc, "status", 422)
        return error_response(status, exc.code, exc.message, exc.field)

    @app.exception_handler(RequestValidationError)
    async def _request_validation(request: Request, exc: RequestValidationError) -> JSONResponse:
        return validation_error(exc)

    @app.exception_handler(StarletteHTTPException)
    async def _http_error(request: Request, exc: StarletteHTTPException) -> JSONResponse:
        codes = {404: "not_found", 405: "method_not_allowed", 401: "unauthorized", 503: "unavailable"}
        return error_response(
            exc.status_code, codes.get(exc.status_code, "http_error"), str(exc.detail), None, exc.headers
        )

    @app.exception_handler(Exception)
    async def _internal(request: Request, exc: Exception) -> JSONResponse:
        log.exception("internal error")
        return error_response(
            500, "internal", f"internal error; report request id {request_id_var.get()}", None
        )

    # ---- access ----------------------------------------------------------------------
    key = settings.api_key.get_secret_value().encode() if settings.api_key else None

    def authorised(request: Request) -> bool:
        if key is None:
            return True
        header = request.headers.get("authorization", "")
        scheme, _, token = header.partition(" ")
        # compare_digest on bytes of any length: constant time in the token's content
        return scheme.lower() == "bearer" and hmac.compare_digest(token.strip().encode(), key)

    def unauthorised() -> JSONResponse:
        metrics.rejected.labels("auth").inc()
        return error_response(
            401,
            "unauthorized",
            "missing or wrong API key: send the header `Authorization: Bearer <key>`",
            "Authorization",
            headers={"WWW-Authenticate": "Bearer"},
        )

    # ---- routes ----------------------------------------------------------------------
    @app.get("/healthz", response_model=schemas.Health, tags=["ops"], responses={401: ERROR_RESPONSES[401]})
    async def healthz(request: Request):
        """Liveness: the process answers (says nothing about the model)."""
        if settings.auth_health and not authorised(request):
            return unauthorised()
        return {"status": "ok"}

    @app.get(
        "/readyz",
        response_model=schemas.Readiness,
        tags=["ops"],
        responses={503: {"model": schemas.Readiness, "description": "not ready"}, 401: ERROR_RESPONSES[401]},
    )
    async def readyz(request: Request):
        """Readiness: the model is loaded and warmed up (503 until then, or if loading failed)."""
        if settings.auth_health and not authorised(request):
            return unauthorised()
        if state.ready.is_set():
            return {"ready": True, "model": state.engine.model_ref}
        reason = state.load_error or f"loading model {str(settings.model_path)!r}"
        return JSONResponse({"ready": False, "reason": reason, "model": None}, status_code=503)

    @app.get(
        "/metrics",
        tags=["ops"],
        response_class=Response,
        responses={
            200: {"content": {"text/plain": {"schema": {"type": "string"}}}},
            401: ERROR_RESPONSES[401],
        },
    )
    async def metrics_endpoint(request: Request):
        """Prometheus text exposition format."""
        if settings.auth_metrics and not authorised(request):
            return unauthorised()
        body, content_type = metrics.exposition()
        return Response(body, media_type=content_type)

    @app.get("/model", tags=["model"], responses={401: ERROR_RESPONSES[401], 503: ERROR_RESPONSES[503]})
    async def model_card(request: Request) -> dict[str, Any]:
        """The model card: gripper, grasp types, architecture, training data, metrics."""
        if not authorised(request):
            return unauthorised()
        if not state.ready.is_set():
            return _not_ready()
        return state.engine.card_json()

    def _not_ready() -> JSONResponse:
        return error_response(
            503,
            "model_load_failed" if state.load_error else "not_ready",
            state.load_error or "the model is still loading; retry shortly",
            None,
            headers={"Retry-After": str(settings.retry_after_s)},
        )

    @app.post(
        "/grasps",
        tags=["grasps"],
        response_model=schemas.GraspResponse,
        responses={k: v for k, v in ERROR_RESPONSES.items()},
        openapi_extra={"requestBody": _request_body_doc()},
    )
    async def grasps(request: Request):
        """Ranked grasps for one scene: clouds + camera poses in, (pose, type, probability) out."""
        if not authorised(request):
            return unauthorised()
        if not state.ready.is_set():
            return _not_ready()
        limit = settings.concurrency + settings.max_queue
        if state.admitted >= limit:
            metrics.rejected.labels("overload").inc()
            return error_response(
                503,
                "overloaded",
                f"{state.admitted} requests in progress or queued (limit {limit}); retry after "
                f"{settings.retry_after_s} s",
                None,
                headers={"Retry-After": str(settings.retry_after_s)},
            )
        state.admitted += 1
        budget = Budget(settings.request_timeout_s)  # answered within it: see multigrasp.service.limits

        def release_late() -> None:  # the overrun thread ended: give back its slot and admission
            state.slots.release()
            state.admitted -= 1

        try:
            body = await budget.wait(request.body(), 408, "body_timeout", "reading the request body")
            metrics.queue_depth.inc()
            try:
                await budget.wait(state.slots.acquire(), 503, "overloaded", "waiting for a processing slot")
            finally:
                metrics.queue_depth.dec()
            try:
                ctx = contextvars.copy_context()
                run = state.engine.handle
                fut = asyncio.get_running_loop().run_in_executor(
                    state.executor,
                    ctx.run,
                    run,
                    request.headers.get("content-type"),
                    body,
                    request_id_var.get(),
                )
                content = await budget.finish(fut, release_late)
            finally:
                if not budget.late:
                    state.slots.release()
        except BudgetExceeded as exc:
            metrics.rejected.labels("timeout").inc()
            headers = {"Retry-After": str(settings.retry_after_s)} if exc.status == 503 else None
            return error_response(exc.status, exc.code, exc.message, None, headers=headers)
        except ValidationError as exc:
            return validation_error(exc)
        except InputError:
            raise  # -> the InputError handler: 400/413/415/422 with the field
        except Exception:
            log.exception("request failed")
            return error_response(
                500, "internal", f"internal error; report request id {request_id_var.get()}"
            )
        finally:
            if not budget.late:
                state.admitted -= 1
        return Response(content, media_type="application/json")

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
    app.add_middleware(RequestContext, metrics=metrics)  # outermost: sees every response

    def custom_openapi() -> dict[str, Any]:
        if app.openapi_schema:
            return app.openapi_schema
        schema = get_openapi(title=app.title, version=app.version, summary=app.summary, routes=app.routes)
        defs = schemas.GraspRequest.model_json_schema(ref_template="#/components/schemas/{model}")
        components = schema.setdefault("components", {}).setdefault("schemas", {})
        for name, sub in defs.pop("$defs", {}).items():
            components.setdefault(name, sub)
        components["GraspRequest"] = defs
        app.openapi_schema = schema
        return schema

    app.openapi = custom_openapi  # type: ignore[method-assign]
    return app


def _request_body_doc() -> dict[str, Any]:
    ref = {"$ref": "#/components/schemas/GraspRequest"}
    return {
        "required": True,
        "content": {
            "application/json": {"schema": ref},
            "multipart/form-data": {
                "schema": {
                    "type": "object",
                    "required": ["request", "cloud"],
                    "properties": {
                        "request": {
                            "type": "string",
                            "description": "the JSON request (GraspRequest) without `points`",
                        },
                        "cloud": {
                            "type": "array",
                            "items": {"type": "string", "format": "binary"},
                            "description": "one file per cloud, in order: *.npy (N×3 float), *.ply or *.pcd",
                        },
                    },
                },
                "encoding": {"request": {"contentType": "application/json"}},
            },
            "application/msgpack": {
                "schema": ref,
                "x-description": "the JSON structure in msgpack; `points.data` may be raw bytes",
            },
        },
    }
