"""``GET /healthz``, ``/readyz``, ``/metrics``: what orchestrators and Prometheus read."""

from __future__ import annotations

from fastapi import APIRouter
from fastapi.responses import JSONResponse, Response

from multigrasp.service import schemas
from multigrasp.service.auth import HealthKey, MetricsKey
from multigrasp.service.deps import MetricsDep, StateDep
from multigrasp.service.errors import ERROR_RESPONSES

router = APIRouter(tags=["ops"])


@router.get("/healthz", response_model=schemas.Health, responses={401: ERROR_RESPONSES[401]})
async def healthz(_: HealthKey):
    """Liveness: the process answers (says nothing about the model)."""
    return {"status": "ok"}


@router.get(
    "/readyz",
    response_model=schemas.Readiness,
    responses={503: {"model": schemas.Readiness, "description": "not ready"}, 401: ERROR_RESPONSES[401]},
)
async def readyz(_: HealthKey, state: StateDep):
    """Readiness: the model is loaded and warmed up (503 until then, or if loading failed)."""
    if state.ready.is_set():
        return {"ready": True, "model": state.engine.model_ref}
    reason = state.load_error or f"loading model {str(state.settings.model_path)!r}"
    body = {"ready": False, "reason": reason, "model": None, "failed": state.load_error is not None}
    return JSONResponse(body, status_code=503)


@router.get(
    "/metrics",
    response_class=Response,
    responses={
        200: {"content": {"text/plain": {"schema": {"type": "string"}}}},
        401: ERROR_RESPONSES[401],
    },
)
async def metrics_endpoint(_: MetricsKey, metrics: MetricsDep):
    """Prometheus text exposition format."""
    body, content_type = metrics.exposition()
    return Response(body, media_type=content_type)
