"""The service's fast path keeps the answer right: stacked pose conversion, the spliced JSON
body, the serialise timing and the start-up warm-up (real model, real engine, real bodies)."""

from __future__ import annotations

import json

import httpx
import numpy as np
import pytest
from multigrasp.service.engine import Engine, _poses_json
from multigrasp.service.metrics import Metrics
from multigrasp.service.settings import load_settings
from multigrasp_client.client import build_options, encode_request
from scipy.spatial.transform import Rotation


def test_stacked_pose_conversion_matches_one_by_one():
    rng = np.random.default_rng(4)
    m = np.tile(np.eye(4), (7, 2, 1, 1))
    m[..., :3, :3] = Rotation.random(14, random_state=5).as_matrix().reshape(7, 2, 3, 3)
    m[..., :3, 3] = rng.normal(size=(7, 2, 3))
    out = _poses_json(m)
    assert len(out) == 14
    for pose, mat in zip(out, m.reshape(-1, 4, 4)):
        assert pose["quaternion"] == Rotation.from_matrix(mat[:3, :3]).as_quat().tolist()
        assert pose["position"] == mat[:3, 3].tolist() and pose["matrix"] == mat.tolist()
    assert _poses_json(np.zeros((0, 2, 4, 4))) == []


@pytest.fixture(scope="module")
def engine(model_path):
    e = Engine.load(load_settings(model_path=model_path), Metrics())
    e.warmup()  # the real start-up path, including the multipart decoder warm-up
    yield e
    e.close()


def test_multipart_answer_is_valid_json_with_consistent_poses(engine, scene):
    kw = encode_request(scene["clouds"], scene["poses"], build_options(num_candidates=200, top_k=5, seed=1))
    req = httpx.Request("POST", "http://127.0.0.1/grasps", **kw)
    body = json.loads(engine.handle(req.headers["content-type"], req.read(), "rid-1"))
    assert body["request_id"] == "rid-1" and body["model"]["name"]
    assert {"counts", "timings_ms", "rounds", "num_candidates", "frame_id"} <= set(body)
    grasps = body["grasps"]
    assert grasps, "the tabletop scene has graspable objects"
    assert [g["id"] for g in grasps] == list(range(len(grasps)))
    probs = [g["probability"] for g in grasps]
    assert probs == sorted(probs, reverse=True)
    for g in grasps:
        for key in ("pose", "pregrasp"):
            mat = np.array(g[key]["matrix"])
            assert np.allclose(Rotation.from_quat(g[key]["quaternion"]).as_matrix(), mat[:3, :3], atol=1e-9)
            assert np.allclose(g[key]["position"], mat[:3, 3])
        # the pre-grasp pose is the palm pose backed off along the approach
        back = np.array(g["pose"]["position"]) - np.array(g["pregrasp"]["position"])
        assert np.dot(back, g["approach"]) > 0
    t = body["timings_ms"]
    assert t["serialise"] > 0 and t["decode"] > 0 and t["total"] >= t["score"]
