"""Memory is bounded by the limits, not by what a small body declares.

A 1414×1414 all-zero 16-bit PNG is ≈ 4 KiB and decodes to 2 million pixels (4 MB, and ≈ 64 MB
of points): N of them in one request cost gigabytes if each is decoded before the request's
point total is checked. Here the live service answers such requests — multipart and JSON —
with a 413 and its peak resident memory (``VmHWM`` of the serving process, reset before each
request through ``/proc/PID/clear_refs``) stays within a small bound; one image that fits the
limit is decoded and costs no more than the documented per-point bound.
"""

from __future__ import annotations

import base64
import io
import json
import time
from pathlib import Path

import httpx
import numpy as np
import psutil
import pytest
from helpers.server import start_server

SIDE = 1414  # 1414² = 1 999 396 pixels: one image fits the default limit of 2 000 000 points
SMALL_BOUND_MIB = 32  # refused requests: the body, its parse, no pixels
BYTES_PER_POINT = 64  # documented peak of decoding a depth image, per pixel (service README)


def zero_png(side: int = SIDE) -> bytes:
    from PIL import Image

    buf = io.BytesIO()
    Image.fromarray(np.zeros((side, side), np.uint16)).save(buf, format="PNG")
    return buf.getvalue()


INTRINSICS = {"fx": 1000.0, "fy": 1000.0, "cx": SIDE / 2, "cy": SIDE / 2}


def multipart(n: int) -> dict:
    png = zero_png()
    files = [
        (
            "request",
            ("request.json", json.dumps({"clouds": [{"intrinsics": INTRINSICS}] * n}), "application/json"),
        )
    ]
    files += [("depth", (f"d{i}.png", png, "image/png")) for i in range(n)]
    return {"files": files}


def as_json(n: int) -> dict:
    data = base64.b64encode(zero_png()).decode()
    return {"json": {"clouds": [{"intrinsics": INTRINSICS, "depth": {"data": data}} for _ in range(n)]}}


@pytest.fixture(scope="module")
def server(model_path, tmp_path_factory):
    """The default limits (2 000 000 points, 8 clouds, 64 MiB bodies)."""
    srv = start_server(model_path, tmp_path_factory.mktemp("memory"), env={"MULTIGRASP_LOG_LEVEL": "warning"})
    yield srv
    srv.stop()


def serving_pid(srv) -> int:
    """The process that listens on the port (``multigrasp serve`` itself, or its uvicorn child)."""
    proc = psutil.Process(srv.proc.pid)
    for p in [proc, *proc.children(recursive=True)]:
        if any(c.status == psutil.CONN_LISTEN and c.laddr.port == srv.port for c in p.net_connections("tcp")):
            return p.pid
    raise AssertionError("no process listens on the server's port")


def status_kib(pid: int, key: str) -> int:
    for line in Path(f"/proc/{pid}/status").read_text().splitlines():
        if line.startswith(key + ":"):
            return int(line.split()[1])
    raise AssertionError(f"no {key} in /proc/{pid}/status")


def peak_growth_mib(srv, kwargs: dict) -> tuple[httpx.Response, float]:
    """(answer, growth of the peak RSS during the request in MiB)."""
    pid = serving_pid(srv)
    time.sleep(0.2)
    Path(f"/proc/{pid}/clear_refs").write_text("5")  # VmHWM := VmRSS
    before = status_kib(pid, "VmRSS")
    r = httpx.post(f"{srv.url}/grasps", timeout=300, **kwargs)
    return r, (status_kib(pid, "VmHWM") - before) / 1024


@pytest.mark.parametrize(
    ("n", "encode", "field"),
    [
        (2, multipart, "depth[1]"),
        (8, multipart, "depth[1]"),
        (32, multipart, "clouds"),
        (64, as_json, "clouds"),
    ],
    ids=["2-multipart", "8-multipart", "32-multipart", "64-json"],
)
def test_amplifying_requests_are_refused_before_decoding(server, n, encode, field):
    """N × 2 M-pixel PNGs of a few KiB: 413 naming the cloud that goes over (or the cloud
    count), and the peak RSS grows by at most SMALL_BOUND_MIB — no image was decoded."""
    r, growth = peak_growth_mib(server, encode(n))
    assert r.status_code == 413, r.text
    assert r.json()["error"]["field"] == field and r.headers["x-request-id"], r.text
    assert growth <= SMALL_BOUND_MIB, f"peak RSS grew by {growth:.0f} MiB for a {n}-image request"


def test_one_image_within_the_limit_costs_the_documented_bound(server):
    """One 1414² image fits the point limit, so it is decoded (all zeros: no valid depth, a
    422 naming it); its peak is within BYTES_PER_POINT per pixel."""
    r, growth = peak_growth_mib(server, multipart(1))
    assert r.status_code == 422 and r.json()["error"]["code"] == "no_valid_points", r.text
    assert growth <= BYTES_PER_POINT * SIDE * SIDE / 2**20, f"peak RSS grew by {growth:.0f} MiB"
