"""The FastAPI application: ``create_app(settings) -> FastAPI``, one per worker process.

The pieces: routers per resource (:mod:`.routes`, ``multigrasp.outcomes.api``,
:mod:`.ui`), the API key and other dependencies (:mod:`.auth`, :mod:`.deps`), the
middleware (:mod:`.middleware`), the one error shape (:mod:`.errors`), OpenAPI additions
(:mod:`.openapi`) and the engine loaded in the background (:mod:`.state`, :mod:`.engine`).
"""

from __future__ import annotations

import asyncio
import os
from contextlib import asynccontextmanager

from fastapi import FastAPI

from multigrasp import __version__
from multigrasp.outcomes.api import install as install_outcomes
from multigrasp.service import schemas
from multigrasp.service.errors import add_exception_handlers
from multigrasp.service.metrics import Metrics, multiprocess_dir
from multigrasp.service.middleware import add_middleware
from multigrasp.service.openapi import add_component_schemas
from multigrasp.service.routes import grasps, model, ops
from multigrasp.service.settings import Settings, load_settings
from multigrasp.service.state import ServiceState
from multigrasp.service.ui import install as install_ui


def create_app(settings: Settings | None = None) -> FastAPI:
    """The service. ``settings`` default to the environment (``MULTIGRASP_*``)."""
    settings = settings or load_settings()
    state = ServiceState(settings, Metrics())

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

    app = FastAPI(
        title="multigrasp",
        version=__version__,
        summary="Multi-modal grasp detection for the Robotiq 3-Finger gripper (Corsaro et al., IROS 2021)",
        lifespan=lifespan,
    )
    app.state.service, app.state.settings, app.state.metrics = state, settings, state.metrics
    add_exception_handlers(app)
    for router in (ops.router, model.router, grasps.router):
        app.include_router(router)
    add_middleware(app, state)
    add_component_schemas(app, schemas.GraspRequest)
    install_outcomes(app, state)  # POST /grasps/{id}/outcomes, GET /outcomes/summary; then the
    install_ui(app, state)  # page: GET /ui/, /gripper, /stats, /requests/recent (after outcomes)
    return app
