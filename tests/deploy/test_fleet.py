"""A fleet on this machine: replicas of the service behind a real HAProxy, one real PostgreSQL.

What ``docker compose --profile fleet up`` runs, with real processes instead of containers
(no Docker engine here): two ``multigrasp serve`` processes sharing one PostgreSQL outcome
store through ``MULTIGRASP_OUTCOMES_URL`` (the public setting, nothing internal), and HAProxy
with the shipped ``deploy/haproxy/haproxy.cfg`` — its health checks, retries and balancing as
shipped; only its listening address and the replicas' addresses (Docker's DNS in compose)
are replaced with local ones. Robots are the SDK. The test shows that

* an outcome reported through the balancer, to whichever replica it picks, is stored exactly
  once (and a report sent twice stays one row), also when the replica that served the grasp
  is not the one that takes the report;
* ``/outcomes/summary`` is the same on every replica and through the balancer;
* SIGKILL of a replica while reports are in flight loses no acknowledged outcome, and the
  restarted replica agrees with the others.

The counts are printed, and written to ``$MULTIGRASP_FLEET_REPORT`` as JSON when it is set
(``bench/fleet.py`` does, for ``bench/results/fleet.json``); no time is asserted.
"""

from __future__ import annotations

import concurrent.futures as cf
import json
import os
import re
import shutil
import signal
import subprocess
import threading
import time
from pathlib import Path

import httpx
import pytest
import yaml
from helpers.paths import ROOT
from helpers.postgres import PostgresServer
from helpers.server import SERVER_ENV, Server, start_server
from multigrasp.net import free_port
from multigrasp_client import GraspClient
from multigrasp_client.errors import ConnectionFailed, ServerError, ServiceUnavailable

HAPROXY_CFG = ROOT / "deploy" / "haproxy" / "haproxy.cfg"
COMPOSE = ROOT / "docker-compose.yml"
PROM = ROOT / "deploy" / "prometheus" / "prometheus.yml"
REPLICAS = 2
REPORT: dict = {}
pytestmark = pytest.mark.timeout(1200)


def replica_env(db_url: str) -> dict[str, str]:
    """What the compose file gives every replica, as environment variables."""
    return {"MULTIGRASP_OUTCOMES_URL": db_url, "MULTIGRASP_WORKERS": "1"}


def local_haproxy_cfg(port: int, stats_port: int, servers: list[tuple[str, int]]) -> str:
    """The shipped config with the fleet frontend on ``port``, the stats one on ``stats_port``
    and these servers in place of the DNS template; every other line as shipped."""
    text = HAPROXY_CFG.read_text()
    template = re.search(
        r"^(\s*)server-template replica \d+ multigrasp-replica:8000 (.*)$", text, re.MULTILINE
    )
    assert template, "deploy/haproxy/haproxy.cfg must fill its backend from the replicas' DNS name"
    indent, options = (
        template.group(1),
        template.group(2).replace("resolvers docker", "").replace("init-addr none", ""),
    )
    lines = "\n".join(f"{indent}server {name} 127.0.0.1:{p} {options.strip()}" for name, p in servers)
    text = text.replace(template.group(0), lines)
    text = re.sub(r"^resolvers docker\n(?:[ \t]+.*\n)*", "", text, flags=re.MULTILINE)  # no Docker DNS here
    text = text.replace("    bind :8080\n", f"    bind 127.0.0.1:{port}\n")
    text = text.replace("    bind :8404\n", f"    bind 127.0.0.1:{stats_port}\n")
    assert f"127.0.0.1:{port}" in text and f"127.0.0.1:{stats_port}" in text
    return text


class Balancer:
    """A real HAProxy in the foreground (``-db``), logging to its stdout."""

    def __init__(self, workdir: Path, servers: list[tuple[str, int]]):
        self.port, self.stats_port = free_port(), free_port()
        self.url = f"http://127.0.0.1:{self.port}"
        self.cfg = workdir / "haproxy.cfg"
        self.cfg.write_text(local_haproxy_cfg(self.port, self.stats_port, servers))
        check = subprocess.run(
            ["haproxy", "-c", "-f", str(self.cfg)], capture_output=True, text=True, check=False
        )
        assert check.returncode == 0, check.stdout + check.stderr
        self.log_path = workdir / "haproxy.log"
        with open(self.log_path, "wb") as log:
            self.proc = subprocess.Popen(
                ["haproxy", "-db", "-f", str(self.cfg)], stdout=log, stderr=subprocess.STDOUT
            )

    def up(self) -> dict[str, bool]:
        """Each server's health as HAProxy sees it (its Prometheus exporter)."""
        text = httpx.get(f"http://127.0.0.1:{self.stats_port}/metrics", timeout=5).text
        found = re.findall(
            r'^haproxy_server_status\{proxy="replicas",server="([^"]+)",state="UP"\} (\S+)$',
            text,
            re.MULTILINE,
        )
        return {name: float(v) == 1.0 for name, v in found}

    def counter(self, name: str) -> float:
        """A backend counter of the ``replicas`` backend from HAProxy's exporter."""
        from prometheus_client.parser import text_string_to_metric_families

        text = httpx.get(f"http://127.0.0.1:{self.stats_port}/metrics", timeout=5).text
        return sum(
            s.value
            for fam in text_string_to_metric_families(text)
            for s in fam.samples
            if s.name == name and s.labels.get("proxy") == "replicas"
        )

    def wait_up(self, names: set[str], timeout: float = 120) -> None:
        deadline = time.monotonic() + timeout
        while True:
            assert self.proc.poll() is None, self.log_path.read_text()[-3000:]
            try:
                up = self.up()
                if all(up.get(n) for n in names):
                    return
            except httpx.HTTPError:
                pass
            assert time.monotonic() < deadline, (
                f"HAProxy did not see {names} up: {self.log_path.read_text()[-2000:]}"
            )
            time.sleep(0.2)

    def stop(self) -> None:
        if self.proc.poll() is None:
            self.proc.send_signal(signal.SIGUSR1)  # soft stop: finish what is in flight
            try:
                self.proc.wait(20)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait(20)


@pytest.fixture(scope="module")
def fleet(model_path, tmp_path_factory):
    if shutil.which("haproxy") is None:
        pytest.fail("haproxy is not installed: scripts/install-system-deps.sh installs Debian's package")
    work = tmp_path_factory.mktemp("fleet")
    pg = PostgresServer()
    replicas: dict[str, Server] = {}
    balancer = None
    try:
        db = pg.create_database("fleet")
        for i in range(REPLICAS):
            replicas[f"r{i}"] = start_server(model_path, work / f"r{i}", env=replica_env(db))
        balancer = Balancer(work, [(name, s.port) for name, s in replicas.items()])
        balancer.wait_up(set(replicas))
        yield {
            "pg": pg,
            "db": db,
            "replicas": replicas,
            "balancer": balancer,
            "work": work,
            "model": model_path,
        }
    finally:
        if balancer is not None:
            balancer.stop()
        for s in replicas.values():
            s.stop()
        pg.close()
        path = os.environ.get("MULTIGRASP_FLEET_REPORT")
        if path and REPORT:
            Path(path).write_text(json.dumps(REPORT, indent=2) + "\n")


def stored(db: str) -> list[tuple[str, int, bool]]:
    """Every outcome row in the store: (outcome id, grasp id, success), read with plain SQL."""
    import psycopg

    with psycopg.connect(db) as conn:
        rows = conn.execute("SELECT request_id, grasp_id, success FROM outcomes").fetchall()
    return [(str(r[0]), int(r[1]), bool(r[2])) for r in rows]


def key(result) -> str:
    """The id an outcome report names (the response's ``outcome_id``)."""
    return str(result.raw["outcome_id"])


def summaries(fleet) -> list[dict]:
    """``/outcomes/summary`` from each replica directly, then through the balancer."""
    urls = [s.url for s in fleet["replicas"].values()] + [fleet["balancer"].url]
    return [httpx.get(f"{u}/outcomes/summary", timeout=30).raise_for_status().json() for u in urls]


def served(server: Server) -> set[str]:
    """X-Request-IDs of the ``POST /grasps`` this replica answered (its access log)."""
    return {e["request_id"] for e in server.logs() if e.get("path") == "/grasps" and e.get("status") == 200}


def reported(server: Server) -> list[str]:
    """Outcome ids of the reports this replica acknowledged, one entry per report."""
    found = (
        re.fullmatch(r"/grasps/([0-9a-f]+)/outcomes", str(e.get("path", "")))
        for e in server.logs()
        if e.get("status") == 200 and e.get("method") == "POST"
    )
    return [m.group(1) for m in found if m]


def serve(url: str, scene, seeds) -> list:
    results = []
    for seed in seeds:
        with GraspClient(url, timeout=120) as client:  # a new connection: the balancer picks a replica
            r = client.detect(scene["clouds"], scene["poses"], top_k=4, seed=seed, num_candidates=120)
        assert len(r) >= 2, "the test scene must give grasps to report on"
        results.append(r)
    return results


def wait_stored(url: str, request_ids, timeout: float = 60) -> None:
    """Until every served request is in the store (a replica writes its served records in the
    background): a report may then reach any replica."""
    deadline = time.monotonic() + timeout
    pending = set(request_ids)
    while pending:
        pending = {
            rid for rid in pending if httpx.get(f"{url}/grasps/{rid}/outcomes", timeout=30).status_code != 200
        }
        assert time.monotonic() < deadline, f"served records not stored: {sorted(pending)}"
        if pending:
            time.sleep(0.2)


def test_the_shipped_fleet_files_fit_together():
    """The compose profile's replicas are what the balancer's template and Prometheus's DNS
    job name, on the port the image listens on, sharing the PostgreSQL service's database."""
    compose = yaml.safe_load(COMPOSE.read_text())["services"]
    fleet = {name for name, svc in compose.items() if "fleet" in svc.get("profiles", [])}
    assert fleet == {"postgres", "multigrasp-replica", "balancer"}
    replica = compose["multigrasp-replica"]
    assert "replicas" in replica["deploy"] and "ports" not in replica  # reached through the balancer only
    url = replica["environment"]["MULTIGRASP_OUTCOMES_URL"]
    assert url.startswith("postgresql://") and "@postgres:5432/" in url
    assert compose["balancer"]["image"].startswith("haproxy:")
    assert any(v.endswith(":/usr/local/etc/haproxy/haproxy.cfg:ro") for v in compose["balancer"]["volumes"])
    cfg = HAPROXY_CFG.read_text()
    assert re.search(r"server-template replica \d+ multigrasp-replica:8000 check", cfg)
    assert "option httpchk GET /readyz" in cfg
    jobs = {j["job_name"]: j for j in yaml.safe_load(PROM.read_text())["scrape_configs"]}
    sd = jobs["multigrasp-fleet"]["dns_sd_configs"][0]
    assert sd["names"] == ["multigrasp-replica"] and sd["port"] == 8000
    assert jobs["balancer"]["static_configs"][0]["targets"] == ["balancer:8404"]
    r = subprocess.run(["haproxy", "-c", "-f", str(HAPROXY_CFG)], capture_output=True, text=True, check=False)
    assert r.returncode == 0, r.stdout + r.stderr


def test_outcomes_through_the_balancer_are_stored_once_and_every_replica_agrees(fleet, scene):
    url, db = fleet["balancer"].url, fleet["db"]
    results = serve(url, scene, range(6))
    wait_stored(url, [key(r) for r in results])
    acked = []
    for i, r in enumerate(results):
        for g in r.grasps[:2]:
            ok = (i + g.id) % 3 != 0
            with GraspClient(url, timeout=60) as client:  # one connection per report
                client.report_outcome(r, g, success=ok, cause=None if ok else "slipped")
            acked.append((key(r), g.id, ok))
    # a robot that lost the acknowledgement sends the same report again: still one row
    with GraspClient(url, timeout=60) as client:
        for r in results[:3]:
            g = r.grasps[0]
            ok = next(a[2] for a in acked if a[:2] == (key(r), g.id))
            client.report_outcome(r, g, success=ok, cause=None if ok else "slipped")
    rows = stored(db)
    assert sorted(rows) == sorted(acked) and len(rows) == len(set(rows)) == 12
    # the balancer spread the work, and reports reached replicas that had not served the grasp
    grasps = {name: served(s) for name, s in fleet["replicas"].items()}
    reports = {name: reported(s) for name, s in fleet["replicas"].items()}
    assert all(grasps.values()) and all(reports.values()), (grasps, reports)
    server_of = {key(r): next(n for n, ids in grasps.items() if r.request_id in ids) for r in results}
    crossed = sum(1 for name, ids in reports.items() for oid in ids if server_of[oid] != name)
    assert crossed > 0
    every = summaries(fleet)
    assert all(s == every[0] for s in every)
    assert every[0]["all"]["executed"] == 12 and every[0]["all"]["succeeded"] == sum(a[2] for a in acked)
    REPORT["spread"] = {
        "replicas": REPLICAS,
        "served_per_replica": {n: len(v) for n, v in grasps.items()},
        "reports_per_replica": {n: len(v) for n, v in reports.items()},
        "reports_to_another_replica_than_served": crossed,
        "outcomes_acknowledged": len(acked),
        "repeated_reports": 3,
        "rows_stored": len(rows),
        "summaries_equal": len(every),
    }


def test_killing_a_replica_loses_no_acknowledged_outcome(fleet, scene):
    url, db, balancer = fleet["balancer"].url, fleet["db"], fleet["balancer"]
    before = set(stored(db))
    results = serve(url, scene, range(100, 108))
    wait_stored(url, [key(r) for r in results])
    todo = [(r, g, (i + g.id) % 3 != 0) for i, r in enumerate(results) for g in r.grasps]
    acked: list[tuple[str, int, bool]] = []
    failures: list[str] = []
    lock = threading.Lock()
    started = threading.Event()

    def robot(part) -> None:
        with GraspClient(url, timeout=60, retries=3) as client:
            for r, g, ok in part:
                for _ in range(20):  # a robot retries until the store acknowledges the outcome
                    try:
                        client.report_outcome(r, g, success=ok, cause=None if ok else "missed")
                        break
                    except (ConnectionFailed, ServerError, ServiceUnavailable) as exc:
                        with lock:
                            failures.append(repr(exc))
                        time.sleep(0.2)
                else:
                    raise AssertionError(
                        f"no acknowledgement for {r.request_id} grasp {g.id}: {failures[-3:]}"
                    )
                with lock:
                    acked.append((key(r), g.id, ok))
                    if len(acked) >= len(todo) // 3:
                        started.set()
                time.sleep(0.02)  # a robot executes its grasp between reports

    victim_name = "r1"
    victim = fleet["replicas"][victim_name]
    victim_before = len(reported(victim))
    retries_before = balancer.counter("haproxy_backend_retry_warnings_total")
    redispatches_before = balancer.counter("haproxy_backend_redispatch_warnings_total")
    with cf.ThreadPoolExecutor(3) as pool:
        jobs = [pool.submit(robot, todo[i::3]) for i in range(3)]
        assert started.wait(300), "the robots did not get going"
        in_flight = len(acked)
        victim.proc.send_signal(signal.SIGKILL)  # no shutdown, no flush
        victim.proc.wait(30)
        for j in jobs:
            j.result(600)
    assert len(acked) == len(todo) and in_flight < len(todo)
    victim_acked = len(reported(victim)) - victim_before
    assert victim_acked > 0  # the killed replica had taken a share of the reports
    rows = stored(db)
    new = [row for row in rows if row not in before]
    assert sorted(new) == sorted(acked) and len(set(rows)) == len(rows)  # every ack stored, once
    # the killed replica comes back on its port, rejoins the rotation, and agrees with the rest
    again = Server(
        fleet["model"],
        victim.log_path.with_name("again.log"),
        extra_env={**SERVER_ENV, **replica_env(db)},
        cwd=ROOT,
        port=victim.port,
    )
    fleet["replicas"][victim_name] = again
    again.wait_ready()
    balancer.wait_up(set(fleet["replicas"]))
    every = summaries(fleet)
    assert all(s == every[0] for s in every)
    assert every[0]["all"]["executed"] == len(rows)
    REPORT["kill"] = {
        "replicas": REPLICAS,
        "robots": 3,
        "reports": len(todo),
        "acknowledged_before_the_kill": in_flight,
        "acknowledged_by_the_killed_replica": victim_acked,
        "balancer_retries": balancer.counter("haproxy_backend_retry_warnings_total") - retries_before,
        "balancer_redispatches": balancer.counter("haproxy_backend_redispatch_warnings_total")
        - redispatches_before,
        "acknowledged": len(acked),
        "stored": len(new),
        "lost": len(set(acked) - set(new)),
        "duplicates": len(rows) - len(set(rows)),
        "client_errors_after_sdk_retries": len(failures),
        "summaries_equal_after_restart": len(every),
    }
    print("\nfleet:", json.dumps(REPORT, indent=1))
