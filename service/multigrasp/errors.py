"""Errors for bad input: a ``ValueError`` subclass that names the offending field and the fix.

Why one type: the service maps it to a 4xx JSON error ``{"error": {"code", "message",
"field"}}`` and the CLI prints it, so every stage raises the same thing.
"""

from __future__ import annotations


class InputError(ValueError):
    """Bad caller input. ``field`` is the HTTP API's JSON path of the value (``clouds[1].points``,
    ``clouds[0].camera_pose.quaternion``, ``target.box``): one vocabulary for the core and the
    API, so the service passes it through as it is. From Python, ``clouds[i].points`` is the
    i-th cloud, ``clouds[i].camera_pose`` the i-th camera pose, ``target.*`` the ``target_*``
    options."""

    code = "invalid_input"

    def __init__(self, message: str, field: str | None = None, code: str | None = None):
        super().__init__(message)
        self.message = message
        self.field = field
        if code:
            self.code = code

    def __str__(self) -> str:
        return f"{self.field}: {self.message}" if self.field else self.message
