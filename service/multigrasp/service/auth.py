"""The optional API key: ``Authorization: Bearer KEY``, compared in constant time.

Routes declare what they need as a parameter (``_: ApiKey``); ``/healthz``/``/readyz`` and
``/metrics``/``/stats`` need the key only where ``MULTIGRASP_AUTH_HEALTH`` /
``MULTIGRASP_AUTH_METRICS`` say so. :func:`scope_authorised` is the same rule on raw ASGI
headers, for the overload shedder that answers before the app (``limits.Shedder``).
"""

from __future__ import annotations

import hmac
from typing import Annotated

from fastapi import Depends, Request
from pydantic import SecretStr

from multigrasp.service.errors import ServiceError

UNAUTHORISED = "missing or wrong API key: send the header `Authorization: Bearer <key>`"


def key_ok(api_key: SecretStr | None, header: str) -> bool:
    """No key set: everyone; else the Bearer scheme (any case) and exactly the key."""
    if api_key is None:
        return True
    scheme, _, token = header.partition(" ")
    # compare_digest on bytes of any length: constant time in the token's content
    return scheme.lower() == "bearer" and hmac.compare_digest(
        token.strip().encode(), api_key.get_secret_value().encode()
    )


def scope_authorised(api_key: SecretStr | None):
    """``key_ok`` on an ASGI scope's ``authorization`` header."""

    def check(scope: dict) -> bool:
        header = next((v.decode("latin-1") for k, v in scope["headers"] if k == b"authorization"), "")
        return key_ok(api_key, header)

    return check


async def require_key(request: Request) -> None:
    """401 (counted as a rejection) unless the request carries the key."""
    if not key_ok(request.app.state.settings.api_key, request.headers.get("authorization", "")):
        request.app.state.metrics.rejected.labels("auth").inc()
        raise ServiceError(401, "unauthorized", UNAUTHORISED, "Authorization", {"WWW-Authenticate": "Bearer"})


async def require_key_for_health(request: Request) -> None:
    if request.app.state.settings.auth_health:
        await require_key(request)


async def require_key_for_metrics(request: Request) -> None:
    if request.app.state.settings.auth_metrics:
        await require_key(request)


ApiKey = Annotated[None, Depends(require_key)]
HealthKey = Annotated[None, Depends(require_key_for_health)]
MetricsKey = Annotated[None, Depends(require_key_for_metrics)]
