"""Optional parts of the install: which extra a verb needs, and a clear error when it is missing.

The base install (``pip install multigrasp``, and the container image) is what serving needs;
the simulator, training and Ray come as extras (``[sim]``, ``[train]``, ``[cluster]``). The
packages of each extra are read from the installed package's own metadata (pyproject.toml),
so this module never keeps a second list of them.
"""

from __future__ import annotations

import re
from importlib import metadata

DIST = "multigrasp"


class MissingExtra(RuntimeError):
    """A verb or option needs an extra that is not installed (the message says how to get it)."""


def _requirements(extra: str) -> list[str]:
    """Distribution names the extra ``extra`` adds, from the installed metadata."""
    names = []
    for req in metadata.requires(DIST) or []:
        marker = re.search(r"""extra\s*==\s*["']([^"']+)["']""", req)
        if marker and marker.group(1) == extra:
            names.append(re.match(r"[A-Za-z0-9_.\-]+", req).group(0))
    return names


def missing(extra: str) -> list[str]:
    """Distributions of ``extra`` that are not installed (empty when multigrasp itself is not
    installed, e.g. run from a source tree: nothing to compare with)."""
    try:
        names = _requirements(extra)
    except metadata.PackageNotFoundError:
        return []
    out = []
    for name in names:
        try:
            metadata.version(name)
        except metadata.PackageNotFoundError:
            out.append(name)
    return out


def require(extra: str, what: str) -> None:
    """Raise :class:`MissingExtra` naming ``extra`` if any of its packages is missing."""
    absent = missing(extra)
    if absent:
        raise MissingExtra(
            f"{what} needs the [{extra}] extra, which is not installed (missing: {', '.join(absent)}); "
            f"install it with: pip install 'multigrasp[{extra}]' (from a checkout: pip install '.[{extra}]' "
            f"or make install)"
        )
