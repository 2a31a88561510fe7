"""``POST /grasps``: admission, the time budget, and the engine in a worker thread.

Path of a request and why each step is where it is: the key check and readiness
(dependencies); **admission** — at most ``concurrency + max_queue`` requests are admitted,
the next gets 503 + ``Retry-After`` at once instead of waiting in an unbounded queue (the
shedder answers most of those before the app, ``limits.Shedder``); the admitted request waits
for one of ``concurrency`` processing slots (``queue_depth``); then in a worker thread — never
on the event loop — the engine decodes the body, validates it, runs the pipeline and
serialises the response, EVAL merged across requests by the ``MicroBatcher``. Every step is
inside the request's time budget (``limits.Budget``).
"""

from __future__ import annotations

import asyncio
import contextvars
import logging

from fastapi import APIRouter, Request
from fastapi.responses import Response
from pydantic import ValidationError
from starlette.requests import ClientDisconnect

from multigrasp.errors import InputError
from multigrasp.service import schemas
from multigrasp.service.auth import ApiKey
from multigrasp.service.deps import ReadyEngine, StateDep
from multigrasp.service.errors import ERROR_RESPONSES, error_response, internal_error, validation_error
from multigrasp.service.limits import Budget, BudgetExceeded
from multigrasp.service.logging import request_id_var
from multigrasp.service.openapi import grasps_request_body

log = logging.getLogger("multigrasp.service")

router = APIRouter(tags=["grasps"])


@router.post(
    "/grasps",
    response_model=schemas.GraspResponse,
    responses=dict(ERROR_RESPONSES),
    openapi_extra={"requestBody": grasps_request_body()},
)
async def grasps(request: Request, _: ApiKey, engine: ReadyEngine, state: StateDep):
    """Ranked grasps for one scene: clouds + camera poses in, (pose, type, probability) out."""
    settings, metrics = state.settings, state.metrics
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
            fut = asyncio.get_running_loop().run_in_executor(
                state.executor,
                ctx.run,
                engine.handle,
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
    except ClientDisconnect:  # the caller hung up mid-body: nobody to answer, and not our bug (no 500)
        log.info("client disconnected before sending the whole body")
        return Response(status_code=499)  # the status nginx logs for it; only the metrics see it
    except Exception:
        log.exception("request failed")
        return internal_error()
    finally:
        if not budget.late:
            state.admitted -= 1
    return Response(content, media_type="application/json")
