"""Service settings: environment variables with the prefix ``MULTIGRASP_``, validated at start-up.

Why pydantic-settings: a robot cell configures the container through its environment; a typo
(``MULTIGRASP_WORKERS=two``) or a missing model file must stop the service at start-up with a
message that names the variable, not surface as a 500 on the first request.

Every field below is one variable, e.g. ``model_path`` ↔ ``MULTIGRASP_MODEL_PATH``. Lists
(``MULTIGRASP_CORS_ORIGINS``) are JSON arrays or comma-separated strings. The optional
features' settings hang off this tree (``settings.outcomes``, ``settings.ui``) and keep their
flat variable names (``MULTIGRASP_OUTCOMES_URL``, ``MULTIGRASP_UI_RECENT``): each feature's
class reads its own variables, so ``create_app(settings)`` is handed everything at once.
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import Annotated, Literal

from pydantic import Field, SecretStr, ValidationError, field_validator, model_validator
from pydantic_settings import BaseSettings, NoDecode, SettingsConfigDict

from multigrasp.envsettings import ENV_PREFIX, invalid_variables
from multigrasp.gripper import DEFAULT_GRIPPER
from multigrasp.outcomes.settings import OutcomeSettings
from multigrasp.service.ui.settings import UISettings

DEFAULT_MODEL = Path("models/default.pt")


class SettingsError(RuntimeError):
    """The environment does not describe a service that can start; the message says why."""


class Settings(BaseSettings):
    """All knobs of the HTTP service. Defaults suit one robot cell on a small CPU box."""

    model_config = SettingsConfigDict(env_prefix=ENV_PREFIX, extra="ignore", frozen=True)

    # --- model and compute -----------------------------------------------------------------
    model_path: Path = Field(DEFAULT_MODEL, description="model file loaded at start-up")
    gripper: str = Field(DEFAULT_GRIPPER, description="gripper spec name or path to a .toml")
    device: Literal["cpu"] = Field(
        "cpu", description="torch device for scoring (the Scorer runs on the CPU only)"
    )
    torch_threads: int = Field(0, ge=0, le=256, description="torch intra-op threads (0 = torch default)")
    mirror_average: bool | None = Field(
        None,
        description="score each crop and its y-mirror and average (half the score-stage time when false); "
        "unset: as the model card says",
    )
    warmup: bool = Field(True, description="score one dummy batch before reporting ready")

    # --- HTTP ------------------------------------------------------------------------------
    host: str = Field("127.0.0.1", description="bind address (the container sets 0.0.0.0)")
    port: int = Field(8000, ge=1, le=65535)
    workers: int = Field(
        1, ge=1, le=64, description="worker processes (uvicorn supervisor restarts dead ones)"
    )
    graceful_timeout_s: float = Field(
        30.0, ge=0, le=600, description="on SIGTERM, wait this long for in-flight requests"
    )
    log_level: Literal["debug", "info", "warning", "error"] = "info"
    log_json: bool = Field(True, description="structured JSON logs (one object per line)")

    # --- limits and overload ------------------------------------------------------------------
    max_body_bytes: int = Field(64 * 2**20, ge=1024, description="request body limit (413 above it)")
    max_points: int = Field(2_000_000, ge=1, description="points per request, all clouds (413 above it)")
    max_clouds: int = Field(8, ge=1, le=64)
    max_candidates: int = Field(4000, ge=2, description="largest num_candidates a request may ask for")
    concurrency: int = Field(2, ge=1, le=64, description="requests processed at once (proposal threads)")
    max_queue: int = Field(8, ge=0, description="requests waiting beyond `concurrency`; more get 503")
    retry_after_s: int = Field(1, ge=1, description="Retry-After seconds sent with a 503")
    shed_linger_bytes: int | None = Field(
        None,
        ge=0,
        description="a shed upload up to this size is skipped on a kept-alive connection so the client reads the "
        "503 (costs reading it); larger ones, and 0, get Connection: close at once; unset: max_body_bytes",
    )
    request_timeout_s: float = Field(
        30.0,
        gt=0,
        le=3600,
        description="time budget of one POST /grasps (body, queue, detection); 408/503/504 after it",
    )
    batch_max_candidates: int = Field(2048, ge=1, description="largest micro-batch handed to the model")
    batch_wait_ms: float = Field(2.0, ge=0, le=1000, description="how long the scorer waits to fill a batch")

    # --- access ----------------------------------------------------------------------------
    api_key: SecretStr | None = Field(None, description="if set, requests need `Authorization: Bearer KEY`")
    auth_metrics: bool = Field(True, description="with an API key: /metrics needs it too")
    auth_health: bool = Field(False, description="with an API key: /healthz and /readyz need it too")
    cors_origins: Annotated[list[str], NoDecode] = Field(
        default_factory=list, description="allowed CORS origins; empty = CORS off"
    )

    # --- features: each reads its own MULTIGRASP_* variables ---------------------------------
    outcomes: Annotated[OutcomeSettings, NoDecode] = Field(
        default_factory=OutcomeSettings, description="outcome storage (multigrasp.outcomes.settings)"
    )
    ui: Annotated[UISettings, NoDecode] = Field(
        default_factory=UISettings,
        description="the web page and its buffers (multigrasp.service.ui.settings)",
    )

    @model_validator(mode="before")
    @classmethod
    def _feature_flags_are_not_trees(cls, data: object) -> object:
        """``MULTIGRASP_OUTCOMES`` and ``MULTIGRASP_UI`` are the features' on/off switches,
        read by their own classes; the environment source also offers them for the tree's
        fields of the same name, where a string is dropped so the default factory reads it."""
        if isinstance(data, dict) and any(isinstance(data.get(k), str) for k in ("outcomes", "ui")):
            return {k: v for k, v in data.items() if not (k in ("outcomes", "ui") and isinstance(v, str))}
        return data

    @field_validator("cors_origins", mode="before")
    @classmethod
    def _split_origins(cls, value: object) -> object:
        if isinstance(value, str):
            text = value.strip()
            if text.startswith("["):
                import json

                return json.loads(text)
            return [part.strip() for part in text.split(",") if part.strip()]
        return value

    @field_validator("api_key", mode="before")
    @classmethod
    def _empty_key_is_none(cls, value: object) -> object:
        return None if value == "" else value

    @field_validator("api_key")
    @classmethod
    def _key_long_enough(cls, value: SecretStr | None) -> SecretStr | None:
        if value is not None and len(value.get_secret_value()) < 16:
            raise ValueError("must be at least 16 characters (use e.g. `openssl rand -hex 32`)")
        return value

    @model_validator(mode="after")
    def _model_file_exists(self) -> Settings:
        path = self.model_path
        if not path.is_file():
            raise ValueError(
                f"model file {str(path)!r} does not exist (set {ENV_PREFIX}MODEL_PATH or pass --model)"
            )
        if not os.access(path, os.R_OK):
            raise ValueError(f"model file {str(path)!r} is not readable by this user")
        return self


def load_settings(**overrides: object) -> Settings:
    """Settings from the environment (plus explicit overrides), or :class:`SettingsError`
    with one line per bad variable, named as the operator wrote it."""
    try:
        return Settings(**overrides)
    except ValidationError as exc:
        raise SettingsError("invalid service settings:\n" + invalid_variables(exc, "model_path")) from None
