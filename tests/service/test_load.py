"""Bounded load test: robots hammering one live service through the client SDK.

Two phases against ``multigrasp serve`` (1 worker, ``concurrency`` 2 + ``max_queue`` 8 = a
bound of 10 admitted requests):

1. **below the bound** — 8 concurrent SDK clients for ``MG_LOAD_SECONDS`` (default 30 s,
   at most 60): every request must succeed; retries are off, so not even a 503 is hidden;
2. **above the bound** — 16 clients for a third of that: answers are only 200 or 503
   ``overloaded`` (the service sheds, it does not queue without limit or fail otherwise).

What is asserted holds under any load of the machine: no errors, nothing shed below the
bound (8 clients cannot have more than 8 requests in progress), nothing but 503
``overloaded`` above it, RSS bounded. *Whether* 16 clients overflow the bound at a given
moment depends on the machine's speed, so shedding itself is tested deterministically by
:func:`test_a_full_bound_sheds_at_once_without_reading_the_body` (the bound held full by
requests still sending their bodies). The time budget is raised so that a starved machine
turns no request into a 504. Latency is reported, never asserted. The figures are printed
and written to ``tests/work/load.json``; the overload benchmark with goodput and
admitted-request latency at 0.5–4× the bound is ``bench/load.py`` (``bench/results/load.json``).
"""

from __future__ import annotations

import json
import os
import platform
import threading
import time
from pathlib import Path

import httpx
import numpy as np
import pytest
from helpers.paths import ROOT
from helpers.server import AdmissionHold, start_server
from multigrasp.testing.metrics import metric_sum
from multigrasp_client import GraspClient
from multigrasp_client.errors import ServiceUnavailable
from prometheus_client.parser import text_string_to_metric_families

SECONDS = min(60.0, float(os.environ.get("MG_LOAD_SECONDS", "30")))
OPTIONS = {"num_candidates": 100, "top_k": 5}
RESULTS = ROOT / "tests" / "work" / "load.json"
CONCURRENCY, MAX_QUEUE = 2, 8


def rss_mib(pid: int) -> float:
    for line in Path(f"/proc/{pid}/status").read_text().splitlines():
        if line.startswith("VmRSS:"):
            return int(line.split()[1]) / 1024
    raise RuntimeError("no VmRSS")


@pytest.fixture(scope="module")
def loaded_server(model_path, tmp_path_factory):
    srv = start_server(
        model_path,
        tmp_path_factory.mktemp("load"),
        env={
            "MULTIGRASP_CONCURRENCY": str(CONCURRENCY),
            "MULTIGRASP_MAX_QUEUE": str(MAX_QUEUE),
            "MULTIGRASP_RETRY_AFTER_S": "1",
            "MULTIGRASP_LOG_LEVEL": "warning",  # no access line per request: the log is not the test
            "MULTIGRASP_REQUEST_TIMEOUT_S": "600",  # a starved machine must not turn requests into 504s
        },
    )
    yield srv
    srv.stop()


def run_clients(url: str, scene: dict, clients: int, seconds: float) -> dict:
    """``clients`` threads, each its own GraspClient (retries off), for ``seconds``."""
    stop = time.monotonic() + seconds
    latencies: list[float] = []
    shed: list[str] = []
    errors: list[str] = []
    lock = threading.Lock()

    def robot(i: int) -> None:
        with GraspClient(url, timeout=120, retries=0) as client:
            n = 0
            while time.monotonic() < stop:
                t0 = time.perf_counter()
                try:
                    result = client.detect(scene["clouds"], scene["poses"], seed=i * 1000 + n, **OPTIONS)
                    ok = len(result.grasps) > 0
                    with lock:
                        (latencies if ok else errors).append(time.perf_counter() - t0 if ok else "no grasps")
                except ServiceUnavailable as exc:
                    with lock:
                        shed.append(f"{exc.code}:{exc.status}")
                    time.sleep(0.05)
                except Exception as exc:  # noqa: BLE001 — anything else is an error the robot sees
                    with lock:
                        errors.append(repr(exc)[:300])
                n += 1

    threads = [threading.Thread(target=robot, args=(i,), daemon=True) for i in range(clients)]
    t0 = time.monotonic()
    for t in threads:
        t.start()
    for t in threads:
        t.join(seconds + 180)
    wall = time.monotonic() - t0
    lat = np.array(latencies) * 1000 if latencies else np.zeros(1)
    return {
        "clients": clients,
        "seconds": round(wall, 1),
        "served": len(latencies),
        "shed_503": len(shed),
        "shed_codes": sorted(set(shed)),
        "errors": len(errors),
        "error_samples": errors[:5],
        "throughput_rps": round(len(latencies) / wall, 2),
        "latency_ms": {
            q: round(float(np.percentile(lat, p)), 1) for q, p in (("p50", 50), ("p95", 95), ("p99", 99))
        }
        | {"max": round(float(lat.max()), 1)},
    }


def batch_sharing(url: str) -> dict:
    text = httpx.get(f"{url}/metrics", timeout=10).text
    values = {
        s.name: s.value for f in text_string_to_metric_families(text) for s in f.samples if not s.labels
    }
    calls = values.get("multigrasp_batch_requests_count", 0.0)
    merged = values.get("multigrasp_batch_requests_sum", 0.0)
    return {"model_calls": int(calls), "requests_per_model_call": round(merged / calls, 2) if calls else None}


def test_load_below_and_above_the_queue_bound(loaded_server, scene):
    srv = loaded_server
    pid = srv.proc.pid
    with GraspClient(srv.url, timeout=120) as client:  # warm every path once
        for seed in range(4):
            client.detect(scene["clouds"], scene["poses"], seed=seed, **OPTIONS)
    rss_start = rss_mib(pid)

    below = run_clients(srv.url, scene, clients=8, seconds=SECONDS)
    rss_after_below = rss_mib(pid)
    above = run_clients(srv.url, scene, clients=16, seconds=max(5.0, SECONDS / 3))
    rss_end = rss_mib(pid)
    # after the storm: a plain request still works
    with GraspClient(srv.url, timeout=120) as client:
        assert client.detect(scene["clouds"], scene["poses"], seed=1, **OPTIONS).grasps

    report = {
        "what": "8 SDK clients (below the bound), then 16 (above it), against one `multigrasp serve` worker",
        "bound": {
            "concurrency": CONCURRENCY,
            "max_queue": MAX_QUEUE,
            "admitted_max": CONCURRENCY + MAX_QUEUE,
        },
        "request": {
            "points": int(sum(len(c) for c in scene["clouds"])),
            "clouds": len(scene["clouds"]),
            "encoding": "multipart .npy (SDK default)",
            **OPTIONS,
        },
        "below_bound": below,
        "above_bound": above,
        "rss_mib": {
            "start": round(rss_start, 1),
            "after_below": round(rss_after_below, 1),
            "end": round(rss_end, 1),
            "growth_below": round(rss_after_below - rss_start, 1),
            "growth_total": round(rss_end - rss_start, 1),
        },
        "micro_batching": batch_sharing(srv.url),
        "machine": {
            "cpus": os.cpu_count(),
            "load_average_1m": round(os.getloadavg()[0], 2),  # the machine is shared: read figures with it
            "python": platform.python_version(),
            "torch_threads": 1,
        },
        "model": "tiny test model (multigrasp.train.quick), not the shipped one",
    }
    RESULTS.parent.mkdir(parents=True, exist_ok=True)
    RESULTS.write_text(json.dumps(report, indent=2) + "\n")
    print("\n" + _table(report))

    # below the bound: nothing fails, nothing is shed
    assert below["errors"] == 0, below["error_samples"]
    assert below["shed_503"] == 0, below
    assert below["served"] >= 8
    # above the bound: only 200s and 503 overloaded, never another failure (whether 16 clients
    # overflow the bound depends on the machine's speed: shedding is tested deterministically below)
    assert above["errors"] == 0, above["error_samples"]
    assert above["served"] > 0, above
    assert set(above["shed_codes"]) <= {"overloaded:503"}, above["shed_codes"]
    # a leak of even 1 kB per request would show over hundreds of requests; the bound is generous
    # because allocator arenas of the worker threads settle during the first minute
    assert rss_end - rss_start < 300, report["rss_mib"]


def test_a_full_bound_sheds_at_once_and_every_client_reads_the_503(loaded_server):
    """With all 10 admissions held (requests still sending their bodies), every further
    request is answered 503 ``overloaded`` + Retry-After, counted in the metrics, on a
    kept-alive connection: the server's parser skips the rest of the upload (what it reads
    from its sockets, ``/proc/PID/io`` rchar, is the bodies and no more) so a plain client
    still uploading reads the 503 instead of a reset. A client waiting on ``Expect:
    100-continue`` gets the 503 and ``Connection: close`` without sending its body. Then the
    held requests, their bodies complete, are all served."""
    srv = loaded_server
    scene = np.load(ROOT / "service" / "multigrasp" / "examples" / "scene.npz")  # a 3.6 MB upload
    from multigrasp_client.client import encode_request

    req = httpx.Request(
        "POST",
        f"{srv.url}/grasps",
        **encode_request(
            [scene["points_0"], scene["points_1"]], [scene["camera_pose_0"], scene["camera_pose_1"]], OPTIONS
        ),
    )
    body, ctype = req.read(), req.headers["content-type"]
    shed_n = 20

    def rejected() -> float:
        text = httpx.get(f"{srv.url}/metrics", timeout=60).text
        return metric_sum(text, "multigrasp_rejected_requests_total", reason="overload")

    with AdmissionHold(srv.url, body, ctype, CONCURRENCY + MAX_QUEUE) as hold:
        hold.wait_admitted(srv.url)
        before, read0 = rejected(), _rchar(srv.proc.pid)
        for _ in range(shed_n):
            r = httpx.post(f"{srv.url}/grasps", content=body, headers={"content-type": ctype}, timeout=120)
            assert r.status_code == 503 and r.json()["error"]["code"] == "overloaded", r.text
            assert r.headers["retry-after"] == "1" and r.headers.get("connection") != "close"
        read = _rchar(srv.proc.pid) - read0
        assert rejected() - before == shed_n
        # each shed request costs the server its upload, skipped in the parser, and nothing more
        assert read < shed_n * (len(body) + 2**16), (read, shed_n * len(body))
        assert _expect_continue_answer(srv.url, len(body), ctype) == (503, "close")
        assert hold.release() == [200] * (CONCURRENCY + MAX_QUEUE)


@pytest.mark.parametrize("upload", ["scene", "two_frames", "scene_chunked"])
def test_an_asyncio_client_still_uploading_reads_the_503(loaded_server, upload):
    """An asyncio client (``httpx.AsyncClient``) still uploading when the shed answer comes
    reads the 503 and its Retry-After, not a reset. Its transport drops whatever it has not
    read yet once a write fails, so a server that resets the connection under an upload (an
    early answer, then a close with body bytes unread) loses the 503 for it, where a
    blocking client still reads it from the socket. Uploads: the example scene (3.6 MB) and
    two 1280×720 organised clouds (22 MB: the default linger size is the body limit, so
    every upload the service would accept gets a readable 503), and the scene sent chunked
    (no declared size: the shedder drains it up to the linger size). Five clients, two
    requests each, on their kept-alive connections."""
    import asyncio

    from multigrasp_client.client import encode_request

    srv = loaded_server
    scene = np.load(ROOT / "service" / "multigrasp" / "examples" / "scene.npz")
    clouds, poses = [scene["points_0"], scene["points_1"]], [scene["camera_pose_0"], scene["camera_pose_1"]]
    held = httpx.Request("POST", f"{srv.url}/grasps", **encode_request(clouds, poses, OPTIONS))
    if upload == "two_frames":  # the scene's points in 720×1280 grids, NaN holes in the rest
        frames = [np.full((720 * 1280, 3), np.nan, np.float32) for _ in clouds]
        for frame, cloud in zip(frames, clouds):
            frame[: len(cloud)] = cloud
        clouds = [f.reshape(720, 1280, 3) for f in frames]
    req = httpx.Request("POST", f"{srv.url}/grasps", **encode_request(clouds, poses, OPTIONS))
    body, ctype = req.read(), req.headers["content-type"]

    async def client() -> list[tuple[int, str | None]]:
        async with httpx.AsyncClient(timeout=120) as http:
            answers = []
            for _ in range(2):
                try:
                    content = _chunks(body) if upload.endswith("_chunked") else body
                    r = await http.post(f"{srv.url}/grasps", content=content, headers={"content-type": ctype})
                    answers.append((r.status_code, r.headers.get("retry-after")))
                except httpx.TransportError as exc:  # a reset: the answer was never read
                    answers.append((0, type(exc).__name__))
            return answers

    async def clients() -> list[tuple[int, str | None]]:
        return [a for answers in await asyncio.gather(*(client() for _ in range(5))) for a in answers]

    with AdmissionHold(srv.url, held.read(), held.headers["content-type"], CONCURRENCY + MAX_QUEUE) as hold:
        hold.wait_admitted(srv.url)
        assert asyncio.run(clients()) == [(503, "1")] * 10, len(body)
        assert hold.release() == [200] * (CONCURRENCY + MAX_QUEUE)


async def _chunks(body: bytes, size: int = 256 * 1024):
    """``body`` as an async stream: httpx sends it with ``Transfer-Encoding: chunked``."""
    for i in range(0, len(body), size):
        yield body[i : i + size]


def _expect_continue_answer(url: str, length: int, ctype: str) -> tuple[int, str]:
    """(status, Connection header) answered to a request that waits on ``Expect: 100-continue``
    and so sends no body before the answer."""
    import socket

    host, port = url.removeprefix("http://").split(":")
    with socket.create_connection((host, int(port)), timeout=60) as sock:
        sock.sendall(
            f"POST /grasps HTTP/1.1\r\nHost: {host}\r\nContent-Type: {ctype}\r\nContent-Length: {length}\r\n"
            "Expect: 100-continue\r\n\r\n".encode()
        )
        data = b""
        while b"\r\n\r\n" not in data:
            chunk = sock.recv(65536)
            if not chunk:
                break
            data += chunk
    head = data.split(b"\r\n\r\n", 1)[0].decode("latin-1").lower().split("\r\n")
    connection = next((h.split(":", 1)[1].strip() for h in head if h.startswith("connection:")), "")
    return int(head[0].split()[1]), connection


def _rchar(pid: int) -> int:
    """Bytes the process has read through read(2)-like calls, sockets included."""
    for line in Path(f"/proc/{pid}/io").read_text().splitlines():
        if line.startswith("rchar:"):
            return int(line.split()[1])
    raise RuntimeError("no rchar")


def _table(r: dict) -> str:
    rows = [("phase", "clients", "served", "503", "errors", "req/s", "p50 ms", "p95 ms", "p99 ms")]
    for name in ("below_bound", "above_bound"):
        p = r[name]
        lat = p["latency_ms"]
        rows.append(
            (
                name,
                p["clients"],
                p["served"],
                p["shed_503"],
                p["errors"],
                p["throughput_rps"],
                lat["p50"],
                lat["p95"],
                lat["p99"],
            )
        )
    width = [max(len(str(row[i])) for row in rows) for i in range(len(rows[0]))]
    lines = ["  ".join(str(v).rjust(w) for v, w in zip(row, width)) for row in rows]
    m = r["rss_mib"]
    lines.append(
        f"RSS MiB: start {m['start']}, end {m['end']}, growth {m['growth_total']}; "
        f"micro-batching: {r['micro_batching']}"
    )
    return "\n".join(lines)
