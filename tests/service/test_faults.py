"""The service survives its own faults: bad model files, failing requests, dying workers, SIGTERM.

All against real processes on 127.0.0.1:

* a model file that is missing, a directory, or corrupt: ``serve`` refuses to start (exit 2),
  or — for a file that exists but cannot be loaded — stays alive with ``/readyz`` 503 and
  every answer naming the file;
* an exception inside one request (a bug in its pipeline, a MemoryError, the model call
  failing on its crops) fails that request with a JSON 500 carrying its request id, and
  neither kills the worker nor changes what concurrent or later requests get
  (``tests/faulty_serve.py`` is the real service with those faults injected);
* ``serve --workers 2``: a worker SIGKILLed under load is replaced by uvicorn's supervisor,
  and clients using the SDK see no error at all (it retries the in-flight requests the dead
  worker dropped); the replacement loads its model before it takes connections;
* SIGTERM: in-flight requests finish with 200, then the process exits 0.
"""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import threading
import time

import httpx
import numpy as np
import psutil
import pytest
from helpers.cli import run_cli
from helpers.paths import ROOT
from helpers.server import start_server
from multigrasp.testing.metrics import metric_sum
from multigrasp_client import GraspClient
from multigrasp_client.client import encode_request

SMALL = {"num_candidates": 60, "seed": 3, "top_k": 5}
BUDGET_S, SLOW_S = 8.0, 14.0  # the faulty server's time budget; how long a fault-slow request works


def scene_kwargs(scene, **options) -> dict:
    """The SDK's own multipart body (what GraspClient sends), for requests that need headers."""
    clouds = [c[::4] for c in scene["clouds"]]
    return encode_request(clouds, scene["poses"], {**SMALL, **options})


def grasp_key(body: dict) -> list:
    return [
        (g["type"], round(g["probability"], 6), tuple(np.round(g["contact_point"], 6)))
        for g in body["grasps"]
    ]


def post(url: str, kwargs: dict, rid: str | None = None, timeout: float = 120) -> httpx.Response:
    headers = {"X-Request-ID": rid} if rid else {}
    return httpx.post(f"{url}/grasps", headers=headers, timeout=timeout, **kwargs)


# ------------------------------------------------------------------------- model files
def run_serve(env: dict[str, str], *args: str) -> subprocess.CompletedProcess:
    return run_cli("serve", "--port", "1", *args, env=env, timeout=120)


@pytest.mark.parametrize("kind", ["missing", "directory"])
def test_no_model_file_refuses_to_start_naming_it(tmp_path, kind):
    path = tmp_path / "models" / "default.pt"
    if kind == "directory":
        path.mkdir(parents=True)
    r = run_serve({"MULTIGRASP_MODEL_PATH": str(path)})
    assert r.returncode == 2, r.stderr
    assert str(path) in r.stderr and "MULTIGRASP_MODEL_PATH" in r.stderr
    assert "Traceback" not in r.stderr  # a message for an operator, not a crash


def test_truncated_model_keeps_readyz_false_naming_the_file(tmp_path, model_path, scene):
    bad = tmp_path / "truncated.pt"
    data = model_path.read_bytes()
    bad.write_bytes(data[: len(data) // 2])  # a copy interrupted half-way
    srv = start_server(bad, tmp_path, wait=False)
    try:
        deadline = time.monotonic() + 120
        reason = ""
        while time.monotonic() < deadline and "cannot load" not in reason:
            time.sleep(0.3)
            assert srv.proc.poll() is None, srv.log_path.read_text()[-3000:]
            try:
                r = httpx.get(f"{srv.url}/readyz", timeout=5)
                reason = r.json().get("reason") or ""
            except httpx.HTTPError:
                continue
        assert r.status_code == 503 and r.json()["ready"] is False and r.json()["failed"] is True
        assert str(bad) in reason, reason
        # the helper gives up at once with the reason, not after its timeout
        with pytest.raises(RuntimeError, match="cannot start.*truncated.pt"):
            srv.wait_ready()
        assert httpx.get(f"{srv.url}/healthz", timeout=5).status_code == 200  # alive, not ready
        g = post(srv.url, scene_kwargs(scene))
        assert g.status_code == 503 and g.json()["error"]["code"] == "model_load_failed"
        assert str(bad) in g.json()["error"]["message"] and g.headers["retry-after"]
        assert any(
            e.get("msg") == "model load failed" and str(bad) in e.get("model_path", "") for e in srv.logs()
        )
    finally:
        srv.stop()


# ------------------------------------------------------------ an exception in one request
@pytest.fixture(scope="module")
def faulty(model_path, tmp_path_factory):
    srv = start_server(
        None,
        tmp_path_factory.mktemp("faulty"),
        env={
            "MULTIGRASP_MODEL_PATH": str(model_path),
            "MULTIGRASP_CONCURRENCY": "4",
            "MULTIGRASP_BATCH_WAIT_MS": "400",  # let concurrent requests share a model call
            "MULTIGRASP_REQUEST_TIMEOUT_S": str(BUDGET_S),
            "MG_FAULT_SLOW_S": str(SLOW_S),
        },
        argv=[sys.executable, str(ROOT / "tests" / "faulty_serve.py")],
    )
    yield srv
    srv.stop()


def test_an_exception_in_one_request_neither_kills_nor_poisons(faulty, scene):
    kwargs = scene_kwargs(scene)
    before = post(faulty.url, kwargs)
    assert before.status_code == 200, before.text
    baseline = grasp_key(before.json())
    assert baseline

    rids = ["ok-1", "ok-2", "fault-raise-1", "ok-3", "fault-model-1", "fault-memory-1", "ok-4"]
    results: dict[str, httpx.Response] = {}

    def fire(rid: str) -> None:
        results[rid] = post(faulty.url, kwargs, rid)

    threads = [threading.Thread(target=fire, args=(rid,), daemon=True) for rid in rids]
    for t in threads:
        t.start()
    for t in threads:
        t.join(180)

    for rid, r in results.items():
        if rid.startswith("fault"):
            assert r.status_code == 500, (rid, r.text)
            err = r.json()["error"]
            assert err["code"] == "internal" and rid in err["message"]  # the id to report
            assert r.headers["x-request-id"] == rid
        else:
            assert r.status_code == 200, (rid, r.text[:300])
            assert grasp_key(r.json()) == baseline, rid  # batch-mates of the bad one unharmed
    assert len(results) == len(rids)

    # the same process still serves, and serves the same answers
    assert faulty.proc.poll() is None
    assert httpx.get(f"{faulty.url}/readyz", timeout=10).status_code == 200
    after = post(faulty.url, kwargs, "ok-after")
    assert after.status_code == 200 and grasp_key(after.json()) == baseline
    pids = {e["pid"] for e in faulty.logs() if e.get("msg") == "request"}
    assert pids == {faulty.proc.pid}
    logs = faulty.logs()
    failed = {e.get("request_id") for e in logs if e.get("level") == "error"}
    assert {"fault-raise-1", "fault-memory-1", "fault-model-1"} <= failed, failed
    metrics = httpx.get(f"{faulty.url}/metrics", timeout=10).text
    errors_500 = metric_sum(metrics, "multigrasp_http_requests_total", route="/grasps", status="500")
    assert errors_500 == 3


def _store(results: dict, url: str, kwargs: dict, rid: str) -> None:
    results[rid] = post(url, kwargs, rid)


def test_a_failed_model_call_retries_its_batch_mates_alone(faulty, scene):
    """When the poisoned request shared a model call, the batch was rescored one by one."""
    kwargs = scene_kwargs(scene, seed=11)
    for attempt in range(3):  # sharing a call depends on timing; a few tries make it certain
        results: dict[str, httpx.Response] = {}
        rids = [f"fault-model-b{attempt}", f"ok-b{attempt}-1", f"ok-b{attempt}-2", f"ok-b{attempt}-3"]
        threads = [
            threading.Thread(target=_store, args=(results, faulty.url, kwargs, rid), daemon=True)
            for rid in rids
        ]
        for t in threads:
            t.start()
        for t in threads:
            t.join(180)
        assert results[rids[0]].status_code == 500
        assert all(results[r].status_code == 200 for r in rids[1:]), {r: results[r].status_code for r in rids}
        if any(e.get("msg", "").startswith("model call failed; scoring the batch") for e in faulty.logs()):
            return
    pytest.fail("the poisoned request never shared a model call with another one")


def test_time_budget_answers_instead_of_abandoning(faulty, scene):
    """Four requests stuck far beyond the budget fill every slot: each is answered 504 at the
    budget; a fifth, waiting for a slot that never frees in time, gets 503 + Retry-After; a
    body that never finishes arriving gets 408. Then the service serves normally again."""
    kwargs = scene_kwargs(scene)
    results: dict[str, httpx.Response] = {}
    slow = [f"fault-slow-{i}" for i in range(4)]  # CONCURRENCY=4 on this server
    threads = [
        threading.Thread(target=_store, args=(results, faulty.url, kwargs, rid), daemon=True) for rid in slow
    ]
    for t in threads:
        t.start()
    deadline = time.monotonic() + 300
    while (
        sum(
            e.get("msg") == "fault-slow: holding a slot" and e.get("request_id") in slow
            for e in faulty.logs()
        )
        < 4
    ):
        assert time.monotonic() < deadline, "the four slow requests never all held a slot"
        time.sleep(0.05)  # until the four hold the slots (a fixed sleep raced on a loaded machine)
    waiting = threading.Thread(target=_store, args=(results, faulty.url, kwargs, "queued-1"), daemon=True)
    waiting.start()
    trickle = _slow_body(faulty.url)
    for t in [*threads, waiting]:
        t.join(60)
    for rid in slow:
        r = results[rid]
        assert r.status_code == 504, (rid, r.text)
        assert (
            r.json()["error"]["code"] == "timeout"
            and "MULTIGRASP_REQUEST_TIMEOUT_S" in r.json()["error"]["message"]
        )
    q = results["queued-1"]
    assert q.status_code == 503 and q.json()["error"]["code"] == "overloaded", q.text
    assert "processing slot" in q.json()["error"]["message"] and q.headers["retry-after"]
    status, body = trickle.result()
    assert status == 408 and body["error"]["code"] == "body_timeout", (status, body)
    # the late threads finish in the background (holding their slots meanwhile); then all is normal
    deadline = time.monotonic() + SLOW_S + 60
    while True:
        r = post(faulty.url, kwargs, "ok-after-budget")
        if r.status_code == 200:
            break
        assert r.status_code == 503 and time.monotonic() < deadline, r.text
        time.sleep(0.5)
    assert r.json()["grasps"]


def _slow_body(url: str):
    """Send the headers and a first byte of a 1000-byte body, then nothing (in a thread)."""
    from concurrent.futures import ThreadPoolExecutor

    def run():
        import json
        import socket

        host, port = url.removeprefix("http://").split(":")
        with socket.create_connection((host, int(port)), timeout=BUDGET_S + 30) as sock:
            sock.sendall(
                b"POST /grasps HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\n"
                b"Content-Length: 1000\r\n\r\n{"
            )
            data = b""
            while not data.rstrip().endswith(b"}"):
                chunk = sock.recv(65536)
                if not chunk:
                    break
                data += chunk
        head, _, body = data.partition(b"\r\n\r\n")
        return int(head.split()[1]), json.loads(body)

    return ThreadPoolExecutor(1).submit(run)


# ------------------------------------------------------------ workers: kill, then SIGTERM
@pytest.fixture(scope="module")
def two_workers(model_path, tmp_path_factory):
    srv = start_server(model_path, tmp_path_factory.mktemp("workers"), env={"MULTIGRASP_WORKERS": "2"})
    deadline = time.monotonic() + 180
    while sum(e.get("msg") == "model ready" for e in srv.logs()) < 2:  # both workers loaded
        assert time.monotonic() < deadline, srv.log_path.read_text()[-3000:]
        time.sleep(0.3)
    yield srv
    srv.stop()


def worker_pids(srv) -> set[int]:
    """uvicorn's live worker processes (children of the supervisor that run the app)."""
    pids = set()
    for child in psutil.Process(srv.proc.pid).children():
        try:
            if child.status() != psutil.STATUS_ZOMBIE and "spawn_main" in " ".join(child.cmdline()):
                pids.add(child.pid)
        except psutil.Error:  # exited (or a zombie) between listing and asking
            continue
    return pids


def test_killed_worker_is_replaced_and_clients_see_no_error(two_workers, scene):
    srv = two_workers
    first = worker_pids(srv)
    assert len(first) == 2, first
    clouds = [c[::4] for c in scene["clouds"]]
    stop = threading.Event()
    served, errors = [0], []

    def robot() -> None:
        with GraspClient(srv.url, timeout=60, retries=4, backoff=0.2) as client:
            while not stop.is_set():
                try:
                    result = client.detect(clouds, scene["poses"], **SMALL)
                    assert result.grasps
                    served[0] += 1
                except Exception as exc:  # noqa: BLE001 — every client-visible failure counts
                    errors.append(repr(exc))

    threads = [threading.Thread(target=robot, daemon=True) for _ in range(4)]
    for t in threads:
        t.start()
    try:
        deadline = time.monotonic() + 300
        while not served[0]:  # traffic flows (a fixed sleep could end before a first answer under load)
            assert time.monotonic() < deadline and not errors, errors
            time.sleep(0.05)
        served_before = served[0]
        victim = min(first)
        os.kill(victim, signal.SIGKILL)
        deadline = time.monotonic() + 120
        while True:
            # one listing per look: two listings could straddle the moment the victim turns
            # zombie before its replacement is forked, and "2 live, victim gone" would be a mix
            now = worker_pids(srv)
            if len(now) == 2 and victim not in now and now - first:
                break
            assert time.monotonic() < deadline, f"the supervisor did not replace the killed worker: {now}"
            time.sleep(0.2)
        replacement = (now - first).pop()
        while not any(e.get("msg") == "model ready" and e.get("pid") == replacement for e in srv.logs()):
            assert time.monotonic() < deadline, "the replacement never loaded its model"
            time.sleep(0.2)
        served_at_replacement = served[0]
        while served[0] <= served_at_replacement:  # the robots go on being served after the replacement
            assert time.monotonic() < deadline and not errors, errors
            time.sleep(0.05)
    finally:
        stop.set()  # the robots stop even when an assertion above failed
        for t in threads:
            t.join(120)
    assert not errors, errors
    assert served_before > 0 and served[0] > served_at_replacement, (
        served_before,
        served_at_replacement,
        served[0],
    )
    # the robots' keep-alive connections stay on the surviving worker; new connections reach
    # the replacement (the kernel hands each accept to whichever worker is waiting)
    # (which worker's accept() wins is up to the kernel and the load: ask until the replacement answers)
    deadline = time.monotonic() + 300
    while not any(e.get("pid") == replacement and e.get("msg") == "request" for e in srv.logs()):
        for _ in range(10):
            assert (
                httpx.get(f"{srv.url}/readyz", timeout=60, headers={"Connection": "close"}).status_code == 200
            )
        assert time.monotonic() < deadline, "no new connection reached the replacement worker"
    assert any(f"[{victim}]" in e.get("msg", "") for e in srv.logs())  # the supervisor noticed
    print(
        f"\nworker kill: {served[0]} requests served, {len(errors)} client errors, {victim} -> {replacement}"
    )


def test_sigterm_lets_in_flight_requests_finish(two_workers, scene):
    srv = two_workers
    kwargs = scene_kwargs(scene, num_candidates=600, seed=5)
    results: list[int | str] = []

    def fire() -> None:
        try:
            results.append(post(srv.url, kwargs).status_code)
        except httpx.HTTPError as exc:
            results.append(repr(exc))

    base = _in_flight(srv)  # the scrape itself, and whatever a SIGKILLed worker left in its gauge file
    # all four inside the app: a connection merely accepted, its request not yet parsed, is
    # closed by uvicorn's shutdown (not in flight) — waiting on accepted sockets raced. A round
    # whose requests finish before a scrape sees all four together is run again.
    for _ in range(5):
        threads = [threading.Thread(target=fire, daemon=True) for _ in range(4)]
        for t in threads:
            t.start()
        deadline = time.monotonic() + 300
        while _in_flight(srv) < base + 4 and not results:
            assert time.monotonic() < deadline, "the four requests never were in flight together"
            time.sleep(0.02)
        if not results:
            break
        for t in threads:
            t.join(300)
        assert results == [200] * 4, results
        results.clear()
    else:
        pytest.fail("in five rounds, the four requests never were in flight together")
    srv.proc.send_signal(signal.SIGTERM)
    for t in threads:
        t.join(120)
    assert results == [200] * 4, results
    assert srv.proc.wait(60) == 0
    with pytest.raises(httpx.ConnectError):
        httpx.get(f"{srv.url}/healthz", timeout=5)
    assert any("Waiting for" in e.get("msg", "") for e in srv.logs())


def _in_flight(srv) -> float:
    """``multigrasp_http_requests_in_flight`` over the workers (the scrape counts itself)."""
    text = httpx.get(f"{srv.url}/metrics", timeout=60).text
    return metric_sum(text, "multigrasp_http_requests_in_flight")
