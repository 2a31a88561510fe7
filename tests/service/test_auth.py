"""Access control: the optional API key, which routes need it, and CORS — on live servers.

The default settings (/metrics needs the key, /healthz and /readyz do not) are covered in
tests/service/test_service.py; here the opposite settings show both are settings, and every way of
*almost* presenting the key is refused. CORS is off unless origins are configured, and then
only those origins get CORS headers.
"""

from __future__ import annotations

import time

import httpx
import numpy as np
import pytest
from helpers.server import start_server
from multigrasp_client import GraspClient
from multigrasp_client.errors import Unauthorized

KEY = "cell-7-" + "9f2c1e" * 5  # 37 characters
ORIGIN = "http://cell-ui.local:8080"
SMALL = {"num_candidates": 40, "seed": 0, "top_k": 3}


@pytest.fixture(scope="module")
def keyed(model_path, tmp_path_factory):
    srv = start_server(
        model_path,
        tmp_path_factory.mktemp("keyed"),
        env={
            "MULTIGRASP_API_KEY": KEY,
            "MULTIGRASP_AUTH_METRICS": "false",  # the opposite of both defaults
            "MULTIGRASP_AUTH_HEALTH": "true",
            "MULTIGRASP_CORS_ORIGINS": ORIGIN,
        },
        wait=False,  # /readyz needs the key on this server: wait with it
    )
    deadline = time.monotonic() + 180
    while True:
        assert srv.proc.poll() is None, srv.log_path.read_text()[-3000:]
        try:
            r = httpx.get(f"{srv.url}/readyz", headers={"Authorization": f"Bearer {KEY}"}, timeout=2)
            if r.status_code == 200:
                break
        except httpx.HTTPError:
            pass
        assert time.monotonic() < deadline, srv.log_path.read_text()[-3000:]
        time.sleep(0.2)
    yield srv
    srv.stop()


@pytest.fixture(scope="module")
def body(scene) -> dict:
    clouds = [
        {"points": c[::8].astype(float).tolist(), "camera_pose": np.asarray(p).tolist()}
        for c, p in zip(scene["clouds"], scene["poses"])
    ]
    return {"clouds": clouds, **SMALL}


def auth(value: str) -> dict[str, str]:
    return {"Authorization": value}


WRONG = {
    "none": {},
    "empty": auth(""),
    "scheme-only": auth("Bearer"),
    "basic-scheme": auth(f"Basic {KEY}"),
    "no-scheme": auth(KEY),
    "wrong-key": auth("Bearer " + "x" * len(KEY)),
    "one-char-off": auth("Bearer " + KEY[:-1] + ("0" if KEY[-1] != "0" else "1")),
    "prefix": auth("Bearer " + KEY[:-1]),
    "longer": auth("Bearer " + KEY + "0"),
    "case-changed": auth("Bearer " + KEY.upper()),
    "other-header": {"X-API-Key": KEY},
    "twice": auth(f"Bearer {KEY} {KEY}"),
}


@pytest.mark.parametrize("name", sorted(WRONG))
def test_grasps_refused_without_the_exact_key(keyed, body, name):
    r = httpx.post(f"{keyed.url}/grasps", json=body, headers=WRONG[name], timeout=60)
    assert r.status_code == 401, r.text
    assert r.headers["www-authenticate"] == "Bearer"
    err = r.json()["error"]
    assert err == {
        "code": "unauthorized",
        "message": "missing or wrong API key: send the header `Authorization: Bearer <key>`",
        "field": "Authorization",
    }


def test_key_in_the_query_string_is_not_accepted(keyed, body):
    r = httpx.post(f"{keyed.url}/grasps", params={"api_key": KEY}, json=body, timeout=60)
    assert r.status_code == 401


@pytest.mark.parametrize("scheme", ["Bearer", "bearer", "BEARER"])
def test_the_key_opens_grasps_and_model(keyed, body, scheme):
    """RFC 7235: the auth scheme is case-insensitive; the key is not."""
    r = httpx.post(f"{keyed.url}/grasps", json=body, headers=auth(f"{scheme} {KEY}"), timeout=60)
    assert r.status_code == 200, r.text
    assert r.json()["grasps"]
    assert httpx.get(f"{keyed.url}/model", headers=auth(f"{scheme} {KEY}"), timeout=10).status_code == 200


def test_model_card_needs_the_key(keyed):
    assert httpx.get(f"{keyed.url}/model", timeout=10).status_code == 401


def test_health_and_metrics_follow_their_settings(keyed):
    # MULTIGRASP_AUTH_HEALTH=true: liveness and readiness need the key
    for path in ("/healthz", "/readyz"):
        assert httpx.get(f"{keyed.url}{path}", timeout=10).status_code == 401, path
        assert httpx.get(f"{keyed.url}{path}", headers=auth(f"Bearer {KEY}"), timeout=10).status_code == 200
    # MULTIGRASP_AUTH_METRICS=false: Prometheus scrapes without it
    r = httpx.get(f"{keyed.url}/metrics", timeout=10)
    assert r.status_code == 200 and "multigrasp_rejected_requests_total" in r.text
    assert 'reason="auth"' in r.text  # the refusals above are counted


def test_sdk_with_and_without_the_key(keyed, scene):
    clouds = [c[::8] for c in scene["clouds"]]
    with GraspClient(keyed.url, api_key=KEY, timeout=60) as client:
        assert client.detect(clouds, scene["poses"], **SMALL).grasps
    n_before = _count_401(keyed)
    with GraspClient(keyed.url, timeout=60, retries=3) as client, pytest.raises(Unauthorized) as info:
        client.detect(clouds, scene["poses"], **SMALL)
    assert info.value.status == 401 and "Authorization: Bearer" in str(info.value)
    assert _count_401(keyed) == n_before + 1  # a 401 is not retried


def _count_401(srv) -> int:
    return sum(1 for e in srv.logs() if e.get("msg") == "request" and e.get("status") == 401)


def test_the_key_is_never_logged_or_echoed(keyed, body):
    r = httpx.post(f"{keyed.url}/grasps", json=body, headers=auth(f"Bearer {KEY}"), timeout=60)
    assert KEY not in r.text and KEY not in str(r.headers)
    wrong = "Bearer " + KEY[:-1] + "Z"
    r = httpx.post(f"{keyed.url}/grasps", json=body, headers=auth(wrong), timeout=60)
    assert KEY[:-1] not in r.text
    log = keyed.log_path.read_text()
    assert KEY not in log and KEY[:-1] not in log
    assert "authorization" not in log.lower().replace('"field": "authorization"', "")


def test_every_route_of_the_api_needs_the_key(keyed):
    """Each path of the served OpenAPI document, each method: 401 without the key, except
    what MULTIGRASP_AUTH_METRICS=false opens on this server; the page's data too."""
    schema = httpx.get(f"{keyed.url}/openapi.json", timeout=10).json()
    open_here = {"/metrics", "/stats"}
    some_id = "0" * 32
    checked = 0
    for path, methods in schema["paths"].items():
        for method in methods:
            r = httpx.request(method.upper(), keyed.url + path.replace("{request_id}", some_id), timeout=30)
            if path in open_here:
                assert r.status_code == 200, (method, path, r.text)
            else:
                assert r.status_code == 401, (method, path, r.text)
                assert r.json()["error"]["field"] == "Authorization"
                assert r.headers["www-authenticate"] == "Bearer"
            checked += 1
    assert checked >= 10
    assert httpx.get(f"{keyed.url}/ui/example-scene.npz", timeout=10).status_code == 401
    ok = httpx.get(f"{keyed.url}/ui/example-scene.npz", headers=auth(f"Bearer {KEY}"), timeout=10)
    assert ok.status_code == 200 and ok.content[:2] == b"PK"


def test_the_key_is_checked_before_the_query(keyed):
    """Without the key a caller learns nothing about the parameters: 401, not 422."""
    assert httpx.get(f"{keyed.url}/requests/recent?limit=0", timeout=10).status_code == 401
    r = httpx.get(f"{keyed.url}/requests/recent?limit=0", headers=auth(f"Bearer {KEY}"), timeout=10)
    assert r.status_code == 422 and r.json()["error"]["field"] == "limit"


def test_cors_only_for_configured_origins(keyed):
    pre = {
        "Access-Control-Request-Method": "POST",
        "Access-Control-Request-Headers": "authorization,content-type",
    }
    ok = httpx.options(f"{keyed.url}/grasps", headers={"Origin": ORIGIN, **pre}, timeout=10)
    assert ok.status_code == 200 and ok.headers["access-control-allow-origin"] == ORIGIN
    assert "authorization" in ok.headers["access-control-allow-headers"].lower()
    other = httpx.options(f"{keyed.url}/grasps", headers={"Origin": "http://evil.example", **pre}, timeout=10)
    assert "access-control-allow-origin" not in other.headers
    simple = httpx.get(f"{keyed.url}/metrics", headers={"Origin": "http://evil.example"}, timeout=10)
    assert "access-control-allow-origin" not in simple.headers
    # CORS off by default (no origins configured): tests/service/test_service.py::test_cors_off_by_default
