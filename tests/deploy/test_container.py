"""The container files, checked without a Docker engine (there is none on these machines).

* hadolint on the Dockerfile, plus the properties the issue asks for, read from it;
* the compose file validated by Docker Compose itself (``docker-compose config``, from the
  ``compose-go`` package) and its references checked (files exist, ports and names agree);
* ``promtool check config`` on the Prometheus config;
* the dashboard's queries reference only metrics the live service exports;
* the image's ENTRYPOINT run as-is outside a container, with the image's ENV (workers from
  the environment, as the container is configured), answering real requests.
"""

from __future__ import annotations

import json
import os
import re
import shlex
import shutil
import subprocess
import sys
from pathlib import Path

import httpx
import pytest
import yaml
from helpers.paths import ROOT
from helpers.server import json_request, start_server
from multigrasp.testing.metrics import metric_sum
from prometheus_client.parser import text_string_to_metric_families

DOCKERFILE = ROOT / "Dockerfile"
COMPOSE = ROOT / "docker-compose.yml"
PROM = ROOT / "deploy" / "prometheus" / "prometheus.yml"
DASHBOARD = ROOT / "deploy" / "grafana" / "dashboards" / "multigrasp.json"


def instructions() -> list[tuple[str, str]]:
    """(INSTRUCTION, arguments) with line continuations joined and comments dropped."""
    text = re.sub(r"\\\n", " ", DOCKERFILE.read_text())
    out = []
    for line in text.splitlines():
        line = line.strip()
        if line and not line.startswith("#"):
            word, _, rest = line.partition(" ")
            out.append((word.upper(), rest.strip()))
    return out


def image_env() -> dict[str, str]:
    env = {}
    for word, rest in instructions():
        if word == "ENV":
            for item in shlex.split(rest):
                key, _, val = item.partition("=")
                env[key] = val
    return env


def test_hadolint_passes():
    hadolint = shutil.which("hadolint") or str(Path(sys.executable).parent / "hadolint")
    r = subprocess.run([hadolint, str(DOCKERFILE)], capture_output=True, text=True, timeout=60, check=False)
    assert r.returncode == 0, r.stdout + r.stderr


def test_dockerfile_has_what_the_issue_asks_for():
    ins = instructions()
    froms = [rest for word, rest in ins if word == "FROM"]
    assert len(froms) >= 2 and all(f.startswith("python:3.11-slim") for f in froms)  # multi-stage, slim 3.11
    runs = " ".join(rest for word, rest in ins if word == "RUN")
    # CPU torch, pinned; its source a build argument defaulting to PyTorch's CPU index
    torch_arg = next(rest for word, rest in ins if word == "ARG" and rest.startswith("TORCH_PIP_ARGS="))
    assert "download.pytorch.org/whl/cpu" in torch_arg
    assert "$TORCH_PIP_ARGS torch==2.13.0" in runs and "torch.version.cuda is None" in runs
    assert "libgomp1" in runs  # numba's OpenMP layer
    assert "pip install ." in runs and "pip install .[" not in runs  # the base install only: no extras
    users = [rest for word, rest in ins if word == "USER"]
    assert users and users[-1].split(":")[0] not in ("root", "0")  # non-root at run time
    assert len([1 for word, _ in ins if word == "EXPOSE"]) == 1
    health = [rest for word, rest in ins if word == "HEALTHCHECK"]
    assert len(health) == 1 and "/healthz" in health[0]
    env = image_env()
    assert env["MULTIGRASP_MODEL_PATH"].startswith("/app/models/")
    assert any(word == "COPY" and "models/" in rest for word, rest in ins)  # model baked in
    assert "MULTIGRASP_WORKERS" in env  # configurable workers
    ignore = (ROOT / ".dockerignore").read_text()
    assert "!models/" in ignore and "!service/" in ignore


def test_compose_file_is_consistent():
    compose = yaml.safe_load(COMPOSE.read_text())
    services = compose["services"]
    assert {"multigrasp", "prometheus", "grafana"} <= set(services)
    assert services["multigrasp"]["build"] == "."  # mounts: test_compose_services_refer_to_files_that_exist
    container_port = image_env()["MULTIGRASP_PORT"]
    assert any(p.endswith(f":{container_port}") for p in services["multigrasp"]["ports"])
    prom = yaml.safe_load(PROM.read_text())
    targets = prom["scrape_configs"][0]["static_configs"][0]["targets"]
    assert targets == [f"multigrasp:{container_port}"]
    grafana_ds = yaml.safe_load((ROOT / "deploy/grafana/provisioning/datasources/prometheus.yml").read_text())
    assert grafana_ds["datasources"][0]["url"] == "http://prometheus:9090"


def compose_config(path: Path) -> subprocess.CompletedProcess:
    """``docker-compose config`` of Docker Compose v2 itself (the ``compose-go`` dev dependency
    ships its binary; no daemon needed): the compose specification's schema plus Compose's own
    loader checks, and the normalised model as JSON."""
    import compose  # the compose-go package: its wrapper drops the exit code, so call the binary

    binary = Path(compose.__file__).parent / "docker-compose"
    return subprocess.run(
        [str(binary), "-f", str(path), "config", "--format", "json"],
        capture_output=True,
        text=True,
        timeout=60,
        check=False,
        cwd=path.parent,
    )


def test_compose_file_is_valid_against_the_compose_specification():
    r = compose_config(COMPOSE)
    assert r.returncode == 0, r.stderr
    model = json.loads(r.stdout)
    assert {"multigrasp", "prometheus", "grafana"} <= set(model["services"])


@pytest.mark.parametrize(
    ("service", "key", "value", "error"),
    [
        ("multigrasp", "ports", {"http": 8000}, "services.multigrasp.ports must be a array"),
        ("grafana", "restrat", "always", "additional properties 'restrat' not allowed"),
    ],
)
def test_compose_validator_rejects_an_invalid_file(tmp_path, service, key, value, error):
    """The check above can fail: the same file with one key of the wrong shape, or a key the
    specification does not have, is refused with an error naming it."""
    bad = yaml.safe_load(COMPOSE.read_text())
    bad["services"][service][key] = value
    path = tmp_path / "docker-compose.yml"
    path.write_text(yaml.safe_dump(bad))
    r = compose_config(path)
    assert r.returncode != 0 and error in r.stderr, r.stderr


def test_compose_services_refer_to_files_that_exist():
    """Every bind mount's source and the build's context and Dockerfile, as Compose resolves
    them, exist in the repository; Grafana's provisioning points into a mounted folder."""
    model = json.loads(compose_config(COMPOSE).stdout)
    build = model["services"]["multigrasp"]["build"]
    context = Path(build["context"])
    assert context == ROOT and (context / build.get("dockerfile", "Dockerfile")).is_file()
    mounts = {}
    for name, svc in model["services"].items():
        for vol in svc.get("volumes", []):
            assert vol["type"] == "bind", (name, vol)
            source = Path(vol["source"])
            assert source.exists() and ROOT in source.parents, f"{name} mounts missing {source}"
            mounts[vol["target"]] = source
    assert mounts["/etc/prometheus/prometheus.yml"] == PROM
    prom_args = model["services"]["prometheus"]["command"]
    assert "--config.file=/etc/prometheus/prometheus.yml" in prom_args
    providers = yaml.safe_load((ROOT / "deploy/grafana/provisioning/dashboards/multigrasp.yml").read_text())
    dash_dir = Path(providers["providers"][0]["options"]["path"])
    assert mounts[str(dash_dir)] == DASHBOARD.parent and DASHBOARD.is_file()
    home = Path(model["services"]["grafana"]["environment"]["GF_DASHBOARDS_DEFAULT_HOME_DASHBOARD_PATH"])
    assert (mounts[str(home.parent)] / home.name).is_file()


def test_promtool_accepts_the_prometheus_config():
    r = subprocess.run(
        ["promtool", "check", "config", str(PROM)], capture_output=True, text=True, timeout=60, check=False
    )
    assert r.returncode == 0, r.stdout + r.stderr


def test_dashboard_queries_use_exported_metrics(server, scene):
    r = httpx.post(f"{server.url}/grasps", json=json_request(scene, num_candidates=40, top_k=3), timeout=120)
    assert r.status_code == 200 and r.json()["grasps"]  # so every labelled series has samples
    dash = json.loads(DASHBOARD.read_text())
    titles = " ".join(p["title"].lower() for p in dash["panels"])
    for topic in ("latency", "throughput", "error", "funnel", "type"):
        assert topic in titles
    exported = set()
    for fam in text_string_to_metric_families(httpx.get(f"{server.url}/metrics").text):
        exported |= {s.name for s in fam.samples}
    used = set()
    for panel in dash["panels"]:
        for target in panel["targets"]:
            used |= set(re.findall(r"\bmultigrasp_[a-z_]+", target["expr"]))
    assert used and used <= exported, used - exported


def test_image_entrypoint_runs_outside_a_container(model_path, scene, tmp_path):
    """ENTRYPOINT + the image's ENV, run here with two workers (MULTIGRASP_WORKERS, as a
    compose file sets it); only the model path, port and numba cache directory are mapped
    to this machine."""
    entry = next(json.loads(rest) for word, rest in instructions() if word == "ENTRYPOINT")
    assert entry[0] == "multigrasp"
    argv = [str(Path(sys.executable).parent / entry[0]), *entry[1:]]
    env = image_env()
    env.pop("PATH", None)
    env.update(
        {"MULTIGRASP_MODEL_PATH": str(model_path), "MULTIGRASP_HOST": "127.0.0.1", "MULTIGRASP_WORKERS": "2"}
    )
    env["NUMBA_CACHE_DIR"] = str(tmp_path / "numba-cache")  # the image's /opt/numba-cache, here
    # the image's build step that compiles the kernels into that cache, run the same way
    build_step = next(rest for word, rest in instructions() if word == "RUN" and "warm_up" in rest)
    snippet = re.search(r'python -c "([^"]+)"', build_step).group(1)
    r = subprocess.run(
        [sys.executable, "-c", snippet],
        env={**os.environ, **env},
        capture_output=True,
        text=True,
        timeout=600,
        check=False,
    )
    assert r.returncode == 0, r.stderr
    srv = start_server(None, tmp_path, env=env, argv=argv)
    try:
        for seed in range(4):  # spread over both workers; metrics must add up across them
            r = httpx.post(
                f"{srv.url}/grasps",
                json=json_request(scene, num_candidates=40, top_k=3, seed=seed),
                timeout=120,
            )
            assert r.status_code == 200, r.text
        text = httpx.get(f"{srv.url}/metrics").text
        total = metric_sum(text, "multigrasp_http_requests_total", route="/grasps")
        assert total == 4
        pids = {entry.get("pid") for entry in srv.logs() if entry.get("msg") == "model ready"}
        assert len(pids) == 2  # two workers loaded the model
    finally:
        srv.stop()
