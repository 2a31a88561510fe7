"""Outcome reporting through the live service (real uvicorn, real HTTP, the SDK): semantics and
security of the endpoints, an acknowledged outcome surviving ``kill -9``, two workers writing
at once, PostgreSQL going down under a running service, and export → fine-tune round trip."""

from __future__ import annotations

import asyncio
import concurrent.futures as cf
import json
import re
import subprocess
import threading
import time

import httpx
import numpy as np
import pytest
from helpers.cli import run_cli
from helpers.postgres import PostgresServer
from helpers.server import start_server
from multigrasp_client import AsyncGraspClient, GraspClient, InvalidRequest
from prometheus_client.parser import text_string_to_metric_families

KEY = "outcome-test-key-" + "x" * 16
HEX32 = re.compile(r"^[0-9a-f]{32}$")


def outcome_env(data_dir, **extra) -> dict[str, str]:
    return {"MULTIGRASP_OUTCOMES": "true", "MULTIGRASP_DATA_DIR": str(data_dir), **extra}


def detect(client: GraspClient, scene, seed: int = 0, **kw):
    result = client.detect(scene["clouds"], scene["poses"], top_k=4, seed=seed, num_candidates=120, **kw)
    assert len(result) >= 2, "the test scene must give grasps to report on"
    return result


def samples(text: str, name: str) -> dict[tuple, float]:
    out = {}
    for family in text_string_to_metric_families(text):
        for s in family.samples:
            if s.name == name:
                out[tuple(sorted(s.labels.items()))] = s.value
    return out


def cli(*args: str, env: dict[str, str]) -> subprocess.CompletedProcess:
    return run_cli(*args, env=env, timeout=600)


@pytest.fixture(scope="module")
def keyed(model_path, tmp_path_factory):
    """Outcome storage on (SQLite under a temporary data dir), with an API key."""
    d = tmp_path_factory.mktemp("outcomes-keyed")
    srv = start_server(model_path, d, env=outcome_env(d / "data", MULTIGRASP_API_KEY=KEY))
    srv.data_dir = d / "data"
    yield srv
    srv.stop()


def test_report_outcomes_through_the_sdk_and_http(keyed, scene):
    with GraspClient(keyed.url, api_key=KEY) as client:
        r = detect(client, scene)
        assert HEX32.match(r.raw["outcome_id"]) and r.raw["outcome_id"] == r.request_id  # server-chosen UUID4
        ack = client.report_outcome(r, r[0], success=True)
        assert (ack["recorded"], ack["repeated"]) == (1, 0)
        assert ack["outcomes"][0]["type"] == r[0].type and ack["outcomes"][0]["probability"] == pytest.approx(
            r[0].probability
        )
        assert client.report_outcome(r, r[0], success=True)["repeated"] == 1  # idempotent: 200 again
        with pytest.raises(InvalidRequest) as err:
            client.report_outcome(r, r[0], success=False, cause="slipped")
        assert err.value.status == 409
        with pytest.raises(InvalidRequest) as err:
            client.report_outcome(r, 99, success=True)
        assert (err.value.status, err.value.field) == (422, "outcomes[0].grasp_id")
        with pytest.raises(InvalidRequest) as err:
            client.report_outcome("0123456789abcdef0123456789abcdef", 0, success=True)
        assert err.value.status == 404
        client.report_outcome(r, r[1], success=False, cause="missed", note="hit the neighbour")

        # a caller-chosen X-Request-ID stays the trace id; the outcome key is a fresh UUID4
        raw = client._http.post(
            "/grasps",
            headers={"X-Request-ID": "robot-7-cycle-1"},
            **client._request_kwargs(
                scene["clouds"], scene["poses"], None, {"top_k": 4, "num_candidates": 120}
            ),
        )
        body = raw.json()
        assert body["request_id"] == "robot-7-cycle-1" and HEX32.match(body["outcome_id"])
        client.report_outcome(body["outcome_id"], 0, success=False, cause="dropped")
        summary = client.outcome_summary()

    async def run_async() -> dict:
        async with AsyncGraspClient(keyed.url, api_key=KEY) as aclient:
            res = await aclient.detect(scene["clouds"], scene["poses"], top_k=4, seed=5, num_candidates=120)
            return await aclient.report_outcome(res, res[0], success=False, cause="collision")

    assert asyncio.run(run_async())["recorded"] == 1

    assert summary["all"]["executed"] == 3 and summary["all"]["succeeded"] == 1
    types = summary["types"]
    assert types[r[0].type]["succeeded"] >= 1 and types[r[1].type]["failures_by_cause"].get("missed") == 1

    url = f"{keyed.url}/grasps/{r.request_id}/outcomes"
    # the same key guards the new endpoints; the size limit holds before parsing
    assert httpx.post(url, json={"grasp_id": 2, "success": True}).status_code == 401
    assert httpx.get(url).status_code == 401
    assert httpx.get(f"{keyed.url}/outcomes/summary").status_code == 401
    auth = {"Authorization": f"Bearer {KEY}"}
    big = httpx.post(
        url, content=b"[" + b" " * 70000 + b"]", headers=auth | {"Content-Type": "application/json"}
    )
    assert big.status_code == 413 and big.json()["error"]["field"] == "body"
    bad = httpx.post(url, json={"outcomes": [{"grasp_id": 2, "success": "yes"}]}, headers=auth)
    assert bad.status_code == 422 and bad.json()["error"]["field"] == "outcomes[0].success"
    assert httpx.post(url, content=b"{", headers=auth).status_code == 400
    read = httpx.get(url, headers=auth).json()
    assert [g["outcome"]["success"] if g["outcome"] else None for g in read["grasps"]][:2] == [True, False]

    metrics = httpx.get(f"{keyed.url}/metrics", headers=auth).text
    counts = samples(metrics, "multigrasp_grasp_outcomes_total")
    assert sum(counts.values()) == 4  # 3 + the async one; the repeated report is not counted
    assert counts[(("result", "success"), ("type", r[0].type))] >= 1
    assert samples(metrics, "multigrasp_outcome_store_up") == {(): 1.0}
    log = keyed.log_path.read_text()
    assert '"level": "error"' not in log and "internal error" not in log


BAD_BODIES = {
    "deep list": b"[" * 1000,
    "deep object": b'{"a":' * 1000,
    "deep but valid JSON": b"[" * 900 + b"]" * 900,
    "deep inside an outcome": b'{"outcomes": [{"grasp_id": 0, "success": true, "note": '
    + b"[" * 990
    + b"]" * 990
    + b"}]}",
    "bad UTF-8": b'{"grasp_id": 0, "success": true, "note": "\xff\xfe"}',
    "lone surrogate": b'{"grasp_id": 0, "success": true, "note": "\\ud800"}',
    "huge number": b'{"grasp_id": 1e999999, "success": true}',
    "NaN": b'{"grasp_id": NaN, "success": true}',
    "a number": b"7",
    "a string": b'"outcomes"',
    "null": b"null",
    "empty": b"",
    "binary": bytes(range(256)),
}


@pytest.mark.parametrize("name", list(BAD_BODIES))
def test_unparseable_reports_are_4xx_with_the_request_id(keyed, name):
    """Any body, however malformed or deeply nested, is a 4xx naming the body or field, with the
    X-Request-ID header, on a connection that stays usable, for any request id."""
    auth = {"Authorization": f"Bearer {KEY}", "Content-Type": "application/json"}
    with httpx.Client(base_url=keyed.url, headers=auth, timeout=30) as http:
        r = http.post(f"/grasps/{'ab' * 16}/outcomes", content=BAD_BODIES[name])
        assert 400 <= r.status_code < 500, (name, r.status_code, r.text[:300])
        assert r.headers.get("x-request-id"), name
        assert r.json()["error"]["field"], r.text
        assert http.get("/healthz").status_code == 200  # the same connection still answers


def test_the_outcome_pool_size_is_honoured(tmp_path):
    """``MULTIGRASP_OUTCOMES_THREADS`` bounds the database work of the outcome routes: a burst
    of calls never runs more than that many at once, on threads of its own."""
    from multigrasp.outcomes.service import OutcomeService
    from multigrasp.outcomes.settings import OutcomeSettings
    from prometheus_client import CollectorRegistry

    svc = OutcomeService(
        OutcomeSettings(outcomes=True, data_dir=tmp_path, outcomes_threads=3),
        tmp_path / "none.pt",
        CollectorRegistry(),
    )
    running, peak, names = [0], [0], set()
    gate = threading.Lock()

    def work() -> None:
        with gate:
            running[0] += 1
            peak[0] = max(peak[0], running[0])
            names.add(threading.current_thread().name)
        time.sleep(0.05)
        with gate:
            running[0] -= 1

    async def burst() -> None:
        await asyncio.gather(*(svc.call(work) for _ in range(12)))

    try:
        asyncio.run(burst())
    finally:
        svc.close()
    assert peak[0] == 3 and len(names) == 3
    assert all(n.startswith("multigrasp-outcomes-io") for n in names)


def test_acknowledged_outcomes_survive_kill_9(model_path, tmp_path, scene):
    data = tmp_path / "data"
    srv = start_server(model_path, tmp_path, env=outcome_env(data, MULTIGRASP_STORE_CLOUDS="true"))
    acked = []
    try:
        with GraspClient(srv.url) as client:
            for seed in range(3):
                r = detect(client, scene, seed=seed)
                for g in r.grasps[:2]:
                    ok = (seed + g.id) % 2 == 0
                    client.report_outcome(r, g, success=ok, cause=None if ok else "slipped")
                    acked.append((r.request_id, g.id, ok))
        srv.proc.kill()  # SIGKILL right after the last acknowledgement: no shutdown, no flush
        srv.proc.wait(30)
    finally:
        srv.stop()
    again = start_server(model_path, tmp_path / "again", env=outcome_env(data))
    try:
        for rid, gid, ok in acked:
            body = httpx.get(f"{again.url}/grasps/{rid}/outcomes").json()
            assert body["grasps"][gid]["outcome"]["success"] is ok
    finally:
        again.stop()
    listed = cli("outcomes", "list", "--json", "--limit", "100", env={"MULTIGRASP_DATA_DIR": str(data)})
    assert listed.returncode == 0, listed.stderr
    rows = {
        (d["request_id"], d["grasp_id"], d["success"]) for d in map(json.loads, listed.stdout.splitlines())
    }
    assert rows == set(acked)

    # MULTIGRASP_STORE_CLOUDS: the clouds as they arrived, beside the crops
    import io

    import sqlalchemy as sa
    from multigrasp.outcomes.settings import OutcomeSettings
    from multigrasp.outcomes.store import OutcomeStore

    store = OutcomeStore(OutcomeSettings(data_dir=data).url)
    try:
        with store.engine.connect() as conn:
            blobs = conn.execute(sa.text("SELECT data FROM served_clouds")).scalars().all()
    finally:
        store.close()
    assert len(blobs) == 3
    with np.load(io.BytesIO(blobs[0])) as z:
        for i, (cloud, pose) in enumerate(zip(scene["clouds"], scene["poses"], strict=True)):
            assert np.array_equal(z[f"points_{i}"], cloud) and np.allclose(z[f"camera_pose_{i}"], pose)


@pytest.fixture(scope="module")
def pg():
    server = PostgresServer()
    yield server
    server.close()


@pytest.mark.parametrize("backend", ["sqlite", "postgresql"])
def test_two_workers_writing_at_once_lose_nothing(backend, model_path, tmp_path, scene, request):
    env = outcome_env(
        tmp_path / "data", MULTIGRASP_WORKERS="2", MULTIGRASP_CONCURRENCY="2", MULTIGRASP_MAX_QUEUE="32"
    )
    if backend == "postgresql":
        env["MULTIGRASP_OUTCOMES_URL"] = request.getfixturevalue("pg").create_database()
    srv = start_server(model_path, tmp_path, env=env)

    def robot(worker: int) -> list[tuple[str, int, bool]]:
        done = []
        for i in range(3):
            with GraspClient(srv.url, timeout=120) as client:  # a new connection: either worker may take it
                r = detect(client, scene, seed=10 * worker + i)
                for g in r.grasps[:2]:
                    ok = bool((worker + i + g.id) % 3)
                    client.report_outcome(r, g, success=ok, cause=None if ok else "missed")
                    done.append((r.request_id, g.id, ok))
        return done

    try:
        deadline = time.monotonic() + 300
        while len({e["pid"] for e in srv.logs() if e.get("msg") == "model ready"}) < 2:  # /readyz: one was
            assert time.monotonic() < deadline, "the second worker did not get ready"
            time.sleep(0.5)
        with cf.ThreadPoolExecutor(4) as pool:
            acked = [x for part in pool.map(robot, range(4)) for x in part]
        with GraspClient(srv.url) as client:
            summary = client.outcome_summary()
        pids = {
            e["pid"] for e in srv.logs() if e.get("path", "").endswith("/outcomes") and e.get("status") == 200
        }
    finally:
        srv.stop()
    assert len(acked) == 24 and len({a[0] for a in acked}) == 12
    assert len(pids) == 2, f"both workers should have written outcomes, saw pids {pids}"
    assert summary["all"]["executed"] == 24 and summary["all"]["succeeded"] == sum(a[2] for a in acked)
    from multigrasp.outcomes.settings import OutcomeSettings
    from multigrasp.outcomes.store import OutcomeStore

    url = env.get("MULTIGRASP_OUTCOMES_URL") or OutcomeSettings(data_dir=tmp_path / "data").url
    store = OutcomeStore(url)
    try:
        assert store.counts()["served_requests"] == 12 and store.counts()["outcomes"] == 24
        stored = {(o["request_id"], o["grasp_id"], o["success"]) for o in store.list_outcomes(limit=100)}
        assert stored == set(acked)
    finally:
        store.close()


def test_database_down_keeps_grasps_serving(model_path, tmp_path, scene):
    pg = PostgresServer()
    srv = None
    try:
        srv = start_server(
            model_path,
            tmp_path,
            env={
                "MULTIGRASP_OUTCOMES_URL": pg.create_database(),
                "MULTIGRASP_OUTCOMES_DB_TIMEOUT_S": "2",
                "MULTIGRASP_OUTCOMES_RETRY_AFTER_S": "3",
            },
        )
        with GraspClient(srv.url, retries=0) as client:
            before = detect(client, scene)
            client.report_outcome(before, before[0], success=True)
            pg.stop()
            during = detect(client, scene, seed=1)  # served as always, its record queued
            assert HEX32.match(during.raw["outcome_id"])
            assert client.ready()
            url = f"{srv.url}/grasps/{during.request_id}/outcomes"
            down = httpx.post(url, json={"grasp_id": 0, "success": False, "cause": "slipped"}, timeout=30)
            assert down.status_code == 503 and down.headers["retry-after"] == "3", down.text
            assert down.json()["error"]["code"] == "store_unavailable"
            summary_down = httpx.get(f"{srv.url}/outcomes/summary", timeout=30)
            assert summary_down.status_code == 503
            metrics = httpx.get(f"{srv.url}/metrics").text
            assert samples(metrics, "multigrasp_outcome_store_up") == {(): 0.0}
            assert sum(samples(metrics, "multigrasp_outcome_store_errors_total").values()) >= 1
            pg.start()
            deadline = time.monotonic() + 60
            while True:  # back: the queued record is written, and the report goes through
                up = httpx.post(url, json={"grasp_id": 0, "success": False, "cause": "slipped"}, timeout=30)
                if up.status_code != 503 or time.monotonic() > deadline:
                    break
                time.sleep(float(up.headers.get("retry-after", 1)) / 3)
            assert up.status_code == 200, up.text
            assert up.json()["recorded"] == 1
            summary = client.outcome_summary()
            assert summary["all"]["executed"] == 2
        log = srv.logs()
        assert any(
            e.get("level") == "warning" and "outcome store unavailable" in e.get("msg", "") for e in log
        )
        assert not any(e.get("status", 0) >= 500 and e.get("status") != 503 for e in log)
        assert not any(e.get("level") == "error" for e in log)
    finally:
        if srv is not None:
            srv.stop()
        pg.close()


def test_export_then_fine_tune_gives_a_loadable_model(keyed, scene, model_path, tmp_path):
    with GraspClient(keyed.url, api_key=KEY) as client:
        for seed in range(20, 26):
            r = detect(client, scene, seed=seed)
            g = r.grasps[seed % 2]
            client.report_outcome(r, g, success=seed % 3 != 0, cause=None if seed % 3 else "slipped")
    env = {"MULTIGRASP_DATA_DIR": str(keyed.data_dir)}
    out = tmp_path / "examples"
    exported = cli("outcomes", "export", "--out", str(out), env=env)
    assert exported.returncode == 0, exported.stderr
    meta = json.loads((out / "examples.json").read_text())
    assert meta["examples"] >= 6 and meta["requests"] >= 6
    report = cli("outcomes", "report", "--plot", str(tmp_path / "calibration.png"), env=env)
    assert report.returncode == 0, report.stderr
    assert (tmp_path / "calibration.png").stat().st_size > 10_000
    tuned = tmp_path / "tuned.pt"
    trained = cli(
        "train",
        "--init",
        str(model_path),
        "--data",
        str(out),
        "--out",
        str(tuned),
        "--epochs",
        "3",
        "--threads",
        "1",
        env={},
    )
    assert trained.returncode == 0, trained.stderr + trained.stdout
    from multigrasp.gripper import load_gripper
    from multigrasp.network import load_model
    from multigrasp.outcomes.service import file_sha256
    from multigrasp.train.dataset import load_dataset

    scorer = load_model(tuned, load_gripper())  # a normal model file, checked like any other
    card = scorer.card
    assert card["finetuned_from"]["sha256"] == file_sha256(model_path)
    assert card["finetune"]["examples"] == meta["examples"] and card["finetune"]["files"] == [meta["file"]]
    assert card["finetune"]["holdout"]["base"]["n"] >= 1  # ≥ 5 requests: a held-out fifth measured both
    base = load_model(model_path, load_gripper())
    crops = load_dataset(out, scorer.n_points).crops.astype(np.float32)
    assert not np.allclose(base(crops), scorer(crops))  # the weights moved


def test_clearing_runner_reports_every_executed_grasp(keyed, tmp_path):
    from multigrasp.cli import main

    with GraspClient(keyed.url, api_key=KEY) as client:
        before = client.outcome_summary()["all"]
        out = tmp_path / "clear"
        assert (
            main(
                [
                    "clear-table",
                    "--url",
                    keyed.url,
                    "--api-key",
                    KEY,
                    "--smoke",
                    "--seed",
                    "3",
                    "--out",
                    str(out),
                    "--no-progress",
                    "--report-outcomes",
                ]
            )
            == 0
        )
        after = client.outcome_summary()["all"]
    log = [json.loads(line) for line in (out / "attempts.jsonl").read_text().splitlines()]
    executed = [a for a in log if a["cause"] != "sim_failure"]
    assert executed, "the smoke trial executed no grasp"
    assert after["executed"] - before["executed"] == len(executed)
    assert after["succeeded"] - before["succeeded"] == sum(a["outcome"] == "success" for a in executed)
