"""Shared fixtures: free ports, a tiny REAL model, live service processes on 127.0.0.1.

Why a subprocess per server: it is exactly what ``multigrasp serve`` (and the container's
entrypoint) runs — real uvicorn, real sockets, its own Prometheus registry — and a test can
read its JSON log lines. One server is shared by the whole session; tests that need other
settings (an API key, a tiny queue) start their own with :func:`start_server`.

The model is trained for a few seconds on the fixture shard by
``multigrasp.train.quick.train_quick``: real weights for the real gripper spec, never a
random-weights stand-in.
"""

from __future__ import annotations

import json
import os
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

import httpx
import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[1]
FIXTURE_SHARD = ROOT / "tests" / "fixtures" / "shard-fixture.npz"
EXAMPLE_SCENE = ROOT / "service" / "multigrasp" / "examples" / "scene.npz"
QUICK_STEPS = 60

# Keep test servers small on a 2-core machine shared by everyone.
SERVER_ENV = {
    "OMP_NUM_THREADS": "1",
    "MKL_NUM_THREADS": "1",
    "MULTIGRASP_TORCH_THREADS": "1",
    "MULTIGRASP_LOG_JSON": "true",
    "MULTIGRASP_LOG_LEVEL": "info",
}


def free_port() -> int:
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.fixture(scope="session")
def model_path(tmp_path_factory) -> Path:
    """A real model, trained for a few seconds on the fixture shard (seeded)."""
    from multigrasp.train.quick import train_quick

    out = tmp_path_factory.mktemp("model") / "quick.pt"
    train_quick(FIXTURE_SHARD, out, 0, QUICK_STEPS)
    assert out.is_file()
    return out


class Server:
    """A ``multigrasp serve`` process on 127.0.0.1 and the file its logs go to."""

    def __init__(self, proc: subprocess.Popen, url: str, log_path: Path):
        self.proc, self.url, self.log_path = proc, url, log_path

    def logs(self) -> list[dict]:
        out = []
        for line in self.log_path.read_text().splitlines():
            try:
                out.append(json.loads(line))
            except ValueError:
                pass  # non-JSON output (a library printing to stderr)
        return out

    def wait_ready(self, timeout: float = 180.0) -> None:
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            if self.proc.poll() is not None:
                raise RuntimeError(f"server exited with {self.proc.returncode}:\n{self.log_path.read_text()[-4000:]}")
            try:
                if httpx.get(f"{self.url}/readyz", timeout=2).status_code == 200:
                    return
            except httpx.HTTPError:
                pass
            time.sleep(0.2)
        raise RuntimeError(f"server not ready after {timeout} s:\n{self.log_path.read_text()[-4000:]}")

    def stop(self) -> None:
        if self.proc.poll() is None:
            self.proc.send_signal(signal.SIGTERM)
            try:
                self.proc.wait(timeout=30)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait()


def start_server(
    model: Path | None,
    log_dir: Path,
    env: dict[str, str] | None = None,
    argv: list[str] | None = None,
    wait: bool = True,
) -> Server:
    """Start ``multigrasp serve`` (or ``argv``) on a free port; waits for /readyz."""
    port = free_port()
    full_env = {k: v for k, v in os.environ.items() if not k.startswith("MULTIGRASP_")}
    full_env.update(SERVER_ENV)
    full_env.update(env or {})
    cmd = argv or [sys.executable, "-m", "multigrasp.cli", "serve", "--host", "127.0.0.1", "--port", str(port)]
    if argv is None and model is not None:
        cmd += ["--model", str(model)]
    if argv is not None:  # e.g. the image's entrypoint: the port comes from the environment
        full_env["MULTIGRASP_PORT"] = str(port)
    log_path = log_dir / f"server-{port}.log"
    with open(log_path, "wb") as log:
        proc = subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT, env=full_env, cwd=ROOT)
    server = Server(proc, f"http://127.0.0.1:{port}", log_path)
    if wait:
        try:
            server.wait_ready()
        except Exception:
            server.stop()
            raise
    return server


@pytest.fixture(scope="session")
def server(model_path, tmp_path_factory):
    """The shared live service (small limits so the 413 paths are cheap to reach)."""
    srv = start_server(
        model_path,
        tmp_path_factory.mktemp("server"),
        env={"MULTIGRASP_MAX_BODY_BYTES": str(4 * 2**20), "MULTIGRASP_MAX_POINTS": "150000"},
    )
    yield srv
    srv.stop()


@pytest.fixture(scope="session")
def scene() -> dict[str, list[np.ndarray]]:
    """Two camera views of a small tabletop scene: ``clouds`` (camera frame) and ``poses``.

    The bundled example scene, thinned to keep requests small and tests fast."""
    data = np.load(EXAMPLE_SCENE)
    rng = np.random.default_rng(0)
    clouds, poses = [], []
    for i in range(2):
        pts = data[f"points_{i}"].astype(np.float32)
        keep = rng.choice(len(pts), size=min(len(pts), 20000), replace=False)
        clouds.append(pts[np.sort(keep)])
        poses.append(np.asarray(data[f"camera_pose_{i}"], dtype=np.float64))
    return {"clouds": clouds, "poses": poses}


def json_request(scene: dict, **options) -> dict:
    """The JSON body for ``scene`` with nested-list points."""
    clouds = [
        {"points": c.astype(np.float64).tolist(), "camera_pose": np.asarray(p).tolist()}
        for c, p in zip(scene["clouds"], scene["poses"])
    ]
    return {"clouds": clouds, **options}
