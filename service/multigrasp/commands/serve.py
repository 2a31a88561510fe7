"""``multigrasp serve``: run the HTTP service (uvicorn; several workers under its supervisor).

Why options become environment variables: every worker process builds its app from the
environment (``create_app`` reads ``MULTIGRASP_*``), so ``--model`` must reach them the same
way a container's ``-e MULTIGRASP_MODEL_PATH=…`` does. Settings are validated here first, so a
bad variable or a missing model file stops the command with a clear message and exit code 2.

With ``--workers N > 1`` uvicorn's supervisor runs N processes on one socket and replaces any
that dies; Prometheus metrics then go through ``PROMETHEUS_MULTIPROC_DIR`` so that a scrape of
any worker reports the whole service.
"""

from __future__ import annotations

import argparse
import os
import shutil
import sys
import tempfile

ENV = {"host": "HOST", "port": "PORT", "model": "MODEL_PATH", "workers": "WORKERS", "log_level": "LOG_LEVEL"}


def configure(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--host", help="bind address (default 127.0.0.1; MULTIGRASP_HOST)")
    parser.add_argument("--port", type=int, help="port (default 8000; MULTIGRASP_PORT)")
    parser.add_argument("--model", help="model file (default models/default.pt; MULTIGRASP_MODEL_PATH)")
    parser.add_argument("--workers", type=int, help="worker processes (default 1; MULTIGRASP_WORKERS)")
    parser.add_argument("--log-level", choices=["debug", "info", "warning", "error"])
    parser.epilog = "Every other setting is an environment variable MULTIGRASP_*; see the README's settings table."


def _multiprocess_metrics_dir() -> str:
    path = os.environ.get("PROMETHEUS_MULTIPROC_DIR")
    if path:
        os.makedirs(path, exist_ok=True)
        for name in os.listdir(path):  # stale samples of a previous run would be summed in
            if name.endswith(".db"):
                os.remove(os.path.join(path, name))
    else:
        path = tempfile.mkdtemp(prefix="multigrasp-metrics-")
        os.environ["PROMETHEUS_MULTIPROC_DIR"] = path
    return path


def main(args: argparse.Namespace) -> int:
    for attr, var in ENV.items():
        value = getattr(args, attr, None)
        if value is not None:
            os.environ[f"MULTIGRASP_{var}"] = str(value)

    from multigrasp.service.logging import configure as configure_logging
    from multigrasp.service.logging import log_config
    from multigrasp.service.settings import SettingsError, load_settings

    try:
        settings = load_settings()
    except SettingsError as exc:
        print(f"multigrasp serve: {exc}", file=sys.stderr)
        return 2

    import uvicorn

    configure_logging(settings.log_level, settings.log_json)
    metrics_dir = _multiprocess_metrics_dir() if settings.workers > 1 else None
    try:
        uvicorn.run(
            "multigrasp.service.app:create_app",
            factory=True,
            host=settings.host,
            port=settings.port,
            workers=settings.workers,
            log_config=log_config(settings.log_level, settings.log_json),
            access_log=False,
            timeout_graceful_shutdown=settings.graceful_timeout_s,
            server_header=False,
        )
    finally:
        if metrics_dir and metrics_dir.startswith(tempfile.gettempdir()) and "multigrasp-metrics-" in metrics_dir:
            shutil.rmtree(metrics_dir, ignore_errors=True)
    return 0
