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
import socket
import sys
import threading
from pathlib import Path
from typing import Self

import numpy as np
import pytest
from multigrasp.sim.clearing.servers import LocalServer

ROOT = Path(__file__).resolve().parents[1]
FIXTURE_SHARD = ROOT / "tests" / "fixtures" / "shard-fixture.npz"
QUICK_STEPS = 60

# Keep test servers small on a 2-core machine shared by everyone.
SERVER_ENV = {
    "OMP_NUM_THREADS": "1",
    "MKL_NUM_THREADS": "1",
    "MULTIGRASP_TORCH_THREADS": "1",
    "MULTIGRASP_LOG_JSON": "true",
    "MULTIGRASP_LOG_LEVEL": "info",
}


_EXIT_STATUS: list[int] = []


def pytest_sessionfinish(session, exitstatus) -> None:
    _EXIT_STATUS.append(int(exitstatus))


def pytest_unconfigure(config) -> None:
    """A thread a test forgot to stop must not keep the interpreter (and CI) alive after the
    summary: the run exits with its own status and names the stray threads."""
    stray = [t for t in threading.enumerate() if t is not threading.main_thread() and t.is_alive() and not t.daemon]
    if stray:
        sys.stdout.flush()
        sys.stderr.write(f"\nconftest: non-daemon threads still running after the session: {stray}; exiting\n")
        sys.stderr.flush()
        os._exit(_EXIT_STATUS[-1] if _EXIT_STATUS else 1)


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


class Server(LocalServer):
    """The real ``multigrasp serve`` process (``multigrasp.sim.clearing.servers.LocalServer``),
    plus its JSON log lines for the tests that read them."""

    def logs(self) -> list[dict]:
        out = []
        for line in self.log_path.read_text().splitlines():
            try:
                out.append(json.loads(line))
            except ValueError:
                pass  # non-JSON output (a library printing to stderr)
        return out


def start_server(
    model: Path | None,
    log_dir: Path,
    env: dict[str, str] | None = None,
    argv: list[str] | None = None,
    wait: bool = True,
) -> Server:
    """Start ``multigrasp serve`` (or ``argv``) on a free port; waits for /readyz.

    Why the retries: ``free_port`` closes its socket before the server binds the port, and on
    a machine where other test runs start servers and clients the port can be taken in that
    gap. A server that lost the race exits ("address already in use") and is started again
    on another port; one whose port answers /readyz from some *other* process (which took
    the port first) is refused too — it must be our process that listens there."""
    for attempt in range(5):
        port = free_port()
        server = Server(model, log_dir / f"server-{port}.log", extra_env={**SERVER_ENV, **(env or {})},
                        argv=argv, cwd=ROOT, port=port)
        if not wait:
            return server
        try:
            server.wait_ready()
            if listens_on(server.proc.pid, port):
                return server
            server.stop()
        except Exception:
            server.stop()
            if attempt == 4 or "address already in use" not in server.log_path.read_text(errors="replace"):
                raise
    raise RuntimeError("no free port for the server after 5 tries")


def listens_on(pid: int, port: int) -> bool:
    """``pid`` (or one of its children: uvicorn's workers, an entrypoint's exec) listens on ``port``."""
    import psutil

    try:
        proc = psutil.Process(pid)
        procs = [proc, *proc.children(recursive=True)]
    except psutil.Error:
        return False
    for p in procs:
        try:
            if any(c.status == psutil.CONN_LISTEN and c.laddr and c.laddr.port == port
                   for c in p.net_connections(kind="tcp")):
                return True
        except psutil.Error:
            continue
    return False


class AdmissionHold:
    """``n`` requests to ``POST /grasps`` that are admitted and then kept reading their body
    (headers and the first byte sent, the rest held back): while they are open the service's
    admission bound is full *for certain*, whatever the machine's load — the way to test
    shedding without racing threads. ``release()`` sends the rest; each then gets its answer."""

    def __init__(self, url: str, body: bytes, content_type: str, n: int, headers: dict[str, str] | None = None):
        host, port = url.removeprefix("http://").split(":")
        extra = "".join(f"{k}: {v}\r\n" for k, v in (headers or {}).items())
        self.head = (f"POST /grasps HTTP/1.1\r\nHost: {host}\r\nContent-Type: {content_type}\r\n"
                     f"Content-Length: {len(body)}\r\nConnection: close\r\n{extra}\r\n").encode()
        self.body, self.addr, self.n, self.socks = body, (host, int(port)), n, []

    def __enter__(self) -> Self:
        for _ in range(self.n):
            sock = socket.create_connection(self.addr, timeout=600)
            sock.sendall(self.head + self.body[:1])
            self.socks.append(sock)
        return self

    def wait_admitted(self, url: str, headers: dict[str, str] | None = None, timeout: float = 300.0) -> None:
        """Until the service counts the held requests in flight (``/metrics``), so the next
        request is the one over the bound."""
        import time

        import httpx
        from prometheus_client.parser import text_string_to_metric_families

        deadline = time.monotonic() + timeout
        while True:
            text = httpx.get(f"{url}/metrics", headers=headers or {}, timeout=60).text
            flying = sum(s.value for f in text_string_to_metric_families(text) for s in f.samples
                         if s.name == "multigrasp_http_requests_in_flight")
            if flying - 1 >= self.n:  # minus the scrape itself
                return
            assert time.monotonic() < deadline, f"only {flying - 1:g} of {self.n} held requests in flight"
            time.sleep(0.05)

    def release(self) -> list[int]:
        """Send the held bodies' rest; the status each request was answered with."""
        statuses = []
        for sock in self.socks:
            sock.sendall(self.body[1:])
        for sock in self.socks:
            data = b""
            while b"\r\n" not in data:
                chunk = sock.recv(65536)
                if not chunk:
                    break
                data += chunk
            statuses.append(int(data.split()[1]) if data else 0)
        self.close()
        return statuses

    def close(self) -> None:
        for sock in self.socks:
            sock.close()
        self.socks = []

    def __exit__(self, *exc: object) -> None:
        self.close()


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


def look_at(eye, target=(0.0, 0.0, 0.05)) -> np.ndarray:
    """4×4 camera→world pose of a camera at ``eye`` whose +z (optical axis) looks at ``target``."""
    eye, target = np.asarray(eye, float), np.asarray(target, float)
    z = (target - eye) / np.linalg.norm(target - eye)
    x = np.cross(z, [0.0, 0.0, 1.0])
    x /= np.linalg.norm(x)
    y = np.cross(z, x)
    pose = np.eye(4)
    pose[:3, :3] = np.c_[x, y, z]
    pose[:3, 3] = eye
    return pose


def tabletop_scene(seed: int = 0, spacing: float = 0.004) -> dict[str, list[np.ndarray]]:
    """Two views, 54° apart as in the paper, of a box and a cylinder on a table: surface
    samples whose outward normal faces the camera, in each camera's frame (float32)."""
    rng = np.random.default_rng(seed)
    g = np.arange(-0.25, 0.25, spacing)
    xx, yy = np.meshgrid(g, g)
    surf = [np.c_[xx.ravel(), yy.ravel(), np.zeros(xx.size)]]
    normals = [np.tile([0.0, 0.0, 1.0], (xx.size, 1))]
    # box 6 × 8 × 10 cm centred at (−0.05, 0.04)
    half, centre = np.array([0.03, 0.04, 0.05]), np.array([-0.05, 0.04, 0.05])
    for axis in range(3):
        for sign in (-1, 1):
            if axis == 2 and sign == -1:
                continue
            u = rng.uniform(-1, 1, (1500, 3)) * half
            u[:, axis] = sign * half[axis]
            n = np.zeros((1500, 3))
            n[:, axis] = sign
            surf.append(u + centre)
            normals.append(n)
    # cylinder r = 3 cm, h = 12 cm at (0.08, −0.06)
    th, h = rng.uniform(0, 2 * np.pi, 5000), rng.uniform(0, 0.12, 5000)
    n = np.c_[np.cos(th), np.sin(th), np.zeros_like(th)]
    surf.append(np.c_[0.08 + 0.03 * n[:, 0], -0.06 + 0.03 * n[:, 1], h])
    normals.append(n)
    pts, nrm = np.concatenate(surf), np.concatenate(normals)
    inside_box = np.all(np.abs(pts - centre) < half - 1e-6, axis=1)
    on_table_under = (pts[:, 2] == 0) & (
        np.all(np.abs(pts[:, :2] - centre[:2]) < half[:2], axis=1)
        | (np.hypot(pts[:, 0] - 0.08, pts[:, 1] + 0.06) < 0.03)
    )
    pts, nrm = pts[~inside_box & ~on_table_under], nrm[~inside_box & ~on_table_under]
    clouds, poses = [], []
    for azimuth in (-27.0, 27.0):
        a = np.radians(azimuth)
        eye = np.array([-0.55 * np.cos(a), 0.55 * np.sin(a), 0.55])
        pose = look_at(eye)
        seen = np.einsum("ij,ij->i", nrm, eye - pts) > 0
        p = pts[seen] + rng.normal(0, 0.0005, (int(seen.sum()), 3))
        clouds.append(((p - pose[:3, 3]) @ pose[:3, :3]).astype(np.float32))
        poses.append(pose)
    return {"clouds": clouds, "poses": poses}


GUARD_KEY = "k" * 32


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


def json_request(scene: dict, **options) -> dict:
    """The JSON body for ``scene`` with nested-list points."""
    clouds = [
        {"points": c.astype(np.float64).tolist(), "camera_pose": np.asarray(p).tolist()}
        for c, p in zip(scene["clouds"], scene["poses"])
    ]
    return {"clouds": clouds, **options}
