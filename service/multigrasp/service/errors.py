"""The one error shape, ``{"error": {"code", "message", "field"}}``, and the handlers that give it.

Why one module: every layer (middleware, dependencies, routes, the outcome and UI routers)
answers errors the same way, so a client reads ``field`` to learn what to fix. Codes: 400
unparseable body, 401 no/wrong key, 408/504 over the time budget, 413 too large, 415
unsupported content type, 422 invalid values, 503 overloaded or not ready, 500 only for bugs
(with the request id to report).
"""

from __future__ import annotations

import logging
from typing import Any

from fastapi import FastAPI, Request
from fastapi.exceptions import RequestValidationError
from fastapi.responses import JSONResponse
from pydantic import ValidationError
from starlette.exceptions import HTTPException as StarletteHTTPException

from multigrasp.errors import InputError
from multigrasp.service import schemas
from multigrasp.service.logging import request_id_var

log = logging.getLogger("multigrasp.service")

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


class ServiceError(Exception):
    """An answer other than 2xx raised from a dependency or route (401, 503 not ready, …);
    the handler below turns it into the error body."""

    def __init__(
        self, status: int, code: str, message: str, field: str | None = None, headers: dict | None = None
    ):
        super().__init__(message)
        self.status, self.code, self.message, self.field, self.headers = status, code, message, field, headers


def error_response(
    status: int, code: str, message: str, field: str | None = None, headers=None
) -> JSONResponse:
    body = {"error": {"code": code, "message": message, "field": field}}
    return JSONResponse(body, status_code=status, headers=headers)


def internal_error() -> JSONResponse:
    return error_response(500, "internal", f"internal error; report request id {request_id_var.get()}", None)


def _is_branch_label(part: Any) -> bool:
    """pydantic names union branches in ``loc`` (``PoseIn``, ``list[...]``, ``function-after[…]``);
    they are not fields of the request (all of which are lower_case, but for CameraInfo's
    one-letter matrices K, D, R, P)."""
    text = str(part)
    return len(text) > 1 and (text[0].isupper() or "[" in text or "-" in text)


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
    msg, field = validation_message(exc)
    return error_response(422, "invalid_input", msg, field)


def validation_message(exc: ValidationError | RequestValidationError) -> tuple[str, str]:
    """(message, dotted field) of a validation failure, as every 422 states it."""
    errors = exc.errors()
    if not errors:
        return "invalid request", "body"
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
    return f"{msg}{more}", field


_HTTP_CODES = {404: "not_found", 405: "method_not_allowed", 401: "unauthorized", 503: "unavailable"}


async def _service_error(request: Request, exc: ServiceError) -> JSONResponse:
    return error_response(exc.status, exc.code, exc.message, exc.field, exc.headers)


async def _input_error(request: Request, exc: InputError) -> JSONResponse:
    return error_response(getattr(exc, "status", 422), exc.code, exc.message, exc.field)


async def _request_validation(request: Request, exc: RequestValidationError) -> JSONResponse:
    return validation_error(exc)


async def _http_error(request: Request, exc: StarletteHTTPException) -> JSONResponse:
    code = _HTTP_CODES.get(exc.status_code, "http_error")
    return error_response(exc.status_code, code, str(exc.detail), None, exc.headers)


async def _internal(request: Request, exc: Exception) -> JSONResponse:
    log.exception("internal error")
    return internal_error()


def add_exception_handlers(app: FastAPI) -> None:
    """One JSON shape for everything the app answers, bugs included."""
    app.add_exception_handler(ServiceError, _service_error)  # type: ignore[arg-type]
    app.add_exception_handler(InputError, _input_error)  # type: ignore[arg-type]
    app.add_exception_handler(RequestValidationError, _request_validation)  # type: ignore[arg-type]
    app.add_exception_handler(StarletteHTTPException, _http_error)  # type: ignore[arg-type]
    app.add_exception_handler(Exception, _internal)
