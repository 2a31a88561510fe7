"""The FastAPI application: ``create_app(settings) -> FastAPI``, one per worker process.

This is the one place that wires the service: every feature it has, and the order in which
the features that see answered requests run, is read off :func:`create_app`. No feature
patches the app, the engine or the response; each one is handed what it needs here.

The pieces: routers per resource (:mod:`.routes`, the page's :mod:`.ui.routes`), the API key
and other dependencies (:mod:`.auth`, :mod:`.deps`), the middleware (:mod:`.middleware`),
the one error shape (:mod:`.errors`), OpenAPI additions (:mod:`.openapi`), the engine loaded
in the background (:mod:`.state`, :mod:`.engine`), outcome storage
(:mod:`multigrasp.outcomes.service`) and the page's buffers (:mod:`.ui.recent`,
:mod:`.ui.stats`).
"""

from __future__ import annotations

import asyncio
import logging
import os
from collections.abc import AsyncIterator, Callable
from contextlib import AbstractAsyncContextManager, asynccontextmanager

from fastapi import FastAPI
from fastapi.staticfiles import StaticFiles
from prometheus_client import multiprocess

from multigrasp import __version__
from multigrasp.gripper import load_gripper
from multigrasp.outcomes.service import OutcomeService
from multigrasp.service import schemas
from multigrasp.service.engine import Subscriber
from multigrasp.service.errors import add_exception_handlers
from multigrasp.service.metrics import Metrics, multiprocess_dir
from multigrasp.service.middleware import add_middleware
from multigrasp.service.openapi import add_component_schemas, add_links
from multigrasp.service.routes import grasps, model, ops, outcomes
from multigrasp.service.settings import Settings, load_settings
from multigrasp.service.state import ServiceState
from multigrasp.service.ui import routes as ui_routes
from multigrasp.service.ui.recent import RecentRequests
from multigrasp.service.ui.stats import StatsTracker

log = logging.getLogger("multigrasp.service")


def create_app(settings: Settings | None = None) -> FastAPI:
    """The service. ``settings`` default to the environment (``MULTIGRASP_*``).

    Features: detection (``POST /grasps``), health, readiness and metrics, the model card,
    outcome storage (``/grasps/{id}/outcomes``, ``/outcomes/summary``; on with
    ``settings.outcomes.enabled``), ``/gripper`` and ``/stats``, and the web page with its
    recent-requests list (``/ui/``, ``/requests/recent``; on with ``settings.ui.ui``)."""
    settings = settings or load_settings()
    metrics = Metrics()
    store = _outcome_service(settings, metrics)
    recent = RecentRequests(settings.ui.ui_recent, settings.ui.ui_recent_points) if settings.ui.ui else None

    # Subscribers of every answered POST /grasps, called in this order by the engine, which
    # merges what each returns into the response: the store first (it adds `outcome_id`),
    # then the recent list (which shows that id).
    subscribers: list[Subscriber] = []
    if store.enabled:
        subscribers.append(Subscriber("outcomes", store.on_served, timing="store"))
    if recent is not None:
        subscribers.append(Subscriber("recent", recent.record))
    state = ServiceState(settings, metrics, tuple(subscribers))

    app = FastAPI(
        title="multigrasp",
        version=__version__,
        summary="Multi-modal grasp detection for the Robotiq 3-Finger gripper (Corsaro et al., IROS 2021)",
        lifespan=_lifespan(state, store),
    )
    app.state.service, app.state.settings, app.state.metrics = state, settings, metrics
    app.state.outcomes = store
    app.state.ui_stats = StatsTracker(settings.ui.ui_stats_window_s)
    app.state.ui_recent = recent
    add_exception_handlers(app)
    for router in (ops.router, model.router, grasps.router, outcomes.router, ui_routes.info_router):
        app.include_router(router)
    if settings.ui.ui:  # the page: GET /ui/, its static files, /requests/recent
        app.include_router(ui_routes.page_router)
        app.mount("/ui/static", StaticFiles(directory=ui_routes.STATIC_DIR), name="ui-static")
    add_middleware(app, state)
    app.add_middleware(outcomes.TraceOrigin)  # outermost: whether the caller chose the request id
    # these routes read their bodies themselves (size limits, accepted shapes): schemas by hand
    add_component_schemas(app, schemas.GraspRequest, outcomes.OutcomeReport)
    add_links(app)  # which response value feeds which route (OpenAPI links)
    return app


def _outcome_service(settings: Settings, metrics: Metrics) -> OutcomeService:
    """Outcome storage on the service's registry, its series preset for the gripper's types."""
    store = OutcomeService(settings.outcomes, settings.model_path, metrics.registry)
    try:
        store.metrics.preset(list(load_gripper(settings.gripper).type_names))
    except Exception:  # a bad spec is reported by the model load (/readyz), not here
        log.debug("no gripper spec for the outcome series", exc_info=True)
    return store


def _lifespan(
    state: ServiceState, store: OutcomeService
) -> Callable[[FastAPI], AbstractAsyncContextManager[None]]:
    """Start: the outcome writer, then the engine, loaded in the background so /healthz
    answers at once and /readyz tells the truth. Stop: in the reverse order."""

    @asynccontextmanager
    async def lifespan(app: FastAPI) -> AsyncIterator[None]:
        store.start()
        try:
            loader = asyncio.get_running_loop().run_in_executor(None, state.load)
            if state.settings.workers > 1:
                # Under the supervisor a worker that is still loading would take its share of
                # the shared socket's connections only to answer 503: a restarted worker must
                # not accept before it can serve (uvicorn listens once lifespan startup returns).
                await loader
            try:
                yield
            finally:
                await loader
                state.close()
                if multiprocess_dir():  # drop this worker's live gauges from the shared samples
                    multiprocess.mark_process_dead(os.getpid())
        finally:
            await asyncio.to_thread(store.close)

    return lifespan
