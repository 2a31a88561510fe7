"""What real robot cells send, over real HTTP: depth images, organised clouds with holes, ROS
PointCloud2, segmented objects without a table, camera-frame-only requests.

The scene is rendered by the simulator's depth camera (PyBullet, a box and a cylinder on a
plane, with the sensor-noise model's dropouts), quantised to a 16-bit millimetre image as a
RealSense gives it. Every other encoding is made from that image: its back-projection as an
organised cloud with NaN holes, a PointCloud2 built with ``struct`` like a ROS driver, .npy,
.pcd, .ply, JSON. Same seed ⇒ the same grasps, whatever the wire format.
"""

from __future__ import annotations

import base64
import io
import json

import httpx
import msgpack
import numpy as np
import pytest
from helpers.cli import run_cli, save_scene
from helpers.inputs import ros_pointcloud2, segmented_object
from helpers.scenes import sim_box
from helpers.server import json_request
from multigrasp import depth as depth_mod
from multigrasp.cloud_io import write_pcd, write_ply
from multigrasp_client import NO_TABLE, DepthImage, GraspClient, InvalidRequest, PointCloud2

OPTS = {"num_candidates": 60, "top_k": 10, "seed": 3}
W, H = 256, 192


# ------------------------------------------------------------------------------- the scene
@pytest.fixture(scope="module")
def rendered() -> dict:
    """A depth image of a box and a cylinder on a table, from the sim camera, in millimetres."""
    from multigrasp.sim import camera
    from multigrasp.sim.world import SimParams, add_plane, connect

    p = connect(SimParams(), render=True)
    try:
        add_plane(p)
        sim_box(p, [0.04, 0.03, 0.04], [0.03, -0.02, 0.04])
        cyl = {"radius": 0.03, "height": 0.12}
        p.createMultiBody(
            0,
            p.createCollisionShape(p.GEOM_CYLINDER, **cyl),
            p.createVisualShape(p.GEOM_CYLINDER, radius=0.03, length=0.12),
            basePosition=[-0.09, 0.06, 0.06],
        )
        K = camera.Intrinsics(width=W, height=H)
        pose = camera.look_at(np.array([0.42, -0.32, 0.48]), np.array([0.0, 0.0, 0.03]))
        z, _ = camera.render_depth(p, pose, K)
    finally:
        p.disconnect()
    z = camera.add_noise(z, np.random.default_rng(0))
    mm = np.round(z * 1000).astype(np.uint16)  # what a 16-bit depth stream holds
    intr = {"fx": K.fx, "fy": K.fy, "cx": K.cx, "cy": K.cy, "width": W, "height": H}
    buf = io.BytesIO()
    from PIL import Image

    Image.fromarray(mm).save(buf, format="PNG")
    cloud = depth_mod.backproject(mm, intr)  # (H·W)×3 float32, NaN at the holes
    assert 0.01 < np.isnan(cloud[:, 2]).mean() < 0.5  # holes, as a real camera has
    return {"mm": mm, "png": buf.getvalue(), "intr": intr, "pose": pose, "cloud": cloud}


def post(server, **kw) -> httpx.Response:
    return httpx.post(f"{server.url}/grasps", timeout=120, **kw)


def npy(arr: np.ndarray) -> bytes:
    buf = io.BytesIO()
    np.save(buf, arr, allow_pickle=False)
    return buf.getvalue()


def multipart(entry: dict, part: str, filename: str, data: bytes, **options) -> dict:
    request = json.dumps({"clouds": [entry], **options})
    return {
        "files": [
            ("request", ("request.json", request, "application/json")),
            (part, (filename, data, "application/octet-stream")),
        ]
    }


def key(body: dict) -> list[tuple]:
    return [(g["type"], g["candidate_index"], round(g["probability"], 6)) for g in body["grasps"]]


# the scene the filters see: the same whichever path read the cloud
SCENE_COUNTS = ("points_in", "after_workspace", "after_table", "after_voxel", "outside_table_extent")


def same_counts(a: dict, b: dict) -> None:
    # organised_clouds: which path read the cloud; at this camera's pixel pitch the pixel-grid
    # path keeps every pixel (3 mm voxels), so both give the same points
    skip = {"points_received", "invalid_points", "organised_clouds"}
    assert {k: v for k, v in a.items() if k not in skip} == {k: v for k, v in b.items() if k not in skip}


def b64(data: bytes) -> str:
    return base64.b64encode(data).decode()


# ---------------------------------------------------------------- done when: same grasps
def test_the_same_scene_in_every_encoding_gives_the_same_grasps(server, rendered, tmp_path):
    """Depth PNG (SDK multipart and JSON), float32 depth .npy in metres, PointCloud2 (LE float32
    multipart, JSON base64, BE float64 msgpack), organised .npy with NaN holes, .pcd/.ply with
    NaN, flat .npy, JSON lists (valid points only) and JSON base64 with NaN: the same scene, and
    identical grasps among the encodings that keep the pixel grid and among those that do not
    (the grid's normals come from neighbouring pixels, the others' from a radius search)."""
    pose, intr, cloud = rendered["pose"], rendered["intr"], rendered["cloud"]
    pose_json = pose.tolist()
    with GraspClient(server.url) as client:
        base = client.detect_depth(rendered["png"], intr, pose, **OPTS)
        assert len(base) > 0 and base.checks["table"] == "found"
        assert base.checks["approach_from_below"] == "applied"
        assert base.counts["points_received"] == W * H
        assert base.counts["invalid_points"] == int(np.isnan(cloud[:, 2]).sum()) > 0
        metres = rendered["mm"].astype(np.float32) * np.float32(0.001)
        results = {
            "sdk-depth-npy-metres": client.detect_depth(metres, intr, pose, **OPTS).raw,
            "sdk-depth-uint16-array": client.detect([DepthImage(rendered["mm"], intr)], [pose], **OPTS).raw,
            "sdk-flat-npy-with-nan": client.detect([cloud], [pose], **OPTS).raw,
        }
        layout, data = ros_pointcloud2(cloud, height=H)
        msg = {**layout, "data": data}  # what a ROS message holds (a dict here: no ROS needed)
        results["sdk-pointcloud2-dict"] = client.detect_pointcloud2(msg, pose, **OPTS).raw
        results["sdk-pointcloud2-pieces"] = client.detect(
            [PointCloud2(layout["fields"], data, layout["point_step"], W, H, layout["row_step"])],
            [pose],
            **OPTS,
        ).raw
    with GraspClient(server.url, encoding="json") as client:
        results["sdk-json-depth"] = client.detect_depth(rendered["png"], intr, pose, **OPTS).raw
    entry = {"camera_pose": pose_json}
    raw = {
        "json-depth-png": {
            "json": {
                "clouds": [{**entry, "depth": {"data": b64(rendered["png"])}, "intrinsics": intr}],
                **OPTS,
            }
        },
        "multipart-depth-part": multipart(
            {**entry, "intrinsics": intr}, "depth", "d.png", rendered["png"], **OPTS
        ),
        "json-pointcloud2": {
            "json": {"clouds": [{**entry, "pointcloud2": {**layout, "data": b64(data)}}], **OPTS}
        },
        "multipart-organised-npy": multipart(entry, "cloud", "c.npy", npy(cloud.reshape(H, W, 3)), **OPTS),
        "json-lists-valid-only": {
            "json": {
                "clouds": [{**entry, "points": cloud[np.isfinite(cloud[:, 2])].astype(np.float64).tolist()}],
                **OPTS,
            }
        },
        "json-base64-with-nan": {
            "json": {
                "clouds": [
                    {
                        **entry,
                        "points": {
                            "data": b64(cloud.astype("<f4").tobytes()),
                            "shape": list(cloud.shape),
                            "dtype": "float32",
                        },
                    }
                ],
                **OPTS,
            }
        },
    }
    be_layout, be_data = ros_pointcloud2(
        cloud.astype(np.float64), height=H, big_endian=True, xyz=8, row_pad=8
    )
    raw["msgpack-pointcloud2-be-f64-padded-rows"] = {
        "content": msgpack.packb(
            {"clouds": [{**entry, "pointcloud2": {**be_layout, "data": be_data}}], **OPTS}
        ),
        "headers": {"Content-Type": "application/msgpack"},
    }
    write_pcd(tmp_path / "c.pcd", cloud)
    write_ply(tmp_path / "c.ply", cloud)
    for suffix in ("pcd", "ply"):
        raw[f"multipart-{suffix}-with-nan"] = multipart(
            entry, "cloud", f"c.{suffix}", (tmp_path / f"c.{suffix}").read_bytes(), **OPTS
        )
    for name, kw in raw.items():
        r = post(server, **kw)
        assert r.status_code == 200, (name, r.text[:400])
        results[name] = r.json()
    refs = {True: base.raw}  # organised encodings against the depth PNG, the others against their first
    for name, body in results.items():
        ref = refs.setdefault("organised_clouds" in body["counts"], body)
        assert key(body) == key(ref), name
        for g, want in zip(body["grasps"], ref["grasps"]):
            np.testing.assert_allclose(g["pose"]["matrix"], want["pose"]["matrix"], atol=1e-9, err_msg=name)
        same_counts(body["counts"], ref["counts"])
        assert {k: body["counts"][k] for k in SCENE_COUNTS} == {k: base.counts[k] for k in SCENE_COUNTS}, name
        assert body["checks"] == base.raw["checks"], name
    assert len(refs) == 2  # both paths were exercised
    # every encoding that carries the holes counts the same invalid points
    for name in (
        "sdk-flat-npy-with-nan",
        "sdk-pointcloud2-dict",
        "multipart-organised-npy",
        "json-base64-with-nan",
        "multipart-pcd-with-nan",
        "msgpack-pointcloud2-be-f64-padded-rows",
    ):
        assert results[name]["counts"]["invalid_points"] == base.counts["invalid_points"], name
    assert results["json-lists-valid-only"]["counts"]["invalid_points"] == 0


def test_depth_intrinsics_as_camera_info_K(server, rendered):
    intr = rendered["intr"]
    k = {"K": [intr["fx"], 0, intr["cx"], 0, intr["fy"], intr["cy"], 0, 0, 1], "width": W, "height": H}
    camera_info = type("CameraInfo", (), {"k": k["K"], "width": W, "height": H})()  # a ROS 2 message's shape
    with GraspClient(server.url) as client:
        a = client.detect_depth(rendered["png"], intr, rendered["pose"], **OPTS)
        b = client.detect_depth(rendered["png"], k, rendered["pose"], **OPTS)
        c = client.detect_depth(rendered["png"], camera_info, rendered["pose"], **OPTS)
        # a 10 mm depth unit with depth_scale 0.01 is the same scene (to float32 rounding: v·0.01 is not
        # bit-identical to 10v·0.001, so the table plane is compared, not the grasps' ranking)
        d = client.detect_depth((rendered["mm"] // 10).astype(np.uint16) * 10, intr, rendered["pose"], **OPTS)
        e = client.detect_depth(rendered["mm"] // 10, intr, rendered["pose"], depth_scale=0.01, **OPTS)
    assert key(a.raw) == key(b.raw) == key(c.raw) and len(a) > 0
    assert e.counts["points_in"] == d.counts["points_in"] and len(e) > 0
    np.testing.assert_allclose(e.checks["table_plane"], d.checks["table_plane"], atol=1e-4)
    np.testing.assert_allclose(
        d.checks["table_plane"], [0, 0, 1, 0], atol=6e-3
    )  # the sim's floor, z = 0 (noisy)


# ------------------------------------------------------------------------------ no table
def test_no_table_is_expressible_everywhere(server, scene, tmp_path):
    """JSON null / "none", SDK False / "none" / NO_TABLE, CLI --table none: nothing removed."""
    bodies = {}
    for name, value in (("json-null", None), ("json-none", "none")):
        r = post(server, json=json_request(scene, table=value, **OPTS))
        assert r.status_code == 200, r.text
        bodies[name] = r.json()
    with GraspClient(server.url) as client:
        for value in (False, "none", NO_TABLE):
            bodies[f"sdk-{value}"] = client.detect(scene["clouds"], scene["poses"], table=value, **OPTS).raw
        default = client.detect(scene["clouds"], scene["poses"], table=None, **OPTS)  # None = server default
    path = save_scene(tmp_path / "scene.npz", scene)
    out = tmp_path / "g.json"
    r = run_cli(
        "detect",
        str(path),
        "--url",
        server.url,
        "--out",
        str(out),
        "--table",
        "none",
        "--k",
        "60",
        "--seed",
        "3",
    )
    assert r.returncode == 0, r.stdout + r.stderr
    bodies["cli-none"] = json.loads(out.read_text())
    for name, body in bodies.items():
        c = body["counts"]
        assert c["after_table"] == c["after_workspace"] == c["points_in"], name
        assert body["checks"] == {"table": "none", "table_plane": None, "approach_from_below": "skipped"}, (
            name
        )
    assert default.counts["after_table"] < default.counts["after_workspace"] / 2  # auto found the table
    assert default.checks["table"] == "found" and default.checks["approach_from_below"] == "applied"


@pytest.mark.parametrize("centred", [False, True])
def test_segmented_object_without_table_gets_grasps_by_default(server, centred):
    """One object cut out of the bundled scene (camera frame; or re-centred at the origin, as
    segmentation pipelines often save it), sent with no pose and no table option: `auto` finds
    no table (the object's largest face is too small), keeps every point, says so, and the
    grasps are on the object."""
    obj = segmented_object(centred)
    with GraspClient(server.url) as client:
        result = client.detect([obj], **OPTS)
    assert result.counts["after_table"] == result.counts["after_workspace"] == len(obj)
    assert "table_not_found" in result.warning_codes and "camera_frame" in result.warning_codes
    assert result.checks["table"] == "not_found" and result.checks["approach_from_below"] == "skipped"
    assert len(result) > 0
    from scipy.spatial import cKDTree

    d, _ = cKDTree(obj).query(np.array([g.contact_point for g in result]))
    assert d.max() < 0.006  # on the object's surface (3 mm voxels)


# ------------------------------------------------------------------------- camera frame only
def test_camera_frame_only_is_the_identity(server, rendered):
    cloud = rendered["cloud"]
    with GraspClient(server.url) as client:
        bare = client.detect([cloud], **OPTS)
        ident = client.detect([cloud], [np.eye(4)], **OPTS)
        no_table = client.detect([cloud], table=False, **OPTS)
    assert key(bare.raw) == key(ident.raw) and len(bare) > 0
    assert "camera_frame" in bare.warning_codes and "camera_frame" not in ident.warning_codes
    # the table is found in the camera frame too; its normal points at the camera (origin)
    d = bare.checks["table_plane"][3]
    assert bare.checks["approach_from_below"] == "applied" and d > 0
    assert no_table.checks["approach_from_below"] == "skipped"
    assert no_table.counts["after_approach"] == no_table.counts["after_point_count"]  # nothing refused


def test_poses_on_some_clouds_only_is_422(server, scene):
    body = json_request(scene, **OPTS)
    del body["clouds"][1]["camera_pose"]
    r = post(server, json=body)
    assert r.status_code == 422 and r.json()["error"]["field"] == "clouds[1].camera_pose"


# ------------------------------------------------------------------------- invalid points
def test_invalid_points_one_rule_in_every_encoding(server, rendered):
    """A cloud that is 70 % holes: dropped and counted the same everywhere, with a warning."""
    cloud = rendered["cloud"].copy()
    rng = np.random.default_rng(5)
    holes = rng.random(len(cloud)) < 0.7
    cloud[holes] = np.nan
    cloud[holes & (rng.random(len(cloud)) < 0.5)] = 0.0  # drivers also write (0, 0, 0)
    mm = rendered["mm"].copy().reshape(-1)
    mm[holes] = 0
    invalid = int((holes | np.isnan(rendered["cloud"][:, 2])).sum())
    entry = {"camera_pose": rendered["pose"].tolist()}
    layout, data = ros_pointcloud2(cloud, height=H)
    sends = {
        "b64": {
            "json": {
                "clouds": [
                    {
                        **entry,
                        "points": {"data": b64(cloud.astype("<f4").tobytes()), "shape": [len(cloud), 3]},
                    }
                ],
                **OPTS,
            }
        },
        "msgpack": {
            "content": msgpack.packb(
                {
                    "clouds": [
                        {**entry, "points": {"data": cloud.astype("<f4").tobytes(), "shape": [len(cloud), 3]}}
                    ],
                    **OPTS,
                }
            ),
            "headers": {"Content-Type": "application/msgpack"},
        },
        "npy": multipart(entry, "cloud", "c.npy", npy(cloud), **OPTS),
        "pointcloud2": multipart({**entry, "pointcloud2": layout}, "pointcloud2", "c.bin", data, **OPTS),
        "depth": multipart(
            {**entry, "intrinsics": rendered["intr"]}, "depth", "d.npy", npy(mm.reshape(H, W)), **OPTS
        ),
    }
    for name, kw in sends.items():
        r = post(server, **kw)
        assert r.status_code == 200, (name, r.text[:300])
        body = r.json()
        assert body["counts"]["invalid_points"] == invalid, name
        assert body["counts"]["points_in"] == W * H - invalid, name
        assert "many_invalid_points" in [w["code"] for w in body["warnings"]], name


def test_no_valid_point_is_422_in_every_encoding(server, rendered, tmp_path):
    nan = np.full((50, 3), np.nan, np.float32)
    zeros = np.zeros((50, 3), np.float32)
    entry = {"camera_pose": np.eye(4).tolist()}
    layout, data = ros_pointcloud2(nan, height=5)
    from PIL import Image

    buf = io.BytesIO()
    Image.fromarray(np.zeros((H, W), np.uint16)).save(buf, format="PNG")
    write_pcd(tmp_path / "n.pcd", nan)
    write_ply(tmp_path / "n.ply", nan)
    sends = {
        "json-zeros": ({"json": {"clouds": [{**entry, "points": zeros.tolist()}]}}, "clouds[0].points"),
        "b64-nan": (
            {"json": {"clouds": [{**entry, "points": {"data": b64(nan.tobytes()), "shape": [50, 3]}}]}},
            "clouds[0].points",
        ),
        "msgpack-nan": (
            {
                "content": msgpack.packb(
                    {"clouds": [{**entry, "points": {"data": nan.tobytes(), "shape": [50, 3]}}]}
                ),
                "headers": {"Content-Type": "application/msgpack"},
            },
            "clouds[0].points",
        ),
        "npy": (multipart(entry, "cloud", "c.npy", npy(nan)), "clouds[0].points"),
        "pcd": (multipart(entry, "cloud", "c.pcd", (tmp_path / "n.pcd").read_bytes()), "clouds[0].points"),
        "ply": (multipart(entry, "cloud", "c.ply", (tmp_path / "n.ply").read_bytes()), "clouds[0].points"),
        "pointcloud2": (
            {"json": {"clouds": [{**entry, "pointcloud2": {**layout, "data": b64(data)}}]}},
            "clouds[0].pointcloud2",
        ),
        "depth-png-zeros": (
            multipart({**entry, "intrinsics": rendered["intr"]}, "depth", "d.png", buf.getvalue()),
            "clouds[0].depth",
        ),
    }
    for name, (kw, field) in sends.items():
        r = post(server, **kw)
        assert r.status_code == 422, (name, r.status_code, r.text[:300])
        err = r.json()["error"]
        assert err["code"] == "no_valid_points" and err["field"] == field, (name, err)


def test_units_check_still_applies_to_depth(server, rendered):
    """A float depth image in millimetres sent as metres is a scene 1000× too large: 422."""
    entry = {"camera_pose": np.eye(4).tolist(), "intrinsics": rendered["intr"]}
    r = post(server, **multipart(entry, "depth", "d.npy", npy(rendered["mm"].astype(np.float32))))
    assert r.status_code == 422 and r.json()["error"]["code"] == "wrong_units"


# ------------------------------------------------------------------------------- bad input
def _bad_cases(rendered) -> list[tuple]:
    intr, png = rendered["intr"], rendered["png"]
    entry = {"camera_pose": np.eye(4).tolist()}
    layout, data = ros_pointcloud2(rendered["cloud"][:600], height=20)
    from PIL import Image

    eight = io.BytesIO()
    Image.fromarray(np.zeros((H, W), np.uint8)).save(eight, format="PNG")
    big = io.BytesIO()
    Image.fromarray(np.zeros((600, 600), np.uint16)).save(big, format="PNG")  # 360 000 px > 350 000 points
    no_z = {**layout, "fields": [f for f in layout["fields"] if f["name"] != "z"]}
    int_x = {**layout, "fields": [{**f, "datatype": 5} if f["name"] == "x" else f for f in layout["fields"]]}

    def js(cloud: dict) -> dict:
        return {"json": {"clouds": [{**entry, **cloud}]}}

    return [
        (
            "depth-size-vs-intrinsics",
            js({"depth": {"data": b64(png)}, "intrinsics": {**intr, "width": 640}}),
            422,
            "clouds[0].intrinsics",
        ),
        (
            "depth-negative-fx",
            js({"depth": {"data": b64(png)}, "intrinsics": {**intr, "fx": -300.0}}),
            422,
            "clouds[0].intrinsics.fx",
        ),
        (
            "depth-zero-fy-K",
            js({"depth": {"data": b64(png)}, "intrinsics": {"K": [300, 0, 1, 0, 0, 1, 0, 0, 1]}}),
            422,
            "clouds[0].intrinsics.K[4]",
        ),
        ("depth-without-intrinsics", js({"depth": {"data": b64(png)}}), 422, "clouds[0].intrinsics"),
        (
            "intrinsics-with-points",
            js({"points": [[0, 0, 1]], "intrinsics": intr}),
            422,
            "clouds[0].intrinsics",
        ),
        (
            "depth-and-points",
            js({"points": [[0, 0, 1]], "depth": {"data": b64(png)}, "intrinsics": intr}),
            422,
            "clouds[0]",
        ),
        (
            "depth-8-bit-png",
            js({"depth": {"data": b64(eight.getvalue())}, "intrinsics": intr}),
            422,
            "clouds[0].depth",
        ),
        (
            "depth-garbage",
            js({"depth": {"data": b64(b"\x89PNG\r\n\x1a\nnot really")}, "intrinsics": intr}),
            400,
            "clouds[0].depth",
        ),
        ("depth-bad-base64", js({"depth": {"data": "***"}, "intrinsics": intr}), 400, "clouds[0].depth.data"),
        (
            "depth-multipart-garbage",
            multipart({**entry, "intrinsics": intr}, "depth", "d.png", b"GIF89a..."),
            400,
            "depth[0]",
        ),
        (
            "depth-over-the-point-limit",
            multipart(
                {**entry, "intrinsics": {"fx": 500, "fy": 500, "cx": 300, "cy": 300}},
                "depth",
                "d.png",
                big.getvalue(),
            ),
            413,
            "depth[0]",
        ),
        (
            "depth-scale-zero",
            js({"depth": {"data": b64(png)}, "intrinsics": intr, "depth_scale": 0}),
            422,
            "clouds[0].depth_scale",
        ),
        ("depth-part-without-intrinsics", multipart(entry, "depth", "d.png", png), 422, "depth[0]"),
        ("png-as-cloud-file", multipart(entry, "cloud", "d.png", png), 422, "cloud[0]"),
        (
            "pc2-data-length",
            js({"pointcloud2": {**layout, "data": b64(data[:-10])}}),
            422,
            "clouds[0].pointcloud2.data",
        ),
        (
            "pc2-multipart-data-length",
            multipart({**entry, "pointcloud2": layout}, "pointcloud2", "c.bin", data + b"\0"),
            422,
            "clouds[0].pointcloud2.data",
        ),
        (
            "pc2-missing-z",
            js({"pointcloud2": {**no_z, "data": b64(data)}}),
            422,
            "clouds[0].pointcloud2.fields",
        ),
        (
            "pc2-integer-x",
            js({"pointcloud2": {**int_x, "data": b64(data)}}),
            422,
            "clouds[0].pointcloud2.fields[0].datatype",
        ),
        ("pc2-no-data", js({"pointcloud2": layout}), 422, "clouds[0].pointcloud2.data"),
        (
            "pc2-over-the-point-limit",
            js({"pointcloud2": {**layout, "height": 1000, "width": 1000, "data": b64(data)}}),
            413,
            "clouds[0].pointcloud2",
        ),
    ]


def test_bad_depth_and_pointcloud2_get_4xx_naming_the_field(server, rendered):
    for name, kw, status, field in _bad_cases(rendered):
        r = post(server, **kw)
        assert r.status_code == status, (name, r.status_code, r.text[:400])
        err = r.json()["error"]
        assert err["field"] == field and len(err["message"]) > 15, (name, err)
    assert post(server, json=json_request_ok(rendered)).status_code == 200  # still serving


def json_request_ok(rendered) -> dict:
    return {
        "clouds": [
            {
                "depth": {"data": b64(rendered["png"])},
                "intrinsics": rendered["intr"],
                "camera_pose": rendered["pose"].tolist(),
            }
        ],
        **OPTS,
    }


def test_sdk_raises_invalid_request_for_a_bad_depth_image(server, rendered):
    with GraspClient(server.url) as client, pytest.raises(InvalidRequest) as info:
        client.detect_depth(rendered["png"], {**rendered["intr"], "height": 100}, rendered["pose"])
    assert info.value.status == 422 and info.value.field == "clouds[0].intrinsics"


# ------------------------------------------------------------------------------------- CLI
def test_cli_detect_takes_a_depth_png_with_intrinsics(server, rendered, tmp_path):
    png = tmp_path / "depth.png"
    png.write_bytes(rendered["png"])
    i = rendered["intr"]
    out = tmp_path / "g.json"
    r = run_cli(
        "detect",
        str(png),
        "--url",
        server.url,
        "--out",
        str(out),
        "--intrinsics",
        str(i["fx"]),
        str(i["fy"]),
        str(i["cx"]),
        str(i["cy"]),
        "--camera-pose",
        *map(str, rendered["pose"].reshape(-1)),
        "--k",
        "60",
        "--top-k",
        "10",
        "--seed",
        "3",
        "--plot",
        str(tmp_path / "g.png"),
    )
    assert r.returncode == 0, r.stdout + r.stderr
    body = json.loads(out.read_text())
    with GraspClient(server.url) as client:
        want = client.detect_depth(rendered["png"], i, rendered["pose"], **OPTS)
    assert key(body) == key(want.raw) and body["grasps"]
    assert (tmp_path / "g.png").stat().st_size > 10_000
    # intrinsics in a JSON file (CameraInfo K), and the 9 numbers on the command line
    (tmp_path / "info.json").write_text(
        json.dumps({"K": [i["fx"], 0, i["cx"], 0, i["fy"], i["cy"], 0, 0, 1]})
    )
    for intr_args in (
        ["--intrinsics", str(tmp_path / "info.json")],
        ["--intrinsics", str(i["fx"]), "0", str(i["cx"]), "0", str(i["fy"]), str(i["cy"]), "0", "0", "1"],
    ):
        r = run_cli(
            "detect",
            str(png),
            "--url",
            server.url,
            "--out",
            str(out),
            *intr_args,
            "--camera-pose",
            *map(str, rendered["pose"].reshape(-1)),
            "--k",
            "60",
            "--seed",
            "3",
        )
        assert r.returncode == 0, r.stdout + r.stderr
        assert key(json.loads(out.read_text())) == key(want.raw)
    bad = run_cli("detect", str(png), "--url", server.url, timeout=120)
    assert bad.returncode == 2 and "--intrinsics" in bad.stderr


def test_async_client_sends_depth_and_pointcloud2(server, rendered):
    import asyncio

    from multigrasp_client import AsyncGraspClient

    layout, data = ros_pointcloud2(rendered["cloud"], height=H)

    async def both():
        async with AsyncGraspClient(server.url) as client:
            return await asyncio.gather(
                client.detect_depth(rendered["png"], rendered["intr"], rendered["pose"], **OPTS),
                client.detect_pointcloud2({**layout, "data": data}, rendered["pose"], **OPTS),
            )

    depth, pc2 = asyncio.run(both())
    with GraspClient(server.url) as client:
        want = client.detect_depth(rendered["png"], rendered["intr"], rendered["pose"], **OPTS)
    assert key(depth.raw) == key(pc2.raw) == key(want.raw) and len(want) > 0


# ------------------------------------------------- the client mirrors the service's intrinsics
def test_client_intrinsics_mirror_the_service_model():
    """What the SDK sends for each intrinsics form is what the service's ``Intrinsics`` model
    accepts, and what it refuses (strings, booleans, a distorted CameraInfo) fails before the
    upload with the service's reason."""
    from multigrasp.depth import parse_intrinsics
    from multigrasp.service.schemas import Intrinsics
    from multigrasp_client.inputs import intrinsics_json

    k = [600.0, 0.0, 320.0, 0.0, 600.0, 240.0, 0.0, 0.0, 1.0]

    class Ros1Info:  # attribute access, as a ROS message
        K, D, width, height = k, [0.0] * 5, 640, 480

    forms = [
        {"fx": 600, "fy": 600, "cx": 320, "cy": 240, "width": 640, "height": 480},
        {"K": k, "width": 640},
        {"k": k, "d": [0.0] * 5, "width": 640, "height": 480, "distortion_model": "plumb_bob"},
        Ros1Info(),
        np.array(k).reshape(3, 3),
    ]
    for form in forms:
        sent = intrinsics_json(form)
        Intrinsics.model_validate(sent)  # the service's schema takes it as it is
        intr = parse_intrinsics(sent)
        assert (intr.fx, intr.fy, intr.cx, intr.cy) == (600.0, 600.0, 320.0, 240.0), form
    for bad, words in [
        ({"fx": "600", "fy": 600, "cx": 320, "cy": 240}, "numbers"),
        ({"K": [True] * 9}, "numbers"),
        ({"k": k, "d": [0.1, 0, 0, 0, 0]}, "not all zeros"),
    ]:
        with pytest.raises(ValueError, match=words):
            intrinsics_json(bad)
