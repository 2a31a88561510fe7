"""The service's web page (``GET /ui/``) and the JSON endpoints it reads.

Why inside the service: a person wiring the service into a cell wants to see the scene and
the ranked hands the service chose, and an operator wants to mark a grasp held or dropped,
without installing anything else. Everything the page needs ships in this package
(``static/``, three.js bundled by ``make ui``): no CDN, no network at run time.

:func:`install` is the one call ``create_app`` makes; see :mod:`.routes` for the endpoints,
:mod:`.recent` for the recent-requests buffer and :mod:`.stats` for the health summary.
"""

from __future__ import annotations

import logging
from typing import Any

from fastapi import FastAPI
from fastapi.staticfiles import StaticFiles

from multigrasp.service.ui.recent import RecentRequests
from multigrasp.service.ui.routes import STATIC_DIR, info_router, page_router
from multigrasp.service.ui.settings import UISettings, load_ui_settings
from multigrasp.service.ui.stats import StatsTracker

log = logging.getLogger("multigrasp.service.ui")


def install(app: FastAPI, state: Any, settings: UISettings | None = None) -> None:
    """Add ``/gripper`` and ``/stats``; with the page on, ``/ui/…`` and ``/requests/recent``,
    and hook the recent-requests buffer into the engine after any hook already there (the
    outcome store's, which puts ``outcome_id`` into the response first)."""
    settings = settings or load_ui_settings()
    app.state.ui_settings = settings
    app.state.ui_stats = StatsTracker(settings.ui_stats_window_s)
    app.include_router(info_router)
    if not settings.ui:
        return
    recent = RecentRequests(settings.ui_recent, settings.ui_recent_points)
    app.state.ui_recent = recent
    previous = state.on_served

    def on_served(*args: Any) -> None:
        if previous is not None:
            previous(*args)
        try:
            recent.record(*args)
        except Exception:  # a display buffer must never fail a request
            log.exception("could not keep the request for the recent list")

    state.on_served = on_served
    app.include_router(page_router)
    app.mount("/ui/static", StaticFiles(directory=STATIC_DIR), name="ui-static")


__all__ = ["install"]
