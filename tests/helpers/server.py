"""Live service processes on 127.0.0.1 for the tests, and requests held in admission.

Why a subprocess per server: it is exactly what ``multigrasp serve`` (and the container's
entrypoint) runs — real uvicorn, real sockets, its own Prometheus registry — and a test can
read its JSON log lines. The shared servers are fixtures (``tests/conftest.py``); tests that
need other settings (an API key, a tiny queue) start their own with :func:`start_server`.
"""

from __future__ import annotations

import json
import socket
from pathlib import Path
from typing import Self

import numpy as np
from multigrasp.net import free_port
from multigrasp.sim.clearing.servers import LocalServer

from helpers.paths import ROOT

# Keep test servers small on a 2-core machine shared by everyone.
SERVER_ENV = {
    "OMP_NUM_THREADS": "1",
    "MKL_NUM_THREADS": "1",
    "MULTIGRASP_TORCH_THREADS": "1",
    "MULTIGRASP_LOG_JSON": "true",
    "MULTIGRASP_LOG_LEVEL": "info",
}

GUARD_KEY = "k" * 32  # the API key of the ``guarded`` fixture's server


class Server(LocalServer):
    """The real ``multigrasp serve`` process (``multigrasp.sim.clearing.servers.LocalServer``),
    plus its JSON log lines for the tests that read them."""

    def logs(self) -> list[dict]:
        return json_lines(self.log_path)


def json_lines(path: Path) -> list[dict]:
    """The JSON lines of a service's log file, in order; other output (a library printing to
    stderr) is passed over."""
    out = []
    for line in path.read_text().splitlines():
        try:
            out.append(json.loads(line))
        except ValueError:
            pass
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
        server = Server(
            model,
            log_dir / f"server-{port}.log",
            extra_env={**SERVER_ENV, **(env or {})},
            argv=argv,
            cwd=ROOT,
            port=port,
        )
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
            if any(
                c.status == psutil.CONN_LISTEN and c.laddr and c.laddr.port == port
                for c in p.net_connections(kind="tcp")
            ):
                return True
        except psutil.Error:
            continue
    return False


class AdmissionHold:
    """``n`` requests to ``POST /grasps`` that are admitted and then kept reading their body
    (headers and the first byte sent, the rest held back): while they are open the service's
    admission bound is full *for certain*, whatever the machine's load — the way to test
    shedding without racing threads. ``release()`` sends the rest; each then gets its answer."""

    def __init__(
        self, url: str, body: bytes, content_type: str, n: int, headers: dict[str, str] | None = None
    ):
        host, port = url.removeprefix("http://").split(":")
        extra = "".join(f"{k}: {v}\r\n" for k, v in (headers or {}).items())
        self.head = (
            f"POST /grasps HTTP/1.1\r\nHost: {host}\r\nContent-Type: {content_type}\r\n"
            f"Content-Length: {len(body)}\r\nConnection: close\r\n{extra}\r\n"
        ).encode()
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
        from multigrasp.testing.metrics import metric_sum

        deadline = time.monotonic() + timeout
        while True:
            text = httpx.get(f"{url}/metrics", headers=headers or {}, timeout=60).text
            flying = metric_sum(text, "multigrasp_http_requests_in_flight")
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


def json_request(scene: dict, **options) -> dict:
    """The JSON body for ``scene`` with nested-list points."""
    clouds = [
        {"points": c.astype(np.float64).tolist(), "camera_pose": np.asarray(p).tolist()}
        for c, p in zip(scene["clouds"], scene["poses"])
    ]
    return {"clouds": clouds, **options}


__all__ = ["GUARD_KEY", "SERVER_ENV", "AdmissionHold", "Server", "json_request", "listens_on", "start_server"]
