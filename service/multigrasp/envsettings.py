"""What every settings class of the package shares: the ``MULTIGRASP_`` prefix and one line
per bad variable when the environment does not validate.

Why a module of its own: the service's settings, outcome storage's and the page's all read
the same environment; outcome storage is also read by the CLI without the service, so the
shared part lives below both.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from pydantic import ValidationError

ENV_PREFIX = "MULTIGRASP_"


def invalid_variables(exc: ValidationError, default: str = "") -> str:
    """One line per bad variable of ``exc``, ``  MULTIGRASP_NAME: what is wrong``, named as
    the operator writes it; ``default`` names an error of the whole object (no field)."""
    lines = []
    for err in exc.errors():
        name = ".".join(str(p) for p in err["loc"]) or default
        lines.append(f"  {ENV_PREFIX}{name.upper()}: {err['msg'].removeprefix('Value error, ')}")
    return "\n".join(lines)
