"""/metrics: real Prometheus text format, counters that move, and a real Prometheus scraping it."""

from __future__ import annotations

import shutil
import subprocess
import time
from pathlib import Path

import httpx
import pytest
import yaml
from helpers.paths import ROOT
from helpers.server import json_request, listens_on
from multigrasp.net import free_port
from prometheus_client.parser import text_string_to_metric_families

PROM_CONFIG = ROOT / "deploy" / "prometheus" / "prometheus.yml"


def scrape(url: str) -> dict[tuple[str, tuple], float]:
    r = httpx.get(f"{url}/metrics", timeout=60)  # httpx's 5 s default is not "any load"
    assert r.status_code == 200 and r.headers["content-type"].startswith("text/plain")
    out = {}
    for fam in text_string_to_metric_families(r.text):
        for s in fam.samples:
            out[(s.name, tuple(sorted(s.labels.items())))] = s.value
    return out


def value(samples: dict, name: str, **labels) -> float:
    return samples.get((name, tuple(sorted(labels.items()))), 0.0)


def test_metrics_parse_and_move_after_a_request(server, scene):
    before = scrape(server.url)
    r = httpx.post(
        f"{server.url}/grasps", json=json_request(scene, num_candidates=60, top_k=7, seed=11), timeout=120
    )
    assert r.status_code == 200
    body = r.json()
    after = scrape(server.url)

    def delta(name, **labels):
        return value(after, name, **labels) - value(before, name, **labels)

    ok = {"route": "/grasps", "method": "POST", "status": "200"}
    assert delta("multigrasp_http_requests_total", **ok) == 1
    assert delta("multigrasp_http_request_duration_seconds_count", route="/grasps") == 1
    for stage in ("preprocess", "gen", "filters", "encode", "score"):
        assert delta("multigrasp_stage_duration_seconds_count", stage=stage) == 1
    counts = body["counts"]
    for stage in ("generated", "after_collision", "after_point_count", "after_scene", "scored"):
        assert delta("multigrasp_candidates_sum", stage=stage) == pytest.approx(counts[stage])
    assert delta("multigrasp_points_sum", stage="points_in") == counts["points_in"]
    by_type: dict[str, int] = {}
    for g in body["grasps"]:
        by_type[g["type"]] = by_type.get(g["type"], 0) + 1
    for name, n in by_type.items():
        assert delta("multigrasp_grasps_returned_total", type=name) == n
    assert delta("multigrasp_batch_size_candidates_count") >= 1
    assert value(after, "multigrasp_model_ready") == 1
    info = [k for k in after if k[0] == "multigrasp_model_info"]
    assert info and dict(info[0][1])["types"].split(",")[0] == "wide_power"
    assert value(after, "multigrasp_http_requests_in_flight") >= 1  # the scrape itself


def test_errors_are_counted_by_status(server):
    before = scrape(server.url)
    httpx.post(f"{server.url}/grasps", content=b"x", headers={"Content-Type": "text/plain"}, timeout=60)
    after = scrape(server.url)
    labels = {"route": "/grasps", "method": "POST", "status": "415"}
    assert (
        value(after, "multigrasp_http_requests_total", **labels)
        - value(before, "multigrasp_http_requests_total", **labels)
        == 1
    )


def test_metric_names_follow_prometheus_conventions(server):
    """promtool's own linter on the live exposition (units, _total suffixes, help text)."""
    text = httpx.get(f"{server.url}/metrics", timeout=60).text
    r = subprocess.run(
        ["promtool", "check", "metrics"], input=text, capture_output=True, text=True, timeout=60, check=False
    )
    assert r.returncode == 0, r.stdout + r.stderr


@pytest.mark.skipif(shutil.which("prometheus") is None, reason="needs the prometheus binary (make system)")
def test_real_prometheus_scrapes_the_service(server, tmp_path):
    """The repo's Prometheus config, its target pointed at the live service, in a real
    Prometheus on loopback: the target must come up and the samples be queryable."""
    config = yaml.safe_load(PROM_CONFIG.read_text())
    job = config["scrape_configs"][0]
    job["static_configs"][0]["targets"] = [server.url.removeprefix("http://")]
    config["global"]["scrape_interval"] = "1s"
    path = tmp_path / "prometheus.yml"
    path.write_text(yaml.safe_dump(config))
    proc, api = _start_prometheus(path, tmp_path)
    try:
        deadline, health, got, targets = time.monotonic() + 300, None, [], None
        while time.monotonic() < deadline:
            assert proc.poll() is None, (tmp_path / "prometheus.log").read_text(errors="replace")[-3000:]
            try:
                targets = httpx.get(f"{api}/targets", timeout=10).json()["data"]["activeTargets"]
                # the config's other jobs (the fleet's replicas and balancer) have no hosts here
                ours = [t for t in targets if t["scrapePool"] == job["job_name"]]
                health = ours[0]["health"] if ours else None
                if health == "up":
                    q = httpx.get(
                        f"{api}/query", params={"query": "multigrasp_model_ready"}, timeout=10
                    ).json()
                    got = q["data"]["result"]
                    if got:
                        break
            except (httpx.HTTPError, KeyError, ValueError):
                pass
            time.sleep(0.5)
        assert health == "up", targets
        assert got and got[0]["metric"]["job"] == job["job_name"] and float(got[0]["value"][1]) == 1.0
    finally:
        proc.terminate()
        proc.wait(timeout=30)


def _start_prometheus(config: Path, tmp_path: Path) -> tuple[subprocess.Popen, str]:
    """Prometheus on a free loopback port, and its API URL once it is *this* process that
    answers there: a port found free can be taken by another process before Prometheus binds
    it (then Prometheus exits, and is started again on another port)."""
    log = tmp_path / "prometheus.log"  # a file, not a pipe nobody reads (a full pipe would block it)
    for attempt in range(5):
        port = free_port()
        with open(log, "wb") as err_file:
            proc = subprocess.Popen(
                [
                    "prometheus",
                    f"--config.file={config}",
                    f"--storage.tsdb.path={tmp_path / f'data-{attempt}'}",
                    f"--web.listen-address=127.0.0.1:{port}",
                ],
                stdout=subprocess.DEVNULL,
                stderr=err_file,
            )
        deadline = time.monotonic() + 300
        while time.monotonic() < deadline and proc.poll() is None and not listens_on(proc.pid, port):
            time.sleep(0.2)
        if proc.poll() is None and listens_on(proc.pid, port):
            return proc, f"http://127.0.0.1:{port}/api/v1"
        if proc.poll() is None:
            proc.kill()
        proc.wait()
        err = log.read_text(errors="replace")
        if "address already in use" not in err:
            raise RuntimeError(f"prometheus did not start: {err[-3000:]}")
    raise RuntimeError("no free port for prometheus after 5 tries")
