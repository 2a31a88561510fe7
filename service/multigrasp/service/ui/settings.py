"""Settings of the web page and its recent-requests buffer (``MULTIGRASP_UI*``).

Why a settings class of its own (like :mod:`multigrasp.outcomes.settings`): the page is an
optional part of the service with its own knobs; the service's
:class:`~multigrasp.service.settings.Settings` carries it as ``settings.ui``.
"""

from __future__ import annotations

from pydantic import Field
from pydantic_settings import BaseSettings, SettingsConfigDict

from multigrasp.envsettings import ENV_PREFIX


class UISettings(BaseSettings):
    """The page at ``GET /ui`` and the in-memory buffer of recent requests it shows."""

    model_config = SettingsConfigDict(env_prefix=ENV_PREFIX, extra="ignore", frozen=True)

    ui: bool = Field(True, description="serve the page at /ui and keep the recent-requests buffer")
    ui_recent: int = Field(
        20, ge=1, le=1000, description="requests kept for GET /requests/recent (newest first)"
    )
    ui_recent_points: int = Field(
        20_000,
        ge=100,
        le=500_000,
        description="points kept per recent request (the cloud downsampled for display)",
    )
    ui_stats_window_s: float = Field(
        60.0, gt=0, le=3600, description="window of /stats rates and latency quantiles"
    )
