"""Start one local ``multigrasp serve`` per system model, for runs that are not pointed at
services already running (``clear-table --model 5type=models/default.pt``, the benchmark).

Why subprocesses of the real command: the benchmark must measure the service a robot talks
to — the same uvicorn app, sockets and micro-batcher — not an in-process shortcut.
"""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from contextlib import contextmanager
from pathlib import Path

import httpx

from multigrasp.net import free_port


class LocalServer:
    """A ``multigrasp serve`` process on 127.0.0.1 with its log file.

    ``argv`` replaces the command (e.g. the image's entrypoint; the port then comes from
    ``MULTIGRASP_PORT``); ``env`` is merged over a copy of this process's environment
    without its ``MULTIGRASP_*`` variables, so a caller's settings never leak in by accident.
    """

    def __init__(
        self,
        model: str | Path | None,
        log_path: str | Path,
        threads: int = 1,
        extra_env: dict | None = None,
        argv: list[str] | None = None,
        cwd: str | Path | None = None,
        port: int | None = None,
    ):
        self.port = port or free_port()
        self.url = f"http://127.0.0.1:{self.port}"
        self.log_path = Path(log_path)
        env = {k: v for k, v in os.environ.items() if not k.startswith("MULTIGRASP_")}
        env.update(
            {
                "OMP_NUM_THREADS": str(threads),
                "MKL_NUM_THREADS": str(threads),
                "MULTIGRASP_TORCH_THREADS": str(threads),
                "MULTIGRASP_LOG_LEVEL": "warning",
            }
        )
        env.update(extra_env or {})
        if argv is None:
            cmd = [
                sys.executable,
                "-m",
                "multigrasp.cli",
                "serve",
                "--host",
                "127.0.0.1",
                "--port",
                str(self.port),
            ]
            if model is not None:
                cmd += ["--model", str(model)]
        else:
            cmd, env["MULTIGRASP_PORT"] = list(argv), str(self.port)
        self.log_path.parent.mkdir(parents=True, exist_ok=True)
        with open(self.log_path, "wb") as log:
            self.proc = subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT, env=env, cwd=cwd)

    def wait_ready(self, timeout: float = 300.0) -> None:
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            if self.proc.poll() is not None:
                raise RuntimeError(
                    f"multigrasp serve exited with {self.proc.returncode}:\n"
                    f"{self.log_path.read_text()[-3000:]}"
                )
            try:
                r = httpx.get(f"{self.url}/readyz", timeout=2)
                if r.status_code == 200:
                    return
                body = r.json() if r.status_code == 503 else {}
                if body.get("failed"):  # will never be ready: say why now
                    raise RuntimeError(
                        f"multigrasp serve cannot start: {body.get('reason')}; log {self.log_path}"
                    )
            except (httpx.HTTPError, ValueError):
                pass
            time.sleep(0.3)
        raise RuntimeError(
            f"multigrasp serve not ready after {timeout:.0f} s; log {self.log_path}:\n"
            f"{self.log_path.read_text()[-3000:]}"
        )

    def stop(self) -> None:
        if self.proc.poll() is None:
            self.proc.send_signal(signal.SIGTERM)
            try:
                self.proc.wait(timeout=30)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait()


@contextmanager
def serving(models: dict[str, str | Path], log_dir: str | Path, threads: int = 1, env: dict | None = None):
    """Start a server per distinct model file; yields system → URL. Systems sharing one
    model file share one server. ``env`` is each server's extra environment (e.g.
    ``MULTIGRASP_GRIPPER`` for a model of another hand version)."""
    servers: dict[str, LocalServer] = {}
    try:
        for path in dict.fromkeys(str(m) for m in models.values()):
            log = Path(log_dir) / f"serve-{Path(path).stem}.log"
            servers[path] = LocalServer(path, log, threads, extra_env=env)
        for s in servers.values():
            s.wait_ready()
        yield {system: servers[str(m)].url for system, m in models.items()}
    finally:
        for s in servers.values():
            s.stop()


__all__ = ["LocalServer", "serving"]
