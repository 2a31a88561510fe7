"""Exceptions of the client: each carries what the server said (status, code, message, field).

Why a hierarchy: robot code wants to tell "my request is wrong" (fix the call, don't retry)
from "the service is busy or down" (retry later, or fall back) without parsing strings.
"""

from __future__ import annotations


class GraspServiceError(Exception):
    """Base class. ``status`` is the HTTP status (None when no answer came back)."""

    def __init__(
        self,
        message: str,
        *,
        status: int | None = None,
        code: str | None = None,
        field: str | None = None,
        request_id: str | None = None,
    ):
        super().__init__(message)
        self.message = message
        self.status = status
        self.code = code
        self.field = field
        self.request_id = request_id

    def __str__(self) -> str:
        where = f" [{self.field}]" if self.field else ""
        status = f"HTTP {self.status} " if self.status else ""
        rid = f" (request {self.request_id})" if self.request_id else ""
        return f"{status}{self.code or 'error'}{where}: {self.message}{rid}"


class InvalidRequest(GraspServiceError):
    """4xx: the request is wrong (bad field, too large, unsupported encoding). Not retried."""


class Unauthorized(InvalidRequest):
    """401: missing or wrong API key."""


class ServiceUnavailable(GraspServiceError):
    """503 after all retries: the service is overloaded or its model is not ready."""


class ServerError(GraspServiceError):
    """5xx other than 503: a bug in the service; the message is the server's."""


class ConnectionFailed(GraspServiceError):
    """No answer after all retries (refused, reset, timed out)."""
