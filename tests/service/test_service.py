"""POST /grasps and the ops endpoints over real HTTP (uvicorn on 127.0.0.1, a real model)."""

from __future__ import annotations

import base64
import io
import json
import subprocess

import httpx
import msgpack
import numpy as np
import pytest
from helpers.cli import run_cli
from helpers.server import GUARD_KEY, AdmissionHold, json_request, start_server
from multigrasp.gripper import load_gripper

SPEC = load_gripper()
SMALL = {"num_candidates": 60, "top_k": 10, "seed": 3}


def post_json(server, body: dict, **kw) -> httpx.Response:
    return httpx.post(f"{server.url}/grasps", json=body, timeout=120, **kw)


def multipart(scene: dict, options: dict, suffix: str = ".npy") -> dict:
    entries = [{"camera_pose": np.asarray(p).tolist()} for p in scene["poses"]]
    files = [("request", ("request.json", json.dumps({"clouds": entries, **options}), "application/json"))]
    for i, c in enumerate(scene["clouds"]):
        buf = io.BytesIO()
        np.save(buf, c.astype(np.float64))
        files.append(("cloud", (f"c{i}{suffix}", buf.getvalue(), "application/octet-stream")))
    return {"files": files}


def grasp_key(body: dict) -> list[tuple]:
    return [(g["type"], g["candidate_index"], round(g["probability"], 6)) for g in body["grasps"]]


@pytest.fixture(scope="module")
def baseline(server, scene) -> dict:
    r = post_json(server, json_request(scene, **SMALL))
    assert r.status_code == 200, r.text
    body = r.json()
    assert body["grasps"], "the example scene must yield grasps"
    return body


# ---------------------------------------------------------------------------- encodings
def test_every_encoding_gives_the_same_grasps(server, scene, baseline):
    """Nested-list JSON, base64 JSON, multipart .npy and msgpack: identical grasps, same seed."""
    b64 = {
        "clouds": [
            {
                "points": {
                    "data": base64.b64encode(c.astype("<f4").tobytes()).decode(),
                    "shape": list(c.shape),
                    "dtype": "float32",
                },
                "camera_pose": np.asarray(p).tolist(),
            }
            for c, p in zip(scene["clouds"], scene["poses"])
        ],
        **SMALL,
    }
    r_b64 = post_json(server, b64)
    r_npy = httpx.post(f"{server.url}/grasps", timeout=120, **multipart(scene, SMALL))
    packed = {
        "clouds": [
            {
                "points": {"data": c.astype("<f4").tobytes(), "shape": list(c.shape), "dtype": "<f4"},
                "camera_pose": np.asarray(p).tolist(),
            }
            for c, p in zip(scene["clouds"], scene["poses"])
        ],
        **SMALL,
    }
    r_mp = httpx.post(
        f"{server.url}/grasps",
        content=msgpack.packb(packed),
        headers={"Content-Type": "application/msgpack"},
        timeout=120,
    )
    for r in (r_b64, r_npy, r_mp):
        assert r.status_code == 200, r.text
        assert grasp_key(r.json()) == grasp_key(baseline)
        assert r.json()["counts"] == baseline["counts"]


def test_pose_as_position_quaternion_equals_matrix(server, scene, baseline):
    from scipy.spatial.transform import Rotation

    body = json_request(scene, **SMALL)
    for cloud, pose in zip(body["clouds"], scene["poses"]):
        cloud["camera_pose"] = {
            "position": pose[:3, 3].tolist(),
            "quaternion": Rotation.from_matrix(pose[:3, :3]).as_quat().tolist(),
        }
    r = post_json(server, body)
    assert r.status_code == 200, r.text
    got = r.json()["grasps"][0]
    want = baseline["grasps"][0]
    assert got["type"] == want["type"]
    np.testing.assert_allclose(got["pose"]["matrix"], want["pose"]["matrix"], atol=1e-6)


# ---------------------------------------------------------------------------- semantics
def test_grasps_ranked_by_probability_and_well_formed(baseline):
    grasps = baseline["grasps"]
    probs = [g["probability"] for g in grasps]
    assert probs == sorted(probs, reverse=True)
    assert len(grasps) <= SMALL["top_k"]
    assert [g["id"] for g in grasps] == list(range(len(grasps)))
    for g in grasps:
        assert g["type"] in SPEC.type_names and SPEC.type_names[g["type_index"]] == g["type"]
        assert set(g["probabilities"]) == set(SPEC.type_names)
        assert g["probabilities"][g["type"]] == pytest.approx(g["probability"])
        m = np.array(g["pose"]["matrix"])
        rot = m[:3, :3]
        np.testing.assert_allclose(rot.T @ rot, np.eye(3), atol=1e-6)
        assert np.linalg.det(rot) == pytest.approx(1.0, abs=1e-6)
        np.testing.assert_allclose(rot[:, 0], g["closing"], atol=1e-6)
        np.testing.assert_allclose(rot[:, 1], g["axis"], atol=1e-6)
        np.testing.assert_allclose(rot[:, 2], g["approach"], atol=1e-6)
        # palm centre = c − d·approach, d the type's offset plus the placement's back-off;
        # pre-grasp further back along −approach
        d = g["palm_offset"]
        nominal = SPEC.palm_offsets[g["type_index"]]
        assert nominal - 1e-9 <= d <= nominal + 0.04 + 1e-9
        c, z = np.array(g["contact_point"]), np.array(g["approach"])
        np.testing.assert_allclose(m[:3, 3], c - d * z, atol=1e-6)
        np.testing.assert_allclose(g["pose"]["position"], m[:3, 3], atol=1e-9)
        pre = np.array(g["pregrasp"]["matrix"])
        np.testing.assert_allclose(pre[:3, 3], c - (d + SPEC.pregrasp_distance) * z, atol=1e-6)
    assert baseline["model"]["name"] and baseline["model"]["version"]
    for stage in (
        "points_in",
        "after_preprocess",
        "generated",
        "after_collision",
        "after_point_count",
        "scored",
    ):
        assert stage in baseline["counts"]
    for stage in ("preprocess", "gen", "filters", "encode", "score", "total"):
        assert baseline["timings_ms"][stage] >= 0


def test_min_probability_and_top_k(server, scene, baseline):
    cut = baseline["grasps"][len(baseline["grasps"]) // 2]["probability"]
    r = post_json(server, json_request(scene, **{**SMALL, "min_probability": cut, "top_k": 3}))
    assert r.status_code == 200, r.text
    grasps = r.json()["grasps"]
    assert 1 <= len(grasps) <= 3
    assert all(g["probability"] >= cut for g in grasps)
    assert grasp_key(r.json()) == grasp_key(baseline)[: len(grasps)]


@pytest.mark.parametrize("types", [["pincher"], ["basic_power", "basic_precision"]])
def test_type_mask_is_honoured(server, scene, types):
    r = post_json(server, json_request(scene, **{**SMALL, "grasp_types": types, "top_k": 50}))
    assert r.status_code == 200, r.text
    grasps = r.json()["grasps"]
    assert grasps, "masked request still finds grasps on the example scene"
    assert {g["type"] for g in grasps} <= set(types)


def test_target_box_yields_grasps_only_inside_it(server, scene, baseline):
    c = np.array(baseline["grasps"][0]["contact_point"])
    box = {"min": (c - 0.04).tolist(), "max": (c + 0.04).tolist()}
    r = post_json(server, json_request(scene, **{**SMALL, "target": {"box": box}, "top_k": 50}))
    assert r.status_code == 200, r.text
    grasps = r.json()["grasps"]
    assert grasps
    for g in grasps:
        p = np.array(g["contact_point"])
        assert np.all(p >= np.array(box["min"]) - 1e-9) and np.all(p <= np.array(box["max"]) + 1e-9)


def test_retries_double_k_when_nothing_is_feasible(server):
    """A bare plane: every gripper's fingers pass through it, so no candidate is ever
    feasible; the service runs 1 + max_retries rounds, doubling k each time."""
    g = np.linspace(-0.15, 0.15, 61)
    xx, yy = np.meshgrid(g, g)
    plane = np.c_[xx.ravel(), yy.ravel(), np.full(xx.size, 0.6)]  # 0.6 m in front of the camera
    cloud = {"points": plane.tolist(), "camera_pose": np.eye(4).tolist()}
    body = {"clouds": [cloud], "num_candidates": 20, "table": None}  # keep the plane
    r = post_json(server, {**body, "max_retries": 2})
    assert r.status_code == 200, r.text
    out = r.json()
    assert out["grasps"] == []
    assert out["rounds"] == 3
    assert out["num_candidates"] == 20 * 4
    r0 = post_json(server, {**body, "max_retries": 0}).json()
    assert r0["rounds"] == 1 and r0["num_candidates"] == 20


# ------------------------------------------------------------------------------- errors
def error_of(r: httpx.Response) -> dict:
    body = r.json()
    assert set(body) == {"error"} and {"code", "message", "field"} <= set(body["error"]), body
    return body["error"]


def test_unsupported_content_type_is_415(server):
    r = httpx.post(f"{server.url}/grasps", content=b"1 2 3", headers={"Content-Type": "text/plain"})
    assert r.status_code == 415
    assert "application/json" in error_of(r)["message"]


def test_malformed_bodies_are_400(server, scene):
    r = httpx.post(
        f"{server.url}/grasps", content=b'{"clouds": [', headers={"Content-Type": "application/json"}
    )
    assert r.status_code == 400 and error_of(r)["code"] == "decode_error"
    bad_b64 = {"clouds": [{"points": {"data": "***", "shape": [1, 3]}, "camera_pose": np.eye(4).tolist()}]}
    r = post_json(server, bad_b64)
    assert r.status_code == 400 and error_of(r)["field"] == "clouds[0].points.data"
    kw = multipart(scene, SMALL)
    name, (fname, data, ctype) = kw["files"][1]
    kw["files"][1] = (name, (fname, data[: len(data) // 2], ctype))  # truncated .npy
    r = httpx.post(f"{server.url}/grasps", timeout=60, **kw)
    assert r.status_code == 400 and error_of(r)["field"] == "cloud[0]"


def test_invalid_fields_are_422_naming_the_field(server, scene):
    r = post_json(server, json_request(scene, grasp_types=["claw"]))
    assert r.status_code == 422
    err = error_of(r)
    assert err["field"] == "grasp_types" and "pincher" in err["message"]
    r = post_json(server, json_request(scene, num_candidates=1))
    assert r.status_code == 422 and error_of(r)["field"] == "num_candidates"
    body = json_request(scene)
    body["clouds"][0]["camera_pose"] = {"position": [0, 0, 0], "quaternion": [0, 0, 0, 0]}
    r = post_json(server, body)
    assert r.status_code == 422 and error_of(r)["field"] == "clouds[0].camera_pose.quaternion"
    body = json_request(scene)
    body["clouds"][1]["points"] = [[0.0, 0.0]]
    r = post_json(server, body)
    assert r.status_code == 422 and error_of(r)["field"] == "clouds[1].points"


def test_over_limits_are_413(server, scene):
    big = np.zeros((360_000, 3), np.float32)  # over MULTIGRASP_MAX_POINTS=350000 of the test server
    r = httpx.post(
        f"{server.url}/grasps", timeout=60, **multipart({"clouds": [big], "poses": [np.eye(4)]}, {})
    )
    assert r.status_code == 413 and error_of(r)["field"] == "cloud[0]"  # the cloud that goes over
    r = httpx.post(
        f"{server.url}/grasps",
        content=b"x" * (17 * 2**20),  # over MULTIGRASP_MAX_BODY_BYTES=16 MiB
        headers={"Content-Type": "application/json"},
        timeout=60,
    )
    assert r.status_code == 413 and error_of(r)["code"] == "too_large"


def test_a_failed_request_does_not_poison_the_next(server, scene, baseline):
    assert post_json(server, json_request(scene, grasp_types=["claw"])).status_code == 422
    r = post_json(server, json_request(scene, **SMALL))
    assert r.status_code == 200 and grasp_key(r.json()) == grasp_key(baseline)


# ---------------------------------------------------------------------------- ops, ids
def test_request_id_in_header_body_and_logs(server, scene):
    r = post_json(server, json_request(scene, **SMALL), headers={"X-Request-ID": "robot-7-cycle-42"})
    assert r.status_code == 200
    assert r.headers["x-request-id"] == "robot-7-cycle-42" == r.json()["request_id"]
    lines = [entry for entry in server.logs() if entry.get("request_id") == "robot-7-cycle-42"]
    assert any(entry.get("msg") == "request" and entry.get("status") == 200 for entry in lines), lines
    r2 = httpx.get(f"{server.url}/healthz")
    assert len(r2.headers["x-request-id"]) == 32  # generated when none was sent


def test_health_ready_model_docs(server):
    assert httpx.get(f"{server.url}/healthz").json() == {"status": "ok"}
    ready = httpx.get(f"{server.url}/readyz")
    assert ready.status_code == 200 and ready.json()["ready"] is True
    card = httpx.get(f"{server.url}/model").json()
    assert card["gripper"]["name"] == SPEC.name and card["gripper"]["types"] == SPEC.type_names
    assert card["model"]["type_names"] and card["model"]["n_points"] > 0
    assert httpx.get(f"{server.url}/docs").status_code == 200
    schema = httpx.get(f"{server.url}/openapi.json").json()
    op = schema["paths"]["/grasps"]["post"]
    assert {"application/json", "multipart/form-data", "application/msgpack"} <= set(
        op["requestBody"]["content"]
    )
    assert {"200", "400", "413", "415", "422", "503"} <= set(op["responses"])
    assert "GraspRequest" in schema["components"]["schemas"]
    assert "ErrorResponse" in schema["components"]["schemas"]


def test_readyz_is_false_before_the_model_loads(model_path):
    """The app answers /readyz 503 until its lifespan has loaded and warmed up the model."""
    import asyncio

    from multigrasp.service.app import create_app
    from multigrasp.service.settings import load_settings

    app = create_app(load_settings(model_path=model_path, torch_threads=1))

    async def scenario():
        transport = httpx.ASGITransport(app=app)
        async with httpx.AsyncClient(transport=transport, base_url="http://svc") as client:
            before = await client.get("/readyz")
            early = await client.post("/grasps", json={"clouds": []})
            async with app.router.lifespan_context(app):
                for _ in range(600):
                    after = await client.get("/readyz")
                    if after.status_code == 200:
                        break
                    await asyncio.sleep(0.1)
        return before, early, after

    before, early, after = asyncio.run(scenario())
    assert before.status_code == 503 and before.json()["ready"] is False
    assert "loading model" in before.json()["reason"] and before.json()["failed"] is False  # still loading
    assert early.status_code == 503 and early.json()["error"]["code"] == "not_ready"
    assert early.headers["retry-after"]
    assert after.status_code == 200 and after.json()["ready"] is True


# --------------------------------------------------------------- overload and access
def test_overload_answers_503_with_retry_after(guarded, scene):
    """The one-slot, no-queue service with its slot held (deterministically, by a request
    still sending its body): every further request is shed at once with 503 + Retry-After on
    a kept-alive connection (its upload is skipped, so the client reads the answer); the held
    request, once its body arrives, is served."""
    body = json_request(scene, num_candidates=200, seed=1)
    auth = {"Authorization": "Bearer " + GUARD_KEY}
    raw = json.dumps(body).encode()
    with AdmissionHold(guarded.url, raw, "application/json", 1, auth) as hold:
        hold.wait_admitted(guarded.url, auth)
        for _ in range(4):
            r = httpx.post(f"{guarded.url}/grasps", json=body, headers=auth, timeout=120)
            assert r.status_code == 503, r.text
            assert r.headers["retry-after"] == "2" and error_of(r)["code"] == "overloaded"
            assert r.headers.get("connection") != "close" and r.headers["x-request-id"]
        # a wrong key is still told so under overload, not 503
        assert httpx.post(f"{guarded.url}/grasps", json=body, timeout=120).status_code == 401
        assert hold.release() == [200]
    assert httpx.post(f"{guarded.url}/grasps", json=body, headers=auth, timeout=120).status_code == 200


def test_api_key_required_and_compared(guarded, scene):
    body = json_request(scene, **SMALL)
    r = post_json(guarded, body)
    assert r.status_code == 401 and r.headers["www-authenticate"] == "Bearer"
    assert error_of(r)["field"] == "Authorization"
    assert post_json(guarded, body, headers={"Authorization": "Bearer wrong"}).status_code == 401
    assert post_json(guarded, body, headers={"Authorization": "Bearer " + GUARD_KEY}).status_code == 200
    # defaults: /metrics needs the key, /healthz and /readyz do not
    assert httpx.get(f"{guarded.url}/metrics").status_code == 401
    assert (
        httpx.get(f"{guarded.url}/metrics", headers={"Authorization": "Bearer " + GUARD_KEY}).status_code
        == 200
    )
    assert httpx.get(f"{guarded.url}/healthz").status_code == 200
    assert httpx.get(f"{guarded.url}/model").status_code == 401


def test_cors_off_by_default(server):
    r = httpx.options(
        f"{server.url}/grasps",
        headers={"Origin": "http://evil.example", "Access-Control-Request-Method": "POST"},
    )
    assert "access-control-allow-origin" not in r.headers


# --------------------------------------------------------------------------- start-up
def run_serve(*args: str, env: dict[str, str] | None = None) -> subprocess.CompletedProcess:
    return run_cli("serve", *args, env=env or {}, timeout=120)


def test_refuses_to_start_with_a_missing_model_or_bad_setting(tmp_path, model_path):
    missing = tmp_path / "nope.pt"
    r = run_serve("--model", str(missing))
    assert r.returncode == 2 and str(missing) in r.stderr and "MULTIGRASP_MODEL_PATH" in r.stderr
    r = run_serve("--model", str(model_path), env={"MULTIGRASP_WORKERS": "two"})
    assert r.returncode == 2 and "MULTIGRASP_WORKERS" in r.stderr
    r = run_serve("--model", str(model_path), env={"MULTIGRASP_API_KEY": "short"})
    assert r.returncode == 2 and "MULTIGRASP_API_KEY" in r.stderr


def test_corrupt_model_keeps_readyz_false_with_the_file_named(tmp_path):
    bad = tmp_path / "corrupt.pt"
    bad.write_bytes(b"this is not a model")
    srv = start_server(bad, tmp_path, wait=False)
    try:
        for _ in range(300):
            try:
                r = httpx.get(f"{srv.url}/readyz", timeout=2)
                if "cannot load" in (r.json().get("reason") or ""):
                    break
            except httpx.HTTPError:
                pass
            import time

            time.sleep(0.2)
        assert r.status_code == 503 and str(bad) in r.json()["reason"]
        g = httpx.post(f"{srv.url}/grasps", json={"clouds": []})
        assert g.status_code == 503 and str(bad) in g.json()["error"]["message"]
    finally:
        srv.stop()


def test_static_obstacles_prune_grasps(server, scene, baseline):
    """A shelf board declared over the objects blocks the approaches that pass through it."""
    shelf = {"type": "box", "center": [0.0, 0.0, 0.3], "half_extents": [0.4, 0.4, 0.05]}
    r = post_json(server, json_request(scene, **{**SMALL, "obstacles": [shelf]}))
    assert r.status_code == 200, r.text
    counts = r.json()["counts"]
    assert counts["generated"] == baseline["counts"]["generated"]  # same candidates
    # the placement finds no palm depth that keeps some hands clear of the board, the scene
    # check rejects the approaches through it
    assert counts["after_placement"] < baseline["counts"]["after_placement"]
    assert counts["after_scene"] < baseline["counts"]["after_scene"]
    bad = {"type": "mesh", "vertices": [[0, 0, 0], [1, 0, 0], [0, 1, 0]], "faces": [[0, 1, 7]]}
    r = post_json(server, json_request(scene, **{**SMALL, "obstacles": [bad]}))
    assert r.status_code == 422 and error_of(r)["field"] == "obstacles[0]"


def test_cors_when_configured_allows_only_the_listed_origins(model_path):
    import asyncio

    from multigrasp.service.app import create_app
    from multigrasp.service.settings import load_settings

    app = create_app(load_settings(model_path=model_path, cors_origins="http://cell-hmi.local"))

    async def preflight(origin: str) -> httpx.Response:
        async with httpx.AsyncClient(transport=httpx.ASGITransport(app=app), base_url="http://svc") as client:
            return await client.options(
                "/grasps", headers={"Origin": origin, "Access-Control-Request-Method": "POST"}
            )

    ok = asyncio.run(preflight("http://cell-hmi.local"))
    assert ok.headers["access-control-allow-origin"] == "http://cell-hmi.local"
    other = asyncio.run(preflight("http://evil.example"))
    assert "access-control-allow-origin" not in other.headers
