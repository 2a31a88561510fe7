"""What routes reach through dependencies: settings, metrics, the worker's state, the engine.

The objects live on ``app.state`` (one app per worker process, made by ``create_app``);
routes name them as typed parameters instead of reaching into the request.
"""

from __future__ import annotations

from typing import Annotated

from fastapi import Depends, Request

from multigrasp.service.engine import Engine
from multigrasp.service.errors import ServiceError
from multigrasp.service.metrics import Metrics
from multigrasp.service.settings import Settings
from multigrasp.service.state import ServiceState


async def get_settings(request: Request) -> Settings:
    return request.app.state.settings


async def get_metrics(request: Request) -> Metrics:
    return request.app.state.metrics


async def get_state(request: Request) -> ServiceState:
    return request.app.state.service


async def ready_engine(request: Request) -> Engine:
    """The loaded :class:`~multigrasp.service.engine.Engine`, or 503 + Retry-After while it loads (or after loading failed)."""
    state: ServiceState = request.app.state.service
    if not state.ready.is_set():
        raise ServiceError(
            503,
            "model_load_failed" if state.load_error else "not_ready",
            state.load_error or "the model is still loading; retry shortly",
            None,
            {"Retry-After": str(state.settings.retry_after_s)},
        )
    return state.engine


SettingsDep = Annotated[Settings, Depends(get_settings)]
MetricsDep = Annotated[Metrics, Depends(get_metrics)]
StateDep = Annotated[ServiceState, Depends(get_state)]
ReadyEngine = Annotated[Engine, Depends(ready_engine)]
