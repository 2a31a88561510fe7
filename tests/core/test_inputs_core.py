"""What real cells send, below HTTP: depth back-projection, PointCloud2 bytes, invalid points, `auto` tables.

The PointCloud2 bytes are built here with ``struct``, field by field, exactly as a ROS driver
lays them out (x y z, padding, rgb packed in a float, intensity; little- and big-endian;
padded rows) — independently of the reader under test. Back-projection is checked against the
simulator's own depth → points conversion (:func:`multigrasp.sim.camera.depth_to_points`).
"""

from __future__ import annotations

import struct

import numpy as np
import pytest
from multigrasp import depth as depth_mod
from multigrasp.cloud import accept_table, assemble, fit_table_ransac, valid_rows
from multigrasp.errors import InputError
from multigrasp.pointcloud2 import read_pointcloud2

ROS_TYPES = {7: "f", 8: "d", 2: "B", 4: "H", 6: "I", 5: "i"}


def ros_pointcloud2(
    points: np.ndarray, *, height: int = 1, big_endian: bool = False, xyz: int = 7, row_pad: int = 0
) -> tuple[dict, bytes]:
    """(layout, data) of a PointCloud2 as a driver writes it, point by point with struct:
    x, y, z (FLOAT32 or FLOAT64), 4 padding bytes, rgb (FLOAT32), intensity (UINT16), 2 padding."""
    end = ">" if big_endian else "<"
    c = ROS_TYPES[xyz]
    size = struct.calcsize(c)
    fields = [
        {"name": "x", "offset": 0, "datatype": xyz, "count": 1},
        {"name": "y", "offset": size, "datatype": xyz, "count": 1},
        {"name": "z", "offset": 2 * size, "datatype": xyz, "count": 1},
        {"name": "rgb", "offset": 3 * size + 4, "datatype": 7, "count": 1},
        {"name": "intensity", "offset": 3 * size + 8, "datatype": 4, "count": 1},
    ]
    fmt = end + c * 3 + "4x" + "f" + "H" + "2x"
    step = struct.calcsize(fmt)
    width = len(points) // height
    rows = []
    for r in range(height):
        row = b"".join(struct.pack(fmt, *map(float, p), 1.5, 7) for p in points[r * width : (r + 1) * width])
        rows.append(row + b"\xee" * row_pad)
    layout = {
        "height": height,
        "width": width,
        "fields": fields,
        "is_bigendian": big_endian,
        "point_step": step,
        "row_step": step * width + row_pad,
        "is_dense": False,
    }
    return layout, b"".join(rows)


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
        half = [0.04, 0.03, 0.04]
        p.createMultiBody(
            0,
            p.createCollisionShape(p.GEOM_BOX, halfExtents=half),
            p.createVisualShape(p.GEOM_BOX, halfExtents=half),
            basePosition=[0.0, 0.0, 0.04],
        )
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
def _example():
    from helpers.paths import ROOT

    z = np.load(ROOT / "service/multigrasp/examples/scene.npz")
    return [z["points_0"], z["points_1"]], [z["camera_pose_0"], z["camera_pose_1"]]


def test_auto_finds_the_example_table():
    clouds, poses = _example()
    scene = assemble(clouds, poses, table="auto")
    assert scene.table_plane is not None and not scene.warnings
    np.testing.assert_allclose(scene.table_plane[:3], [0, 0, 1], atol=1e-3)
    # a 30 cm workspace crop still shows a table
    scene = assemble(clouds, poses, table="auto", workspace=((-0.3, -0.3, -0.1), (0.0, 0.0, 0.3)))
    assert scene.table_plane is not None


def segmented_object(centred: bool = False) -> np.ndarray:
    """One object of the bundled scene as a segmentation gives it: camera 0's points of the
    object only (in the camera frame), no table."""
    clouds, poses = _example()
    world = clouds[0] @ poses[0][:3, :3].T + poses[0][:3, 3]
    inside = np.all((world >= (-0.3, -0.23, 0.012)) & (world <= (-0.145, -0.08, 0.2)), axis=1)
    obj = clouds[0][inside]
    return obj - obj.mean(axis=0) if centred else obj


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
    clouds, poses = _example()
    for table in (None, False, "none", "None"):
        scene = assemble(clouds, poses, table=table, voxel_size=0.01)
        assert scene.table_plane is None and scene.counts["after_table"] == scene.counts["after_workspace"]
