"""What real cells send, below HTTP: depth back-projection, PointCloud2 bytes, invalid points, `auto` tables.

The PointCloud2 bytes are built with ``struct`` (tests/helpers/inputs.py), field by field, as a ROS driver
lays them out (x y z, padding, rgb packed in a float, intensity; little- and big-endian;
padded rows) — independently of the reader under test. Back-projection is checked against the
simulator's own depth → points conversion (:func:`multigrasp.sim.camera.depth_to_points`).
"""

from __future__ import annotations

import struct

import numpy as np
import pytest
from helpers.inputs import example_views, ros_pointcloud2, segmented_object
from helpers.scenes import sim_box
from multigrasp import depth as depth_mod
from multigrasp.cloud import accept_table, assemble, fit_table_ransac, valid_rows
from multigrasp.errors import InputError
from multigrasp.pointcloud2 import read_pointcloud2

CLOUD = np.random.default_rng(0).uniform(-0.2, 0.2, (24, 3)).astype(np.float32) + np.float32([0, 0, 0.6])
CLOUD[5] = np.nan  # a driver's invalid pixel


# ------------------------------------------------------------------------------ PointCloud2
@pytest.mark.parametrize("big_endian", [False, True])
@pytest.mark.parametrize("xyz", [7, 8])
@pytest.mark.parametrize(("height", "row_pad"), [(1, 0), (4, 0), (4, 6)])
def test_pointcloud2_round_trip(big_endian, xyz, height, row_pad):
    layout, data = ros_pointcloud2(CLOUD, height=height, big_endian=big_endian, xyz=xyz, row_pad=row_pad)
    out = read_pointcloud2(layout, data)
    np.testing.assert_array_equal(out, CLOUD.astype(np.float64))  # NaN rows kept, in order


def test_pointcloud2_fields_in_any_order_and_offset():
    """rgb first, then z, x, y at odd offsets: the offsets decide, not the order."""
    fmt = "<f3xfff"  # rgb, 3 pad bytes, z, x, y
    data = b"".join(struct.pack(fmt, 0.5, z, x, y) for x, y, z in CLOUD[:4].tolist())
    fields = [
        {"name": "rgb", "offset": 0, "datatype": 7, "count": 1},
        {"name": "z", "offset": 7, "datatype": 7, "count": 1},
        {"name": "x", "offset": 11, "datatype": 7, "count": 1},
        {"name": "y", "offset": 15, "datatype": 7, "count": 1},
    ]
    layout = {
        "height": 1,
        "width": 4,
        "fields": fields,
        "point_step": 19,
        "row_step": 76,
        "is_bigendian": False,
    }
    np.testing.assert_array_equal(read_pointcloud2(layout, data), CLOUD[:4].astype(np.float64))


@pytest.mark.parametrize(
    ("change", "field", "words"),
    [
        (lambda lay, d: (lay, d[:-1]), "pointcloud2.data", "row_step × height"),
        (
            lambda lay, d: ({**lay, "width": lay["width"] + 1, "row_step": None}, d),
            "pointcloud2.data",
            "bytes",
        ),
        (
            lambda lay, d: ({**lay, "fields": [f for f in lay["fields"] if f["name"] != "z"]}, d),
            "pointcloud2.fields",
            "no z",
        ),
        (
            lambda lay, d: (
                {**lay, "fields": [{**f, "datatype": 5} if f["name"] == "x" else f for f in lay["fields"]]},
                d,
            ),
            "pointcloud2.fields[0].datatype",
            "FLOAT32",
        ),
        (
            lambda lay, d: (
                {**lay, "fields": [{**f, "datatype": 42} if f["name"] == "y" else f for f in lay["fields"]]},
                d,
            ),
            "pointcloud2.fields[1].datatype",
            "1–8",
        ),
        (lambda lay, d: ({**lay, "row_step": 4}, d), "pointcloud2.row_step", "point_step × width"),
        (lambda lay, d: ({**lay, "point_step": 8}, d), "pointcloud2.fields[2].offset", "point_step"),
        (lambda lay, d: ({**lay, "height": 0}, d), "pointcloud2.height", "≥ 1"),
    ],
)
def test_pointcloud2_bad_layouts_name_the_field(change, field, words):
    layout, data = change(*ros_pointcloud2(CLOUD, height=2))
    layout = {k: v for k, v in layout.items() if v is not None}
    with pytest.raises(InputError) as err:
        read_pointcloud2(layout, data)
    assert err.value.field == field and words in err.value.message, (err.value.field, err.value.message)


# ---------------------------------------------------------------------------- depth images
def test_backprojection_matches_the_simulators_camera():
    """The sim renders a box on a plane; our back-projection (camera frame, then the pose) puts
    every valid pixel where the sim's own conversion does."""
    from multigrasp.sim import camera
    from multigrasp.sim.world import SimParams, add_plane, connect

    p = connect(SimParams(), render=True)
    try:
        add_plane(p)
        sim_box(p, [0.04, 0.03, 0.04], [0.0, 0.0, 0.04])
        K = camera.Intrinsics(width=160, height=120)
        pose = camera.look_at(np.array([0.4, -0.3, 0.45]), np.zeros(3))
        z, _ = camera.render_depth(p, pose, K)
    finally:
        p.disconnect()
    intr = {"fx": K.fx, "fy": K.fy, "cx": K.cx, "cy": K.cy, "width": 160, "height": 120}
    pts = depth_mod.backproject(z, intr)  # float metres: scale 1
    assert pts.shape == (160 * 120, 3) and pts.dtype == np.float32
    valid = z.reshape(-1) > 0
    assert np.isnan(pts[~valid]).all() and np.isfinite(pts[valid]).all()
    world = pts[valid].astype(np.float64) @ pose[:3, :3].T + pose[:3, 3]
    np.testing.assert_allclose(world, camera.depth_to_points(z, pose, K), atol=2e-6)


def test_millimetre_png_and_float_metres_give_identical_points(tmp_path):
    """The same image as a 16-bit PNG (mm) and as float32 metres (mm × 0.001 in float32, what a
    driver computes) back-projects to bit-identical points; K (9 numbers) equals fx/fy/cx/cy."""
    from PIL import Image

    mm = np.random.default_rng(1).integers(300, 1500, (30, 40)).astype(np.uint16)
    mm[3, 4] = 0  # no return
    Image.fromarray(mm).save(tmp_path / "d.png")
    png = depth_mod.read_depth_bytes((tmp_path / "d.png").read_bytes())
    assert png.dtype == np.uint16 and (png == mm).all()
    four = {"fx": 50.0, "fy": 52.0, "cx": 19.5, "cy": 14.5, "width": 40, "height": 30}
    k9 = {"K": [50.0, 0, 19.5, 0, 52.0, 14.5, 0, 0, 1]}
    a = depth_mod.backproject(png, four)
    b = depth_mod.backproject(mm.astype(np.float32) * np.float32(0.001), k9)
    np.testing.assert_array_equal(a, b)
    assert np.isnan(a[3 * 40 + 4]).all()
    # a pixel by hand: (u, v) = (7, 2)
    z = float(np.float32(mm[2, 7]) * np.float32(0.001))
    np.testing.assert_allclose(a[2 * 40 + 7], [(7 - 19.5) / 50 * z, (2 - 14.5) / 52 * z, z], rtol=1e-6)


@pytest.mark.parametrize(
    ("intr", "field", "words"),
    [
        ({"fx": -500.0, "fy": 500.0, "cx": 1, "cy": 1}, "intrinsics.fx", "positive"),
        ({"fx": 500.0, "fy": 0.0, "cx": 1, "cy": 1}, "intrinsics.fy", "positive"),
        ({"K": [0, 0, 1, 0, 5, 1, 0, 0, 1]}, "intrinsics.K[0]", "positive"),
        ({"K": [5, 0, 1, 0, 5, 1, 0, 0]}, "intrinsics.K", "9"),
        ({"K": [5, 0, 1, 0, 5, 1, 0, 0, 2]}, "intrinsics.K", "pinhole"),
        ({"fx": 5.0, "fy": 5.0, "cx": 1.0}, "intrinsics", "cy"),
        ({"fx": 5.0, "fy": 5.0, "cx": 1, "cy": 1, "width": 0}, "intrinsics.width", "pixels"),
        ({"fx": 5.0, "fy": 5.0, "cx": 1, "cy": 1, "focal": 3}, "intrinsics", "unknown"),
    ],
)
def test_bad_intrinsics_name_the_field(intr, field, words):
    with pytest.raises(InputError) as err:
        depth_mod.parse_intrinsics(intr)
    assert err.value.field == field and words in err.value.message, (err.value.field, err.value.message)


def test_image_size_must_match_the_intrinsics():
    with pytest.raises(InputError) as err:
        depth_mod.backproject(
            np.ones((480, 640), np.uint16), {"fx": 1, "fy": 1, "cx": 0, "cy": 0, "width": 1280, "height": 720}
        )
    assert err.value.field == "intrinsics" and "640×480" in err.value.message


def test_depth_bytes_that_are_no_depth_image(tmp_path):
    from PIL import Image

    Image.fromarray(np.zeros((4, 4, 3), np.uint8)).save(tmp_path / "rgb.png")
    with pytest.raises(InputError, match="16-bit"):
        depth_mod.read_depth_bytes((tmp_path / "rgb.png").read_bytes())
    with pytest.raises(depth_mod.UndecodableImage):
        depth_mod.read_depth_bytes(b"\x89PNG\r\n\x1a\n garbage")
    with pytest.raises(depth_mod.UndecodableImage):
        depth_mod.read_depth_bytes(b"GIF89a")
    with pytest.raises(depth_mod.TooManyPixels):
        Image.fromarray(np.zeros((100, 100), np.uint16)).save(tmp_path / "big.png")
        depth_mod.read_depth_bytes((tmp_path / "big.png").read_bytes(), max_pixels=9999)


# ------------------------------------------------------------------------- invalid points
def test_one_invalid_point_rule():
    pts = np.array([[0.1, 0.2, 0.5], [np.nan, 0, 1], [0, np.inf, 1], [0, 0, 0], [0, 0, 0.5], [0.1, 0, 0]])
    assert valid_rows(pts).tolist() == [True, False, False, False, True, True]
    assert valid_rows(pts[[0, 4, 5]]) is None  # all valid: no row-wise pass


def test_assembly_drops_counts_and_warns_about_invalid_points():
    good = np.random.default_rng(2).uniform(-0.1, 0.1, (40, 3)) + [0, 0, 0.6]
    bad = np.full((60, 3), np.nan)
    bad[:10] = 0.0
    scene = assemble([np.r_[good, bad], good], [np.eye(4), np.eye(4)], voxel_size=0.0)
    assert scene.counts["invalid_points"] == 60
    assert scene.counts["points_received"] == 140 and scene.counts["points_in"] == 80
    assert [w["code"] for w in scene.warnings] == ["many_invalid_points"]
    assert "clouds[0]" in scene.warnings[0]["message"]
    masks = [np.r_[np.ones(40, bool), np.ones(60, bool)], np.zeros(40, bool)]
    scene = assemble([np.r_[good, bad], good], [np.eye(4), np.eye(4)], voxel_size=0.0, masks=masks)
    assert scene.target_mask.sum() == 40  # masks follow their points through the drop
    with pytest.raises(InputError) as err:
        assemble([good, bad], [np.eye(4), np.eye(4)])
    assert err.value.field == "clouds[1].points" and err.value.code == "no_valid_points"


# ------------------------------------------------------------------------------ auto table
def test_auto_finds_the_example_table():
    clouds, poses = example_views()
    scene = assemble(clouds, poses, table="auto")
    assert scene.table_plane is not None and not scene.warnings
    np.testing.assert_allclose(scene.table_plane[:3], [0, 0, 1], atol=1e-3)
    # a 30 cm workspace crop still shows a table
    scene = assemble(clouds, poses, table="auto", workspace=((-0.3, -0.3, -0.1), (0.0, 0.0, 0.3)))
    assert scene.table_plane is not None


@pytest.mark.parametrize("centred", [False, True])
def test_auto_does_not_take_an_objects_face_for_a_table(centred):
    obj = segmented_object(centred)
    plane = fit_table_ransac(obj.astype(np.float64))
    kept, why = accept_table(obj.astype(np.float64), plane, np.zeros((1, 3)))
    assert kept is None and "less than a table" in why
    scene = assemble([obj], [np.eye(4)], table="auto", voxel_size=0.0)
    assert scene.table_plane is None
    assert scene.counts["after_table"] == scene.counts["after_workspace"] == len(obj)
    assert [w["code"] for w in scene.warnings] == ["table_not_found"]


def test_a_plane_through_the_objects_is_refused():
    """A large plane with as many points below as above it (a cut through a scene) is no table."""
    rng = np.random.default_rng(3)
    sheet = np.c_[rng.uniform(-0.3, 0.3, (4000, 2)), np.zeros(4000)]
    blobs = np.r_[rng.normal([0.1, 0, 0.08], 0.02, (1500, 3)), rng.normal([-0.1, 0, -0.08], 0.02, (1500, 3))]
    pts = np.r_[sheet, blobs]
    cam = np.array([[0.0, -0.5, 0.6]])
    kept, why = accept_table(pts, np.array([0.0, 0, 1, 0]), cam)
    assert kept is None and "far side" in why
    kept, _ = accept_table(pts[pts[:, 2] > -0.01], np.array([0.0, 0, 1, 0]), cam)
    np.testing.assert_allclose(kept, [0, 0, 1, 0])  # the same plane with everything on top: a table


def test_table_none_spellings():
    clouds, poses = example_views()
    for table in (None, False, "none", "None"):
        scene = assemble(clouds, poses, table=table, voxel_size=0.01)
        assert scene.table_plane is None and scene.counts["after_table"] == scene.counts["after_workspace"]
