"""Outcome-storage settings: environment variables ``MULTIGRASP_*``, like the service's own.

Why a settings class of its own: storage is an optional part of the service with its own
knobs, and the CLI (``multigrasp outcomes …``) must find the same database as the service
without loading a model (the service's :class:`~multigrasp.service.settings.Settings`
insists on a readable model file, and carries this class as ``settings.outcomes``).

Storage is off unless ``MULTIGRASP_OUTCOMES=true`` or ``MULTIGRASP_OUTCOMES_URL`` is set.
The default database is the SQLite file ``<data dir>/outcomes.sqlite3``; the data directory
is ``MULTIGRASP_DATA_DIR``, else ``$XDG_DATA_HOME/multigrasp``, else
``~/.local/share/multigrasp``.
"""

from __future__ import annotations

import os
from pathlib import Path

from pydantic import Field, ValidationError, field_validator
from pydantic_settings import BaseSettings, SettingsConfigDict

from multigrasp.envsettings import ENV_PREFIX, invalid_variables

DB_FILE = "outcomes.sqlite3"


def default_data_dir() -> Path:
    """``$XDG_DATA_HOME/multigrasp`` or ``~/.local/share/multigrasp`` (the XDG base-dir rule)."""
    base = os.environ.get("XDG_DATA_HOME") or str(Path.home() / ".local" / "share")
    return Path(base) / "multigrasp"


class OutcomeSettings(BaseSettings):
    """Where outcomes are stored, what is kept, and for how long."""

    model_config = SettingsConfigDict(env_prefix=ENV_PREFIX, extra="ignore", frozen=True)

    outcomes: bool | None = Field(
        None,
        description="store what was served and accept outcome reports (default: on iff OUTCOMES_URL is set)",
    )
    outcomes_url: str | None = Field(
        None, description="SQLAlchemy URL: postgresql://user:pass@host/db (psycopg 3) or sqlite:///path"
    )
    data_dir: Path = Field(default_factory=default_data_dir, description="holds outcomes.sqlite3 by default")
    store_clouds: bool = Field(
        False, description="also store the request's full clouds (≈ 12 bytes per point)"
    )
    outcomes_retention_days: float = Field(
        0.0, ge=0, description="delete served requests older than this; 0 = keep"
    )
    outcomes_retention_rows: int = Field(
        0, ge=0, description="keep at most this many served requests; 0 = no cap"
    )
    outcomes_unreported_hours: float = Field(
        24.0, ge=0, description="a served request with no outcome reported expires after this; 0 = never"
    )
    outcomes_retention_interval_s: float = Field(600.0, gt=0, description="how often retention runs")
    outcomes_queue: int = Field(2000, ge=1, description="served records waiting for the database, at most")
    outcomes_max_body_bytes: int = Field(
        65536, ge=256, description="outcome report body limit (413 above it)"
    )
    outcomes_max_entries: int = Field(1000, ge=1, description="outcomes in one report, at most")
    outcomes_db_timeout_s: float = Field(5.0, gt=0, le=120, description="connect / lock / statement timeout")
    outcomes_retry_after_s: int = Field(5, ge=1, description="Retry-After of a 503 when the database is down")
    outcomes_threads: int = Field(
        4,
        ge=1,
        le=64,
        description="threads for the outcome routes' database work, apart from every other route's",
    )

    @field_validator("outcomes_url", mode="before")
    @classmethod
    def _empty_is_none(cls, value: object) -> object:
        return None if value == "" else value

    @property
    def enabled(self) -> bool:
        return self.outcomes if self.outcomes is not None else self.outcomes_url is not None

    @property
    def url(self) -> str:
        """The database URL (the SQLite default under the data directory when none is set)."""
        if self.outcomes_url:
            return self.outcomes_url
        return f"sqlite:///{(self.data_dir / DB_FILE).resolve()}"


def load_outcome_settings(**overrides: object) -> OutcomeSettings:
    """Settings from the environment, or a ``ValueError`` naming the bad variables."""
    try:
        return OutcomeSettings(**overrides)
    except ValidationError as exc:
        raise ValueError("invalid outcome settings:\n" + invalid_variables(exc)) from None
