"""Overload benchmark: goodput and admitted-request latency at 0.5×, 1×, 2× and 4× the bound.

One ``multigrasp serve`` worker with the test's bound (``concurrency`` 2 + ``max_queue`` 8 =
10 admitted requests), the standard request of ``bench/latency.py`` (the example scene,
multipart ``.npy``, k = 400, no retries), and ``wrk`` as the load generator: C and epoll,
so that on a 2-core machine the figure measures the server, not a Python client sharing
its cores (the generator's CPU seconds are recorded with each level). ``bench/load.lua``
times each answer and keeps the 200s apart from the 503s.

Each level is a closed loop of N connections (N = 5, 10, 20, 40 for a bound of 10) that
send the next request as soon as the previous one is answered, in two modes: ``no_backoff``
— a 503 included, the worst case for shedding, since every shed request comes straight back
and the shed requests take CPU from the admitted ones — and ``retry_after``, where a shed
client waits the ``Retry-After`` it was sent (what the SDK does) before trying again.

Before the levels, ``shed_cost`` measures the server's CPU per shed request alone: the bound
held full by 10 uploads that never finish (nothing is computed), 40 connections hammering.

    python bench/load.py                       # both models, 20 s a level, both modes
    python bench/load.py --tag after --tiny-model /tmp/tiny.pt
    python bench/load.py --tag before --src ../before --tiny-model /tmp/tiny.pt   # an older checkout

``--raw`` runs client kinds as robot programs write them, each with its library's defaults
(blocking httpx, requests and curl; ``httpx.AsyncClient``; the SDK's ``GraspClient`` and
``AsyncGraspClient``, which retry), closed loops at 3× and 8× the bound, with bodies from
0.24 MB to two 1280×720 organised clouds (22 MB): served/s, readable 503s with
``Retry-After``, and resets (the answer never read: an asyncio client loses a 503 that comes
with a close while it is still uploading). ``--beside PATH`` serves an older checkout's code
next to this one and runs every cell on both in turn; before the cells, the server CPU per
shed request of each code and body, the bound held full (``raw_clients.TAG``, merged cell by
cell, so that runs of different bodies add up under one tag). ``--memory`` sends the
memory-amplification requests (N all-zero 16-bit 1414×1414 PNGs, a few KiB each, as
multipart and as JSON) and records the server's peak RSS before and after each
(``/proc/PID/status`` VmHWM, reset between cases through ``/proc/PID/clear_refs``) under
``memory_amplification.TAG``.

    python bench/load.py --memory --models default --levels ''                 # this checkout
    python bench/load.py --memory --models default --levels '' --tag base --src /work/base
    python bench/load.py --raw --models default --levels '' --beside /work/base              # scene
    python bench/load.py --raw --models default --levels '' --beside /work/base --raw-bodies frames2
    python bench/load.py --raw --models default --levels '' --raw-bodies small,frame --raw-kinds ''

(``--raw-kinds`` picks client kinds, ``''`` for the shed cost alone; ``--raw-env KEY=VALUE`` a
setting of this code's server, e.g. ``MULTIGRASP_SHED_LINGER_BYTES=0``.)

Needs ``wrk`` (``apt-get install -y wrk``; ``make system`` installs it). Writes
``bench/results/load.json``: ``runs.TAG.models.MODEL.MODE.levels["0.5x"|"1x"|"2x"|"4x"]`` with
clients, goodput_rps (200s per second), shed_rps, admitted_p50_ms / admitted_p99_ms (the 200s
alone), shed_p50_ms, errors (statuses other than 200/503, failed or timed-out connections),
the server's and wrk's CPU; ``verdict`` against the issue's target; ``load_generator`` (wrk's
CPU seconds in all) and ``machine`` (CPU model, load average, what else ran). Runs are kept by
tag, so a "before"/"after" pair survives a later run with another tag. ``--src`` serves the
code of another checkout (its ``service/`` and ``client/`` first on ``PYTHONPATH``) with the
same client, body and generator.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import shutil
import socket
import subprocess
import sys
import tempfile
import threading
import time
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any

import httpx
import numpy as np
from _machine import cpu_name  # bench/ is on sys.path when run as a script

ROOT = Path(__file__).resolve().parent.parent
RESULTS = ROOT / "bench" / "results" / "load.json"
SCENE = ROOT / "service" / "multigrasp" / "examples" / "scene.npz"
FIXTURE = ROOT / "tests" / "fixtures" / "shard-fixture.npz"
LUA = Path(__file__).with_name("load.lua")
TABLE_PLANE = (0.0, 0.0, 1.0, 0.0)  # bench/latency.py's standard request
WORKSPACE = ((-0.35, -0.35, -0.05), (0.35, 0.35, 0.5))
CONCURRENCY, MAX_QUEUE = 2, 8
TARGET = {"goodput_vs_bound": 0.90, "p50_vs_bound": 1.20}
MODES = ("no_backoff", "retry_after")


def prepared_body(k: int) -> tuple[bytes, str]:
    """The SDK's multipart ``.npy`` body of the standard request, built once."""
    from multigrasp_client.client import build_options, encode_request

    scene = np.load(SCENE)
    clouds = [scene["points_0"], scene["points_1"]]
    poses = [scene["camera_pose_0"], scene["camera_pose_1"]]
    options = build_options(num_candidates=k, table=TABLE_PLANE, workspace=WORKSPACE, max_retries=0, seed=0)
    req = httpx.Request("POST", "http://127.0.0.1/grasps", **encode_request(clouds, poses, options))
    return req.read(), req.headers["content-type"]


def proc_cpu_s(pid: int) -> float:
    return sum(proc_user_sys_s(pid))


def proc_user_sys_s(pid: int) -> tuple[float, float]:
    """(user, system) CPU seconds of ``pid`` (all its threads)."""
    fields = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
    tick = os.sysconf("SC_CLK_TCK")
    return int(fields[11]) / tick, int(fields[12]) / tick


def rss_mib(pid: int) -> float:
    for line in Path(f"/proc/{pid}/status").read_text().splitlines():
        if line.startswith("VmRSS:"):
            return int(line.split()[1]) / 1024
    return float("nan")


def others_running() -> list[str]:
    """What else used the CPU while we measured (the machine is shared)."""
    import psutil

    me = {os.getpid(), *(p.pid for p in psutil.Process().children(recursive=True))}
    busy = []
    for p in psutil.process_iter(["pid", "cmdline", "cpu_times"]):
        if p.info["pid"] in me or not p.info["cmdline"]:
            continue
        cmd = " ".join(p.info["cmdline"])[:100]
        if any(w in cmd for w in ("datagen", "pytest", "bench/", "multigrasp", "yes", "train")):
            busy.append(cmd)
    return busy


def _pct(values_ms: np.ndarray, p: float) -> float | None:
    return round(float(np.percentile(values_ms, p)), 2) if len(values_ms) else None


def run_level(
    url: str,
    pid: int,
    connections: int,
    seconds: float,
    body: Path,
    ctype: str,
    tmp: Path,
    honour_retry_after: bool = False,
) -> dict:
    """One closed-loop level: ``connections`` wrk connections for ``seconds``."""
    out = tmp / f"wrk-{connections}.json"
    out.unlink(missing_ok=True)
    env = {
        **os.environ,
        "LOAD_BODY": str(body),
        "LOAD_CTYPE": ctype,
        "LOAD_OUT": str(out),
        "LOAD_HONOUR_RETRY_AFTER": "1" if honour_retry_after else "0",
    }
    cmd = [
        "wrk",
        "-t",
        str(connections),
        "-c",
        str(connections),
        "-d",
        f"{seconds:g}s",
        "--timeout",
        "60s",
        "-s",
        str(LUA),
        f"{url}/grasps",
    ]
    cpu0, t0 = proc_cpu_s(pid), time.monotonic()
    proc = subprocess.Popen(cmd, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
    _, status, usage = os.wait4(proc.pid, 0)
    proc.returncode = os.waitstatus_to_exitcode(status)
    text = proc.stdout.read().decode(errors="replace")
    wall, server_cpu = time.monotonic() - t0, proc_cpu_s(pid) - cpu0
    if proc.returncode != 0 or not out.exists():
        raise RuntimeError(f"wrk failed ({proc.returncode}):\n{text}")
    r = json.loads(out.read_text())
    seconds_run = r["wrk_duration_us"] / 1e6
    ok = np.array(r["ok_us"], float) / 1e3
    shed = np.array(r["shed_us"], float) / 1e3
    sock = r["socket_errors"]
    wrk_cpu = usage.ru_utime + usage.ru_stime
    return {
        "clients": connections,
        "seconds": round(seconds_run, 1),
        "served": len(ok),
        "goodput_rps": round(len(ok) / seconds_run, 2),
        "admitted_p50_ms": _pct(ok, 50),
        "admitted_p90_ms": _pct(ok, 90),
        "admitted_p99_ms": _pct(ok, 99),
        "shed": len(shed),
        "shed_rps": round(len(shed) / seconds_run, 1),
        "shed_p50_ms": _pct(shed, 50),
        "shed_p99_ms": _pct(shed, 99),
        "shed_without_retry_after": r["shed_no_retry_after"],
        # anything but a 200 or a 503: other statuses, and connections that failed or timed out
        # (wrk's "status" count is every non-2xx/3xx, the 503s included, so it is not added)
        "errors": sum(r["other"].values()) + sock["connect"] + sock["read"] + sock["timeout"],
        "other_status": r["other"],
        "socket_errors": sock,
        "server_cpu_s_per_s": round(server_cpu / wall, 2),
        "wrk_cpu_s": round(wrk_cpu, 2),
        "wrk_cpu_s_per_s": round(wrk_cpu / wall, 3),
    }


@contextmanager
def held_bound(url: str, body: bytes, ctype: str) -> Iterator[None]:
    """The admission bound held full for the block: 10 requests admitted and still sending
    their bodies (headers and one byte sent), so that every further request is shed and
    nothing is computed."""
    from multigrasp.testing.metrics import metric_sum

    host, port = url.removeprefix("http://").split(":")
    head = (
        f"POST /grasps HTTP/1.1\r\nHost: {host}\r\nContent-Type: {ctype}\r\nContent-Length: {len(body)}"
        "\r\nConnection: close\r\n\r\n"
    ).encode()

    def in_flight() -> float:  # minus the scrape itself
        return (
            metric_sum(httpx.get(f"{url}/metrics", timeout=60).text, "multigrasp_http_requests_in_flight") - 1
        )

    held = []
    try:
        deadline = time.monotonic() + 60
        while in_flight() > 0 and time.monotonic() < deadline:  # an earlier hold's requests let go
            time.sleep(0.05)
        for _ in range(CONCURRENCY + MAX_QUEUE):
            sock = socket.create_connection((host, int(port)), timeout=120)
            sock.sendall(head + body[:1])
            held.append(sock)
        while in_flight() < len(held) and time.monotonic() < deadline + 60:
            time.sleep(0.05)
        yield
    finally:
        for sock in held:
            sock.close()


def shed_cost(
    url: str, pid: int, body: bytes, body_path: Path, ctype: str, tmp: Path, seconds: float = 5.0
) -> dict:
    """Server CPU per shed request, alone: the bound held full by requests still sending their
    bodies (nothing is being computed), 40 wrk connections hammering — every answer a 503."""
    with held_bound(url, body, ctype):
        u0, s0 = proc_user_sys_s(pid)
        r = run_level(url, pid, 40, seconds, body_path, ctype, tmp)
        u1, s1 = proc_user_sys_s(pid)
    n = max(1, r["shed"])
    return {
        "clients": 40,
        "seconds": r["seconds"],
        "shed": r["shed"],
        "other_status": r["other_status"],
        "errors": r["errors"],
        "shed_rps": r["shed_rps"],
        "shed_p50_ms": r["shed_p50_ms"],
        "server_cpu_us_per_shed": round((u1 - u0 + s1 - s0) / n * 1e6, 1),
        "server_user_us_per_shed": round((u1 - u0) / n * 1e6, 1),
        "server_system_us_per_shed": round((s1 - s0) / n * 1e6, 1),
        "wrk_cpu_us_per_shed": round(r["wrk_cpu_s"] / n * 1e6, 1),
    }


def bench_model(
    name: str,
    model: Path,
    levels: list[float],
    seconds: float,
    k: int,
    tmp: Path,
    src: Path | None,
    modes: tuple[str, ...],
) -> dict:
    from multigrasp.sim.clearing.servers import LocalServer

    body, ctype = prepared_body(k)
    body_path = tmp / "body.bin"
    body_path.write_bytes(body)
    env = {
        "MULTIGRASP_CONCURRENCY": str(CONCURRENCY),
        "MULTIGRASP_MAX_QUEUE": str(MAX_QUEUE),
        "MULTIGRASP_RETRY_AFTER_S": "1",
        "MULTIGRASP_LOG_LEVEL": "warning",
        "MULTIGRASP_REQUEST_TIMEOUT_S": "600",
    }  # a 504 would measure the budget, not the shedding
    if src is not None:  # the server's code from another checkout (e.g. a `git worktree` of an older commit)
        env["PYTHONPATH"] = os.pathsep.join([str(src / "service"), str(src / "client")])
    srv = LocalServer(model, tmp / f"serve-{name}.log", threads=1, extra_env=env, cwd=src or ROOT)
    try:
        srv.wait_ready()
        for _ in range(3):  # warm every path once
            r = httpx.post(f"{srv.url}/grasps", content=body, headers={"content-type": ctype}, timeout=120)
            r.raise_for_status()
        rss0 = rss_mib(srv.proc.pid)
        cost = shed_cost(srv.url, srv.proc.pid, body, body_path, ctype, tmp)
        print(f"{name:8s} shed cost: {cost}", flush=True)
        time.sleep(3)
        bound = CONCURRENCY + MAX_QUEUE
        out = {}
        for mode in modes:
            rows = {}
            for x in levels:
                rows[f"{x:g}x"] = run_level(
                    srv.url,
                    srv.proc.pid,
                    max(1, round(x * bound)),
                    seconds,
                    body_path,
                    ctype,
                    tmp,
                    mode == "retry_after",
                )
                print(_row(f"{name}/{mode}", x, rows[f"{x:g}x"]), flush=True)
                time.sleep(3)  # let the admitted backlog of this level drain before the next
            out[mode] = {"levels": rows, "verdict": verdict(rows)}
        after = httpx.post(f"{srv.url}/grasps", content=body, headers={"content-type": ctype}, timeout=120)
        return {
            "model": str(model.relative_to(ROOT)) if model.is_relative_to(ROOT) else name,
            "body_bytes": len(body),
            "shed_cost": cost,
            **out,
            "rss_mib": {"start": round(rss0, 1), "end": round(rss_mib(srv.proc.pid), 1)},
            "after_storm_status": after.status_code,
        }
    finally:
        srv.stop()


# --- raw clients -----------------------------------------------------------------------------
# Client kinds as robot programs write them, each with its library's defaults: blocking httpx,
# requests and curl (one process per request, its default ``Expect: 100-continue`` above 1 MiB),
# an asyncio ``httpx.AsyncClient``, and the SDK's blocking and asyncio clients (which retry).
RAW_KINDS = ("httpx", "httpx_async", "requests", "curl", "sdk", "sdk_async")
# Bodies: the scene's points thinned to below what the kernel's socket buffers absorb at once,
# the standard request, and 1280×720 organised clouds (NaN holes), one and two cameras — the
# last larger than the default ``MULTIGRASP_SHED_LINGER_BYTES``.
RAW_BODIES = ("small", "scene", "frame", "frames2")
FRAME = (720, 1280)


def frame_cloud(points: np.ndarray, shape: tuple[int, int] = FRAME) -> np.ndarray:
    """An organised H×W×3 float32 cloud as a depth camera's driver publishes it: the scene's
    points in the first cells, NaN holes in the rest."""
    grid = np.full((shape[0] * shape[1], 3), np.nan, np.float32)
    n = min(len(points), len(grid))
    grid[:n] = points[:n]
    return grid.reshape(*shape, 3)


def raw_body(name: str, k: int) -> tuple[bytes, str]:
    """The multipart ``.npy`` body of one of :data:`RAW_BODIES`, as the SDK encodes it."""
    from multigrasp_client.client import build_options, encode_request

    scene = np.load(SCENE)
    clouds = [scene["points_0"], scene["points_1"]]
    poses = [scene["camera_pose_0"], scene["camera_pose_1"]]
    if name == "small":
        clouds = [c[::15] for c in clouds]
    elif name == "frame":
        clouds, poses = [frame_cloud(clouds[0])], poses[:1]
    elif name == "frames2":
        clouds = [frame_cloud(c) for c in clouds]
    elif name != "scene":
        raise ValueError(f"body: one of {RAW_BODIES}")
    options = build_options(num_candidates=k, table=TABLE_PLANE, workspace=WORKSPACE, max_retries=0, seed=0)
    req = httpx.Request("POST", "http://127.0.0.1/grasps", **encode_request(clouds, poses, options))
    return req.read(), req.headers["content-type"]


class Tally:
    """Thread-safe outcome counts of one raw run."""

    def __init__(self, keys: tuple[str, ...]):
        from collections import Counter

        self.counts: Counter[str] = Counter(dict.fromkeys(keys, 0))
        self.errors: Counter[str] = Counter()
        self.lock = threading.Lock()

    def note(self, key: str, error: BaseException | None = None) -> None:
        with self.lock:
            self.counts[key] += 1
            if error is not None:
                self.errors[type(error).__name__] += 1

    def answer(self, status: int, retry_after: str | None) -> None:
        """A response that was read: a 200, a 503 with or without Retry-After, another status."""
        if status == 503:
            self.note("readable_503" if retry_after else "503_without_retry_after")
        else:
            self.note("served" if status == 200 else f"status_{status}")


# What a connection reset looks like to each library: the answer never read.
RESETS_HTTPX = (httpx.ReadError, httpx.WriteError, httpx.RemoteProtocolError)
CURL_RESET_EXITS = {52: "empty reply", 55: "send failed", 56: "recv failed"}


def _httpx_loop(url: str, body: bytes, ctype: str, end: float, tally: Tally) -> None:
    with httpx.Client(timeout=120) as http:
        while time.monotonic() < end:
            try:
                r = http.post(f"{url}/grasps", content=body, headers={"content-type": ctype})
            except RESETS_HTTPX as exc:
                tally.note("resets", exc)
                continue
            except httpx.HTTPError as exc:
                tally.note("other_errors", exc)
                continue
            tally.answer(r.status_code, r.headers.get("retry-after"))


def _requests_loop(url: str, body: bytes, ctype: str, end: float, tally: Tally) -> None:
    import requests

    with requests.Session() as http:
        while time.monotonic() < end:
            try:
                r = http.post(f"{url}/grasps", data=body, headers={"content-type": ctype}, timeout=120)
            except requests.Timeout as exc:
                tally.note("other_errors", exc)
                continue
            except requests.ConnectionError as exc:
                tally.note("resets", exc)
                continue
            tally.answer(r.status_code, r.headers.get("retry-after"))


def _curl_loop(url: str, body_path: Path, ctype: str, end: float, tally: Tally) -> None:
    cmd = ["curl", "-sS", "-o", "/dev/null", "--max-time", "120", "-w", "%{http_code} %header{retry-after}"]
    cmd += ["-H", f"content-type: {ctype}", "--data-binary", f"@{body_path}", f"{url}/grasps"]
    while time.monotonic() < end:
        p = subprocess.run(cmd, capture_output=True, text=True, check=False)
        if p.returncode != 0:
            tally.note("resets" if p.returncode in CURL_RESET_EXITS else "other_errors")
            tally.errors[f"curl_exit_{p.returncode}"] += 1
            continue
        status, _, retry = p.stdout.partition(" ")
        tally.answer(int(status), retry.strip() or None)


class _CountingTransport(httpx.HTTPTransport):
    """The SDK's tries, counted below its retry loop: each try's 503 or reset."""

    def __init__(self, tally: Tally):
        super().__init__()
        self.tally = tally

    def handle_request(self, request: httpx.Request) -> httpx.Response:
        try:
            r = super().handle_request(request)
        except RESETS_HTTPX as exc:
            self.tally.note("try_resets", exc)
            raise
        self.tally.note("try_503" if r.status_code == 503 else "try_answered")
        return r


class _AsyncCountingTransport(httpx.AsyncHTTPTransport):
    """:class:`_CountingTransport` for the asyncio SDK."""

    def __init__(self, tally: Tally):
        super().__init__()
        self.tally = tally

    async def handle_async_request(self, request: httpx.Request) -> httpx.Response:
        try:
            r = await super().handle_async_request(request)
        except RESETS_HTTPX as exc:
            self.tally.note("try_resets", exc)
            raise
        self.tally.note("try_503" if r.status_code == 503 else "try_answered")
        return r


def _sdk_loop(url: str, body: bytes, ctype: str, end: float, tally: Tally) -> None:
    from multigrasp_client import GraspClient

    with GraspClient(url, timeout=120, retries=8) as client:
        # the SDK's own client, with a transport that counts each try under the retry loop
        client._http.close()
        client._http = httpx.Client(
            base_url=client.url,
            headers=client._headers,
            timeout=client._timeout,
            transport=_CountingTransport(tally),
        )
        while time.monotonic() < end:
            try:
                client._send("POST", "/grasps", content=body, headers={"content-type": ctype})
                tally.note("served")
            except Exception as exc:  # noqa: BLE001 - what the SDK raised after its retries: counted
                tally.note("sdk_gave_up", exc)


async def _httpx_async_loop(url: str, body: bytes, ctype: str, end: float, tally: Tally) -> None:
    async with httpx.AsyncClient(timeout=120) as http:
        while time.monotonic() < end:
            try:
                r = await http.post(f"{url}/grasps", content=body, headers={"content-type": ctype})
            except RESETS_HTTPX as exc:
                tally.note("resets", exc)
                continue
            except httpx.HTTPError as exc:
                tally.note("other_errors", exc)
                continue
            tally.answer(r.status_code, r.headers.get("retry-after"))


async def _sdk_async_loop(url: str, body: bytes, ctype: str, end: float, tally: Tally) -> None:
    from multigrasp_client import AsyncGraspClient

    async with AsyncGraspClient(url, timeout=120, retries=8) as client:
        await client._http.aclose()
        client._http = httpx.AsyncClient(
            base_url=client.url,
            headers=client._headers,
            timeout=client._timeout,
            transport=_AsyncCountingTransport(tally),
        )
        while time.monotonic() < end:
            try:
                await client._send("POST", "/grasps", content=body, headers={"content-type": ctype})
                tally.note("served")
            except Exception as exc:  # noqa: BLE001 - what the SDK raised after its retries: counted
                tally.note("sdk_gave_up", exc)


def raw_run(
    url: str, kind: str, body: bytes, body_path: Path, ctype: str, clients: int, seconds: float
) -> dict:
    """``clients`` closed-loop clients of one kind posting ``body`` for ``seconds`` (each
    finishes the request it is in): what each answer came to — served, a readable 503 with
    Retry-After, a reset (the answer never read) or another error; the SDK kinds count the
    requests served after their retries and, per try, the 503s and resets they absorbed."""
    import asyncio

    sdk = kind.startswith("sdk")
    tally = Tally(
        ("served", "sdk_gave_up", "try_503", "try_resets")
        if sdk
        else ("served", "readable_503", "resets", "other_errors")
    )
    end = time.monotonic() + seconds
    t0 = time.monotonic()
    if kind.endswith("_async"):
        loop_fn = _sdk_async_loop if sdk else _httpx_async_loop

        async def all_clients() -> None:
            await asyncio.gather(*(loop_fn(url, body, ctype, end, tally) for _ in range(clients)))

        asyncio.run(all_clients())
    else:
        loops = {"httpx": _httpx_loop, "requests": _requests_loop, "sdk": _sdk_loop}
        if kind == "curl":
            args: tuple = (url, body_path, ctype, end, tally)
            target: Any = _curl_loop
        else:
            args, target = (url, body, ctype, end, tally), loops[kind]
        threads = [threading.Thread(target=target, args=args, daemon=True) for _ in range(clients)]
        for t in threads:
            t.start()
        for t in threads:
            t.join()
    wall = time.monotonic() - t0
    c = tally.counts
    out: dict[str, Any] = {"kind": kind, "clients": clients, "seconds": round(wall, 1), **c}
    out["served_per_s"] = round(c["served"] / wall, 2)
    if sdk:
        tries = c["try_503"] + c["try_resets"]
        out["try_reset_share"] = round(c["try_resets"] / tries, 3) if tries else None
    else:
        shed = c["readable_503"] + c["resets"]
        out["readable_503_share"] = round(c["readable_503"] / shed, 3) if shed else None
    out["error_types"] = dict(tally.errors)
    return out


SHED_COST_KINDS = ("httpx", "httpx_async")


def raw_shed_cost(
    url: str,
    pid: int,
    body: bytes,
    body_path: Path,
    ctype: str,
    kind: str,
    clients: int = 20,
    seconds: float = 4.0,
) -> dict:
    """Server CPU per shed request for one client kind, alone: the bound held full (nothing
    computed), ``clients`` closed-loop clients — every answer a 503 or a reset. (wrk cannot
    measure a lingering shed: it starts its next request while the last body is still unsent.)"""
    with held_bound(url, body, ctype):
        idle0 = proc_cpu_s(pid)
        time.sleep(2.0)
        idle = (proc_cpu_s(pid) - idle0) / 2.0  # the held server's own ticking, not the sheds'
        u0, s0 = proc_user_sys_s(pid)
        r = raw_run(url, kind, body, body_path, ctype, clients, seconds)
        u1, s1 = proc_user_sys_s(pid)
    n = max(1, r["readable_503"] + r["resets"])
    return {
        "served": r["served"],  # 0 unless the hold let a request in
        "error_types": r["error_types"],
        "server_idle_cpu_s_per_s": round(idle, 3),
        "server_cpu_us_per_shed_above_idle": round((u1 - u0 + s1 - s0 - idle * r["seconds"]) / n * 1e6, 1),
        "clients": clients,
        "seconds": r["seconds"],
        "readable_503": r["readable_503"],
        "resets": r["resets"],
        "other_errors": r["other_errors"],
        "shed_per_s": round(n / r["seconds"], 1),
        "server_cpu_us_per_shed": round((u1 - u0 + s1 - s0) / n * 1e6, 1),
        "server_user_us_per_shed": round((u1 - u0) / n * 1e6, 1),
        "server_system_us_per_shed": round((s1 - s0) / n * 1e6, 1),
    }


def raw_clients(
    model: Path,
    codes: dict[str, tuple[Path | None, dict[str, str]]],
    bodies: list[str],
    levels: list[float],
    kinds: list[str],
    seconds: float,
    k: int,
    tmp: Path,
    shed_kinds: list[str],
    save: Callable[[dict], None],
) -> None:
    """Every client kind at each multiple of the bound, for each body, against one server of
    each code (e.g. an older checkout and this one) started side by side; every cell runs on
    each code in turn (which first alternates), so that the machine's load falls on both
    alike. Before the cells, the server CPU per shed request of each code and body for the
    ``shed_kinds`` (:func:`raw_shed_cost`). ``save`` gets the results so far after each
    measurement, so that a run cut short keeps what it measured."""
    servers = {
        name: _server(model, tmp / f"serve-raw-{i}.log", src, env)
        for i, (name, (src, env)) in enumerate(codes.items())
    }
    try:
        for srv in servers.values():
            srv.wait_ready()
        encoded = {b: raw_body(b, k) for b in bodies}
        costs: dict[str, dict] = {}
        runs: dict[str, dict] = {}
        res = {"body_bytes": {b: len(v[0]) for b, v in encoded.items()}, "shed_cost": costs, "runs": runs}
        for b, (body, ctype) in encoded.items():
            body_path = tmp / f"raw-{b}.bin"
            body_path.write_bytes(body)
            for name, srv in servers.items():
                r = httpx.post(
                    f"{srv.url}/grasps", content=body, headers={"content-type": ctype}, timeout=600
                )
                costs.setdefault(b, {})[name] = {"first_status": r.status_code}
                for kind in shed_kinds:
                    costs[b][name][kind] = raw_shed_cost(srv.url, srv.proc.pid, body, body_path, ctype, kind)
                    save(res)
                print(f"shed cost {b:8s} {name:4s} {costs[b][name]}", flush=True)
        for b, (body, ctype) in encoded.items():
            for x in levels:
                n = max(1, round(x * (CONCURRENCY + MAX_QUEUE)))
                for kind in kinds:
                    cell = runs.setdefault(f"{b}/{x:g}x/{kind}", {})
                    order = list(servers.items())
                    if len(runs) % 2 == 0:  # every other cell the other code first: no order bias
                        order.reverse()
                    for name, srv in order:
                        cpu0 = proc_cpu_s(srv.proc.pid)
                        r = raw_run(srv.url, kind, body, tmp / f"raw-{b}.bin", ctype, n, seconds)
                        r["server_cpu_s_per_s"] = round((proc_cpu_s(srv.proc.pid) - cpu0) / r["seconds"], 2)
                        cell[name] = r
                        save(res)
                        print(_raw_row(f"{b}/{x:g}x/{kind}", name, r), flush=True)
                        time.sleep(1)
    finally:
        for srv in servers.values():
            srv.stop()


def _raw_row(cell: str, code: str, r: dict) -> str:
    if r["kind"].startswith("sdk"):
        what = f"gave up {r['sdk_gave_up']:5d}  tries: 503 {r['try_503']:5d}  reset {r['try_resets']:5d}"
    else:
        what = f"503 {r['readable_503']:5d}  reset {r['resets']:5d}  other {r['other_errors']:3d}"
    return (
        f"{cell:28s} {code:4s} served {r['served_per_s']:6.2f}/s  {what}  "
        f"server CPU {r['server_cpu_s_per_s']}/s  {r['error_types']}"
    )


def raw_table(res: dict) -> str:
    """The human table of a raw run: one line per cell, the codes side by side."""
    lines = []
    for cell, by_code in res["runs"].items():
        parts = []
        for code, r in sorted(by_code.items(), reverse=True):  # old | new
            if r["kind"].startswith("sdk"):
                parts.append(
                    f"{code}: {r['served_per_s']:5.2f}/s  tries 503/reset {r['try_503']}/{r['try_resets']}"
                )
            else:
                parts.append(
                    f"{code}: {r['served_per_s']:5.2f}/s  503 {r['readable_503']}  reset {r['resets']}"
                    f"  other {r['other_errors']}"
                )
        lines.append(f"{cell:28s} " + "  |  ".join(parts))
    for b, by_code in res["shed_cost"].items():
        for kind in SHED_COST_KINDS:
            parts = [
                f"{c}: {v[kind]['server_cpu_us_per_shed']} µs/shed, 503 {v[kind]['readable_503']} "
                f"reset {v[kind]['resets']}"
                for c, v in by_code.items()
                if kind in v
            ]
            lines.append(f"shed cost {b:8s} {kind:12s} " + "  |  ".join(parts))
    return "\n".join(lines)


def _server(model: Path, log: Path, src: Path | None, env: dict[str, str] | None = None) -> Any:
    from multigrasp.sim.clearing.servers import LocalServer

    base = {
        "MULTIGRASP_CONCURRENCY": str(CONCURRENCY),
        "MULTIGRASP_MAX_QUEUE": str(MAX_QUEUE),
        "MULTIGRASP_RETRY_AFTER_S": "1",
        "MULTIGRASP_LOG_LEVEL": "warning",
        "MULTIGRASP_REQUEST_TIMEOUT_S": "600",
        "MULTIGRASP_TORCH_THREADS": "1",
    }
    if src is not None:
        base["PYTHONPATH"] = os.pathsep.join([str(src / "service"), str(src / "client")])
    return LocalServer(model, log, threads=1, extra_env={**base, **(env or {})}, cwd=src or ROOT)


def zero_png(side: int = 1414) -> bytes:
    """An all-zero 16-bit grayscale PNG: ≈ 4 KiB that decode to side² pixels."""
    import io

    from PIL import Image

    buf = io.BytesIO()
    Image.fromarray(np.zeros((side, side), np.uint16)).save(buf, format="PNG")
    return buf.getvalue()


def amplification_bodies(n: int, encoding: str) -> tuple[bytes, str]:
    """``n`` all-zero 1414×1414 depth PNGs in one request (multipart or JSON)."""
    import base64

    png = zero_png()
    entry = {"intrinsics": {"fx": 1000.0, "fy": 1000.0, "cx": 707.0, "cy": 707.0}}
    if encoding == "json":
        data = base64.b64encode(png).decode()
        body = json.dumps({"clouds": [{**entry, "depth": {"data": data}} for _ in range(n)]}).encode()
        return body, "application/json"
    files = [("request", ("request.json", json.dumps({"clouds": [entry] * n}), "application/json"))]
    files += [("depth", (f"d{i}.png", png, "image/png")) for i in range(n)]
    req = httpx.Request("POST", "http://127.0.0.1/grasps", files=files)
    return req.read(), req.headers["content-type"]


def _status_kib(pid: int, key: str) -> int:
    for line in Path(f"/proc/{pid}/status").read_text().splitlines():
        if line.startswith(key + ":"):
            return int(line.split()[1])
    return -1


def memory_amplification(model: Path, tmp: Path, src: Path | None, cases: list[tuple[int, str]]) -> dict:
    """Peak RSS (VmHWM, reset before each case) and RSS after each amplification request."""
    srv = _server(model, tmp / "serve-mem.log", src)
    try:
        srv.wait_ready()
        pid = srv.proc.pid
        rows = {}
        for n, encoding in cases:
            body, ctype = amplification_bodies(n, encoding)
            time.sleep(0.5)
            Path(f"/proc/{pid}/clear_refs").write_text("5")  # VmHWM := VmRSS
            rss0 = _status_kib(pid, "VmRSS")
            t0 = time.monotonic()
            r = httpx.post(f"{srv.url}/grasps", content=body, headers={"content-type": ctype}, timeout=600)
            rows[f"{n}x{encoding}"] = {
                "images": n,
                "encoding": encoding,
                "body_kib": round(len(body) / 1024, 1),
                "status": r.status_code,
                "answer": r.json().get("error", {}).get("message", "")[:160]
                if r.status_code != 200
                else "200",
                "seconds": round(time.monotonic() - t0, 2),
                "rss_before_mib": round(rss0 / 1024, 1),
                "peak_rss_mib": round(_status_kib(pid, "VmHWM") / 1024, 1),
                "peak_growth_mib": round((_status_kib(pid, "VmHWM") - rss0) / 1024, 1),
                "rss_after_mib": round(_status_kib(pid, "VmRSS") / 1024, 1),
            }
            print(f"memory {n}x{encoding}: {rows[f'{n}x{encoding}']}", flush=True)
        return rows
    finally:
        srv.stop()


def verdict(rows: dict[str, dict]) -> dict:
    """The issue's target: goodput at 2× and 4× ≥ 90 % of that at the bound, admitted p50
    within 20 % of its value there."""
    base = rows.get("1x")
    if not base or not base["goodput_rps"] or not base["admitted_p50_ms"]:
        return {}
    out = {}
    for x in ("2x", "4x"):
        if x in rows and rows[x]["admitted_p50_ms"]:
            g = rows[x]["goodput_rps"] / base["goodput_rps"]
            p = rows[x]["admitted_p50_ms"] / base["admitted_p50_ms"]
            out[x] = {
                "goodput_vs_1x": round(g, 3),
                "p50_vs_1x": round(p, 3),
                "met": bool(g >= TARGET["goodput_vs_bound"] and p <= TARGET["p50_vs_bound"]),
            }
    return out


def _row(model: str, x: float, r: dict) -> str:
    return (
        f"{model:20s} {x:>4g}x  clients {r['clients']:>3}  goodput {r['goodput_rps']:6.2f}/s  "
        f"p50 {r['admitted_p50_ms']} ms  p99 {r['admitted_p99_ms']} ms  shed {r['shed_rps']:7.1f}/s "
        f"(p50 {r['shed_p50_ms']} ms)  errors {r['errors']} {r['socket_errors']}  "
        f"server CPU {r['server_cpu_s_per_s']}/s  wrk CPU {r['wrk_cpu_s']} s"
    )


def _wrk_version() -> str:
    r = subprocess.run(["wrk", "-v"], capture_output=True, text=True, check=False)
    return (r.stdout + r.stderr).splitlines()[0].strip() if (r.stdout + r.stderr) else "wrk"


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument(
        "--models",
        default="default,tiny",
        help="comma list: default (models/default.pt), tiny (trained for seconds on the fixture), "
        "or model files",
    )
    ap.add_argument(
        "--tiny-model",
        type=Path,
        help="where the tiny model is (trained there if missing), "
        "so that runs of several checkouts use the same weights",
    )
    ap.add_argument(
        "--levels", default="0.5,1,2,4", help="offered load as multiples of the bound (10 admitted)"
    )
    ap.add_argument("--seconds", type=float, default=20.0, help="per level")
    ap.add_argument("--k", type=int, default=400, help="num_candidates of the request")
    ap.add_argument("--modes", default=",".join(MODES), help=f"comma list of {', '.join(MODES)}")
    ap.add_argument(
        "--src",
        type=Path,
        help="serve the code of another checkout (its service/ and client/ "
        "first on PYTHONPATH), e.g. a `git worktree` of an older commit",
    )
    ap.add_argument(
        "--tag", default="current", help="the key under `runs` in the results (e.g. before, after)"
    )
    ap.add_argument("--out", type=Path, default=RESULTS)
    ap.add_argument("--raw", action="store_true", help="also the raw-client and SDK runs")
    ap.add_argument("--raw-levels", default="3,8", help="multiples of the bound for --raw")
    ap.add_argument("--raw-seconds", type=float, default=8.0, help="per --raw run")
    ap.add_argument("--raw-kinds", default=",".join(RAW_KINDS), help=f"comma list of {', '.join(RAW_KINDS)}")
    ap.add_argument("--raw-bodies", default="scene", help=f"comma list of {', '.join(RAW_BODIES)}")
    ap.add_argument(
        "--raw-shed-kinds",
        default=",".join(SHED_COST_KINDS),
        help="client kinds of the shed-cost measurement before the --raw cells ('' for none)",
    )
    ap.add_argument(
        "--beside",
        type=Path,
        help="with --raw: also serve the code of this checkout (labelled old; this one, or --src, is new), "
        "every cell run on both in turn",
    )
    ap.add_argument(
        "--raw-env",
        action="append",
        default=[],
        metavar="KEY=VALUE",
        help="with --raw: a setting of the new code's server (e.g. MULTIGRASP_SHED_LINGER_BYTES=0), "
        "named in its label",
    )
    ap.add_argument("--memory", action="store_true", help="also the memory-amplification requests")
    args = ap.parse_args()
    if not args.levels:  # only the --raw / --memory parts
        return extras_only(args)
    if not shutil.which("wrk"):
        print("wrk not found: apt-get install -y wrk", file=sys.stderr)
        return 2
    levels = [float(x) for x in args.levels.split(",")]
    modes = tuple(m for m in args.modes.split(",") if m)
    if set(modes) - set(MODES):
        ap.error(f"--modes: one of {MODES}")
    src = args.src.resolve() if args.src else None
    load0 = os.getloadavg()
    others = others_running()
    result: dict = {"models": {}}
    with tempfile.TemporaryDirectory(prefix="mg-load-") as td:
        tmp = Path(td)
        for name in args.models.split(","):
            if name == "default":
                model = ROOT / "models" / "default.pt"
            elif name == "tiny":
                model = args.tiny_model or tmp / "tiny.pt"
                if not model.exists():
                    from multigrasp.train.quick import train_quick

                    model.parent.mkdir(parents=True, exist_ok=True)
                    train_quick(FIXTURE, model, 0, 60)  # the test suite's model (tests/conftest.py)
            else:
                model = Path(name)
            load_m, others_m = os.getloadavg()[0], others_running()
            result["models"][name] = bench_model(name, model, levels, args.seconds, args.k, tmp, src, modes)
            result["models"][name]["load"] = {
                "load_average_1m_before": round(load_m, 2),
                "load_average_1m_after": round(os.getloadavg()[0], 2),
                "others_running": others_m,
            }
    code_dir = src or ROOT
    result.update(
        {
            "when": time.strftime("%Y-%m-%dT%H:%M:%S%z"),
            "code": subprocess.run(
                ["git", "rev-parse", "--short", "HEAD"],
                cwd=code_dir,
                capture_output=True,
                text=True,
                check=False,
            ).stdout.strip(),
            "load_generator": {"name": _wrk_version(), "cpu_s_total": None},  # summed below, all models
            "machine": {
                "cpu": cpu_name(),
                "cpus": os.cpu_count(),
                "python": platform.python_version(),
                "load_average_1m_before": round(load0[0], 2),
                "load_average_1m_after": round(os.getloadavg()[0], 2),
                "others_running": others,
            },
        }
    )
    doc = json.loads(args.out.read_text()) if args.out.exists() else {}
    if "runs" not in doc:  # an older layout (tests/service/test_load.py wrote here once): start afresh
        doc = {"runs": {}}
    doc.update(
        {
            "what": "goodput and admitted-request latency of one `multigrasp serve` worker (concurrency 2 + "
            "max_queue 8) under wrk closed-loop load at 0.5/1/2/4x the bound; bench/load.py",
            "request": {
                "scene": "service/multigrasp/examples/scene.npz",
                "encoding": "multipart .npy",
                "num_candidates": args.k,
                "max_retries": 0,
            },
            "generator": "wrk (bench/load.lua), one connection per thread; modes: no_backoff (the next "
            "request right after a 503) and retry_after (waits the 503's Retry-After, as the SDK does)",
            "target": TARGET,
        }
    )
    # a run of some models under a tag keeps that tag's other models (runs can be interleaved:
    # after/default, before/default, after/tiny, ... so that the machine's load falls on both alike)
    kept = doc["runs"].get(args.tag, {}).get("models", {})
    result["models"] = {**kept, **result["models"]}
    result["load_generator"]["cpu_s_total"] = round(
        sum(
            lv["wrk_cpu_s"]
            for m in result["models"].values()
            for mode in MODES
            if mode in m
            for lv in m[mode]["levels"].values()
        ),
        2,
    )
    doc["runs"][args.tag] = result
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(doc, indent=1) + "\n")
    print(f"wrote {args.out} (runs.{args.tag})")
    for name, m in result["models"].items():
        for mode in modes:
            print(f"{name}/{mode}: {m[mode]['verdict']}")
    return 0


MEMORY_CASES = [(1, "multipart"), (8, "multipart"), (32, "multipart"), (64, "json")]


def extras_only(args: argparse.Namespace) -> int:
    """``--levels ''``: the raw-client and memory runs alone, merged into the results file."""
    src = args.src.resolve() if args.src else None
    model = ROOT / "models" / "default.pt" if args.models in ("default", "") else Path(args.models)
    doc = json.loads(args.out.read_text()) if args.out.exists() else {"runs": {}}
    machine = {"cpu": cpu_name(), "cpus": os.cpu_count(), "load_average_1m": round(os.getloadavg()[0], 2)}
    code = subprocess.run(
        ["git", "rev-parse", "--short", "HEAD"], cwd=src or ROOT, capture_output=True, text=True, check=False
    ).stdout.strip()
    what = {
        "code": code,
        "src": str(src or ROOT),
        "when": time.strftime("%Y-%m-%dT%H:%M:%S%z"),
        "machine": machine,
    }
    with tempfile.TemporaryDirectory(prefix="mg-load-") as td:
        tmp = Path(td)
        if args.memory:
            rows = memory_amplification(model, tmp, src, MEMORY_CASES)
            doc.setdefault("memory_amplification", {})[args.tag] = {**what, "cases": rows}
        if args.raw:
            extras_raw(args, model, src, tmp, lambda res: _save_raw(args.out, doc, args.tag, {**what, **res}))
            print(raw_table(doc["raw_clients"][args.tag]))
    args.out.write_text(json.dumps(doc, indent=1) + "\n")
    print(f"wrote {args.out} ({args.tag})")
    return 0


def _save_raw(out: Path, doc: dict, tag: str, res: dict) -> None:
    """Merge a raw run's results so far into ``doc`` under ``raw_clients.TAG`` and write it:
    cells of other bodies, and other codes' results in a cell, stay."""
    kept = doc.setdefault("raw_clients", {}).get(tag, {})
    merged = {**kept, **res}
    for key in ("body_bytes", "codes"):
        merged[key] = {**kept.get(key, {}), **res.get(key, {})}
    for key in ("shed_cost", "runs"):
        merged[key] = dict(kept.get(key, {}))
        for cell, by_code in res.get(key, {}).items():
            merged[key][cell] = {**merged[key].get(cell, {}), **by_code}
    doc["raw_clients"][tag] = merged
    out.write_text(json.dumps(doc, indent=1) + "\n")


def extras_raw(
    args: argparse.Namespace, model: Path, src: Path | None, tmp: Path, save: Callable[[dict], None]
) -> None:
    """``--raw``: the raw-client cells, on this code (or ``--src``) and on ``--beside``'s."""
    kinds = [x for x in args.raw_kinds.split(",") if x]
    bodies = [x for x in args.raw_bodies.split(",") if x]
    if set(kinds) - set(RAW_KINDS) or set(bodies) - set(RAW_BODIES):
        raise SystemExit(f"--raw-kinds: of {RAW_KINDS}; --raw-bodies: of {RAW_BODIES}")
    env = dict(kv.split("=", 1) for kv in args.raw_env)
    label = " ".join(["new", *(f"{k.removeprefix('MULTIGRASP_')}={v}" for k, v in env.items())])
    codes: dict[str, tuple[Path | None, dict[str, str]]] = {label: (src, env)}
    if args.beside:
        codes = {"old": (args.beside.resolve(), {}), **codes}
    about: dict[str, Any] = {"codes": {name: _code_of(path or ROOT) for name, (path, _) in codes.items()}}
    about["clients"] = (
        "closed loops, each client kind with its library's defaults (no socket options): blocking httpx, "
        "requests and curl (one process per request; Expect: 100-continue above 1 MiB), httpx.AsyncClient, "
        "and the SDK's GraspClient / AsyncGraspClient with retries=8"
    )
    shed_kinds = [x for x in args.raw_shed_kinds.split(",") if x]
    levels = [float(x) for x in args.raw_levels.split(",")]
    raw_clients(
        model,
        codes,
        bodies,
        levels,
        kinds,
        args.raw_seconds,
        args.k,
        tmp,
        shed_kinds,
        lambda r: save({**about, **r}),
    )


def _code_of(path: Path) -> str:
    """The commit of a checkout, and whether its tree differs from it."""

    def git(*a: str) -> str:
        return subprocess.run(
            ["git", *a], cwd=path, capture_output=True, text=True, check=False
        ).stdout.strip()

    head = git("rev-parse", "--short", "HEAD") or "not a git checkout"
    dirty = bool(git("status", "--porcelain", "--untracked-files=no", "service", "client"))
    return f"{head}{' + working tree' if dirty else ''} ({path})"


if __name__ == "__main__":
    raise SystemExit(main())
