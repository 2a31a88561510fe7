"""``multigrasp serve``: run the HTTP service (uvicorn; several workers under its supervisor).

Why options become environment variables: every worker process builds its app from the
environment (``create_app`` reads ``MULTIGRASP_*``), so ``--model`` must reach them the same
way a container's ``-e MULTIGRASP_MODEL_PATH=…`` does. Settings are validated here first, so a
bad variable or a missing model file stops the command with a clear message and exit code 2.

With ``--workers N > 1`` uvicorn's supervisor runs N processes on one socket and replaces any
that dies; Prometheus metrics then go through ``PROMETHEUS_MULTIPROC_DIR`` so that a scrape of
any worker reports the whole service.

CPU settings (``CPU_ENV``): passive OpenMP waiting, so idle torch threads do not spin against
the proposal side and other processes, and glibc malloc thresholds high enough that big
activations are not mmap'd and unmapped on every forward pass
(``docs/pointconv-cpu.md``). glibc and OpenMP read them only at process start,
so when one is missing the command re-executes itself (same pid) with it set; the image's
``ENV`` sets them already, and a value the user set is never overridden.
"""

from __future__ import annotations

import argparse
import os
import shutil
import sys
import tempfile

CPU_ENV = {
    "OMP_WAIT_POLICY": "PASSIVE",
    "MALLOC_MMAP_THRESHOLD_": str(1 << 30),
    "MALLOC_TRIM_THRESHOLD_": str(1 << 30),
}
ENV = {"host": "HOST", "port": "PORT", "model": "MODEL_PATH", "workers": "WORKERS", "log_level": "LOG_LEVEL"}


def configure(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--host", help="bind address (default 127.0.0.1; MULTIGRASP_HOST)")
    parser.add_argument("--port", type=int, help="port (default 8000; MULTIGRASP_PORT)")
    parser.add_argument("--model", help="model file (default models/default.pt; MULTIGRASP_MODEL_PATH)")
    parser.add_argument("--workers", type=int, help="worker processes (default 1; MULTIGRASP_WORKERS)")
    parser.add_argument("--log-level", choices=["debug", "info", "warning", "error"])
    parser.epilog = (
        "Every other setting is an environment variable MULTIGRASP_*; see the README's settings table."
    )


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


def _reexec_with_cpu_env() -> None:
    """Restart this very command with ``CPU_ENV`` in the environment, if something is
    missing and we are the ``multigrasp serve`` process itself (not a caller importing it)."""
    missing = {k: v for k, v in CPU_ENV.items() if k not in os.environ}
    if not missing or os.environ.get("_MULTIGRASP_CPU_ENV_SET") or "serve" not in sys.argv[1:2]:
        return
    env = {**os.environ, **missing, "_MULTIGRASP_CPU_ENV_SET": "1"}
    os.execve(sys.executable, [sys.executable, "-m", "multigrasp.cli", *sys.argv[1:]], env)


def main(args: argparse.Namespace) -> int:
    _reexec_with_cpu_env()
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
        if (
            metrics_dir
            and metrics_dir.startswith(tempfile.gettempdir())
            and "multigrasp-metrics-" in metrics_dir
        ):
            shutil.rmtree(metrics_dir, ignore_errors=True)
    return 0
