"""Shared fixtures and pytest hooks: a tiny REAL model, live service processes on 127.0.0.1,
a small scene. What tests import (``start_server``, ``json_request``, ``ROOT``, the scenes, a
PostgreSQL server) lives in ``tests/helpers/``; this file only holds fixtures and hooks.

Why a subprocess per server: it is exactly what ``multigrasp serve`` (and the container's
entrypoint) runs — real uvicorn, real sockets, its own Prometheus registry — and a test can
read its JSON log lines. One server is shared by the whole session; tests that need other
settings (an API key, a tiny queue) start their own with ``helpers.server.start_server``.

The model is trained for a few seconds on the fixture shard by
``multigrasp.train.quick.train_quick``: real weights for the real gripper spec, never a
random-weights stand-in.
"""

from __future__ import annotations

import os
import sys
import threading
from pathlib import Path

import numpy as np
import pytest
from helpers.paths import FIXTURE_SHARD
from helpers.scenes import tabletop_scene
from helpers.server import GUARD_KEY, start_server

QUICK_STEPS = 60


_EXIT_STATUS: list[int] = []


def pytest_sessionfinish(session, exitstatus) -> None:
    _EXIT_STATUS.append(int(exitstatus))


def pytest_unconfigure(config) -> None:
    """A thread a test forgot to stop must not keep the interpreter (and CI) alive after the
    summary: the run exits with its own status and names the stray threads."""
    stray = [
        t for t in threading.enumerate() if t is not threading.main_thread() and t.is_alive() and not t.daemon
    ]
    if stray:
        sys.stdout.flush()
        sys.stderr.write(
            f"\nconftest: non-daemon threads still running after the session: {stray}; exiting\n"
        )
        sys.stderr.flush()
        os._exit(_EXIT_STATUS[-1] if _EXIT_STATUS else 1)


@pytest.fixture(scope="session")
def model_path(tmp_path_factory) -> Path:
    """A real model, trained for a few seconds on the fixture shard (seeded)."""
    from multigrasp.train.quick import train_quick

    out = tmp_path_factory.mktemp("model") / "quick.pt"
    train_quick(FIXTURE_SHARD, out, 0, QUICK_STEPS)
    assert out.is_file()
    return out


@pytest.fixture(scope="session")
def server(model_path, tmp_path_factory):
    """The shared live service (small limits so the 413 paths are cheap to reach)."""
    srv = start_server(
        model_path,
        tmp_path_factory.mktemp("server"),
        env={"MULTIGRASP_MAX_BODY_BYTES": str(16 * 2**20), "MULTIGRASP_MAX_POINTS": "350000"},
    )
    yield srv
    srv.stop()


@pytest.fixture(scope="session")
def guarded(model_path, tmp_path_factory):
    """A server with an API key and no queue: one request at a time, the next gets 503."""
    srv = start_server(
        model_path,
        tmp_path_factory.mktemp("guarded"),
        env={
            "MULTIGRASP_API_KEY": GUARD_KEY,
            "MULTIGRASP_CONCURRENCY": "1",
            "MULTIGRASP_MAX_QUEUE": "0",
            "MULTIGRASP_RETRY_AFTER_S": "2",
            "MULTIGRASP_REQUEST_TIMEOUT_S": "600",  # a held request (AdmissionHold) keeps its slot
        },
    )
    yield srv
    srv.stop()


@pytest.fixture(scope="session")
def scene() -> dict[str, list[np.ndarray]]:
    """Two camera views of a small tabletop scene: ``clouds`` (camera frame, float32) and
    ``poses`` (4×4 camera→world). Analytic, so requests stay small and tests fast."""
    return tabletop_scene()
