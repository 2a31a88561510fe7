"""HTTP endpoints of the outcome store (``multigrasp.outcomes``: the store stays domain code).

* ``POST /grasps/{request_id}/outcomes`` — one or more ``{grasp_id, success, cause?, note?}``;
  ``request_id`` is the response's ``outcome_id`` (the same as its ``request_id`` unless the
  caller chose its own ``X-Request-ID``). 200 recorded (the same report again: 200, nothing
  new), 400 a body that is not JSON (whatever the parser's error), 404 unknown or expired
  request, 422 a grasp id the request did not return, 409 a different outcome for a grasp
  that has one, 413 body too large, 503 + Retry-After while the database is down.
* ``GET /grasps/{request_id}/outcomes`` — what was served and reported for one request.
* ``GET /outcomes/summary`` — per grasp type: executed, succeeded, success rate with a Wilson
  95 % interval, mean predicted probability, Brier score, a 10-bin reliability table.

The same API key as ``/grasps`` guards all three. Ids are 128-bit random (UUID4), so a
request cannot be found by guessing. The database work runs in the outcome service's own
bounded pool (:meth:`~multigrasp.outcomes.service.OutcomeService.call`), never in the
threads other routes share.
"""

from __future__ import annotations

import datetime as dt
import json
import logging
import re
from typing import Annotated, Any, Literal

from fastapi import APIRouter, Query, Request
from fastapi.responses import JSONResponse
from pydantic import BaseModel, ConfigDict, Field, StrictBool, ValidationError, model_validator
from starlette.types import ASGIApp, Receive, Scope, Send

from multigrasp.outcomes.service import OutcomeService, client_chose_id
from multigrasp.outcomes.stats import summarise
from multigrasp.outcomes.store import Conflict, GraspNotServed, NotFound, StoreUnavailable
from multigrasp.service.auth import ApiKey
from multigrasp.service.deps import StateDep
from multigrasp.service.errors import ERROR_RESPONSES, error_response, validation_error
from multigrasp.service.schemas import ErrorResponse

log = logging.getLogger("multigrasp.outcomes")
_UUID = re.compile(r"^[0-9a-fA-F]{8}-?[0-9a-fA-F]{4}-?[0-9a-fA-F]{4}-?[0-9a-fA-F]{4}-?[0-9a-fA-F]{12}$")


class OutcomeIn(BaseModel):
    """What happened when one returned grasp was executed."""

    model_config = ConfigDict(extra="forbid")

    grasp_id: int = Field(ge=0, description="the grasp's `id` in the /grasps response")
    success: StrictBool = Field(description="true: the object was held (and lifted)")
    cause: Literal["missed", "slipped", "dropped", "collision", "other"] | None = Field(
        None, description="why it failed (failures only)"
    )
    note: str | None = Field(None, max_length=1000)

    @model_validator(mode="after")
    def _cause_for_failures(self) -> OutcomeIn:
        if self.success and self.cause is not None:
            raise ValueError("`cause` is for failed grasps; leave it out when success is true")
        return self


class OutcomeReport(BaseModel):
    """``{"outcomes": [...]}``; a bare list or a single outcome object is accepted too."""

    model_config = ConfigDict(extra="forbid")

    outcomes: Annotated[list[OutcomeIn], Field(min_length=1)]


class OutcomeOut(BaseModel):
    grasp_id: int
    type: str
    probability: float
    success: bool
    cause: str | None
    note: str | None
    reported_at: str | None
    new: bool = Field(description="false: this exact outcome had been reported before")


class ReportOut(BaseModel):
    request_id: str
    recorded: int = Field(description="outcomes stored by this call")
    repeated: int = Field(description="outcomes that were already stored, identical")
    outcomes: list[OutcomeOut]


def _service(request: Request) -> OutcomeService:
    return request.app.state.outcomes


def _guard(request: Request) -> JSONResponse | None:
    """404 while outcome storage is off (the key is checked before, by ``ApiKey``)."""
    svc = _service(request)
    if not svc.enabled:
        return error_response(
            404,
            "outcomes_off",
            "outcome storage is off on this service; start it with "
            "MULTIGRASP_OUTCOMES=true (or MULTIGRASP_OUTCOMES_URL=…)",
        )
    return None


def _unavailable(request: Request, exc: Exception) -> JSONResponse:
    svc = _service(request)
    log.warning("outcome store unavailable for a request", extra={"error": str(exc)})
    return error_response(
        503,
        "store_unavailable",
        f"the outcome database is unavailable; retry after {svc.settings.outcomes_retry_after_s} s",
        None,
        headers={"Retry-After": str(svc.settings.outcomes_retry_after_s)},
    )


def _request_key(request_id: str) -> str | None:
    return request_id.replace("-", "").lower() if _UUID.match(request_id) else None


async def _read_limited(request: Request, limit: int) -> bytes | JSONResponse:
    length = request.headers.get("content-length")
    if length is not None and length.isdigit() and int(length) > limit:
        return error_response(
            413,
            "too_large",
            f"body of {length} bytes; an outcome report is at most {limit} "
            "(MULTIGRASP_OUTCOMES_MAX_BODY_BYTES)",
            "body",
        )
    body = bytearray()
    async for chunk in request.stream():
        body += chunk
        if len(body) > limit:
            return error_response(
                413, "too_large", f"body over {limit} bytes (MULTIGRASP_OUTCOMES_MAX_BODY_BYTES)", "body"
            )
    return bytes(body)


def parse_report(body: bytes, max_entries: int) -> OutcomeReport | JSONResponse:
    """The body as an :class:`OutcomeReport`, or the 4xx that says why not. Every failure of
    the JSON parser is a 400 — a syntax error, bad UTF-8, or nesting too deep for it
    (``RecursionError``) — and so is nesting too deep for validation."""
    try:
        payload = json.loads(body)
    except (ValueError, RecursionError) as exc:
        reason = "nested too deeply" if isinstance(exc, RecursionError) else str(exc)
        return error_response(400, "decode_error", f"the body is not JSON ({reason})", "body")
    if isinstance(payload, list):
        payload = {"outcomes": payload}
    elif isinstance(payload, dict) and "outcomes" not in payload:
        payload = {"outcomes": [payload]}
    try:
        report = OutcomeReport.model_validate(payload)
    except ValidationError as exc:
        return validation_error(exc)
    except RecursionError:
        return error_response(
            400, "decode_error", "the body is nested too deeply to be an outcome report", "body"
        )
    if len(report.outcomes) > max_entries:
        return error_response(
            413,
            "too_large",
            f"{len(report.outcomes)} outcomes; at most {max_entries} per report (MULTIGRASP_OUTCOMES_MAX_ENTRIES)",
            "outcomes",
        )
    return report


router = APIRouter(tags=["outcomes"])
_DESCRIPTIONS = {
    404: "unknown or expired request, or outcome storage off",
    409: "a different outcome was reported for this grasp before",
    503: "the outcome database is unavailable; retry after Retry-After s",
}


def _errors(*codes: int) -> dict[int | str, dict[str, Any]]:
    return {
        c: {"model": ErrorResponse, "description": _DESCRIPTIONS[c]}
        if c in _DESCRIPTIONS
        else ERROR_RESPONSES[c]
        for c in codes
    }


@router.post(
    "/grasps/{request_id}/outcomes",
    response_model=ReportOut,
    responses=_errors(400, 401, 404, 409, 413, 422, 503),
    openapi_extra={
        "requestBody": {
            "required": True,
            "content": {"application/json": {"schema": {"$ref": "#/components/schemas/OutcomeReport"}}},
        }
    },
)
async def report_outcomes(request_id: str, request: Request, _: ApiKey):
    """Report what happened when grasps of one response were executed."""
    if (denied := _guard(request)) is not None:
        return denied
    svc = _service(request)
    key = _request_key(request_id)
    if key is None:
        return error_response(
            404, "not_found", "unknown request id: use the `outcome_id` of a /grasps response", "request_id"
        )
    body = await _read_limited(request, svc.settings.outcomes_max_body_bytes)
    if isinstance(body, JSONResponse):
        return body
    report = parse_report(body, svc.settings.outcomes_max_entries)
    if isinstance(report, JSONResponse):
        return report
    try:
        result = await svc.report(key, [o.model_dump() for o in report.outcomes])
    except StoreUnavailable as exc:
        return _unavailable(request, exc)
    except NotFound:
        return error_response(
            404,
            "not_found",
            "unknown or expired request id (served requests without outcomes expire "
            "after MULTIGRASP_OUTCOMES_UNREPORTED_HOURS)",
            "request_id",
        )
    except GraspNotServed as exc:
        return error_response(422, "invalid_input", str(exc), f"outcomes[{exc.index}].grasp_id")
    except Conflict as exc:
        return error_response(409, "conflict", str(exc), f"outcomes[{exc.index}]")
    return {
        "request_id": key,
        "recorded": result.recorded,
        "repeated": result.repeated,
        "outcomes": result.outcomes,
    }


@router.get("/grasps/{request_id}/outcomes", responses=_errors(401, 404, 503))
async def read_outcomes(request_id: str, request: Request, _: ApiKey) -> dict[str, Any]:
    """The outcomes reported for one served request (and which grasps it returned)."""
    if (denied := _guard(request)) is not None:
        return denied
    svc = _service(request)
    key = _request_key(request_id)
    try:
        found = await svc.call(svc.served, key) if key else await svc.call(svc.ensure_ready)
    except StoreUnavailable as exc:
        return _unavailable(request, exc)
    if found is None:
        return error_response(404, "not_found", "unknown or expired request id", "request_id")
    return found


@router.get("/outcomes/summary", responses=_errors(401, 404, 422, 503))
async def outcome_summary(
    request: Request,
    _: ApiKey,
    state: StateDep,
    model: Annotated[str | None, Query(max_length=128, description="only this model name")] = None,
    since: Annotated[
        dt.datetime | None, Query(description="only outcomes reported at or after (ISO 8601)")
    ] = None,
    hours: Annotated[float | None, Query(gt=0, le=24 * 3650, description="only the last N hours")] = None,
) -> dict[str, Any]:
    """Success rate with a 95 % interval, mean predicted probability, Brier score and a
    10-bin reliability table, per grasp type (and over all types)."""
    if (denied := _guard(request)) is not None:
        return denied
    svc = _service(request)
    if since is not None and since.tzinfo is None:
        since = since.replace(tzinfo=dt.UTC)
    if hours is not None:
        cut = dt.datetime.now(dt.UTC) - dt.timedelta(hours=hours)
        since = max(since, cut) if since else cut
    engine = state.engine
    order = list(engine.spec.type_names) if engine is not None else None

    def compute() -> dict:
        svc.ensure_ready()
        return summarise(
            svc.store.calibration_rows(model, since), svc.store.cause_counts(model, since), order
        )

    try:
        body = await svc.call(compute)
    except StoreUnavailable as exc:
        return _unavailable(request, exc)
    body["filters"] = {"model": model, "since": since.isoformat() if since else None}
    return body


class TraceOrigin:
    """Pure ASGI middleware: notes whether the caller chose the request id (``X-Request-ID``),
    so a caller-chosen — possibly guessable — id is never used as the outcome key."""

    def __init__(self, app: ASGIApp) -> None:
        self.app = app

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http":
            return await self.app(scope, receive, send)
        token = client_chose_id.set(any(k == b"x-request-id" for k, _ in scope["headers"]))
        try:
            await self.app(scope, receive, send)
        finally:
            client_chose_id.reset(token)
